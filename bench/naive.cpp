#include "naive.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace texstitch::bench {

namespace {

// A face inside the box: its corners in box space and in texture uv (uv_transform applied).
struct Face {
    glm::vec3 box[3];
    glm::vec2 uv[3];
};

// True if the intervals of triangle (a, b, c) and of the box [-half, half] on `axis` are disjoint.
bool separated(const glm::vec3& axis, const glm::vec3& a, const glm::vec3& b, const glm::vec3& c,
               const glm::vec3& half) {
    const float pa = glm::dot(axis, a), pb = glm::dot(axis, b), pc = glm::dot(axis, c);
    const float lo = std::min({pa, pb, pc}), hi = std::max({pa, pb, pc});
    const float r =
        half.x * std::fabs(axis.x) + half.y * std::fabs(axis.y) + half.z * std::fabs(axis.z);
    return lo > r || hi < -r;
}

// Exact triangle/box overlap by the separating axis theorem (the box's 3 face normals, the
// triangle's normal, the 9 edge cross products); touching counts as overlapping.
bool overlaps(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, const glm::vec3& half) {
    for (int axis = 0; axis < 3; ++axis) {
        const float lo = std::min({a[axis], b[axis], c[axis]});
        const float hi = std::max({a[axis], b[axis], c[axis]});
        if (lo > half[axis] || hi < -half[axis]) return false;
    }
    const glm::vec3 e0 = b - a, e1 = c - b, e2 = a - c;
    const glm::vec3 n = glm::cross(e0, e1);
    if (glm::dot(n, n) > 0.0f && separated(n, a, b, c, half)) return false;
    for (const glm::vec3& e : {e0, e1, e2}) {
        const glm::vec3 axes[3] = {{0.0f, -e.z, e.y}, {e.z, 0.0f, -e.x}, {-e.y, e.x, 0.0f}};
        for (const glm::vec3& axis : axes) {
            if (glm::dot(axis, axis) > 0.0f && separated(axis, a, b, c, half)) return false;
        }
    }
    return true;
}

// The faces of `scene` sampling `image` in `channel` that intersect the box, in scene order
// (after a test of their scene-space bounds against the box's).
std::vector<Face> faces_in_box(const Scene& scene, int image, Channel channel,
                               const glm::mat3& box_from_world, const Box& box) {
    const glm::vec3 half = box.size * 0.5f;
    const glm::mat3 world_from_box = glm::transpose(box_from_world);
    glm::vec3 extent(0.0f);
    for (int axis = 0; axis < 3; ++axis) extent += glm::abs(world_from_box[axis]) * half[axis];
    const glm::vec3 lo = box.center - extent, hi = box.center + extent;
    std::vector<Face> out;
    for (const Primitive& prim : scene.primitives) {
        if (prim.material < 0 || prim.material >= static_cast<int>(scene.materials.size()))
            continue;
        const TextureBinding& b = scene.materials[static_cast<std::size_t>(prim.material)]
                                      .channels[static_cast<int>(channel)];
        if (b.image != image || b.image >= static_cast<int>(scene.image_sizes.size()) ||
            b.uv_set < 0 || b.uv_set >= static_cast<int>(prim.uv_sets.size()))
            continue;
        const std::vector<glm::vec2>& uvs = prim.uv_sets[static_cast<std::size_t>(b.uv_set)];
        if (uvs.size() != prim.positions.size()) continue;
        for (std::size_t k = 0; k + 2 < prim.indices.size(); k += 3) {
            glm::vec3 tmin(1e30f), tmax(-1e30f);
            for (int corner = 0; corner < 3; ++corner) {
                const glm::vec3 p = prim.positions[prim.indices[k + corner]];
                tmin = glm::min(tmin, p);
                tmax = glm::max(tmax, p);
            }
            if (tmin.x > hi.x || tmax.x < lo.x || tmin.y > hi.y || tmax.y < lo.y || tmin.z > hi.z ||
                tmax.z < lo.z)
                continue;
            Face f;
            for (int corner = 0; corner < 3; ++corner) {
                const std::uint32_t v = prim.indices[k + corner];
                f.box[corner] = box_from_world * (prim.positions[v] - box.center);
                f.uv[corner] = glm::vec2(b.uv_transform * glm::vec3(uvs[v], 1.0f));
            }
            if (!overlaps(f.box[0], f.box[1], f.box[2], half)) continue;
            out.push_back(f);
        }
    }
    return out;
}

}  // namespace

std::size_t naive_stitch(Image& target, int image, const Scene& scene, const Image& detail,
                         const Box& box, Channel channel) {
    // Rotation turns box axes into scene axes, so its transpose takes scene vectors into box space.
    const glm::mat3 box_from_world = glm::transpose(glm::mat3_cast(glm::normalize(box.rotation)));
    const glm::vec3 half = box.size * 0.5f;
    const std::vector<Face> faces = faces_in_box(scene, image, channel, box_from_world, box);
    std::size_t written = 0;
    const std::size_t px = pixel_bytes(target);
    const std::size_t dpx = pixel_bytes(detail);
    for (int j = 0; j < target.height; ++j) {
        for (int i = 0; i < target.width; ++i) {
            const glm::vec2 p((static_cast<float>(i) + 0.5f) / static_cast<float>(target.width),
                              (static_cast<float>(j) + 0.5f) / static_cast<float>(target.height));
            for (const Face& f : faces) {
                const glm::vec2* uv = f.uv;
                const float area = (uv[1].x - uv[0].x) * (uv[2].y - uv[0].y) -
                                   (uv[2].x - uv[0].x) * (uv[1].y - uv[0].y);
                if (area == 0.0f) continue;
                const float w0 =
                    ((uv[1].x - p.x) * (uv[2].y - p.y) - (uv[2].x - p.x) * (uv[1].y - p.y)) / area;
                const float w1 =
                    ((uv[2].x - p.x) * (uv[0].y - p.y) - (uv[0].x - p.x) * (uv[2].y - p.y)) / area;
                const float w2 = 1.0f - w0 - w1;
                if (w0 < 0.0f || w1 < 0.0f || w2 < 0.0f) continue;
                const glm::vec3 q = w0 * f.box[0] + w1 * f.box[1] + w2 * f.box[2];
                const bool inside = q.x >= -half.x && q.x <= half.x && q.y >= -half.y &&
                                    q.y <= half.y && q.z >= -half.z && q.z <= half.z;
                if (!inside) break;
                // Detail (s, t) of the box-space point: s right, t down.
                const glm::vec2 st(q.x / box.size.x + 0.5f, 0.5f - q.y / box.size.y);
                const int x =
                    std::min(detail.width - 1, std::max(0, static_cast<int>(st.x * detail.width)));
                const int y = std::min(detail.height - 1,
                                       std::max(0, static_cast<int>(st.y * detail.height)));
                const std::uint8_t* s =
                    detail.pixels.data() + (static_cast<std::size_t>(y) * detail.width + x) * dpx;
                std::uint8_t* d =
                    target.pixels.data() + (static_cast<std::size_t>(j) * target.width + i) * px;
                for (std::size_t k = 0; k < std::min(px, dpx); ++k) d[k] = s[k];
                ++written;
                break;
            }
        }
    }
    return written;
}

}  // namespace texstitch::bench
