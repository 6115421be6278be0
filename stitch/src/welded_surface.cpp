#include "welded_surface.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <unordered_map>
#include <utility>

namespace texstitch::internal {

namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

bool finite(const glm::vec3& p) {
    return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

glm::dvec3 to_double(const glm::vec3& p) {
    return glm::dvec3(p);
}

// Bounds of the finite corners; lo > hi when there are none.
void finite_bounds(const glm::vec3* p, std::size_t n, glm::dvec3* lo, glm::dvec3* hi) {
    *lo = glm::dvec3(std::numeric_limits<double>::infinity());
    *hi = -*lo;
    for (std::size_t i = 0; i < n; ++i) {
        if (!finite(p[i])) continue;
        *lo = glm::min(*lo, to_double(p[i]));
        *hi = glm::max(*hi, to_double(p[i]));
    }
}

// A uniform grid of cells at least twice the weld distance wide, so the weld ball around a
// point meets its own cell and at most one neighbour per axis: 8 cells in all.
class WeldGrid {
  public:
    WeldGrid(const glm::dvec3& lo, double diagonal, double weld_distance) : lo_(lo) {
        constexpr double kMaxCellsPerAxis = 1 << 20;  // 21 bits per axis in the key
        double cell = std::max(2.0 * weld_distance, diagonal / kMaxCellsPerAxis);
        if (!(cell > 0.0)) cell = 1.0;
        inv_cell_ = 1.0 / cell;
    }

    // The vertex within `radius` of p among those added, or kNone; on a miss p is added as
    // `vertex`.
    std::uint32_t find_or_add(const glm::dvec3& p, double radius,
                              const std::vector<glm::vec3>& positions, std::uint32_t vertex) {
        const glm::dvec3 q = (p - lo_) * inv_cell_;
        const glm::dvec3 c = glm::floor(q);
        const glm::ivec3 cell(c);
        glm::ivec3 step;
        for (int a = 0; a < 3; ++a) step[a] = q[a] - c[a] < 0.5 ? -1 : 1;
        const double r2 = radius * radius;
        for (int k = 0; k < 8; ++k) {
            const glm::ivec3 at =
                cell + glm::ivec3(k & 1 ? step.x : 0, k & 2 ? step.y : 0, k & 4 ? step.z : 0);
            const auto it = heads_.find(key(at));
            if (it == heads_.end()) continue;
            for (std::uint32_t v = it->second; v != kNone; v = next_[v]) {
                const glm::dvec3 d = to_double(positions[v]) - p;
                if (glm::dot(d, d) <= r2) return v;
            }
        }
        if (next_.size() <= vertex) next_.resize(vertex + 1, kNone);
        auto [it, inserted] = heads_.try_emplace(key(cell), vertex);
        if (!inserted) {
            next_[vertex] = it->second;
            it->second = vertex;
        }
        return kNone;
    }

    void reserve(std::size_t n) {
        heads_.reserve(n);
        next_.reserve(n);
    }

  private:
    static std::uint64_t key(const glm::ivec3& c) {
        constexpr std::uint64_t kMask = (1u << 21) - 1;
        // Cells run from -1 (a neighbour below the lowest point) upwards; +1 keeps them >= 0.
        return (static_cast<std::uint64_t>(c.x + 1) & kMask) |
               ((static_cast<std::uint64_t>(c.y + 1) & kMask) << 21) |
               ((static_cast<std::uint64_t>(c.z + 1) & kMask) << 42);
    }

    glm::dvec3 lo_;
    double inv_cell_ = 1.0;
    std::unordered_map<std::uint64_t, std::uint32_t> heads_;  // first vertex of each cell
    std::vector<std::uint32_t> next_;                         // next vertex in the same cell
};

void weld_corners(const glm::vec3* corners, std::size_t corner_count, const glm::dvec3& lo,
                  WeldedSurface* s) {
    WeldGrid grid(lo, s->diagonal, s->weld_distance);
    grid.reserve(corner_count / 2);
    s->corner_vertex.resize(corner_count);
    for (std::size_t i = 0; i < corner_count; ++i) {
        const auto next = static_cast<std::uint32_t>(s->positions.size());
        std::uint32_t v = kNone;
        if (finite(corners[i])) {
            v = grid.find_or_add(to_double(corners[i]), s->weld_distance, s->positions, next);
        }
        if (v == kNone) {
            s->positions.push_back(corners[i]);
            v = next;
        } else {
            ++s->stats.corners_welded;
        }
        s->corner_vertex[i] = v;
    }
}

// Unit normal by winding, or zero for a triangle with two corners on one vertex, a non-finite
// corner, or an area below 1e-10 of its longest edge squared (collinear within rounding).
glm::vec3 face_normal(const WeldedSurface& s, std::size_t t) {
    const std::uint32_t* v = &s.corner_vertex[t * 3];
    if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2]) return glm::vec3(0.0f);
    const glm::dvec3 a = to_double(s.positions[v[0]]), b = to_double(s.positions[v[1]]),
                     c = to_double(s.positions[v[2]]);
    const glm::dvec3 n = glm::cross(b - a, c - a);
    const double len = glm::length(n);
    const double longest2 =
        std::max({glm::dot(b - a, b - a), glm::dot(c - b, c - b), glm::dot(a - c, a - c)});
    if (!std::isfinite(len) || !(len > 1e-10 * longest2)) return glm::vec3(0.0f);
    return glm::vec3(n / len);
}

