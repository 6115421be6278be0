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

#include "texstitch/stitch.h"

namespace texstitch::detail {

struct Footprint {
    // Detail-pixel offsets between taps (level-0 pixels), number of taps, and the mip level.
    glm::vec2 step{0.0f};
    int taps = 1;
    float level = 0.0f;
    float major = 1.0f;  // detail pixels per texel along the longer axis
};

// dst_dx, dst_dy: change of detail pixel coordinates per texel step in x and in y.
Footprint make_footprint(const glm::vec2& dst_dx, const glm::vec2& dst_dy, int levels);

// Premultiplied sample at detail pixel coordinates (px, py) (pixel centres at +0.5).
glm::vec4 sample_detail(const DetailPyramid& d, const Footprint& fp, float px, float py);

}  // namespace texstitch::detail
