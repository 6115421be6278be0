#include "texstitch/engine/camera.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace texstitch::engine {

glm::vec3 OrbitCamera::forward() const {
    return glm::vec3(-std::sin(yaw) * std::cos(pitch), -std::sin(pitch),
                     -std::cos(yaw) * std::cos(pitch));
}

glm::vec3 OrbitCamera::eye() const {
    return target - forward() * distance;
}

glm::mat4 OrbitCamera::view() const {
    return glm::lookAt(eye(), target, glm::vec3(0.0f, 1.0f, 0.0f));
}

glm::mat4 OrbitCamera::projection() const {
    const float near_plane = std::max(distance * 0.01f, 1e-4f);
    return glm::perspective(fov_y, aspect, near_plane, distance * 100.0f);
}

float OrbitCamera::view_height(float depth) const {
    return 2.0f * depth * std::tan(0.5f * fov_y);
}

void OrbitCamera::orbit(float d_yaw, float d_pitch) {
    yaw += d_yaw;
    const float limit = glm::radians(89.0f);
    pitch = std::clamp(pitch + d_pitch, -limit, limit);
}

void OrbitCamera::pan(float dx, float dy) {
    const glm::vec3 f = forward();
    const glm::vec3 right = glm::normalize(glm::cross(f, glm::vec3(0.0f, 1.0f, 0.0f)));
    const glm::vec3 up = glm::cross(right, f);
    target += (right * dx + up * dy) * view_height();
}

void OrbitCamera::zoom(float factor) {
    distance = std::max(distance * factor, 1e-4f);
}

void OrbitCamera::frame(const glm::vec3& lo, const glm::vec3& hi) {
    target = 0.5f * (lo + hi);
    const float radius = std::max(0.5f * glm::length(hi - lo), 1e-4f);
    const float half = 0.5f * std::min(fov_y, fov_y * std::max(aspect, 1e-3f));
    distance = radius / std::sin(std::max(half, 0.05f)) * 1.05f;
}

}  // namespace texstitch::engine
