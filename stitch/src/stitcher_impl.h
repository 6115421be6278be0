// Internal: the state a Stitcher keeps between calls, shared with live_preview.cpp.
#pragma once

#include <utility>
#include <vector>

#include "geometry.h"
#include "texstitch/stitch.h"

namespace texstitch {

struct Stitcher::Impl {
    detail::Geometry geo;
    std::vector<std::string> image_names;
    int threads = 1;

    struct ImageState {
        bool coverage_built = false;
        std::vector<std::uint8_t> coverage;  // 0 gutter, 1 partly covered, 2 centre covered
        std::vector<std::uint8_t> changed;   // seam_padding radius codes, 0 = unchanged
        std::vector<std::uint8_t> scratch;   // per stitch: 1 written, 3 decided unchanged (stitch.cpp)
    };
    std::vector<ImageState> states;

    const std::vector<std::uint8_t>& coverage(int image);
    ImageState& state(int image);  // coverage built, masks sized

    // Texel rects (per image) a layer may write, its seam padding included. Empty if it hits
    // nothing or is invalid.
    std::vector<std::pair<int, Rect>> plan(const StitchLayer& layer);

    // Stamps one layer. clip: only texels inside the rect of their image are touched (nullptr:
    // everywhere). Marks changed texels in the changed masks; does not pad.
    StitchReport stamp(std::vector<Image>& images, const StitchLayer& layer,
                       const std::vector<std::pair<int, Rect>>* clip);

    // Pads the seams of `image` inside `region` from the changed masks.
    std::size_t pad(Image& image, int index, const Rect& region);

    std::string image_label(int image) const;
};

}  // namespace texstitch
