// texstitch engine: the editing camera, an orbit camera as Blender and Maya users expect.
#pragma once

#include <glm/glm.hpp>

namespace texstitch::engine {

struct OrbitCamera {
    glm::vec3 target{0.0f};
    float distance = 3.0f;
    float yaw = 0.0f;    // radians about +Y; 0 looks along -Z (from +Z)
    float pitch = 0.0f;  // radians, positive looks down
    float fov_y = 0.7f;  // radians
    float aspect = 1.0f;

    glm::vec3 eye() const;
    glm::vec3 forward() const;  // unit, from the eye towards the target
    glm::mat4 view() const;
    glm::mat4 projection() const;
    glm::mat4 view_projection() const { return projection() * view(); }
    // The scene height the view spans at `depth` in front of the eye (the target's depth by
    // default).
    float view_height(float depth) const;
    float view_height() const { return view_height(distance); }

    // Turns by screen-space deltas (radians), keeping pitch inside (-89, 89) degrees.
    void orbit(float d_yaw, float d_pitch);
    // Moves target and eye together by a fraction of the view's height (dx right, dy up).
    void pan(float dx, float dy);
    // Scales the distance: factor < 1 moves in.
    void zoom(float factor);
    // Puts the whole box [lo, hi] in view, keeping the direction.
    void frame(const glm::vec3& lo, const glm::vec3& hi);
};

}  // namespace texstitch::engine
