// Step 3, the faces the box collides with (face_selection.*): exact overlap and the facing rule.
#include <gtest/gtest.h>

#include "box_projection.h"
#include "face_selection.h"
#include "geometry.h"
#include "support/scenes.h"

namespace texstitch {
namespace {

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

}  // namespace
}  // namespace texstitch
