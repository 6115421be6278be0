#include "geometry.h"

#include <algorithm>
#include <cassert>

#include "texstitch/tangents.h"

namespace texstitch::internal {

Geometry flatten_scene(const Scene& scene) {
    Geometry g;
    g.image_sizes = scene.image_sizes;
    std::size_t count = 0;
    for (const Primitive& p : scene.primitives) count += p.indices.size() / 3;
    g.triangle_count = count;
    g.positions.resize(count * 3);
    g.normals.resize(count * 3);
    g.tri_min.resize(count);
    g.tri_max.resize(count);
    g.faces.resize(count);

    std::array<bool, kChannelCount> used{};
    for (const Material& m : scene.materials) {
        for (int c = 0; c < kChannelCount; ++c) used[c] = used[c] || m.channels[c].image >= 0;
    }
    for (int c = 0; c < kChannelCount; ++c) {
        if (!used[c]) continue;
        g.channels[c].image.assign(count, -1);
        g.channels[c].wrap.assign(count, 0);
        g.channels[c].uv.assign(count * 3, glm::vec2(0.0f));
    }

    const bool normal_maps = used[static_cast<int>(Channel::Normal)];
    if (normal_maps) g.tangents.assign(count * 3, glm::vec4(1.0f, 0.0f, 0.0f, 1.0f));

    std::size_t t = 0;
    for (std::size_t pi = 0; pi < scene.primitives.size(); ++pi) {
        const Primitive& prim = scene.primitives[pi];
        const Material* mat =
            (prim.material >= 0 && prim.material < static_cast<int>(scene.materials.size()))
                ? &scene.materials[prim.material]
                : nullptr;
        const std::size_t n = prim.indices.size() / 3;
        if (normal_maps && mat && mat->channels[static_cast<int>(Channel::Normal)].image >= 0) {
            std::vector<glm::vec4> generated;
            const std::vector<glm::vec4>* tangents = &prim.corner_tangents;
            if (prim.corner_tangents.size() != n * 3) {
                generated = generate_corner_tangents(
                    prim, mat->channels[static_cast<int>(Channel::Normal)].uv_set);
                tangents = &generated;
            }
            if (tangents->size() == n * 3)
                std::copy(tangents->begin(), tangents->end(), g.tangents.begin() + t * 3);
        }
        const bool has_normals = prim.normals.size() == prim.positions.size();
        for (std::size_t k = 0; k < n; ++k, ++t) {
            glm::vec3 lo(1e30f), hi(-1e30f);
            for (int corner = 0; corner < 3; ++corner) {
                const std::uint32_t vi = prim.indices[k * 3 + corner];
                assert(vi < prim.positions.size() && "index out of range: the loader must check");
                const glm::vec3 p = prim.positions[vi];
                g.positions[t * 3 + corner] = p;
                lo = glm::min(lo, p);
                hi = glm::max(hi, p);
            }
            const glm::vec3* v = &g.positions[t * 3];
            glm::vec3 geometric = glm::cross(v[1] - v[0], v[2] - v[0]);
            const float len = glm::length(geometric);
            geometric = len > 0.0f ? geometric / len : glm::vec3(0.0f, 0.0f, 1.0f);
            for (int corner = 0; corner < 3; ++corner) {
                glm::vec3 nrm = geometric;
                if (has_normals) {
                    const glm::vec3 fn = prim.normals[prim.indices[k * 3 + corner]];
                    const float fl = glm::length(fn);
                    if (fl > 0.0f) nrm = fn / fl;
                }
                g.normals[t * 3 + corner] = nrm;
            }
            g.tri_min[t] = lo;
            g.tri_max[t] = hi;
            g.faces[t] = {static_cast<std::uint32_t>(pi), static_cast<std::uint32_t>(k)};
            if (!mat) continue;
            for (int c = 0; c < kChannelCount; ++c) {
                const TextureBinding& b = mat->channels[c];
                if (b.image < 0 || b.image >= static_cast<int>(scene.image_sizes.size()) ||
                    b.uv_set < 0 || b.uv_set >= static_cast<int>(prim.uv_sets.size()))
                    continue;
                const std::vector<glm::vec2>& uvs = prim.uv_sets[b.uv_set];
                if (uvs.size() != prim.positions.size()) continue;
                Geometry::ChannelUv& ch = g.channels[c];
                ch.image[t] = b.image;
                ch.wrap[t] = static_cast<std::uint8_t>(static_cast<int>(b.wrap_s) |
                                                       (static_cast<int>(b.wrap_t) << 4));
                for (int corner = 0; corner < 3; ++corner) {
                    const glm::vec2 uv = uvs[prim.indices[k * 3 + corner]];
                    const glm::vec3 tuv = b.uv_transform * glm::vec3(uv, 1.0f);
                    ch.uv[t * 3 + corner] = glm::vec2(tuv);
                }
            }
        }
    }
    return g;
}

}  // namespace texstitch::internal
