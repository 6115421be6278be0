// texstitch editor: placing the texture cube, GL-free so it is tested without a window.
//   pick_surface      the first surface a ray meets (the cursor's ray into the scene)
//   place_on_surface  surface drag: the box sits on the surface, facing along its normal,
//                     keeping its size and roll
//   follow_camera     camera-follow mode (the paper's): the cube rides with the editing camera
//   ray_box, boxes_along_ray   selecting a stitch by clicking its box or its stamp
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "texstitch/engine/camera.h"
#include "texstitch/stitch.h"

namespace texstitch::editor {

struct Ray {
    glm::vec3 origin{0.0f};
    glm::vec3 direction{0.0f, 0.0f, -1.0f};  // unit
};

// The ray through pixel (x, y) of a width x height viewport (y down, pixel centres at +0.5).
Ray ray_through_pixel(const engine::OrbitCamera& camera, float x, float y, int width, int height);

struct SurfaceHit {
    float distance = 0.0f;
    glm::vec3 point{0.0f};   // scene space
    glm::vec3 normal{0.0f};  // unit, interpolated shading normal turned towards the ray's origin
    std::size_t primitive = 0;
    std::size_t triangle = 0;
};

// The nearest triangle the ray meets in front of its origin, if any.
std::optional<SurfaceHit> pick_surface(const Scene& scene, const Ray& ray);

// The box moved so that its centre lies on the hit point and its +Z (the projection's viewer side)
// points along the surface normal. Its size is kept, and so is its roll: the box's up axis is the
// old one carried onto the new tangent plane (world up when the old one is parallel to the normal).
Box place_on_surface(const Box& box, const SurfaceHit& hit);

// Camera-follow: the box faces the camera (its +Z towards the eye, its +Y the view's up), centred
// on the camera's target. Its width and height are `view_fraction` of the view's height at the
// target, keeping the box's aspect ratio and its depth relative to its width.
Box follow_camera(const Box& box, const engine::OrbitCamera& camera, float view_fraction);

// Where the ray enters the (oriented) box: the distance along it, 0 when the origin is inside;
// nullopt when it misses the box or the box lies behind the origin.
std::optional<float> ray_box(const Ray& ray, const Box& box);

// A click's candidates: of `boxes` (nullopt: not pickable, e.g. hidden), those the ray enters
// before `surface_distance` (the model's first surface along the ray; a box behind the surface
// is hidden by it, but a box around the surface point, whose stamp the artist clicked, is
// entered before it), nearest entry first; ties (a box inside another) keep the stack's top
// first. Returns their indices.
std::vector<int> boxes_along_ray(const Ray& ray, const std::vector<std::optional<Box>>& boxes,
                                 std::optional<float> surface_distance);

}  // namespace texstitch::editor