void build_vertex_faces(WeldedSurface* s) {
    const std::size_t nv = s->vertex_count();
    s->vertex_face_begin.assign(nv + 1, 0);
    auto each_distinct = [&](std::size_t t, auto&& f) {
        const std::uint32_t* v = &s->corner_vertex[t * 3];
        f(v[0]);
        if (v[1] != v[0]) f(v[1]);
        if (v[2] != v[0] && v[2] != v[1]) f(v[2]);
    };
    for (std::size_t t = 0; t < s->triangle_count; ++t)
        each_distinct(t, [&](std::uint32_t v) { ++s->vertex_face_begin[v + 1]; });
    for (std::size_t v = 0; v < nv; ++v) s->vertex_face_begin[v + 1] += s->vertex_face_begin[v];
    s->vertex_faces.resize(s->vertex_face_begin[nv]);
    std::vector<std::uint32_t> fill(s->vertex_face_begin.begin(), s->vertex_face_begin.end() - 1);
    for (std::size_t t = 0; t < s->triangle_count; ++t)
        each_distinct(t, [&](std::uint32_t v) {
            s->vertex_faces[fill[v]++] = static_cast<std::uint32_t>(t);
        });
}

double corner_angle(const glm::dvec3& at, const glm::dvec3& b, const glm::dvec3& c) {
    const glm::dvec3 u = b - at, w = c - at;
    return std::atan2(glm::length(glm::cross(u, w)), glm::dot(u, w));
}

void build_vertex_normals(WeldedSurface* s) {
    const std::size_t nv = s->vertex_count();
    s->normals.assign(nv, glm::vec3(0.0f));
    for (std::size_t v = 0; v < nv; ++v) {
        // By winding, each triangle weighted by its corner angle; and the same with every normal
        // first turned to agree with the largest triangle's, for when the windings cancel.
        glm::dvec3 wound(0.0), aligned(0.0), reference(0.0);
        double largest = 0.0, weight = 0.0;
        for (std::uint32_t i = s->vertex_face_begin[v]; i < s->vertex_face_begin[v + 1]; ++i) {
            const std::uint32_t t = s->vertex_faces[i];
            if (s->degenerate(t)) continue;
            const std::uint32_t* c = &s->corner_vertex[t * 3];
            const glm::dvec3 a = to_double(s->positions[c[0]]);
            const double area = glm::length(
                glm::cross(to_double(s->positions[c[1]]) - a, to_double(s->positions[c[2]]) - a));
            if (area > largest) {
                largest = area;
                reference = glm::dvec3(s->face_normals[t]);
            }
        }
        if (largest == 0.0) continue;
        for (std::uint32_t i = s->vertex_face_begin[v]; i < s->vertex_face_begin[v + 1]; ++i) {
            const std::uint32_t t = s->vertex_faces[i];
            if (s->degenerate(t)) continue;
            const std::uint32_t* c = &s->corner_vertex[t * 3];
            const int k = c[0] == v ? 0 : (c[1] == v ? 1 : 2);
            const double angle =
                corner_angle(to_double(s->positions[c[k]]), to_double(s->positions[c[(k + 1) % 3]]),
                             to_double(s->positions[c[(k + 2) % 3]]));
            const glm::dvec3 n(s->face_normals[t]);
            wound += angle * n;
            aligned += (glm::dot(n, reference) < 0.0 ? -angle : angle) * n;
            weight += angle;
        }
        // Windings that cancel to a tenth (a sheet modelled twice, back to back) say nothing.
        const glm::dvec3 sum = glm::length(wound) > 0.1 * weight ? wound : aligned;
        const double len = glm::length(sum);
        s->normals[v] = glm::vec3(len > 0.0 ? sum / len : reference);
    }
}

