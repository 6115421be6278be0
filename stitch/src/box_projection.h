// Internal: step 1 of the paper, the texture cube as a projector (its M^P matrix).
#pragma once

#include "texstitch/types.h"

namespace texstitch::internal {

struct BoxFrame {
    glm::mat3 box_from_world_rotation{1.0f};
    glm::vec3 center{0.0f};
    glm::vec3 half{0.5f};  // half extents
    glm::vec3 size{1.0f};

    glm::vec3 box_from_world(const glm::vec3& p_world) const {
        return box_from_world_rotation * (p_world - center);
    }
    glm::vec3 box_direction(const glm::vec3& v_world) const {
        return box_from_world_rotation * v_world;
    }
    // Detail coordinates of a box-space point: s right, t down, both 0..1 across the front face.
    glm::vec2 detail_st(const glm::vec3& p_box) const {
        return {p_box.x / size.x + 0.5f, 0.5f - p_box.y / size.y};
    }
    bool contains(const glm::vec3& p_box) const {
        return p_box.x >= -half.x && p_box.x <= half.x && p_box.y >= -half.y && p_box.y <= half.y &&
               p_box.z >= -half.z && p_box.z <= half.z;
    }
    // Scene-space bounds of the box.
    void world_bounds(glm::vec3* lo, glm::vec3* hi) const;
};

BoxFrame make_box_frame(const Box& box);

}  // namespace texstitch::internal
