// The wrap projection's geometry: welding the soup, the anchor, and the
// discrete exponential map. Every expected value is computed here from the
// shape's own formula (in-plane coordinates, great-circle angles, arc lengths),
// never by the code under test.
#include "exponential_map.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <set>

#include <glm/gtc/quaternion.hpp>

#include "box_projection.h"
#include "geometry.h"
#include "welded_surface.h"

namespace texstitch {
namespace {

using internal::BoxFrame;
using internal::WeldedSurface;
using internal::WrapFace;
using internal::WrapMap;

constexpr double kPi = 3.14159265358979323846;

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

// A box whose axes are the columns of `axes` (box X, Y, Z in scene space).
BoxFrame box_frame(glm::vec3 center, glm::vec3 size, const glm::mat3& axes) {
    Box b;
    b.center = center;
    b.size = size;
    b.rotation = glm::quat_cast(axes);
    return internal::make_box_frame(b);
}

// Unit box axes with Z along `z` and X as near `x_hint` as the plane
// perpendicular to z allows.
glm::mat3 axes_from(glm::vec3 z, glm::vec3 x_hint) {
    z = glm::normalize(z);
    const glm::vec3 x = glm::normalize(x_hint - glm::dot(x_hint, z) * z);
    return glm::mat3(x, glm::cross(z, x), z);
}

bool all_finite(const WrapMap& m) {
    for (const glm::vec2& p : m.vertex_xy)
        if (!std::isfinite(p.x) || !std::isfinite(p.y)) return false;
    return true;
}

// An n x n grid of quads over [-size/2, size/2]^2 in the plane through `origin`
// spanned by unit u and v (normal u x v), two triangles a quad,
// counter-clockwise about u x v. Interior vertices are moved by up to `jitter`
// of a cell, in the plane, so the triangulation is irregular.
//   (i, j+1) -- (i+1, j+1)
//      |     \      |
//   (i, j) ---- (i+1, j)
struct Grid {
    int n = 0;
    std::vector<glm::dvec3> points;  // (n + 1)^2, row-major in j
    std::vector<glm::dvec2> plane;   // the same in (u, v) coordinates
    glm::dvec3 origin, u, v;
    glm::dvec3 at(int i, int j) const { return points[static_cast<std::size_t>(j) * (n + 1) + i]; }
};

Grid make_grid(glm::dvec3 origin, glm::dvec3 u, glm::dvec3 v, int n, double size, double jitter,
               unsigned seed) {
    Grid g;
    g.n = n;
    g.origin = origin;
    g.u = u;
    g.v = v;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> d(-1.0, 1.0);
    const double cell = size / n;
    for (int j = 0; j <= n; ++j) {
        for (int i = 0; i <= n; ++i) {
            glm::dvec2 q(-0.5 * size + i * cell, -0.5 * size + j * cell);
            if (i > 0 && j > 0 && i < n && j < n) q += jitter * cell * glm::dvec2(d(rng), d(rng));
            g.plane.push_back(q);
            g.points.push_back(origin + q.x * u + q.y * v);
        }
    }
    return g;
}

// The grid's triangles into the soup; `keep(i, j, second)` may drop some.
template <typename Keep>
void add_grid(Soup& s, const Grid& g, Keep keep) {
    for (int j = 0; j < g.n; ++j) {
        for (int i = 0; i < g.n; ++i) {
            const glm::vec3 a(g.at(i, j)), b(g.at(i + 1, j)), c(g.at(i, j + 1)),
                d(g.at(i + 1, j + 1));
            if (keep(i, j, false)) add_triangle(s, a, b, c);
            if (keep(i, j, true)) add_triangle(s, c, b, d);
        }
    }
}
void add_grid(Soup& s, const Grid& g) {
    add_grid(s, g, [](int, int, bool) { return true; });
}

// ---------------------------------------------------------------------------------------------
// Welding

TEST(welded_surface, split_corners_weld_into_one_vertex_each) {
    // Two triangles of a quad, each with its own corners (as a UV seam leaves
    // them), the second set a few float ulps away:  c --- d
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
    // The same quad with the second triangle's corners 1e-3 of the diagonal away:
    // not welded.
    Soup s;
    add_triangle(s, {0, 0, 0}, {1, 0, 0}, {0, 1, 0});
    add_triangle(s, {0, 1.0014f, 0}, {1.0014f, 0, 0}, {1, 1, 0});
    EXPECT_EQ(weld(s).vertex_count(), 6u);
}

TEST(welded_surface, two_sided_sheet_keeps_its_normal) {
    // A gently folded quad modelled twice, back to back (a leaf), split along one diagonal in
    // front and the other behind, so the windings nearly cancel at every vertex:
    //   c (0, 1, 0.1) --- d (1, 1, 0)
    //   |                 |
    //   a (0, 0, 0) ----- b (1, 0, 0.1)
    // The normal must still be the sheet's (within 10 degrees of +-Z), not what is left over.
    const glm::vec3 a(0, 0, 0), b(1, 0, 0.1f), c(0, 1, 0.1f), d(1, 1, 0);
    Soup s;
    add_triangle(s, a, b, c);  // front, facing +Z
    add_triangle(s, c, b, d);
    add_triangle(s, a, d, b);  // back, facing -Z
    add_triangle(s, a, c, d);
    const WeldedSurface w = weld(s);
    ASSERT_EQ(w.vertex_count(), 4u);
    for (const glm::vec3& n : w.normals) EXPECT_GT(std::fabs(n.z), std::cos(glm::radians(10.0f)));
}

TEST(welded_surface, octahedron_vertices_carry_its_angle_defect_and_faces_their_neighbours) {
    // The octahedron with vertices +-X, +-Y, +-Z: at each vertex four equilateral
    // triangles of side sqrt 2 (area sqrt 3 / 2) meet, so the angle defect is 2
    // pi - 4 pi / 3 = 2 pi / 3 over a third of their area, 2 sqrt 3 / 3: K = pi /
    // sqrt 3.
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

// ---------------------------------------------------------------------------------------------
// The anchor

TEST(wrap_anchor, ray_from_the_front_face_centre_hits_the_first_surface_inside_the_box) {
    // Two parallel squares at z = 0 and z = 0.3; the box (depth 1, centre z = 0)
    // sees z = 0.3 first, and only surfaces inside its depth.
    Soup s;
    for (float z : {0.0f, 0.3f}) {
        add_triangle(s, {-1, -1, z}, {1, -1, z}, {-1, 1, z});
        add_triangle(s, {-1, 1, z}, {1, -1, z}, {1, 1, z});
    }
    const WeldedSurface w = weld(s);
    const BoxFrame box = box_frame({0.2f, 0.1f, 0.0f}, {1, 1, 1}, glm::mat3(1.0f));
    const internal::SurfaceHit hit = internal::cast_anchor_ray(w, box);
    ASSERT_TRUE(hit.hit);
    EXPECT_GE(hit.triangle, 2u);
    EXPECT_NEAR(hit.point.z, 0.3f, 1e-6f);
    EXPECT_NEAR(hit.point.x, 0.2f, 1e-6f);
    EXPECT_NEAR(hit.distance, 0.2f, 1e-6f);  // front face at z = 0.5
    // Moved so that z = 0.3 lies above the front face: the hit is the lower
    // square.
    const BoxFrame low = box_frame({0.2f, 0.1f, -0.25f}, {1, 1, 0.5f}, glm::mat3(1.0f));
    EXPECT_NEAR(internal::cast_anchor_ray(w, low).point.z, 0.0f, 1e-6f);
    // Both squares beyond the depth: no hit.
    const BoxFrame none = box_frame({0, 0, 0.9f}, {1, 1, 0.4f}, glm::mat3(1.0f));
    EXPECT_FALSE(internal::cast_anchor_ray(w, none).hit);
}

// ---------------------------------------------------------------------------------------------
// A plane: wrap gives the in-plane coordinates

// The in-plane coordinates the wrap frame must give: anchor where the box's
// centre ray meets the plane, X = box X projected into the plane, Y = N x X, N
// turned towards box +Z.
struct PlaneExpectation {
    glm::dvec3 anchor, x, y;
};
PlaneExpectation expected_plane_frame(const Grid& g, const BoxFrame& box) {
    const glm::dmat3 axes = glm::transpose(glm::dmat3(box.box_from_world_rotation));
    const glm::dvec3 bx = axes[0], bz = axes[2];
    glm::dvec3 n = glm::normalize(glm::cross(g.u, g.v));
    const glm::dvec3 o = glm::dvec3(box.center) + bz * static_cast<double>(box.half.z);
    const double r = glm::dot(g.origin - o, n) / glm::dot(-bz, n);
    if (glm::dot(n, bz) < 0.0) n = -n;
    PlaneExpectation e;
    e.anchor = o - r * bz;
    e.x = glm::normalize(bx - glm::dot(bx, n) * n);
    e.y = glm::cross(n, e.x);
    return e;
}

TEST(wrap_map, plane_gives_the_in_plane_coordinates_for_any_anchor_and_turn) {
    // A 2 x 2 tilted plane, 24 x 24 quads, jittered; boxes tilted up to 35
    // degrees off its normal, turned about it, aimed at several points, from both
    // sides.
    const glm::dvec3 u = glm::normalize(glm::dvec3(1, 0.2, -0.3));
    const glm::dvec3 v = glm::normalize(glm::cross(glm::dvec3(0.1, 0.3, 1.0), u));
    const glm::dvec3 normal = glm::cross(u, v);
    const Grid g = make_grid({0.3, -0.2, 0.5}, u, v, 24, 2.0, 0.3, 7);
    Soup s;
    add_grid(s, g);
    const WeldedSurface w = weld(s);
    ASSERT_EQ(w.vertex_count(), 25u * 25u);
    struct Case {
        glm::dvec2 aim;  // in (u, v)
        double tilt;     // degrees off the normal
        double turn;     // degrees about it
        double side;     // +1 from the front, -1 from behind
    };
    const Case cases[] = {{{0.0, 0.0}, 0.0, 0.0, 1.0},
                          {{0.31, -0.22}, 20.0, 37.0, 1.0},
                          {{-0.6, 0.45}, 35.0, 160.0, 1.0},
                          {{0.05, 0.7}, 10.0, -75.0, -1.0},
                          {{-0.4, -0.5}, 0.0, 90.0, -1.0}};
    WrapMap m;
    for (const Case& c : cases) {
        SCOPED_TRACE(testing::Message() << "aim " << c.aim.x << "," << c.aim.y << " tilt " << c.tilt
                                        << " turn " << c.turn << " side " << c.side);
        const double turn = glm::radians(c.turn), tilt = glm::radians(c.tilt);
        const glm::dvec3 x0 = std::cos(turn) * u + std::sin(turn) * v;
        const glm::dvec3 z =
            c.side * (std::cos(tilt) * normal + std::sin(tilt) * glm::cross(normal, x0));
        const glm::dvec3 target = g.origin + c.aim.x * u + c.aim.y * v;
        // The box covers the whole plane: every vertex is in the region.
        const BoxFrame box = box_frame(glm::vec3(target + 0.1 * z), {6, 6, 3},
                                       axes_from(glm::vec3(z), glm::vec3(x0)));
        internal::compute_wrap_map(&m, w, box);
        ASSERT_TRUE(m.report.error.empty()) << m.report.error;
        const PlaneExpectation e = expected_plane_frame(g, box);
        EXPECT_NEAR(glm::distance(glm::dvec3(m.frame.origin), e.anchor), 0.0, 1e-6);
        EXPECT_NEAR(glm::distance(glm::dvec3(m.frame.x), e.x), 0.0, 1e-6);
        EXPECT_NEAR(glm::distance(glm::dvec3(m.frame.y), e.y), 0.0, 1e-6);
        EXPECT_EQ(m.frame.normal_turned, c.side < 0.0);
        EXPECT_EQ(m.report.vertices_reached, w.vertex_count());
        EXPECT_EQ(m.report.faces_mapped, w.triangle_count);
        EXPECT_EQ(m.report.faces_folded, 0u);
        EXPECT_TRUE(m.report.warnings.empty());
        double worst = 0.0;
        for (std::size_t vi = 0; vi < w.vertex_count(); ++vi) {
            const glm::dvec3 d = glm::dvec3(w.positions[vi]) - e.anchor;
            const glm::dvec2 expected(glm::dot(d, e.x), glm::dot(d, e.y));
            worst = std::max(worst, glm::distance(glm::dvec2(m.vertex_xy[vi]), expected));
        }
        // Float positions: the plane itself is flat only to ~1e-7 of its size.
        EXPECT_LT(worst, 1e-6);
    }
}

TEST(wrap_map, plane_agrees_with_box_mode_from_the_front_and_from_behind) {
    // Box Z along the normal: wrap (x, y) is the box-space (x, y) of every
    // vertex, so s = x / w + 0.5 and t = 0.5 - y / h are box mode's, upright from
    // either side.
    const Grid g = make_grid({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 16, 1.0, 0.25, 3);
    Soup s;
    add_grid(s, g);
    const WeldedSurface w = weld(s);
    for (float side : {1.0f, -1.0f}) {
        const glm::vec3 bz(0, 0, side);
        const BoxFrame box =
            box_frame({0.1f, -0.05f, 0.0f}, {1.5f, 1.2f, 0.5f},
                      axes_from(bz, glm::vec3(std::cos(0.4f), std::sin(0.4f), 0.0f)));
        WrapMap m;
        internal::compute_wrap_map(&m, w, box);
        std::size_t inside = 0;
        for (std::size_t vi = 0; vi < w.vertex_count(); ++vi) {
            const glm::vec3 p = box.box_from_world(w.positions[vi]);
            if (!box.contains(p)) continue;  // the box's corners leave the plane's corners out
            ++inside;
            ASSERT_TRUE(m.vertex_reached[vi]);
            EXPECT_NEAR(m.vertex_xy[vi].x, p.x, 1e-6f);
            EXPECT_NEAR(m.vertex_xy[vi].y, p.y, 1e-6f);
        }
        EXPECT_GT(inside, 200u);
    }
}

// ---------------------------------------------------------------------------------------------
// A sphere: geodesic distance and direction

// Icosphere of radius r about c, `levels` times subdivided (20 * 4^levels
// triangles), outward.
Soup icosphere(glm::dvec3 c, double r, int levels) {
    const double t = (1.0 + std::sqrt(5.0)) / 2.0;
    std::vector<glm::dvec3> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                                 {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                                 {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
    for (glm::dvec3& p : v) p = glm::normalize(p);
    std::vector<glm::ivec3> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                 {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                 {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                 {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
    for (int l = 0; l < levels; ++l) {
        std::map<std::pair<int, int>, int> mid;
        auto midpoint = [&](int a, int b) {
            const auto key = std::minmax(a, b);
            const auto it = mid.find(key);
            if (it != mid.end()) return it->second;
            v.push_back(glm::normalize(v[a] + v[b]));
            return mid[key] = static_cast<int>(v.size() - 1);
        };
        std::vector<glm::ivec3> next;
        for (const glm::ivec3& q : f) {
            const int ab = midpoint(q.x, q.y), bc = midpoint(q.y, q.z), ca = midpoint(q.z, q.x);
            next.insert(next.end(), {{q.x, ab, ca}, {q.y, bc, ab}, {q.z, ca, bc}, {ab, bc, ca}});
        }
        f = std::move(next);
    }
    Soup s;
    for (const glm::ivec3& q : f)
        add_triangle(s, glm::vec3(c + r * v[q.x]), glm::vec3(c + r * v[q.y]),
                     glm::vec3(c + r * v[q.z]));
    return s;
}

TEST(wrap_map, sphere_distance_within_1_percent_and_direction_within_half_a_degree_to_60_degrees) {
    // R = 0.7, 81,920 triangles (edges about 1/60 of R); the box holds the whole
    // sphere, aimed at a point off every symmetry axis and turned about it.
    const glm::dvec3 center(0.2, -0.1, 0.3);
    const double R = 0.7;
    const Soup s = icosphere(center, R, 6);
    const WeldedSurface w = weld(s);
    ASSERT_EQ(w.vertex_count(),
              40962u);  // 10 * 4^6 + 2: every split corner welded
    const glm::vec3 aim = glm::normalize(glm::vec3(0.3f, 0.5f, 0.81f));
    const BoxFrame box = box_frame(glm::vec3(center), glm::vec3(2.4f * static_cast<float>(R)),
                                   axes_from(aim, glm::vec3(-0.2f, 0.9f, 0.4f)));
    WrapMap m;
    internal::compute_wrap_map(&m, w, box);
    ASSERT_TRUE(m.report.error.empty());
    // The true sphere normal at the anchor, and the frame the contract asks for
    // around it.
    const glm::dvec3 a = glm::normalize(glm::dvec3(m.frame.origin) - center);
    const glm::dvec3 bx = glm::transpose(glm::dmat3(box.box_from_world_rotation))[0];
    const glm::dvec3 X = glm::normalize(bx - glm::dot(bx, a) * a), Y = glm::cross(a, X);
    std::size_t checked = 0;
    double worst_distance = 0.0, worst_angle = 0.0;
    for (std::size_t vi = 0; vi < w.vertex_count(); ++vi) {
        const glm::dvec3 p = glm::normalize(glm::dvec3(w.positions[vi]) - center);
        const double angle = std::acos(std::clamp(glm::dot(p, a), -1.0, 1.0));
        if (angle > kPi / 3.0) continue;
        ASSERT_TRUE(m.vertex_reached[vi]);
        const glm::dvec2 xy(m.vertex_xy[vi]);
        const double geodesic = R * angle;
        // Relative, but not below a hundredth of an edge where the geodesic is a
        // few edges long.
        const double distance_error = std::fabs(glm::length(xy) - geodesic);
        EXPECT_LE(distance_error, std::max(0.01 * geodesic, 1e-4 * R)) << "vertex " << vi;
        worst_distance = std::max(worst_distance, distance_error / std::max(geodesic, 1e-9));
        if (angle >= glm::radians(5.0)) {
            // The great circle leaves the anchor towards p's projection into the
            // tangent plane.
            const glm::dvec3 dir = p - glm::dot(p, a) * a;
            const double expected = std::atan2(glm::dot(dir, Y), glm::dot(dir, X));
            const double got = std::atan2(xy.y, xy.x);
            const double off = std::fabs(std::remainder(got - expected, 2.0 * kPi));
            EXPECT_LE(off, glm::radians(0.5)) << "vertex " << vi;
            worst_angle = std::max(worst_angle, off);
        }
        ++checked;
    }
    EXPECT_GT(checked,
              9000u);  // a 60-degree cap holds a quarter of the sphere's vertices
    std::printf(
        "sphere: %zu vertices to 60 degrees, worst distance error %.4f "
        "%%, worst angle "
        "%.4f degrees\n",
        checked, 100.0 * worst_distance, glm::degrees(worst_angle));
    EXPECT_EQ(m.report.faces_folded, 0u);
}

// ---------------------------------------------------------------------------------------------
// A cylinder with a UV seam inside the region

// Cylinder of radius r about +Y, `segments` columns, `rows` rows from y = -h/2
// to h/2, as two primitives: columns [0, split) and [split, segments). Column k
// spans phi = 2 pi k / segments - pi to the next (phi = atan2(x, z): phi = 0
// faces +Z), so the islands meet at column `split` and at the back (phi = pi).
// The second island's positions are computed in float (a few ulps from the
// first's at the seams) and its UVs are turned 90 degrees and halved: only
// positions may matter.
Scene split_cylinder(double r, double h, int segments, int rows, int split) {
    Scene scene;
    for (int island = 0; island < 2; ++island) {
        Primitive p;
        p.material = 0;
        p.uv_sets.resize(1);
        const int k0 = island == 0 ? 0 : split, k1 = island == 0 ? split : segments;
        for (int k = k0; k <= k1; ++k) {
            for (int j = 0; j <= rows; ++j) {
                const double y = -0.5 * h + h * j / rows;
                glm::vec3 pos;
                if (island == 0) {
                    const double phi = 2.0 * kPi * k / segments - kPi;
                    pos = glm::vec3(glm::dvec3(r * std::sin(phi), y, r * std::cos(phi)));
                } else {
                    const float phi =
                        6.2831853f * static_cast<float>(k) / static_cast<float>(segments) -
                        3.14159265f;
                    pos = glm::vec3(static_cast<float>(r) * std::sin(phi), static_cast<float>(y),
                                    static_cast<float>(r) * std::cos(phi));
                }
                p.positions.push_back(pos);
                const glm::vec2 uv(static_cast<float>(k - k0) / static_cast<float>(segments),
                                   static_cast<float>(j) / static_cast<float>(rows));
                p.uv_sets[0].push_back(island == 0 ? uv
                                                   : glm::vec2(0.5f + 0.5f * uv.y, 0.5f * uv.x));
            }
        }
        const auto at = [&](int k, int j) {
            return static_cast<std::uint32_t>((k - k0) * (rows + 1) + j);
        };
        for (int k = k0; k < k1; ++k) {
            for (int j = 0; j < rows; ++j) {
                // Outward: (k, j), (k+1, j), (k, j+1) runs counter-clockwise seen from
                // outside.
                p.indices.insert(p.indices.end(), {at(k, j), at(k + 1, j), at(k, j + 1),
                                                   at(k, j + 1), at(k + 1, j), at(k + 1, j + 1)});
            }
        }
        scene.primitives.push_back(std::move(p));
    }
    scene.materials.emplace_back();
    scene.materials[0].channels[0].image = 0;
    scene.image_sizes.push_back({256, 256});
    return scene;
}

TEST(wrap_map, cylinder_arc_length_within_half_a_percent_and_continuous_across_the_uv_seam) {
    // r = 0.3, 128 columns, 24 rows over h = 0.6; the seam at column 71 (phi
    // = 19.7 degrees). The detail is 0.9 x half the circumference wide: it wraps
    // to phi = +-81 degrees.
    const double r = 0.3;
    const int segments = 128, rows = 24, split = 71;
    const internal::Geometry g =
        internal::flatten_scene(split_cylinder(r, 0.6, segments, rows, split));
    const WeldedSurface w = internal::weld_surface(g.positions.data(), g.triangle_count);
    EXPECT_EQ(w.vertex_count(), static_cast<std::size_t>(segments * (rows + 1)));
    const double width = 0.9 * kPi * r;
    const double anchor_y = 0.013;
    const BoxFrame box = box_frame({0.0f, static_cast<float>(anchor_y), 0.0f},
                                   {static_cast<float>(width), 0.5f, 0.7f}, glm::mat3(1.0f));
    WrapMap m;
    internal::compute_wrap_map(&m, w, box);
    ASSERT_TRUE(m.report.error.empty());
    EXPECT_EQ(m.report.faces_folded, 0u);
    std::size_t checked = 0;
    for (std::size_t vi = 0; vi < w.vertex_count(); ++vi) {
        const glm::dvec3 p(w.positions[vi]);
        const double phi = std::atan2(p.x, p.z);
        const double arc = r * phi;
        if (std::fabs(arc) > 0.5 * width || std::fabs(p.y - anchor_y) > 0.25) continue;
        ASSERT_TRUE(m.vertex_reached[vi]);
        EXPECT_NEAR(m.vertex_xy[vi].x, arc, 0.005 * std::fabs(arc) + 1e-6) << "phi " << phi;
        EXPECT_NEAR(m.vertex_xy[vi].y, p.y - anchor_y, 0.005 * width) << "phi " << phi;
        ++checked;
    }
    EXPECT_EQ(checked,
              57u * 20u);  // 57 columns within +-81 degrees, 20 rows inside the box
    // Both islands' corners on the seam column carry one coordinate, and the
    // faces on both sides keep their orientation (the detail is not mirrored on
    // either island).
    const double seam_phi = 2.0 * kPi * split / segments - kPi;
    std::size_t seam_corners[2] = {0, 0};
    for (std::size_t t = 0; t < g.triangle_count; ++t) {
        for (int k = 0; k < 3; ++k) {
            const glm::dvec3 p(g.positions[t * 3 + k]);
            if (std::fabs(std::atan2(p.x, p.z) - seam_phi) > 1e-5 ||
                std::fabs(p.y - anchor_y) > 0.25)
                continue;
            const glm::vec2 xy = m.corner_xy(w, t, k);
            EXPECT_NEAR(xy.x, r * seam_phi, 0.005 * r * seam_phi);
            ++seam_corners[g.faces[t].primitive];
        }
        const glm::dvec3 c = (glm::dvec3(g.positions[t * 3]) + glm::dvec3(g.positions[t * 3 + 1]) +
                              glm::dvec3(g.positions[t * 3 + 2])) /
                             3.0;
        if (std::fabs(r * std::atan2(c.x, c.z)) < 0.5 * width && std::fabs(c.y - anchor_y) < 0.25) {
            EXPECT_EQ(m.faces[t], WrapFace::Mapped) << "triangle " << t;
        }
    }
    EXPECT_GT(seam_corners[0], 0u);
    EXPECT_GT(seam_corners[1], 0u);
}

// ---------------------------------------------------------------------------------------------
// A board's edge: the frame follows the surface round 180 degrees

TEST(wrap_map, thin_board_edge_unrolls_onto_the_back_without_a_fold) {
    // A board's skin seen edge-on, normals outward (-Z below, +X at the edge, +Z
    // on top):
    //
    //     z = 0.1  <------------------.
    //                                  )  half cylinder, radius 0.05, about x =
    //                                  0, z = 0.05
    //     z = 0    ------------------'
    //            x = -1             x = 0
    //
    // Developable: the map is the strip unrolled, x = (arc length along the
    // strip) - (that of the anchor), on round the edge onto the top.
    const double rb = 0.05, len = 1.0;
    const int nl = 60, nb = 40,
              nw = 10;  // segments along each flat part, round the bend, across
    auto along = [&](double sa, double y) {  // the strip's point at arc length sa
        if (sa <= len) return glm::dvec3(-len + sa, y, 0.0);
        if (sa <= len + kPi * rb) {
            const double a = (sa - len) / rb;
            return glm::dvec3(rb * std::sin(a), y, rb - rb * std::cos(a));
        }
        return glm::dvec3(-(sa - len - kPi * rb), y, 2.0 * rb);
    };
    std::vector<double> stations;
    for (int i = 0; i <= nl; ++i) stations.push_back(len * i / nl);
    for (int i = 1; i <= nb; ++i) stations.push_back(len + kPi * rb * i / nb);
    for (int i = 1; i <= nl; ++i) stations.push_back(len + kPi * rb + len * i / nl);
    Soup s;
    for (std::size_t i = 0; i + 1 < stations.size(); ++i) {
        for (int j = 0; j < nw; ++j) {
            const double y0 = -0.1 + 0.2 * j / nw, y1 = -0.1 + 0.2 * (j + 1) / nw;
            const glm::vec3 a(along(stations[i], y0)), b(along(stations[i + 1], y0)),
                c(along(stations[i], y1)), d(along(stations[i + 1], y1));
            add_triangle(s, a, c, b);  // outward: -Z on the bottom
            add_triangle(s, c, d, b);
        }
    }
    const WeldedSurface w = weld(s);
    // Aimed up at the bottom at x = -0.4 (box +Z = scene -Z), box +X towards the
    // edge, so box +Y = scene -Y.
    const double anchor_sa = 0.6;
    const glm::mat3 axes(glm::vec3(1, 0, 0), glm::vec3(0, -1, 0), glm::vec3(0, 0, -1));
    const BoxFrame box = box_frame({-0.4f, 0.0f, 0.05f}, {1.6f, 0.3f, 0.4f}, axes);
    WrapMap m;
    internal::compute_wrap_map(&m, w, box);
    ASSERT_TRUE(m.report.error.empty());
    EXPECT_NEAR(m.frame.origin.z, 0.0f, 1e-6f);
    EXPECT_FALSE(m.frame.normal_turned);
    EXPECT_EQ(m.report.faces_folded, 0u);
    std::size_t back = 0;
    for (std::size_t vi = 0; vi < w.vertex_count(); ++vi) {
        if (!m.vertex_reached[vi]) continue;
        const glm::dvec3 p(w.positions[vi]);
        double sa;
        if (p.z < 1e-6)
            sa = p.x + len;
        else if (p.z > 2.0 * rb - 1e-6 && p.x < 0.0)
            sa = len + kPi * rb - p.x;
        else
            sa = len + rb * std::atan2(p.x, rb - p.z);
        if (sa > len + kPi * rb + 0.1) ++back;
        EXPECT_NEAR(m.vertex_xy[vi].x, sa - anchor_sa, 5e-4) << "s " << sa;
        EXPECT_NEAR(m.vertex_xy[vi].y, -p.y, 1e-4) << "s " << sa;
    }
    EXPECT_GT(back, 0u);
}

TEST(wrap_map, faces_in_the_box_beyond_the_detail_reach_are_left_unmapped_without_a_warning) {
    // A plane at 80 degrees to the box's XY plane (spanned by X and (0, cos 80,
    // sin 80)), through a box 0.2 x 0.2 wide and 2 deep: it runs 0.58 through the
    // box along its slope, while the detail reaches only the half-diagonal 0.141
    // from the anchor at the origin.
    const double slope = glm::radians(80.0);
    const glm::dvec3 u(1, 0, 0), v(0, std::cos(slope), std::sin(slope));
    const Grid g = make_grid({0, 0, 0}, u, v, 60, 1.2, 0.0, 1);  // cells 0.02
    Soup s;
    add_grid(s, g);
    const WeldedSurface w = weld(s);
    const BoxFrame box = box_frame({0, 0, 0}, {0.2f, 0.2f, 2.0f}, glm::mat3(1.0f));
    WrapMap m;
    internal::compute_wrap_map(&m, w, box);
    ASSERT_TRUE(m.report.error.empty());
    const double reach = std::sqrt(0.02), cell_diagonal = 0.02 * std::sqrt(2.0);
    std::size_t near = 0, far = 0;
    for (std::size_t t = 0; t < w.triangle_count; ++t) {
        double nearest = 1e9, farthest = 0.0;
        bool inside = true;
        for (int k = 0; k < 3; ++k) {
            const glm::dvec3 p(s[t * 3 + k]);
            nearest = std::min(nearest, glm::length(p));
            farthest = std::max(farthest, glm::length(p));
            inside = inside && std::fabs(p.x) < 0.1 && std::fabs(p.y) < 0.1 && std::fabs(p.z) < 1.0;
        }
        if (!inside) continue;
        if (farthest < reach) {
            EXPECT_EQ(m.faces[t], WrapFace::Mapped) << "triangle " << t;
            ++near;
            for (int k = 0; k < 3; ++k) {
                const glm::dvec3 p(s[t * 3 + k]);
                EXPECT_NEAR(glm::distance(glm::dvec2(m.corner_xy(w, t, k)),
                                          glm::dvec2(glm::dot(p, u), glm::dot(p, v))),
                            0.0, 1e-6);
            }
        } else if (nearest > reach + 2.0 * cell_diagonal) {
            EXPECT_EQ(m.faces[t], WrapFace::BeyondReach) << "triangle " << t;
            ++far;
        }
    }
    EXPECT_GT(near, 100u);
    EXPECT_GT(far, 500u);
    EXPECT_EQ(m.report.faces_disconnected, 0u);
    EXPECT_GT(m.report.faces_beyond_reach, far - 1);
    EXPECT_TRUE(m.report.warnings.empty());
}

// ---------------------------------------------------------------------------------------------
// Bad meshes

// 2D reference: does the triangle (in the xy plane) overlap the square [-h,
// h]^2?
bool triangle_meets_square(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c, double h) {
    const glm::dvec2 lo = glm::min(a, glm::min(b, c)), hi = glm::max(a, glm::max(b, c));
    if (lo.x > h || hi.x < -h || lo.y > h || hi.y < -h) return false;
    const glm::dvec2 p[3] = {a, b, c};
    for (int k = 0; k < 3; ++k) {
        const glm::dvec2 e = p[(k + 1) % 3] - p[k];
        const glm::dvec2 n(-e.y, e.x);
        const double side = glm::dot(n, p[(k + 2) % 3] - p[k]);
        // The square's corner nearest the outside of this edge.
        const double reach = h * (std::fabs(n.x) + std::fabs(n.y));
        const double box_min = glm::dot(n, -p[k]) - reach, box_max = glm::dot(n, -p[k]) + reach;
        if (side > 0.0 ? box_max < 0.0 : box_min > 0.0) return false;
    }
    return true;
}

TEST(wrap_map, holes_fins_degenerate_and_loose_parts_are_survived_and_reported) {
    // The plane z = 0 over [-1, 1]^2, 24 x 24 quads, box [-0.9, 0.9]^2 x [-0.3,
    // 0.3], anchor at (0.05, -0.1). Damage:
    //   a hole: the quads around (0.45, 0.45) removed;
    //   a slit along x = -0.5 from the bottom edge to y = 0.95 (above the box):
    //   left of it the
    //     plane joins the rest only outside the box, so it is not wrapped;
    //   two fins on the edge (0.25, -0.5)-(1/3, -0.5): a non-manifold edge of
    //   four triangles; three degenerate triangles (collinear, a repeated corner,
    //   a non-finite corner); a loose quad floating at z = 0.2 inside the box,
    //   and one outside it.
    const Grid g = make_grid({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 24, 2.0, 0.0, 1);
    const double cell = 2.0 / 24;
    auto slit_column = [&](int i) { return i == 5; };  // x from -0.583 to -0.5
    auto kept = [&](int i, int j, bool) {
        const double cx = -1.0 + (i + 0.5) * cell, cy = -1.0 + (j + 0.5) * cell;
        if (std::fabs(cx - 0.45) < 0.15 && std::fabs(cy - 0.45) < 0.15) return false;
        if (slit_column(i) && cy < 0.95) return false;
        return true;
    };
    Soup s;
    add_grid(s, g, kept);
    const std::size_t plane_triangles = triangles(s);
    const glm::vec3 fa(0.25f, -0.5f, 0.0f), fb(1.0f / 3.0f, -0.5f, 0.0f);
    add_triangle(s, fa, fb, {0.29f, -0.45f, 0.08f});
    add_triangle(s, fb, fa, {0.29f, -0.55f, 0.06f});
    add_triangle(s, fa, fb, 0.5f * (fa + fb));  // collinear
    add_triangle(s, fa, fa, fb);                // repeated corner
    const float nan = std::numeric_limits<float>::quiet_NaN();
    add_triangle(s, {nan, 0, 0}, {0.1f, 0.1f, 0.0f}, {0.2f, 0.1f, 0.0f});
    const std::size_t loose_first = triangles(s);
    add_triangle(s, {0.0f, 0.6f, 0.2f}, {0.2f, 0.6f, 0.2f}, {0.0f, 0.8f, 0.2f});
    add_triangle(s, {0.0f, 0.8f, 0.2f}, {0.2f, 0.6f, 0.2f}, {0.2f, 0.8f, 0.2f});
    add_triangle(s, {3.0f, 3.0f, 0.0f}, {3.2f, 3.0f, 0.0f}, {3.0f, 3.2f, 0.0f});

    const WeldedSurface w = weld(s);
    EXPECT_EQ(w.stats.degenerate_triangles, 3u);
    EXPECT_EQ(w.stats.non_manifold_edges, 1u);
    const glm::dvec2 anchor(0.05, -0.1);
    const BoxFrame box = box_frame({0.05f, -0.1f, 0.0f}, {1.8f, 1.8f, 0.6f}, glm::mat3(1.0f));
    WrapMap m;
    internal::compute_wrap_map(&m, w, box);
    ASSERT_TRUE(m.report.error.empty());
    EXPECT_TRUE(all_finite(m));

    // Expected, from the grid alone: plane triangles meeting the box, right of
    // the slit (in the region) or left of it (disconnected); plus the floating
    // quad.
    std::size_t expect_disconnected = 2, expect_region = 0;
    for (std::size_t t = 0; t < plane_triangles; ++t) {
        glm::dvec2 c[3];
        for (int k = 0; k < 3; ++k) c[k] = glm::dvec2(glm::dvec3(s[t * 3 + k])) - anchor;
        if (!triangle_meets_square(c[0], c[1], c[2], 0.9)) continue;
        const double cx = (c[0].x + c[1].x + c[2].x) / 3.0 + anchor.x;
        if (cx < -0.5)
            ++expect_disconnected;
        else
            ++expect_region;
        const WrapFace f = m.faces[t];
        EXPECT_TRUE(cx < -0.5 ? f == WrapFace::Disconnected
                              : (f == WrapFace::Mapped || f == WrapFace::Folded))
            << "triangle " << t;
        if (cx >= -0.5) {
            for (int k = 0; k < 3; ++k) {
                const glm::vec2 xy = m.corner_xy(w, t, k);
                EXPECT_NEAR(xy.x, c[k].x, 1e-6) << "triangle " << t;
                EXPECT_NEAR(xy.y, c[k].y, 1e-6) << "triangle " << t;
            }
        }
    }
    EXPECT_EQ(m.report.faces_disconnected, expect_disconnected);
    EXPECT_EQ(m.faces[loose_first], WrapFace::Disconnected);
    EXPECT_EQ(m.faces[loose_first + 2], WrapFace::Outside);
    // Region: the plane's triangles plus the two fins and the two finite
    // degenerate ones.
    EXPECT_EQ(m.report.faces_mapped, expect_region + 4);
    EXPECT_EQ(m.report.faces_degenerate, 2u);
    const std::string sentence = std::to_string(expect_disconnected) +
                                 " faces inside the box are not connected to the surface under "
                                 "the anchor and cannot be wrapped";
    EXPECT_NE(std::find(m.report.warnings.begin(), m.report.warnings.end(), sentence),
              m.report.warnings.end());
}

TEST(wrap_map, a_box_that_misses_the_surface_is_an_error_and_reaches_nothing) {
    Soup s;
    add_grid(s, make_grid({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 4, 1.0, 0.0, 1));
    const WeldedSurface w = weld(s);
    WrapMap m;
    internal::compute_wrap_map(&m, w, box_frame({5, 0, 0}, {1, 1, 1}, glm::mat3(1.0f)));
    EXPECT_FALSE(m.report.error.empty());
    EXPECT_EQ(m.report.vertices_reached, 0u);
    EXPECT_TRUE(m.region.empty());
    // An empty soup is no surface either.
    const WeldedSurface empty = internal::weld_surface(nullptr, 0);
    internal::compute_wrap_map(&m, empty, box_frame({0, 0, 0}, {1, 1, 1}, glm::mat3(1.0f)));
    EXPECT_FALSE(m.report.error.empty());
}

// ---------------------------------------------------------------------------------------------
// Folds

// Closed tube of radius r about +Y, `segments` around, `rows` rows over height h, outward, each
// row of vertices turned 1.5 segments further round than the one below (a helical mesh), so that
// every triangle is obtuse: its apex lies beyond both ends of its edge along a row.
//   row j+1:        o-----o-----o
//                 /     /     /         (quads sheared 1.5 segments, split along (k+1, j)-(k, j+1))
//   row j:    o-----o-----o
// Where the wrap meets itself such an apex may jump along its opposite edge: torn, not turned over.
Soup tube(double r, double h, int segments, int rows) {
    Soup s;
    auto at = [&](int k, int j) {
        const double phi = 2.0 * kPi * (k + 1.5 * j) / segments;
        return glm::vec3(glm::dvec3(r * std::sin(phi), -0.5 * h + h * j / rows, r * std::cos(phi)));
    };
    for (int k = 0; k < segments; ++k)
        for (int j = 0; j < rows; ++j) {
            add_triangle(s, at(k, j), at(k + 1, j), at(k, j + 1));
            add_triangle(s, at(k, j + 1), at(k + 1, j), at(k + 1, j + 1));
        }
    return s;
}

TEST(wrap_map, detail_wider_than_the_tube_reports_where_it_meets_itself_at_the_back) {
    // r = 0.2, 64 segments, 8 rows over 0.4; the detail is 1.5 circumferences wide, so the wrap
    // goes round both ways and meets itself along phi = 180 degrees. The faces there are torn:
    // turned over, or (the obtuse ones) stretched across the whole circumference; none of them
    // may mark the faces it spans as overlapping.
    const double r = 0.2;
    const int segments = 64, rows = 8;
    const Soup s = tube(r, 0.4, segments, rows);
    const WeldedSurface w = weld(s);
    const float width = static_cast<float>(1.5 * 2.0 * kPi * r);
    const BoxFrame box = box_frame({0.0f, 0.01f, 0.0f}, {width, 0.6f, 0.6f}, glm::mat3(1.0f));
    WrapMap m;
    internal::compute_wrap_map(&m, w, box);
    ASSERT_TRUE(m.report.error.empty());
    EXPECT_GE(m.report.faces_folded, static_cast<std::size_t>(rows));
    std::set<int> rows_folded;
    for (std::size_t t = 0; t < w.triangle_count; ++t) {
        const glm::dvec3 c =
            (glm::dvec3(s[t * 3]) + glm::dvec3(s[t * 3 + 1]) + glm::dvec3(s[t * 3 + 2])) / 3.0;
        const double phi = std::atan2(c.x, c.z);  // 0 at the anchor, +-pi at the back
        if (std::fabs(phi) < kPi - 2.0 * (2.0 * kPi / segments)) {
            EXPECT_EQ(m.faces[t], WrapFace::Mapped) << "phi " << phi;
        } else if (m.faces[t] == WrapFace::Folded) {
            rows_folded.insert(static_cast<int>(std::floor((c.y + 0.2) / (0.4 / rows))));
        }
    }
    EXPECT_EQ(rows_folded.size(),
              static_cast<std::size_t>(rows));  // the whole back seam
    ASSERT_FALSE(m.report.warnings.empty());
    EXPECT_EQ(m.report.warnings[0].rfind("the wrapped detail overlaps itself on " +
                                             std::to_string(m.report.faces_folded) + " faces",
                                         0),
              0u);
}

TEST(wrap_map, moebius_band_wrapped_all_round_is_folded_only_where_the_fronts_meet) {
    // A Moebius band of radius 0.5 and width 0.2, 120 x 6 quads: its ends weld
    // with the width reversed. Wrapped from u = 0 with a box holding the whole
    // band, the fronts going either way meet at u = pi with opposite sides up:
    // the only place the map can fold.
    const int n = 120, rows = 6;
    auto at = [&](int i, int j) {
        const double a = 2.0 * kPi * i / n, b = -0.1 + 0.2 * j / rows;
        const double radius = 0.5 + b * std::cos(a / 2.0);
        return glm::vec3(
            glm::dvec3(radius * std::cos(a), radius * std::sin(a), b * std::sin(a / 2.0)));
    };
    Soup s;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < rows; ++j) {
            add_triangle(s, at(i, j), at(i + 1, j), at(i, j + 1));
            add_triangle(s, at(i, j + 1), at(i + 1, j), at(i + 1, j + 1));
        }
    const WeldedSurface w = weld(s);
    EXPECT_EQ(w.vertex_count(), static_cast<std::size_t>(n * (rows + 1)));
    EXPECT_EQ(w.stats.boundary_edges,
              static_cast<std::size_t>(2 * n));  // one boundary, 2n long
    const BoxFrame box = box_frame({0.5f, 0.0f, 0.0f}, {3.0f, 3.0f, 2.0f}, glm::mat3(1.0f));
    WrapMap m;
    internal::compute_wrap_map(&m, w, box);
    ASSERT_TRUE(m.report.error.empty());
    EXPECT_TRUE(all_finite(m));
    EXPECT_EQ(m.report.vertices_reached, w.vertex_count());
    EXPECT_GE(m.report.faces_folded, static_cast<std::size_t>(rows));
    for (std::size_t t = 0; t < w.triangle_count; ++t) {
        const int column = static_cast<int>(t / 2) / rows;
        if (std::abs(column - n / 2) > 5) {
            EXPECT_EQ(m.faces[t], WrapFace::Mapped) << "column " << column;
        }
    }
}

TEST(wrap_map, a_flap_lying_back_over_the_surface_is_an_overlap) {
    // The plane z = 0 over [-1, 1]^2 and a flap hinged on the grid line x = 0.5
    // (its edges are non-manifold: two plane triangles and a flap triangle each),
    // lying back over the plane at 18 degrees: flap points at distance d <= 0.42
    // from the hinge are at x = 0.5 - 0.95 d, z = 0.32 d. Wherever the map lays
    // the flap down, it lies on the plane's own map within the flap's length of
    // the hinge: an overlap, with no triangle turned over.
    const Grid g = make_grid({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 12, 2.0, 0.0, 1);
    Soup s;
    add_grid(s, g);
    const double cell = 2.0 / 12;
    const double dir_x = -0.9 / std::sqrt(0.9 * 0.9 + 0.3 * 0.3),
                 dir_z = 0.3 / std::sqrt(0.9 * 0.9 + 0.3 * 0.3);
    const std::size_t flap_first = triangles(s);
    for (int j = 0; j < 12; ++j) {
        for (int i = 0; i < 3; ++i) {
            auto at = [&](int a, int b) {
                const double d = a * 0.14;
                return glm::vec3(glm::dvec3(0.5 + d * dir_x, -1.0 + b * cell, d * dir_z));
            };
            // i = 0 starts at the hinge x = 0.5 (a grid line: 9 cells from -1).
            add_triangle(s, at(i, j), at(i, j + 1), at(i + 1, j));
            add_triangle(s, at(i + 1, j), at(i, j + 1), at(i + 1, j + 1));
        }
    }
    const WeldedSurface w = weld(s);
    EXPECT_EQ(w.stats.non_manifold_edges, 12u);  // the hinge's 12 edges
    const BoxFrame box = box_frame({0.0f, 0.0f, 0.0f}, {1.8f, 1.8f, 1.0f}, glm::mat3(1.0f));
    WrapMap m;
    internal::compute_wrap_map(&m, w, box);
    ASSERT_TRUE(m.report.error.empty());
    EXPECT_GT(m.report.faces_folded, 0u);
    // Both layers are reported, and no plane triangle beyond the flap's reach
    // (its length, plus the cell a triangle's centroid may lie from its far
    // corner).
    std::size_t flap = 0, plane = 0;
    for (std::size_t t = 0; t < w.triangle_count; ++t) {
        if (m.faces[t] != WrapFace::Folded) continue;
        const double cx =
            (glm::dvec3(s[t * 3]) + glm::dvec3(s[t * 3 + 1]) + glm::dvec3(s[t * 3 + 2])).x / 3.0;
        (t >= flap_first ? flap : plane)++;
        if (t < flap_first) {
            EXPECT_LT(std::fabs(cx - 0.5), 0.42 + cell) << "triangle " << t;
        }
    }
    EXPECT_GT(flap, 0u);
    EXPECT_GT(plane, 0u);
}

}  // namespace
}  // namespace texstitch
