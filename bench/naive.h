// The paper's own loop (Fig. 7), kept as the benchmark baseline for bench_stitch: for every texel
// of the target, test every face inside the box; centre sampling, nearest detail pixel, no padding,
// no facing, no occlusion. Written on the stitch module's public types alone; not used by
// texstitch itself.
#pragma once

#include <cstddef>

#include "texstitch/stitch.h"

namespace texstitch::bench {

// Stamps `detail` (raw bytes, no colour conversion) into `target`, image `image` of `scene`,
// through the faces whose `channel` texture is that image and that intersect `box`. Returns the
// texels written.
std::size_t naive_stitch(Image& target, int image, const Scene& scene, const Image& detail,
                         const Box& box, Channel channel);

}  // namespace texstitch::bench
