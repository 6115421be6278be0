// Internal: the wrap projection's geometry, geodesic polar coordinates around an anchor.
//
// The anchor is the first surface point on the ray from the centre of the box's front face
// along box -Z. Every welded vertex of the region around it gets 2D coordinates (x, y) in the
// anchor's tangent frame: its geodesic distance from the anchor and the direction the geodesic
// leaves in, so that a detail laid on at s = x / w + 0.5, t = 0.5 - y / h keeps lengths along
// the surface. The map is affine on each triangle (per-corner coordinates, interpolated), so a
// face still has one Jacobian downstream.
//
// Method: the discrete exponential map (Schmidt, Grimm & Wyvill 2006) with upwind averaging, in
// a Dijkstra order keyed by the estimated geodesic distance |(x, y)|. Each vertex is fixed from
// the neighbours fixed before it. From each, the edge is read in the plane of the region's
// triangles on it, with the neighbour's frame turned into that plane, and added to the
// neighbour's coordinates. The candidates that agree with the first are averaged with weights
// 1 / |edge|^2 (fronts meeting from two sides of a cut do not average into nonsense). Frames
// travel with the front: the mean of the upwind neighbours' frames, each carried across the edge
// by the smallest rotations vertex normal -> face normal -> vertex normal (the discrete
// Levi-Civita transport). So the frame follows the surface however far it turns (round an arm,
// over the edge of a thin board), instead of being aligned with the anchor's normal, which fails
// once the surface turns past 90 degrees. Beyond the paper: the Jacobi field G(r) of the radial
// geodesics (G'' = -K G, K from the mesh's angle defects) travels with the front too. It corrects
// each step for the map's stretch across the radial direction (r / G) and each frame for the
// turn of parallel transport against radial transport ((1 - G') dphi). Plain DEM's error on a
// sphere at 60 degrees (0.5 % in distance, 2.6 degrees in direction) falls to 0.01 % and 0.1
// degrees.
//
// Chosen over the vector heat method's log map (Sharp, Soliman & Crane 2019) because it touches
// only the region, and needs neither a factorisation (the region changes with every drag of the
// box) nor a sparse solver: O(n log n) in the region's vertex count. On a plane it is exact; on
// a cylinder it is off only by its edges' chord-versus-arc error (1e-4 relative at 128
// segments); on doubly curved surfaces it converges to first order (docs/wrap.md).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "box_projection.h"
#include "welded_surface.h"

