#include "texstitch/tangents.h"

#include <cmath>
#include <cstring>
#include <unordered_map>

namespace texstitch {

namespace {

glm::vec3 any_perpendicular(const glm::vec3& n) {
    const glm::vec3 axis = std::fabs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    const glm::vec3 t = axis - n * glm::dot(axis, n);
    return glm::normalize(t);
}

// A key for "the same vertex" as MikkTSpace welds them: identical position, normal and uv bits.
struct VertexKey {
    float v[8];
    int orientation;
    bool operator==(const VertexKey& o) const {
        return std::memcmp(v, o.v, sizeof(v)) == 0 && orientation == o.orientation;
    }
};
struct VertexKeyHash {
    std::size_t operator()(const VertexKey& k) const {
        std::uint32_t bits[8];
        std::memcpy(bits, k.v, sizeof(bits));
        std::size_t h = static_cast<std::size_t>(k.orientation) * 0x9e3779b97f4a7c15ull;
        for (std::uint32_t b : bits) h = (h ^ b) * 0x100000001b3ull;
        return h;
    }
};

}  // namespace

bool tangent_frame(const glm::vec3& n, const glm::vec3& t, float w, glm::vec3* N, glm::vec3* T,
                   glm::vec3* B) {
    const float nl = glm::length(n);
    if (!(nl > 1e-12f)) return false;
    const glm::vec3 nn = n / nl;
    const glm::vec3 tp = t - nn * glm::dot(t, nn);
    const float tl = glm::length(tp);
    if (!(tl > 1e-12f)) return false;
    *N = nn;
    *T = tp / tl;
    *B = (w < 0.0f ? -1.0f : 1.0f) * glm::cross(nn, *T);
    return true;
}

std::vector<glm::vec4> generate_corner_tangents(const Primitive& prim, int uv_set) {
    std::vector<glm::vec4> out;
    if (uv_set < 0 || uv_set >= static_cast<int>(prim.uv_sets.size())) return out;
    const std::vector<glm::vec2>& uv = prim.uv_sets[static_cast<std::size_t>(uv_set)];
    if (uv.size() != prim.positions.size()) return out;
    const std::size_t corners = prim.indices.size() / 3 * 3;
    const bool has_normals = prim.normals.size() == prim.positions.size();

    // Per corner: its normal, the face's tangent direction projected into that normal's plane,
    // weighted by the corner angle, and the face's handedness.
    std::vector<glm::vec3> normal(corners);
    std::vector<glm::vec3> contribution(corners, glm::vec3(0.0f));
    std::vector<int> orientation(corners, 1);
    for (std::size_t f = 0; f < corners; f += 3) {
        const std::uint32_t i[3] = {prim.indices[f], prim.indices[f + 1], prim.indices[f + 2]};
        const glm::vec3 p[3] = {prim.positions[i[0]], prim.positions[i[1]], prim.positions[i[2]]};
        // MikkTSpace's t axis runs up the image: glTF's v runs down, so flip it.
        const glm::vec2 st[3] = {
            {uv[i[0]].x, -uv[i[0]].y}, {uv[i[1]].x, -uv[i[1]].y}, {uv[i[2]].x, -uv[i[2]].y}};
        const glm::vec3 d1 = p[1] - p[0], d2 = p[2] - p[0];
        const glm::vec2 t21 = st[1] - st[0], t31 = st[2] - st[0];
        const float area2 = t21.x * t31.y - t21.y * t31.x;
        const glm::vec3 os = t31.y * d1 - t21.y * d2;  // dP/ds times area2
        glm::vec3 face_normal = glm::cross(d1, d2);
        const float fl = glm::length(face_normal);
        face_normal = fl > 0.0f ? face_normal / fl : glm::vec3(0, 0, 1);
        const int orient = area2 < 0.0f ? -1 : 1;
        glm::vec3 dir = area2 != 0.0f ? os * (1.0f / area2) : glm::vec3(0.0f);
        for (int k = 0; k < 3; ++k) {
            glm::vec3 n = face_normal;
            if (has_normals) {
                const glm::vec3 vn = prim.normals[i[k]];
                const float l = glm::length(vn);
                if (l > 0.0f) n = vn / l;
            }
            normal[f + k] = n;
            orientation[f + k] = orient;
            glm::vec3 t = dir - n * glm::dot(dir, n);
            const float tl = glm::length(t);
            if (!(tl > 0.0f) || !std::isfinite(tl)) continue;
            t /= tl;
            // The corner's angle, between its two edges projected into the normal's plane.
            glm::vec3 e1 = p[(k + 1) % 3] - p[k], e2 = p[(k + 2) % 3] - p[k];
            e1 -= n * glm::dot(e1, n);
            e2 -= n * glm::dot(e2, n);
            const float l1 = glm::length(e1), l2 = glm::length(e2);
            if (!(l1 > 0.0f && l2 > 0.0f)) continue;
            const float c = glm::clamp(glm::dot(e1, e2) / (l1 * l2), -1.0f, 1.0f);
            contribution[f + k] = t * std::acos(c);
        }
    }

    // Sum over the corners of each welded vertex with the same handedness.
    std::unordered_map<VertexKey, std::size_t, VertexKeyHash> group_of;
    group_of.reserve(corners);
    std::vector<std::size_t> group(corners);
    std::vector<glm::vec3> sum;
    for (std::size_t c = 0; c < corners; ++c) {
        const std::uint32_t v = prim.indices[c];
        VertexKey key;
        const glm::vec3& p = prim.positions[v];
        const glm::vec3 n = has_normals ? prim.normals[v] : normal[c];
        const float values[8] = {p.x, p.y, p.z, n.x, n.y, n.z, uv[v].x, uv[v].y};
        std::memcpy(key.v, values, sizeof(values));
        key.orientation = orientation[c];
        auto [it, inserted] = group_of.emplace(key, sum.size());
        if (inserted) sum.push_back(glm::vec3(0.0f));
        group[c] = it->second;
        sum[it->second] += contribution[c];
    }
    out.resize(corners);
    for (std::size_t c = 0; c < corners; ++c) {
        const glm::vec3& n = normal[c];
        glm::vec3 t = sum[group[c]];
        t -= n * glm::dot(t, n);
        const float tl = glm::length(t);
        t = tl > 1e-20f && std::isfinite(tl) ? t / tl : any_perpendicular(n);
        out[c] = glm::vec4(t, static_cast<float>(orientation[c]));
    }
    return out;
}

}  // namespace texstitch
