// Step 1, the texture cube (box_projection.*): box space, detail (s, t), the box projection.
#include <gtest/gtest.h>

#include <cmath>

#include "box_projection.h"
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

}  // namespace
}  // namespace texstitch
