#include "placement.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace texstitch::editor {

Ray ray_through_pixel(const engine::OrbitCamera& camera, float x, float y, int width, int height) {
    const glm::mat4 inv = glm::inverse(camera.view_projection());
    const float nx = 2.0f * x / static_cast<float>(width) - 1.0f;
    const float ny = 1.0f - 2.0f * y / static_cast<float>(height);
    const glm::vec4 near_h = inv * glm::vec4(nx, ny, -1.0f, 1.0f);
    const glm::vec4 far_h = inv * glm::vec4(nx, ny, 1.0f, 1.0f);
    const glm::vec3 a = glm::vec3(near_h) / near_h.w, b = glm::vec3(far_h) / far_h.w;
    return Ray{camera.eye(), glm::normalize(b - a)};
}

std::optional<SurfaceHit> pick_surface(const Scene& scene, const Ray& ray) {
    std::optional<SurfaceHit> best;
    float best_t = std::numeric_limits<float>::infinity();
    for (std::size_t pi = 0; pi < scene.primitives.size(); ++pi) {
        const Primitive& p = scene.primitives[pi];
        for (std::size_t t = 0; t + 2 < p.indices.size(); t += 3) {
            const glm::vec3& v0 = p.positions[p.indices[t]];
            const glm::vec3& v1 = p.positions[p.indices[t + 1]];
            const glm::vec3& v2 = p.positions[p.indices[t + 2]];
            // Moller-Trumbore.
            const glm::vec3 e1 = v1 - v0, e2 = v2 - v0;
            const glm::vec3 pv = glm::cross(ray.direction, e2);
            const float det = glm::dot(e1, pv);
            if (std::fabs(det) < 1e-12f) continue;
            const float inv = 1.0f / det;
            const glm::vec3 tv = ray.origin - v0;
            const float u = glm::dot(tv, pv) * inv;
            if (u < 0.0f || u > 1.0f) continue;
            const glm::vec3 qv = glm::cross(tv, e1);
            const float v = glm::dot(ray.direction, qv) * inv;
            if (v < 0.0f || u + v > 1.0f) continue;
            const float d = glm::dot(e2, qv) * inv;
            if (d <= 0.0f || d >= best_t) continue;
            best_t = d;
            SurfaceHit hit;
            hit.distance = d;
            hit.point = ray.origin + d * ray.direction;
            glm::vec3 n = glm::cross(e1, e2);
            if (p.normals.size() == p.positions.size()) {
                n = (1.0f - u - v) * p.normals[p.indices[t]] + u * p.normals[p.indices[t + 1]] +
                    v * p.normals[p.indices[t + 2]];
            }
            n = glm::normalize(n);
            if (glm::dot(n, ray.direction) > 0.0f) n = -n;  // the side the viewer sees
            hit.normal = n;
            hit.primitive = pi;
            hit.triangle = t / 3;
            best = hit;
        }
    }
    return best;
}

Box place_on_surface(const Box& box, const SurfaceHit& hit) {
    const glm::vec3 z = glm::normalize(hit.normal);
    const glm::vec3 old_up = glm::mat3_cast(glm::normalize(box.rotation))[1];
    glm::vec3 up = old_up - glm::dot(old_up, z) * z;
    if (glm::dot(up, up) < 1e-8f) {
        up = glm::vec3(0.0f, 1.0f, 0.0f) - z.y * z;
        if (glm::dot(up, up) < 1e-8f) up = glm::vec3(0.0f, 0.0f, -1.0f) - z.z * z;
    }
    up = glm::normalize(up);
    const glm::vec3 x = glm::cross(up, z);
    Box out = box;
    out.center = hit.point;
    out.rotation = glm::normalize(glm::quat_cast(glm::mat3(x, up, z)));
    return out;
}

Box follow_camera(const Box& box, const engine::OrbitCamera& camera, float view_fraction) {
    const glm::vec3 z = -camera.forward();
    const glm::vec3 x = glm::normalize(glm::cross(glm::vec3(0.0f, 1.0f, 0.0f), z));
    const glm::vec3 y = glm::cross(z, x);
    const float view_height = camera.view_height();
    const float aspect = box.size.x / box.size.y;
    const float depth_ratio = box.size.z / box.size.x;
    Box out = box;
    out.center = camera.target;
    out.rotation = glm::normalize(glm::quat_cast(glm::mat3(x, y, z)));
    out.size.y = view_fraction * view_height;
    out.size.x = out.size.y * aspect;
    out.size.z = out.size.x * depth_ratio;
    return out;
}

std::optional<float> ray_box(const Ray& ray, const Box& box) {
    // The slab test in the box's own frame.
    const glm::mat3 r = glm::mat3_cast(glm::normalize(box.rotation));
    const glm::vec3 o = glm::transpose(r) * (ray.origin - box.center);
    const glm::vec3 d = glm::transpose(r) * ray.direction;
    const glm::vec3 half = 0.5f * glm::abs(box.size);
    float t_in = -std::numeric_limits<float>::infinity();
    float t_out = std::numeric_limits<float>::infinity();
    for (int a = 0; a < 3; ++a) {
        if (std::fabs(d[a]) < 1e-12f) {
            if (std::fabs(o[a]) > half[a]) return std::nullopt;
            continue;
        }
        float t0 = (-half[a] - o[a]) / d[a], t1 = (half[a] - o[a]) / d[a];
        if (t0 > t1) std::swap(t0, t1);
        t_in = std::max(t_in, t0);
        t_out = std::min(t_out, t1);
    }
    if (!(t_in <= t_out) || t_out < 0.0f) return std::nullopt;
    return std::max(t_in, 0.0f);
}

std::vector<int> boxes_along_ray(const Ray& ray, const std::vector<std::optional<Box>>& boxes,
                                 std::optional<float> surface_distance) {
    std::vector<std::pair<float, int>> hits;
    for (std::size_t i = 0; i < boxes.size(); ++i) {
        if (!boxes[i]) continue;
        const auto t = ray_box(ray, *boxes[i]);
        if (!t || (surface_distance && *t > *surface_distance)) continue;
        hits.emplace_back(*t, static_cast<int>(i));
    }
    // Nearest first; at equal distance the later stitch (higher in the stack) first.
    std::sort(hits.begin(), hits.end(), [](const auto& a, const auto& b) {
        return a.first != b.first ? a.first < b.first : a.second > b.second;
    });
    std::vector<int> out;
    for (const auto& h : hits) out.push_back(h.second);
    return out;
}

}  // namespace texstitch::editor
