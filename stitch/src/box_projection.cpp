#include "box_projection.h"

#include <cmath>

#include "face_setup.h"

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

BoxProjection::BoxProjection(const BoxFrame& frame, int width, int height)
    : size_(frame.size.x, frame.size.y),
      pixels_(static_cast<float>(width), static_cast<float>(height)),
      to_px_(pixels_.x / size_.x, -pixels_.y / size_.y) {}

DetailAffine BoxProjection::face_map(const FaceSetup& face) const {
    DetailAffine m;
    m.origin = glm::vec2(face.origin) * to_px_ + glm::vec2(0.5f * pixels_.x, 0.5f * pixels_.y);
    m.dx = glm::vec2(face.dx) * to_px_;
    m.dy = glm::vec2(face.dy) * to_px_;
    return m;
}

glm::vec2 BoxProjection::point(const FaceSetup&, const glm::vec3& p_box, const glm::vec3&) const {
    return glm::vec2((p_box.x / size_.x + 0.5f) * pixels_.x,
                     (0.5f - p_box.y / size_.y) * pixels_.y);
}

}  // namespace texstitch::internal
