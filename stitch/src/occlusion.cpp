#include "occlusion.h"

#include "parallel.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace texstitch::internal {

void DepthMap::build(const BoxFrame& frame, const std::vector<SelectedFace>& occluders,
                     int resolution, int threads) {
    const float longer = std::max(frame.size.x, frame.size.y);
    cell_ = longer / static_cast<float>(resolution);
    inv_cell_ = 1.0f / cell_;
    width_ = std::max(1, static_cast<int>(std::ceil(frame.size.x / cell_)));
    height_ = std::max(1, static_cast<int>(std::ceil(frame.size.y / cell_)));
    origin_ = glm::vec2(-frame.half.x, -frame.half.y);
    depth_range_ = frame.size.z;
    const float lowest = -std::numeric_limits<float>::infinity();
    depth_.assign(static_cast<std::size_t>(width_) * height_, lowest);
    const float zmin = -frame.half.z, zmax = frame.half.z;
    // Rows of cells are independent: each thread rasterises every occluder into its own band.
    parallel_for(
        threads, static_cast<std::size_t>(height_), 64, [&](std::size_t row0, std::size_t row1) {
            const int band0 = static_cast<int>(row0), band1 = static_cast<int>(row1);
            for (const SelectedFace& f : occluders) {
                // Cell-space corners.
                glm::vec2 v[3];
                for (int k = 0; k < 3; ++k) v[k] = (glm::vec2(f.box[k]) - origin_) / cell_;
                const float area =
                    (v[1].x - v[0].x) * (v[2].y - v[0].y) - (v[2].x - v[0].x) * (v[1].y - v[0].y);
                if (!(std::fabs(area) > 1e-12f))
                    continue;  // edge-on to the projector: hides nothing
                const int x0 =
                    std::max(0, static_cast<int>(std::floor(std::min({v[0].x, v[1].x, v[2].x}))));
                const int x1 = std::min(
                    width_, static_cast<int>(std::ceil(std::max({v[0].x, v[1].x, v[2].x}))));
                const int y0 = std::max(
                    band0, static_cast<int>(std::floor(std::min({v[0].y, v[1].y, v[2].y}))));
                const int y1 = std::min(
                    band1, static_cast<int>(std::ceil(std::max({v[0].y, v[1].y, v[2].y}))));
                if (y0 >= y1) continue;
                const float inv = 1.0f / area;
                for (int y = y0; y < y1; ++y) {
                    for (int x = x0; x < x1; ++x) {
                        const glm::vec2 p(static_cast<float>(x) + 0.5f,
                                          static_cast<float>(y) + 0.5f);
                        const float w0 =
                            ((v[1].x - p.x) * (v[2].y - p.y) - (v[2].x - p.x) * (v[1].y - p.y)) *
                            inv;
                        const float w1 =
                            ((v[2].x - p.x) * (v[0].y - p.y) - (v[0].x - p.x) * (v[2].y - p.y)) *
                            inv;
                        const float w2 = 1.0f - w0 - w1;
                        if (w0 < 0.0f || w1 < 0.0f || w2 < 0.0f) continue;
                        const float z = w0 * f.box[0].z + w1 * f.box[1].z + w2 * f.box[2].z;
                        if (z < zmin || z > zmax)
                            continue;  // that part of the surface is outside the box
                        float& d = depth_[static_cast<std::size_t>(y) * width_ + x];
                        d = std::max(d, z);
                    }
                }
            }
        });
    lenient_.resize(depth_.size());
    parallel_for(threads, static_cast<std::size_t>(height_), 64,
                 [&](std::size_t row0, std::size_t row1) {
                     for (int y = static_cast<int>(row0); y < static_cast<int>(row1); ++y) {
                         const int y1 = std::min(y + 1, height_ - 1);
                         const float* r0 = depth_.data() + static_cast<std::size_t>(y) * width_;
                         const float* r1 = depth_.data() + static_cast<std::size_t>(y1) * width_;
                         float* out = lenient_.data() + static_cast<std::size_t>(y) * width_;
                         for (int x = 0; x < width_; ++x) {
                             const int x1 = std::min(x + 1, width_ - 1);
                             out[x] = std::min(std::min(r0[x], r0[x1]), std::min(r1[x], r1[x1]));
                         }
                     }
                 });
}

bool DepthMap::all_visible(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c,
                           float bias) const {
    if (width_ == 0) return true;
    const float lo_x = std::min({a.x, b.x, c.x}), hi_x = std::max({a.x, b.x, c.x});
    const float lo_y = std::min({a.y, b.y, c.y}), hi_y = std::max({a.y, b.y, c.y});
    // The cells visible() may consult for any point in those bounds.
    const int x0 = std::clamp(static_cast<int>(std::floor((lo_x - origin_.x) * inv_cell_ - 0.5f)),
                              0, width_ - 1);
    const int x1 = std::clamp(static_cast<int>(std::floor((hi_x - origin_.x) * inv_cell_ - 0.5f)),
                              0, width_ - 1);
    const int y0 = std::clamp(static_cast<int>(std::floor((lo_y - origin_.y) * inv_cell_ - 0.5f)),
                              0, height_ - 1);
    const int y1 = std::clamp(static_cast<int>(std::floor((hi_y - origin_.y) * inv_cell_ - 0.5f)),
                              0, height_ - 1);
    if (static_cast<long long>(x1 - x0 + 1) * (y1 - y0 + 1) > 4096)
        return false;  // large: test per texel
    const float lowest = std::min({a.z, b.z, c.z}) + bias;
    for (int y = y0; y <= y1; ++y) {
        const float* row = lenient_.data() + static_cast<std::size_t>(y) * width_;
        for (int x = x0; x <= x1; ++x) {
            if (row[x] > lowest) return false;
        }
    }
    return true;
}

float DepthMap::bias(const glm::vec3& n) const {
    // The surface's own depth may differ from the cell-centre sample by its slope times up to
    // one cell diagonal; tolerate that, plus a small constant for float error.
    const float slope =
        std::min((std::fabs(n.x) + std::fabs(n.y)) / std::max(std::fabs(n.z), 1e-3f), 50.0f);
    return cell_ * (1.0f + slope) + depth_range_ * 1e-4f;
}

}  // namespace texstitch::internal
