#include "face_selection.h"

#include <algorithm>
#include <cmath>

namespace texstitch::internal {

namespace {

// Projects the triangle and the box onto `axis`; true if the intervals are disjoint.
bool separated(const glm::vec3& axis, const glm::vec3& a, const glm::vec3& b, const glm::vec3& c,
               const glm::vec3& half) {
    const float pa = glm::dot(axis, a), pb = glm::dot(axis, b), pc = glm::dot(axis, c);
    const float lo = std::min({pa, pb, pc}), hi = std::max({pa, pb, pc});
    const float r =
        half.x * std::fabs(axis.x) + half.y * std::fabs(axis.y) + half.z * std::fabs(axis.z);
    return lo > r || hi < -r;
}

}  // namespace

bool triangle_overlaps_box(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c,
                           const glm::vec3& half) {
    // Box face normals: the triangle's bounds against the box's.
    for (int axis = 0; axis < 3; ++axis) {
        const float lo = std::min({a[axis], b[axis], c[axis]});
        const float hi = std::max({a[axis], b[axis], c[axis]});
        if (lo > half[axis] || hi < -half[axis]) return false;
    }
    const glm::vec3 e0 = b - a, e1 = c - b, e2 = a - c;
    // Triangle normal.
    const glm::vec3 n = glm::cross(e0, e1);
    if (glm::dot(n, n) > 0.0f && separated(n, a, b, c, half)) return false;
    // Cross products of box axes with triangle edges.
    const glm::vec3 edges[3] = {e0, e1, e2};
    for (const glm::vec3& e : edges) {
        const glm::vec3 axes[3] = {{0.0f, -e.z, e.y}, {e.z, 0.0f, -e.x}, {-e.y, e.x, 0.0f}};
        for (const glm::vec3& axis : axes) {
            if (glm::dot(axis, axis) > 0.0f && separated(axis, a, b, c, half)) return false;
        }
    }
    return true;
}

std::vector<SelectedFace> select_faces(const Geometry& g, const BoxFrame& frame, int channel) {
    std::vector<SelectedFace> out;
    glm::vec3 lo, hi;
    frame.world_bounds(&lo, &hi);
    const std::int32_t* images = channel >= 0 && !g.channels[channel].image.empty()
                                     ? g.channels[channel].image.data()
                                     : nullptr;
    if (channel >= 0 && !images) return out;
    for (std::size_t t = 0; t < g.triangle_count; ++t) {
        if (images && images[t] < 0) continue;
        const glm::vec3& tmin = g.tri_min[t];
        const glm::vec3& tmax = g.tri_max[t];
        if (tmin.x > hi.x || tmax.x < lo.x || tmin.y > hi.y || tmax.y < lo.y || tmin.z > hi.z ||
            tmax.z < lo.z) {
            continue;
        }
        SelectedFace f;
        f.triangle = static_cast<std::uint32_t>(t);
        for (int k = 0; k < 3; ++k) f.box[k] = frame.box_from_world(g.positions[t * 3 + k]);
        if (!triangle_overlaps_box(f.box[0], f.box[1], f.box[2], frame.half)) continue;
        const glm::vec3 n = glm::cross(f.box[1] - f.box[0], f.box[2] - f.box[0]);
        // Edge-on faces (cos < 1e-5) do not face the projector; without the tolerance, transform
        // round-off decides them either way.
        f.facing = n.z > 1e-5f * glm::length(n);
        out.push_back(f);
    }
    return out;
}

}  // namespace texstitch::internal
