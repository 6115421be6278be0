// Internal: step 1 of the paper, the texture cube as a projector (its M^P matrix), and the box
// mode of the detail projection (detail_projection.h).
#pragma once

#include "detail_projection.h"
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

// The box projection: a face point's detail pixel is frame.detail_st of its box-space position
// times the detail's size (`width` x `height`, level 0). It reads only the face's box-space map,
// so every face point inside the box lands in the detail; points outside it are the box test's.
class BoxProjection final : public DetailProjection {
  public:
    BoxProjection(const BoxFrame& frame, int width, int height);
    DetailAffine face_map(const FaceSetup& face) const override;
    glm::vec2 point(const FaceSetup& face, const glm::vec3& p_box,
                    const glm::vec3& w) const override;

  private:
    glm::vec2 size_;    // box width and height
    glm::vec2 pixels_;  // detail width and height
    glm::vec2 to_px_;   // box x, y units to detail pixels (y down)
};

}  // namespace texstitch::internal
