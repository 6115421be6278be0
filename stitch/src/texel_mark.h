// Internal: the per-stitch mark of each texel of an image (ImageState::marks), shared by the texel
// loop (stamp.cpp), which sets them, and the report (report.cpp), which reads them. Before a layer
// stamps an image, the marks are cleared to Untouched wherever its faces may write.
#pragma once

#include <cstdint>

namespace texstitch::internal {

enum class TexelMark : std::uint8_t {
    Untouched = 0,  // no stamped face has decided this texel (yet)
    Written = 1,    // its centre lies in a stamped face, which wrote it
    Counted = 2,    // Written, and already counted by report_shared_texels (which restores it)
    Decided = 3,    // its centre lies in a stamped face, which left it unchanged (outside the
                    // box, hidden, faded out): the border pass keeps away from it
    Border = 4,     // written by the border pass: no stamped face owns its centre, but bilinear
                    // sampling inside one reads it
};

// Whether the stitch being applied wrote the texel (by its centre or as a border texel).
inline bool is_written(TexelMark mark) {
    return mark == TexelMark::Written || mark == TexelMark::Border;
}

}  // namespace texstitch::internal
