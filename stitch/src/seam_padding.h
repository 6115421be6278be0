// Internal: seam padding. After stamping, the changed texels are grown outward into the gutter
// (texels no triangle touches) so that bilinear and mipmapped sampling across UV island borders
// never reads the old colour. A breadth-first search from every covered texel splits the gutter
// between islands by (chessboard) distance, so a gutter texel takes the value of its nearest
// covered texel; it is rewritten only when that texel was changed and lies within the padding
// radius of the stitch that changed it. Texels no triangle covers are the only ones ever written,
// so padding never grows into another island.
#pragma once

#include <cstdint>
#include <vector>

#include "texstitch/stitch.h"

namespace texstitch::internal {

// Radius codes stored in the changed mask: 0 = unchanged, 1..254 = padding radius + 1 (radius
// 0..253), 255 = fill.
inline std::uint8_t radius_code(int padding) {
    if (padding < 0 || padding >= 254) return 255;
    return static_cast<std::uint8_t>(padding + 1);
}

// Pads `img` inside `region` (stored texel coordinates), reading sources up to the largest
// radius beyond it. coverage: Stitcher::coverage of the image (only Gutter texels are written).
// changed: radius codes. Returns texels written. `state` is a work buffer, reused across calls.
std::size_t pad_seams(Image& img, const std::vector<Coverage>& coverage,
                      const std::vector<std::uint8_t>& changed, const Rect& region, int max_radius,
                      std::vector<std::uint8_t>* state);

}  // namespace texstitch::internal
