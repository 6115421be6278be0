// Internal: step 5 of the paper, resampling the detail for one target texel, with a filter
// matched to the texel's footprint on the detail.
//
// The map from texel_xy to detail pixels is affine on each triangle, so its Jacobian J is
// constant there and the footprint of a texel (the unit square through J) is a parallelogram of
// known size. Magnification (both axes of J at most one detail pixel per texel) samples bilinearly
// at level 0. Minification picks the mip level from the footprint's shorter axis and averages
// up to 16 trilinear taps along its longer axis, so a large detail stamped into a coarse texture
// is area-averaged instead of aliased.
#pragma once

#include <glm/gtc/type_precision.hpp>

#include "texstitch/stitch.h"

namespace texstitch::internal {

struct Footprint {
    // Detail-pixel offsets between taps (level-0 pixels), number of taps, and the mip level.
    glm::vec2 step{0.0f};
    int taps = 1;
    float level = 0.0f;
    float major = 1.0f;  // detail pixels per texel along the longer axis
    // Trilinear: the two levels, the blend between them, and level-0 to level pixel scales.
    int level0 = 0, level1 = 0;
    float blend = 0.0f;
    glm::vec2 scale0{1.0f}, scale1{1.0f};
    bool bilinear_only() const { return taps <= 1 && level <= 0.0f; }
};

// dst_dx, dst_dy: change of detail pixel coordinates per texel step in x and in y.
Footprint make_footprint(const glm::vec2& dst_dx, const glm::vec2& dst_dy,
                         const DetailPyramid& pyramid);

// Bilinear sample of one level at level-pixel coordinates (pixel centres at +0.5), clamped to
// the edge. Inline: it is the magnification path of every stamped texel.
#if defined(__GNUC__)
__attribute__((always_inline))
#endif
inline glm::vec4
bilinear_sample(const DetailPyramid::Level& l, float px, float py) {
    float fx = px - 0.5f, fy = py - 0.5f;
    const float mx = static_cast<float>(l.width - 1), my = static_cast<float>(l.height - 1);
    fx = fx < 0.0f ? 0.0f : (fx > mx ? mx : fx);
    fy = fy < 0.0f ? 0.0f : (fy > my ? my : fy);
    const int x0 = static_cast<int>(fx), y0 = static_cast<int>(fy);
    const int x1 = x0 + 1 < l.width ? x0 + 1 : x0, y1 = y0 + 1 < l.height ? y0 + 1 : y0;
    const float tx = fx - static_cast<float>(x0), ty = fy - static_cast<float>(y0);
    const glm::u16vec4* row0 = l.texels.data() + static_cast<std::size_t>(y0) * l.width;
    const glm::u16vec4* row1 = l.texels.data() + static_cast<std::size_t>(y1) * l.width;
    const glm::vec4 a(row0[x0]), b(row0[x1]), c(row1[x0]), d(row1[x1]);
    const glm::vec4 top = a + (b - a) * tx;
    const glm::vec4 bottom = c + (d - c) * tx;
    return (top + (bottom - top) * ty) * (1.0f / 65535.0f);
}

// Premultiplied sample at detail pixel coordinates (px, py) (level-0 pixels, centres at +0.5):
// the mean of `taps` trilinear samples along the footprint's longer axis.
inline glm::vec4 sample_detail(const DetailPyramid& d, const Footprint& fp, float px, float py) {
    if (fp.bilinear_only()) return bilinear_sample(d.levels[0], px, py);
    const DetailPyramid::Level& l0 = d.levels[static_cast<std::size_t>(fp.level0)];
    const DetailPyramid::Level& l1 = d.levels[static_cast<std::size_t>(fp.level1)];
    glm::vec4 sum(0.0f);
    const float offset0 = -0.5f * static_cast<float>(fp.taps - 1);
    for (int k = 0; k < fp.taps; ++k) {
        const float o = offset0 + static_cast<float>(k);
        const float x = px + fp.step.x * o, y = py + fp.step.y * o;
        glm::vec4 v = bilinear_sample(l0, x * fp.scale0.x, y * fp.scale0.y);
        if (fp.blend > 0.0f)
            v += (bilinear_sample(l1, x * fp.scale1.x, y * fp.scale1.y) - v) * fp.blend;
        sum += v;
    }
    return fp.taps == 1 ? sum : sum / static_cast<float>(fp.taps);
}

}  // namespace texstitch::internal
