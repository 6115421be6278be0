// Step 1, the texture cube (box_projection.*): box space, detail (s, t), the box projection.
#include <gtest/gtest.h>

#include <cmath>

#include "box_projection.h"
#include "face_setup.h"
#include "support/scenes.h"

namespace texstitch {
namespace {

TEST(box_projection, corners_of_the_front_face_map_to_0_and_1) {
    Box box = test::box_at({1, 2, 3}, {2, 4, 1});
    const internal::BoxFrame f = internal::make_box_frame(box);
    // Top-left of the front face: box (-w/2, +h/2): s = 0, t = 0.
    glm::vec2 st = f.detail_st(f.box_from_world({0, 4, 3.5f}));
    EXPECT_FLOAT_EQ(st.x, 0.0f);
    EXPECT_FLOAT_EQ(st.y, 0.0f);
    st = f.detail_st(f.box_from_world({2, 0, 3.5f}));  // bottom-right
    EXPECT_FLOAT_EQ(st.x, 1.0f);
    EXPECT_FLOAT_EQ(st.y, 1.0f);
}

TEST(box_projection, rotation_turns_box_axes_into_scene_axes) {
    // 90 degrees about +Y: box +X is scene -Z, box +Z (front) is scene +X.
    const glm::quat q = glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 1, 0));
    const internal::BoxFrame f = internal::make_box_frame(test::box_at({0, 0, 0}, {1, 1, 1}, q));
    const glm::vec3 p = f.box_from_world({0.3f, 0.0f, 0.0f});
    EXPECT_NEAR(p.z, 0.3f, 1e-6f);
    const glm::vec3 r = f.box_from_world({0.0f, 0.0f, -0.2f});
    EXPECT_NEAR(r.x, 0.2f, 1e-6f);
    glm::vec3 lo, hi;
    f.world_bounds(&lo, &hi);
    EXPECT_NEAR(hi.x, 0.5f, 1e-6f);
}

// A face whose texel_xy maps to box space as on the unit quad with identity UVs in a 64 x 64
// texture: box (x / 64 - 0.5, 0.5 - y / 64, 0). The box is 2 wide and 0.5 high, the detail 32 x 16.
// By the contract, s = bx / 2 + 0.5 and t = 0.5 - by / 0.5, in pixels (32 s, 16 t).
TEST(box_projection, a_face_point_lands_on_the_detail_pixel_of_its_box_coordinates) {
    const internal::BoxFrame frame =
        internal::make_box_frame(test::box_at({0, 0, 0}, {2, 0.5f, 1}));
    const internal::BoxProjection projection(frame, 32, 16);
    internal::FaceSetup face{};
    face.origin = glm::vec3(-0.5f, 0.5f, 0.0f);
    face.dx = glm::vec3(1.0f / 64.0f, 0.0f, 0.0f);
    face.dy = glm::vec3(0.0f, -1.0f / 64.0f, 0.0f);
    const internal::DetailAffine map = projection.face_map(face);
    // texel_xy (0, 0): box (-0.5, 0.5): s = 0.25, t = -0.5 -> pixel (8, -8). Per texel step in x
    // s grows by 1 / 128 (0.25 pixel), per step in y t grows by 1 / 32 (0.5 pixel).
    EXPECT_FLOAT_EQ(map.origin.x, 8.0f);
    EXPECT_FLOAT_EQ(map.origin.y, -8.0f);
    EXPECT_FLOAT_EQ(map.dx.x, 0.25f);
    EXPECT_FLOAT_EQ(map.dx.y, 0.0f);
    EXPECT_FLOAT_EQ(map.dy.x, 0.0f);
    EXPECT_FLOAT_EQ(map.dy.y, 0.5f);
    // One point: box (0.3, -0.1): s = 0.65, t = 0.7 -> pixel (20.8, 11.2).
    const glm::vec2 p = projection.point(face, {0.3f, -0.1f, 0.0f}, {1.0f, 0.0f, 0.0f});
    EXPECT_NEAR(p.x, 20.8f, 1e-5f);
    EXPECT_NEAR(p.y, 11.2f, 1e-5f);
    // The map and the point agree at the texel_xy point of that box point: (51.2, 38.4).
    EXPECT_NEAR(map.origin.x + 51.2f * map.dx.x + 38.4f * map.dy.x, p.x, 1e-4f);
    EXPECT_NEAR(map.origin.y + 51.2f * map.dx.y + 38.4f * map.dy.y, p.y, 1e-4f);
}

}  // namespace
}  // namespace texstitch
