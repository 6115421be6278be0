// Internal: the occlusion rule, "only the first surface along each projection ray inside the
// box is stamped". Every triangle of the scene that overlaps the box is rasterised orthographically
// onto the front face into a depth map holding, per cell, the highest box z (nearest the front
// face, since projection runs along -Z) of any surface inside the box. A point is visible when its
// z is within a slope-scaled bias of that depth.
#pragma once

#include <cmath>
#include <vector>

#include "box_projection.h"
#include "face_selection.h"

namespace texstitch::internal {

class DepthMap {
  public:
    DepthMap() = default;
    // Rasterises the occluders; resolution: cells along the longer box side. Reuses the
    // object's buffers, so keep one DepthMap across stitches.
    void build(const BoxFrame& frame, const std::vector<SelectedFace>& occluders, int resolution,
               int threads = 1);
    void clear() { width_ = height_ = 0; }

    // True if box-space point p on a surface with box-space unit normal n is the first hit.
    bool visible(const glm::vec3& p, const glm::vec3& n) const { return visible(p, bias(n)); }
    // The same with the bias of a surface precomputed (per face).
    bool visible(const glm::vec3& p, float bias) const {
        if (width_ == 0) return true;
        const float cx = (p.x - origin_.x) * inv_cell_ - 0.5f,
                    cy = (p.y - origin_.y) * inv_cell_ - 0.5f;
        // floor() by truncation: exact for cx > -1, and anything lower clamps to 0 either way.
        int x = static_cast<int>(cx + 1.0f) - 1, y = static_cast<int>(cy + 1.0f) - 1;
        x = x < 0 ? 0 : (x >= width_ ? width_ - 1 : x);
        y = y < 0 ? 0 : (y >= height_ ? height_ - 1 : y);
        return p.z >= lenient_[static_cast<std::size_t>(y) * width_ + x] - bias;
    }
    // True if every point of the box-space triangle (a, b, c) passes visible() with `bias`:
    // the deepest cell under its bounds is no nearer than its lowest corner plus the bias.
    bool all_visible(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, float bias) const;
    // How far behind the depth map a point on a surface with box-space unit normal n may lie and
    // still count as the first hit.
    float bias(const glm::vec3& n) const;
    bool empty() const { return width_ == 0; }

  private:
    int width_ = 0, height_ = 0;
    glm::vec2 origin_{0.0f};  // box xy of the map's corner
    float cell_ = 1.0f;       // cell size in box units
    float inv_cell_ = 1.0f;
    float depth_range_ = 1.0f;
    std::vector<float> depth_;
    // lenient_[c] = lowest depth among cells c, c + x, c + y, c + x + y: near an occluder's edge
    // a point is hidden only if all four cells around it hide it. Erring this way stamps at most
    // a cell under an edge, where no one sees it; erring the other way would leave an unstamped
    // crack on a visible surface.
    std::vector<float> lenient_;
};

}  // namespace texstitch::internal
