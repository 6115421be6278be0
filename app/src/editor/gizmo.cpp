#include "editor/gizmo.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/quaternion.hpp>

namespace texstitch::editor {

namespace {

float segment_distance(glm::vec2 p, glm::vec2 a, glm::vec2 b) {
    const glm::vec2 ab = b - a;
    const float len2 = glm::dot(ab, ab);
    const float t = len2 > 0.0f ? std::clamp(glm::dot(p - a, ab) / len2, 0.0f, 1.0f) : 0.0f;
    return glm::length(p - (a + t * ab));
}

engine::OrbitCamera camera_for(const GizmoView& view) {
    engine::OrbitCamera c = view.camera;
    c.aspect = static_cast<float>(view.width) / static_cast<float>(std::max(view.height, 1));
    return c;
}

}  // namespace

GizmoView gizmo_view(const engine::OrbitCamera& camera, int width, int height) {
    GizmoView v;
    v.camera = camera;
    v.width = std::max(width, 1);
    v.height = std::max(height, 1);
    v.camera.aspect = static_cast<float>(v.width) / static_cast<float>(v.height);
    return v;
}

std::optional<SurfaceHit> pick_surface(const Scene& scene, const GizmoView& view, glm::vec2 px) {
    return pick_surface(scene, ray_through_pixel(view.camera, px.x, px.y, view.width, view.height));
}

std::optional<glm::vec2> to_screen(const GizmoView& view, const glm::vec3& point) {
    const glm::vec4 clip = camera_for(view).view_projection() * glm::vec4(point, 1.0f);
    if (clip.w <= 1e-6f) return std::nullopt;
    const glm::vec3 ndc = glm::vec3(clip) / clip.w;
    return glm::vec2((ndc.x * 0.5f + 0.5f) * static_cast<float>(view.width),
                     (0.5f - ndc.y * 0.5f) * static_cast<float>(view.height));
}

std::optional<GizmoGeometry> gizmo_geometry(GizmoMode mode, const Box& box, const GizmoView& view) {
    const engine::OrbitCamera cam = camera_for(view);
    const auto c = to_screen(view, box.center);
    if (!c) return std::nullopt;
    GizmoGeometry g;
    g.centre = *c;
    const float depth = glm::dot(box.center - cam.eye(), cam.forward());
    if (depth <= 0.0f) return std::nullopt;
    const float view_height = cam.view_height(depth);
    g.world_length = kGizmoPixels / static_cast<float>(std::max(view.height, 1)) * view_height;
    const glm::mat3 r = glm::mat3_cast(glm::normalize(box.rotation));
    for (int a = 0; a < 3; ++a) {
        g.axes[static_cast<std::size_t>(a)] = glm::normalize(r[a]);
        const glm::vec3 axis = g.axes[static_cast<std::size_t>(a)];
        if (mode == GizmoMode::Rotate) {
            const glm::vec3 u = glm::normalize(r[(a + 1) % 3]), v = glm::normalize(r[(a + 2) % 3]);
            std::vector<glm::vec2>& ring = g.rings[static_cast<std::size_t>(a)];
            for (int k = 0; k <= 64; ++k) {
                const float t = static_cast<float>(k) / 64.0f * 6.2831853f;
                const auto p = to_screen(
                    view, box.center + g.world_length * (std::cos(t) * u + std::sin(t) * v));
                if (p) ring.push_back(*p);
            }
        } else {
            const auto e = to_screen(view, box.center + g.world_length * axis);
            g.ends[static_cast<std::size_t>(a)] = e ? *e : g.centre;
            g.visible[static_cast<std::size_t>(a)] =
                e && std::abs(glm::dot(axis, cam.forward())) < 0.97f;
        }
    }
    return g;
}

GizmoHandle gizmo_hit(GizmoMode mode, const Box& box, const GizmoView& view, glm::vec2 mouse) {
    const auto g = gizmo_geometry(mode, box, view);
    if (!g) return GizmoHandle::None;
    if (mode != GizmoMode::Rotate && glm::length(mouse - g->centre) <= kGizmoGrabPixels * 1.3f)
        return GizmoHandle::Centre;
    GizmoHandle best = GizmoHandle::None;
    float best_d = kGizmoGrabPixels;
    for (int a = 0; a < 3; ++a) {
        float d = 1e30f;
        if (mode == GizmoMode::Rotate) {
            const std::vector<glm::vec2>& ring = g->rings[static_cast<std::size_t>(a)];
            for (std::size_t k = 1; k < ring.size(); ++k)
                d = std::min(d, segment_distance(mouse, ring[k - 1], ring[k]));
        } else if (g->visible[static_cast<std::size_t>(a)]) {
            d = segment_distance(mouse, g->centre, g->ends[static_cast<std::size_t>(a)]);
        }
        if (d <= best_d) {
            best_d = d;
            best = axis_handle(a);
        }
    }
    return best;
}

GizmoDrag::GizmoDrag(GizmoMode mode, GizmoHandle handle, const Box& box, const GizmoView& view,
                     glm::vec2 mouse, bool keep_aspect)
    : mode_(mode),
      handle_(handle),
      start_(box),
      view_(view),
      mouse0_(mouse),
      keep_aspect_(keep_aspect) {
    view_.camera = camera_for(view);
    if (handle == GizmoHandle::X || handle == GizmoHandle::Y || handle == GizmoHandle::Z) {
        axis_ = glm::normalize(glm::mat3_cast(glm::normalize(box.rotation))[handle_axis(handle)]);
    }
    if (mode == GizmoMode::Rotate && handle != GizmoHandle::None) {
        const auto p = plane_point(mouse, axis_);
        p0_ok_ = p.has_value();
        if (p) p0_ = *p;
    } else if (handle == GizmoHandle::Centre && mode == GizmoMode::Translate) {
        const auto p = plane_point(mouse, view_.camera.forward());
        p0_ok_ = p.has_value();
        if (p) p0_ = *p;
    } else if (handle != GizmoHandle::Centre) {
        const auto t = axis_param(mouse);
        t0_ok_ = t.has_value();
        if (t) t0_ = *t;
    }
}

std::optional<float> GizmoDrag::axis_param(glm::vec2 mouse) const {
    const Ray ray = ray_through_pixel(view_.camera, mouse.x, mouse.y, view_.width, view_.height);
    // Closest points of the axis line c + a t and the ray o + d s.
    const glm::vec3 w = start_.center - ray.origin;
    const float b = glm::dot(axis_, ray.direction);
    const float denom = 1.0f - b * b;
    if (denom < 1e-4f) return std::nullopt;
    const float d = glm::dot(axis_, w), e = glm::dot(ray.direction, w);
    return (b * e - d) / denom;
}

std::optional<glm::vec3> GizmoDrag::plane_point(glm::vec2 mouse, const glm::vec3& normal) const {
    const Ray ray = ray_through_pixel(view_.camera, mouse.x, mouse.y, view_.width, view_.height);
    const float dn = glm::dot(ray.direction, normal);
    if (std::abs(dn) < 1e-3f) return std::nullopt;
    const float s = glm::dot(start_.center - ray.origin, normal) / dn;
    if (s <= 0.0f) return std::nullopt;
    return ray.origin + s * ray.direction;
}

Box GizmoDrag::update(glm::vec2 mouse) const {
    Box box = start_;
    if (handle_ == GizmoHandle::None) return box;
    const auto centre_px = to_screen(view_, start_.center);
    if (mode_ == GizmoMode::Translate) {
        if (handle_ == GizmoHandle::Centre) {
            const auto p = plane_point(mouse, view_.camera.forward());
            if (p0_ok_ && p) box.center = start_.center + (*p - p0_);
        } else {
            const auto t = axis_param(mouse);
            if (t0_ok_ && t) box.center = start_.center + axis_ * (*t - t0_);
        }
    } else if (mode_ == GizmoMode::Rotate) {
        float angle = 0.0f;
        const auto p = plane_point(mouse, axis_);
        const glm::vec3 to_eye = glm::normalize(view_.camera.eye() - start_.center);
        if (p0_ok_ && p && std::abs(glm::dot(axis_, to_eye)) > 0.15f) {
            const glm::vec3 a = *p - start_.center, b = p0_ - start_.center;
            angle = std::atan2(glm::dot(glm::cross(b, a), axis_), glm::dot(a, b));
        } else if (centre_px) {
            // The ring is seen edge-on: turn by the cursor's angle around the centre on screen.
            const glm::vec2 a = mouse - *centre_px, b = mouse0_ - *centre_px;
            const float screen = std::atan2(a.y, a.x) - std::atan2(b.y, b.x);
            angle = glm::dot(axis_, to_eye) >= 0.0f ? -screen : screen;
        }
        box.rotation = glm::normalize(glm::angleAxis(angle, axis_) * start_.rotation);
    } else {
        float factor = 1.0f;
        if (handle_ == GizmoHandle::Centre) {
            // By how far the cursor went, not by its distance from the centre (a ratio of
            // distances is dead on the dot and wild beside it): right or up grows, left or down
            // shrinks, a handle's length doubles or halves.
            const glm::vec2 d = mouse - mouse0_;
            factor = std::exp2((d.x - d.y) / kGizmoPixels);
        } else {
            const auto t = axis_param(mouse);
            if (t0_ok_ && t && std::abs(t0_) > 1e-6f) factor = *t / t0_;
        }
        factor = std::max(factor, 1e-3f);
        if (handle_ == GizmoHandle::Centre) {
            box.size = start_.size * factor;
        } else if (keep_aspect_ && handle_ != GizmoHandle::Z) {
            box.size.x = start_.size.x * factor;  // width and height together keep the detail's
            box.size.y = start_.size.y * factor;  // aspect ratio
        } else {
            const int a = handle_axis(handle_);
            box.size[a] = start_.size[a] * factor;
        }
    }
    return box;
}

}  // namespace texstitch::editor
