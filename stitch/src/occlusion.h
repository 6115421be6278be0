// Internal: the occlusion rule, "only the first surface along each projection ray inside the
// box is stamped". Every triangle of the scene that overlaps the box is rasterised orthographically
// onto the front face into a depth map holding, per cell, the highest box z (nearest the front
// face, since projection runs along -Z) of any surface inside the box. A point is visible when its
// z is within a slope-scaled bias of that depth.
#pragma once

#include <vector>

#include "box_projection.h"
#include "face_selection.h"

namespace texstitch::detail {

class DepthMap {
public:
    DepthMap() = default;
    // resolution: cells along the longer box side.
    DepthMap(const BoxFrame& frame, const std::vector<SelectedFace>& occluders, int resolution);

    // True if box-space point p on a surface with box-space unit normal n is the first hit.
    bool visible(const glm::vec3& p, const glm::vec3& n) const;
    bool empty() const { return width_ == 0; }

private:
    int width_ = 0, height_ = 0;
    glm::vec2 origin_{0.0f};  // box xy of the map's corner
    float cell_ = 1.0f;        // cell size in box units
    float depth_range_ = 1.0f;
    std::vector<float> depth_;
};

}  // namespace texstitch::detail
