// The wrap projection's geometry: welding the soup, the anchor, and the discrete exponential map.
// Every expected value is computed here from the shape's own formula (in-plane coordinates,
// great-circle angles, arc lengths), never by the code under test.
#include "welded_surface.h"

#include <gtest/gtest.h>

#include <cmath>

namespace texstitch {
namespace {

using internal::WeldedSurface;

using Soup = std::vector<glm::vec3>;  // 3 corners per triangle, as Geometry::positions

void add_triangle(Soup& s, glm::vec3 a, glm::vec3 b, glm::vec3 c) {
    s.insert(s.end(), {a, b, c});
}

std::size_t triangles(const Soup& s) {
    return s.size() / 3;
}

WeldedSurface weld(const Soup& s) {
    return internal::weld_surface(s.data(), triangles(s));
}

// ---------------------------------------------------------------------------------------------
// Welding

TEST(welded_surface, split_corners_weld_into_one_vertex_each) {
    // Two triangles of a quad, each with its own corners (as a UV seam leaves them), the second
    // set a few float ulps away:  c --- d
    //                             | \   |
    //                             a --- b
    Soup s;
    add_triangle(s, {0, 0, 0}, {1, 0, 0}, {0, 1, 0});
    add_triangle(s, {0, 1.0000001f, 0}, {1.0000001f, 0, 0}, {1, 1, 0});
    const WeldedSurface w = weld(s);
    EXPECT_EQ(w.vertex_count(), 4u);
    EXPECT_EQ(w.stats.corners_welded, 2u);
    EXPECT_EQ(w.corner_vertex[3], w.corner_vertex[2]);
    EXPECT_EQ(w.corner_vertex[4], w.corner_vertex[1]);
    EXPECT_EQ(w.stats.boundary_edges, 4u);
    EXPECT_EQ(w.stats.non_manifold_edges, 0u);
    // A flat quad: every vertex normal is the plane's.
    for (const glm::vec3& n : w.normals) EXPECT_NEAR(n.z, 1.0f, 1e-6f);
}

TEST(welded_surface, corners_farther_apart_than_the_tolerance_stay_apart) {
    // The same quad with the second triangle's corners 1e-3 of the diagonal away: not welded.
    Soup s;
    add_triangle(s, {0, 0, 0}, {1, 0, 0}, {0, 1, 0});
    add_triangle(s, {0, 1.0014f, 0}, {1.0014f, 0, 0}, {1, 1, 0});
    EXPECT_EQ(weld(s).vertex_count(), 6u);
}

TEST(welded_surface, two_sided_sheet_keeps_its_normal) {
    // A sheet modelled twice with opposite windings (a leaf): the normals must not cancel.
    Soup s;
    add_triangle(s, {0, 0, 0}, {1, 0, 0}, {0, 1, 0});
    add_triangle(s, {0, 0, 0}, {0, 1, 0}, {1, 0, 0});
    const WeldedSurface w = weld(s);
    ASSERT_EQ(w.vertex_count(), 3u);
    for (const glm::vec3& n : w.normals) EXPECT_NEAR(std::fabs(n.z), 1.0f, 1e-6f);
    EXPECT_EQ(w.stats.non_manifold_edges, 0u);  // each edge is shared by exactly two
}

TEST(welded_surface, octahedron_vertices_carry_its_angle_defect_and_faces_their_neighbours) {
    // The octahedron with vertices +-X, +-Y, +-Z: at each vertex four equilateral triangles of
    // side sqrt 2 (area sqrt 3 / 2) meet, so the angle defect is 2 pi - 4 pi / 3 = 2 pi / 3 over a
    // third of their area, 2 sqrt 3 / 3: K = pi / sqrt 3.
    Soup s;
    for (int sx : {-1, 1})
        for (int sy : {-1, 1})
            for (int sz : {-1, 1}) {
                const glm::vec3 a(static_cast<float>(sx), 0, 0), b(0, static_cast<float>(sy), 0),
                    c(0, 0, static_cast<float>(sz));
                if (sx * sy * sz > 0)
                    add_triangle(s, a, b, c);
                else
                    add_triangle(s, a, c, b);
            }
    const WeldedSurface w = weld(s);
    ASSERT_EQ(w.vertex_count(), 6u);
    EXPECT_EQ(w.stats.boundary_edges, 0u);
    for (float k : w.curvature) EXPECT_NEAR(k, 3.14159265f / std::sqrt(3.0f), 1e-5f);
    for (std::size_t t = 0; t < w.triangle_count; ++t)
        EXPECT_EQ(w.face_neighbour_begin[t + 1] - w.face_neighbour_begin[t], 3u);
    // Outward normals: each vertex normal points along its own axis.
    for (std::size_t v = 0; v < w.vertex_count(); ++v)
        EXPECT_NEAR(glm::dot(w.normals[v], glm::normalize(w.positions[v])), 1.0f, 1e-6f);
}

}  // namespace
}  // namespace texstitch