// Sorts the edges of every triangle (by their welded vertices), counts boundary and
// non-manifold edges among the triangles with three distinct vertices, fills the triangles'
// neighbours across shared edges, and returns per vertex whether it lies on an edge that is not
// shared by exactly two such triangles.
std::vector<std::uint8_t> build_edges(WeldedSurface* s) {
    struct EdgeRef {
        std::uint32_t a, b, face;
        bool full;  // the triangle has three distinct vertices
        bool operator<(const EdgeRef& o) const {
            return a != o.a ? a < o.a : (b != o.b ? b < o.b : face < o.face);
        }
    };
    std::vector<EdgeRef> edges;
    edges.reserve(s->triangle_count * 3);
    for (std::size_t t = 0; t < s->triangle_count; ++t) {
        const std::uint32_t* v = &s->corner_vertex[t * 3];
        const bool full = v[0] != v[1] && v[1] != v[2] && v[0] != v[2];
        const std::size_t first = edges.size();
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = std::min(v[k], v[(k + 1) % 3]);
            const std::uint32_t b = std::max(v[k], v[(k + 1) % 3]);
            // (a, a, b) has the edge (a, b) twice: once is enough.
            bool seen = a == b;
            for (std::size_t i = first; i < edges.size(); ++i)
                seen = seen || (edges[i].a == a && edges[i].b == b);
            if (!seen) edges.push_back({a, b, static_cast<std::uint32_t>(t), full});
        }
    }
    std::sort(edges.begin(), edges.end());
    std::vector<std::uint8_t> irregular(s->vertex_count(), 0);
    s->face_neighbour_begin.assign(s->triangle_count + 1, 0);
    // A fan of more triangles than this on one edge (only broken meshes have one) is chained
    // rather than joined pairwise, so that it costs linear memory.
    constexpr std::size_t kMaxPairwise = 16;
    auto each_pair = [&](std::size_t i, std::size_t j, auto&& f) {
        if (j - i <= kMaxPairwise) {
            for (std::size_t x = i; x < j; ++x)
                for (std::size_t y = i; y < j; ++y)
                    if (x != y) f(edges[x].face, edges[y].face);
        } else {
            for (std::size_t x = i; x + 1 < j; ++x) {
                f(edges[x].face, edges[x + 1].face);
                f(edges[x + 1].face, edges[x].face);
            }
        }
    };
    std::vector<std::pair<std::size_t, std::size_t>> runs;
    for (std::size_t i = 0; i < edges.size();) {
        std::size_t j = i + 1, full = edges[i].full ? 1 : 0;
        while (j < edges.size() && edges[j].a == edges[i].a && edges[j].b == edges[i].b) {
            if (edges[j].full) ++full;
            ++j;
        }
        if (full == 1) ++s->stats.boundary_edges;
        if (full >= 3) ++s->stats.non_manifold_edges;
        if (full != 2) irregular[edges[i].a] = irregular[edges[i].b] = 1;
        if (j - i > 1) {
            runs.emplace_back(i, j);
            each_pair(i, j,
                      [&](std::uint32_t f, std::uint32_t) { ++s->face_neighbour_begin[f + 1]; });
        }
        i = j;
    }
    for (std::size_t t = 0; t < s->triangle_count; ++t)
        s->face_neighbour_begin[t + 1] += s->face_neighbour_begin[t];
    s->face_neighbours.resize(s->face_neighbour_begin[s->triangle_count]);
    std::vector<std::uint32_t> fill(s->face_neighbour_begin.begin(),
                                    s->face_neighbour_begin.end() - 1);
    for (const auto& [i, j] : runs)
        each_pair(i, j,
                  [&](std::uint32_t f, std::uint32_t g) { s->face_neighbours[fill[f]++] = g; });
    return irregular;
}

