// Box projection, face selection, sampling footprints and the pixel codec.
#include <gtest/gtest.h>

#include <cmath>

#include "../../stitch/src/box_projection.h"
#include "../../stitch/src/detail_sampling.h"
#include "../../stitch/src/face_selection.h"
#include "../../stitch/src/pixel_codec.h"
#include "../../stitch/src/uv_raster.h"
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

TEST(face_selection, triangle_crossing_the_box_with_all_vertices_outside_is_selected) {
    const glm::vec3 half(0.5f);
    EXPECT_TRUE(internal::triangle_overlaps_box({-5, -0.1f, 0}, {5, -0.1f, 0}, {0, 5, 0}, half));
}

TEST(face_selection, triangle_whose_bounds_overlap_but_plane_misses_is_rejected) {
    const glm::vec3 half(0.5f);
    // The plane x + y + z = 2.0 misses the unit box (nearest corner sum is 1.5), although the
    // triangle's bounds overlap the box.
    EXPECT_FALSE(internal::triangle_overlaps_box({2, 0, 0}, {0, 2, 0}, {0, 0, 2}, half));
    EXPECT_TRUE(internal::triangle_overlaps_box({1.4f, 0, 0}, {0, 1.4f, 0}, {0, 0, 1.4f}, half));
}

TEST(face_selection, sliver_beyond_a_box_edge_is_rejected) {
    const glm::vec3 half(0.5f);
    // A thin sliver near the box's (+x, +y) edge, running along z, tilted so that only an
    // edge-cross-axis separates it: its bounds and its plane both overlap the box.
    EXPECT_FALSE(
        internal::triangle_overlaps_box({1.2f, 0.0f, -1}, {0.0f, 1.2f, -1}, {0.0f, 1.2f, 1}, half));
    EXPECT_TRUE(
        internal::triangle_overlaps_box({0.9f, 0.0f, -1}, {0.0f, 0.9f, -1}, {0.0f, 0.9f, 1}, half));
}

TEST(face_selection, facing_follows_the_geometric_normal) {
    Scene s = test::scene_of({test::unit_quad()}, 8, 8);
    const internal::Geometry g = internal::flatten_scene(s);
    auto faces =
        internal::select_faces(g, internal::make_box_frame(test::box_at({0, 0, 0}, {1, 1, 1})), 0);
    ASSERT_EQ(faces.size(), 2u);
    EXPECT_TRUE(faces[0].facing && faces[1].facing);
    const glm::quat flip = glm::angleAxis(glm::radians(180.0f), glm::vec3(0, 1, 0));
    faces = internal::select_faces(
        g, internal::make_box_frame(test::box_at({0, 0, 0}, {1, 1, 1}, flip)), 0);
    ASSERT_EQ(faces.size(), 2u);
    EXPECT_FALSE(faces[0].facing || faces[1].facing);
}

TEST(uv_raster, conservative_coverage_includes_partly_covered_texels) {
    // Triangle (0.2, 0.2) - (3.8, 0.2) - (0.2, 3.8) in texel_xy.
    const internal::UvTriangle t = internal::make_uv_triangle({0.2f, 0.2f}, {3.8f, 0.2f}, {0.2f, 3.8f});
    int inside = 0, touched = 0;
    internal::rasterize_uv(t, 8, 8, Wrap::ClampToEdge, Wrap::ClampToEdge, Rect{0, 0, 8, 8}, 0.5f,
                         [&](int, int, float, float, float, float, float, bool in) {
                             ++touched;
                             inside += in ? 1 : 0;
                         });
    // Centres (i + .5, j + .5) with i + j + 1 <= 4: 4 + 3 + 2 + 1.
    EXPECT_EQ(inside, 10);
    // Squares meeting the closed triangle: the 10 above plus the three whose corner touches the
    // hypotenuse x + y = 4 at (1, 3), (2, 2) and (3, 1).
    EXPECT_EQ(touched, 13);
}

TEST(uv_raster, repeat_wraps_a_triangle_shifted_by_one_tile) {
    const internal::UvTriangle t =
        internal::make_uv_triangle({8.0f, 8.0f}, {16.0f, 8.0f}, {8.0f, 16.0f});
    int min_i = 100, max_i = -1;
    internal::rasterize_uv(t, 8, 8, Wrap::Repeat, Wrap::Repeat, Rect{0, 0, 8, 8}, 0.0f,
                         [&](int i, int, float, float, float, float, float, bool) {
                             min_i = std::min(min_i, i);
                             max_i = std::max(max_i, i);
                         });
    EXPECT_EQ(min_i, 0);
    EXPECT_EQ(max_i, 7);
    EXPECT_EQ(internal::wrap_index(-1, 8, Wrap::MirroredRepeat), 0);
    EXPECT_EQ(internal::wrap_index(9, 8, Wrap::MirroredRepeat), 6);
    EXPECT_EQ(internal::wrap_index(8, 8, Wrap::ClampToEdge), -1);
}

TEST(pixel_codec, srgb8_round_trips_every_byte_and_rounds_like_the_formula) {
    const internal::Srgb8& s = internal::srgb8();
    for (int i = 0; i < 256; ++i) EXPECT_EQ(s.encode(s.decode[i]), i);
    for (int k = 0; k <= 1000; ++k) {
        const float l = static_cast<float>(k) / 1000.0f;
        const long expected = std::lround(255.0 * static_cast<double>(internal::linear_to_srgb(l)));
        EXPECT_NEAR(static_cast<long>(s.encode(l)), expected, 1) << l;
    }
}

TEST(detail_sampling, magnification_is_bilinear_and_minification_averages) {
    DetailPyramid pyramid;
    ASSERT_EQ(prepare_detail(test::solid_image(128, 128, 1, 2, 3), true, &pyramid),
              "");  // 8 levels
    const glm::vec2 id_x(1, 0), id_y(0, 1);
    internal::Footprint fp = internal::make_footprint(id_x, id_y, pyramid);
    EXPECT_EQ(fp.taps, 1);
    EXPECT_EQ(fp.level, 0.0f);
    // Four detail pixels per texel in both directions: mip level 2, one tap.
    fp = internal::make_footprint({4, 0}, {0, 4}, pyramid);
    EXPECT_EQ(fp.taps, 1);
    EXPECT_NEAR(fp.level, 2.0f, 1e-6f);
    EXPECT_EQ(fp.level0, 2);
    EXPECT_FLOAT_EQ(fp.scale0.x, 0.25f);
    // Anisotropic 8:1 footprint: level 0, 8 taps along x.
    fp = internal::make_footprint({8, 0}, {0, 1}, pyramid);
    EXPECT_EQ(fp.taps, 8);
    EXPECT_NEAR(fp.level, 0.0f, 1e-6f);
    EXPECT_NEAR(std::fabs(fp.step.x), 1.0f, 1e-5f);
}

TEST(detail_sampling, pyramid_is_premultiplied_linear) {
    Image d = test::solid_image(4, 4, 255, 0, 0, 128);
    DetailPyramid p;
    ASSERT_EQ(prepare_detail(d, true, &p), "");
    ASSERT_EQ(p.levels.size(), 3u);
    EXPECT_NEAR(p.levels[0].at(0).r, 128.0f / 255.0f, 1.0f / 65535.0f);
    EXPECT_NEAR(p.levels[2].at(0).a, 128.0f / 255.0f, 1.0f / 65535.0f);
    Image bad = d;
    bad.pixels.pop_back();
    EXPECT_NE(prepare_detail(bad, true, &p), "");
}

}  // namespace
}  // namespace texstitch