namespace texstitch::internal {

// A point on a triangle of the surface, as a ray cast finds it.
struct SurfaceHit {
    bool hit = false;
    std::uint32_t triangle = 0;
    glm::vec3 barycentric{0.0f};  // weights of the triangle's corners 0, 1, 2 (in soup order)
    glm::vec3 point{0.0f};        // scene space
    float distance = 0.0f;        // along the ray, scene units
};

// The nearest triangle the ray origin + r * direction, 0 <= r <= max_distance, meets; both sides
// of a triangle count, degenerate triangles never do. `direction` is a unit vector in scene space.
// Ties (an edge or vertex shared by several triangles) go to the lowest triangle index.
SurfaceHit cast_ray(const WeldedSurface& surface, const glm::vec3& origin,
                    const glm::vec3& direction, float max_distance);

// The anchor ray: from the centre of the box's front face (box z = +d/2) along box -Z, through the
// box's depth only (0 <= r <= d), so the anchor lies inside the box.
SurfaceHit cast_anchor_ray(const WeldedSurface& surface, const BoxFrame& box);

// The anchor's tangent frame, scene space, right-handed (x cross y = z).
struct WrapFrame {
    glm::vec3 origin{0.0f};  // the anchor point
    glm::vec3 x{1.0f, 0.0f, 0.0f}, y{0.0f, 1.0f, 0.0f}, z{0.0f, 0.0f, 1.0f};
    // The surface's normal at the anchor faced away from box +Z and was turned round: the ray met
    // a back face. Turning it keeps the detail unmirrored seen from the box, as in box mode.
    bool normal_turned = false;
    // Box +X was within 0.06 degrees of the normal: y is box +Y in the tangent plane, and
    // x = y cross z.
    bool x_from_box_y = false;
};

// Z: the barycentric interpolation of the welded vertex normals of the hit triangle (each first
// turned to agree with the triangle's winding), turned to face box +Z; the triangle's own normal
// where they cancel. Interpolated rather than the triangle's geometric normal so that the frame,
// and with it the detail, turns continuously while the anchor slides across edges; taken from
// the welded surface rather than the file's shading normals because those are split at hard
// edges and seams (the detail would jump there) and are the normals the propagation transports,
// so the anchor and its first ring agree. X: box +X projected into the tangent plane,
// normalised; when that is shorter than 1e-3 (box +X along the normal), Y is box +Y projected and
// X = Y x Z. Y = Z x X. Requires hit.hit.
WrapFrame make_wrap_frame(const WeldedSurface& surface, const SurfaceHit& hit, const BoxFrame& box);

// What became of a triangle.
enum class WrapFace : std::uint8_t {
    Outside,       // misses the box (or has a non-finite corner)
    Disconnected,  // meets the box, but not connected to the anchor's triangle inside the box
    BeyondReach,   // connected, but a corner lies beyond the reach: no part of the detail lands
    Mapped,        // every corner has coordinates; the map keeps its orientation there
    // Every corner has coordinates, but the map turns it over, tears it (see fold_stretch), or
    // lays it on the same part of the detail as another triangle (a fin, a flap).
    Folded,
};

struct WrapOptions {
    // Geodesic distance beyond which vertices stop propagating, scene units; <= 0: the box's
    // half-diagonal in its XY plane (the farthest a point of the detail lies from its centre).
    // Vertices up to one longest edge further out still get coordinates, so every triangle that
    // reaches into the disc is complete.
    float reach = 0.0f;
    // A mapped triangle whose map stretches some direction by more than this (the larger singular
    // value of its 2x2 Jacobian) is Folded: such a triangle spans a tear, where two fronts of the
    // propagation met from different sides (the back of a cylinder the detail wraps round, behind
    // a hole). Most torn triangles are also turned over; an obtuse one whose apex jumps along its
    // opposite edge is not, and without this test it would be taken for an overlap of everything
    // it spans. The log map of a sphere stretches circles 1.2x at 60 degrees and 8x at 160.
    float fold_stretch = 8.0f;
};

struct WrapReport {
    std::size_t faces_in_box = 0;        // triangles meeting the box (any state but Outside)
    std::size_t faces_mapped = 0;        // Mapped + Folded
    std::size_t faces_folded = 0;        // Folded triangles whose (x, y) bounds meet the detail
    std::size_t faces_disconnected = 0;  // Disconnected
    std::size_t faces_beyond_reach = 0;  // BeyondReach
    std::size_t faces_degenerate = 0;    // zero-area triangles among the mapped ones
    std::size_t vertices_reached = 0;
    std::vector<std::string> warnings;  // one sentence each, for the artist
    std::string error;                  // non-empty: no map (the anchor ray met no surface)
};

// The map. Buffers are reused when the same object is passed again.
struct WrapMap {
    SurfaceHit anchor;
    WrapFrame frame;
    // Per welded vertex (surface.vertex_count()): geodesic polar coordinates (x, y) in the anchor
    // frame, scene units, where vertex_reached; (0, 0) elsewhere.
    std::vector<glm::vec2> vertex_xy;
    std::vector<std::uint8_t> vertex_reached;
    // Per triangle (surface.triangle_count).
    std::vector<WrapFace> faces;
    std::vector<std::uint32_t> region;  // the Mapped and Folded triangles, ascending
    WrapReport report;

    // (x, y) of a corner of a Mapped or Folded triangle. Its detail coordinates are box mode's
    // BoxFrame::detail_st(glm::vec3(x, y, 0)): s = x / w + 0.5, t = 0.5 - y / h.
    glm::vec2 corner_xy(const WeldedSurface& surface, std::size_t triangle, int corner) const {
        return vertex_xy[surface.corner_vertex[triangle * 3 + static_cast<std::size_t>(corner)]];
    }
};

// Computes the wrap map of `box` over `surface` into *out: casts the anchor ray, builds the frame,
// selects the region (triangles meeting the box, connected to the anchor's triangle through
// shared welded edges of such triangles), propagates the coordinates through the region's
// edges, and classifies every triangle. Costs O(T) for the box test of every triangle plus
// O(n log n) in the region. Never produces a non-finite coordinate. On error (no anchor) every
// triangle is Outside or Disconnected and nothing is reached. `surface` is only read: maps of
// several boxes may be computed at once on different threads, one WrapMap each.
void compute_wrap_map(WrapMap* out, const WeldedSurface& surface, const BoxFrame& box,
                      const WrapOptions& options = {});

}  // namespace texstitch::internal
