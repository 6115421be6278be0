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

#include <cstdint>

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

// One face's filter for the texel loop (types.h DetailFilter): how a texel's value is gathered
// from the detail at its footprint, the parallelogram that the face's Jacobian J = [dx dy]
// (detail pixels per texel step in x and in y) makes of the texel's square.
//   Sharp  a tent of radius one texel in x and in y (the texel's bilinear hat), mapped through
//          J, integrated by (2n+1)^2 taps at spacing 1/n texel on the finest level whose pixels
//          are no coarser than a tap step: the weights are the hat's exact integral against the
//          taps' linear interpolation. `cross` then asks the texel loop for the hat's inverse
//          Gram filter across texels (kCrossTaps).
//   Box    the mean of n_x * n_y taps at the midpoints of an even grid over the texel's square.
//   Mipmap the 1.0 lookup (`mip`).
// A magnified face (every detail pixel at least a texel) takes the bilinear sample at the texel
// centre under every filter but Mipmap's own rule, which agrees.
struct TexelFilter {
    enum class Kind : std::uint8_t { Bilinear, Taps, Mip };
    Kind kind = Kind::Bilinear;
    float major = 1.0f;  // detail pixels per texel along the footprint's longer axis
    bool cross = false;  // Sharp and minified: the inverse Gram filter follows
    Footprint mip;       // Kind::Mip
    // Kind::Taps: taps at p + ox[i] * dx + oy[j] * dy (level-0 pixels) with weight wx[i] * wy[j],
    // on `level` (level-0 to level scale `scale`).
    static constexpr int kMaxTaps = 9;
    int nx = 1, ny = 1;
    float ox[kMaxTaps] = {}, oy[kMaxTaps] = {}, wx[kMaxTaps] = {}, wy[kMaxTaps] = {};
    glm::vec2 dx{0.0f}, dy{0.0f};
    int level = 0;
    glm::vec2 scale{1.0f};
};

TexelFilter make_texel_filter(DetailFilter filter, const glm::vec2& dst_dx,
                              const glm::vec2& dst_dy, const DetailPyramid& pyramid);

// The hat's inverse Gram filter, truncated: the texel loop's Sharp pass along rows, then columns,
// of the texels of one island, weights kCrossWeights[|k|] for k = -kCrossReach..kCrossReach
// (normalised to sum 1), the run continued past its ends by point reflection.
inline constexpr int kCrossReach = 3;
extern const float kCrossWeights[kCrossReach + 1];

// Premultiplied value of a texel whose centre maps to detail pixel (px, py), by `f`.
inline glm::vec4 sample_texel(const DetailPyramid& d, const TexelFilter& f, float px, float py) {
    if (f.kind == TexelFilter::Kind::Bilinear) return bilinear_sample(d.levels[0], px, py);
    if (f.kind == TexelFilter::Kind::Mip) return sample_detail(d, f.mip, px, py);
    const DetailPyramid::Level& l = d.levels[static_cast<std::size_t>(f.level)];
    glm::vec4 sum(0.0f);
    for (int j = 0; j < f.ny; ++j) {
        const float ry = px + f.oy[j] * f.dy.x, sy = py + f.oy[j] * f.dy.y;
        glm::vec4 row(0.0f);
        for (int i = 0; i < f.nx; ++i) {
            const float x = ry + f.ox[i] * f.dx.x, y = sy + f.ox[i] * f.dx.y;
            row += f.wx[i] * bilinear_sample(l, x * f.scale.x, y * f.scale.y);
        }
        sum += f.wy[j] * row;
    }
    return sum;
}

}  // namespace texstitch::internal