// Angle defect over a third of the area around each vertex; 0 where the defect means something
// else (boundary and non-manifold vertices) or there is no area.
void build_curvature(WeldedSurface* s, const std::vector<std::uint8_t>& irregular) {
    const std::size_t nv = s->vertex_count();
    std::vector<double> angle(nv, 0.0), area(nv, 0.0);
    for (std::size_t t = 0; t < s->triangle_count; ++t) {
        if (s->degenerate(t)) continue;
        const std::uint32_t* c = &s->corner_vertex[t * 3];
        const glm::dvec3 p[3] = {to_double(s->positions[c[0]]), to_double(s->positions[c[1]]),
                                 to_double(s->positions[c[2]])};
        const double third = glm::length(glm::cross(p[1] - p[0], p[2] - p[0])) / 6.0;
        for (int k = 0; k < 3; ++k) {
            angle[c[k]] += corner_angle(p[k], p[(k + 1) % 3], p[(k + 2) % 3]);
            area[c[k]] += third;
        }
    }
    s->curvature.assign(nv, 0.0f);
    for (std::size_t v = 0; v < nv; ++v) {
        if (irregular[v] || !(area[v] > 0.0)) continue;
        s->curvature[v] = static_cast<float>((2.0 * 3.14159265358979323846 - angle[v]) / area[v]);
    }
}

}  // namespace

WeldedSurface weld_surface(const glm::vec3* corner_positions, std::size_t triangle_count,
                           const WeldOptions& options) {
    assert((corner_positions || triangle_count == 0) && "weld_surface: no positions");
    WeldedSurface s;
    s.triangle_count = triangle_count;
    glm::dvec3 lo, hi;
    finite_bounds(corner_positions, triangle_count * 3, &lo, &hi);
    if (!(lo.x <= hi.x)) lo = hi = glm::dvec3(0.0);  // no finite corner
    s.diagonal = glm::length(hi - lo);
    s.weld_distance = std::max(0.0, options.tolerance) * s.diagonal;
    weld_corners(corner_positions, triangle_count * 3, lo, &s);
    s.face_normals.resize(triangle_count);
    s.face_min.resize(triangle_count);
    s.face_max.resize(triangle_count);
    for (std::size_t t = 0; t < triangle_count; ++t) {
        const glm::vec3& a = s.positions[s.corner_vertex[t * 3]];
        const glm::vec3& b = s.positions[s.corner_vertex[t * 3 + 1]];
        const glm::vec3& c = s.positions[s.corner_vertex[t * 3 + 2]];
        if (finite(a) && finite(b) && finite(c)) {
            s.face_min[t] = glm::min(a, glm::min(b, c));
            s.face_max[t] = glm::max(a, glm::max(b, c));
        } else {
            s.face_min[t] = glm::vec3(1.0f);
            s.face_max[t] = glm::vec3(-1.0f);
        }
        s.face_normals[t] = face_normal(s, t);
        if (s.degenerate(t)) ++s.stats.degenerate_triangles;
    }
    build_vertex_faces(&s);
    build_vertex_normals(&s);
    build_curvature(&s, build_edges(&s));
    s.stats.vertices = s.vertex_count();
    return s;
}

}  // namespace texstitch::internal
