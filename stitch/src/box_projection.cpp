#include "box_projection.h"

#include <cmath>

namespace texstitch::internal {

BoxFrame make_box_frame(const Box& box) {
    BoxFrame f;
    const glm::quat q = glm::normalize(box.rotation);
    // Rotation turns box axes into scene axes, so its transpose takes scene vectors into box space.
    f.box_from_world_rotation = glm::transpose(glm::mat3_cast(q));
    f.center = box.center;
    f.size = box.size;
    f.half = box.size * 0.5f;
    return f;
}

void BoxFrame::world_bounds(glm::vec3* lo, glm::vec3* hi) const {
    const glm::mat3 world_from_box = glm::transpose(box_from_world_rotation);
    glm::vec3 extent(0.0f);
    for (int axis = 0; axis < 3; ++axis) {
        extent += glm::abs(world_from_box[axis]) * half[axis];
    }
    *lo = center - extent;
    *hi = center + extent;
}

}  // namespace texstitch::internal
