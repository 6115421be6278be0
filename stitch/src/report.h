// Internal: the warnings an artist needs before a result surprises them.
#pragma once

#include <string>
#include <vector>

#include "geometry.h"

namespace texstitch::internal {

struct FaceResult {
    std::uint32_t triangle;
    std::size_t texels;
    float detail_per_texel;  // footprint major axis, detail pixels per texel
};

// Faces that use `image` in `channel`, were not stamped, and own (by texel centre) texels whose
// centre a stamped face owns too (scratch == 1): mirrored or overlapping UVs, where the detail will
// appear too. Only `candidates` (ascending triangle indices whose UVs may reach `changed`) are
// examined. scratch is used for marking and restored before returning.
void report_shared_texels(const Geometry& g, int channel, int image, const std::string& label,
                          std::vector<std::uint8_t>& scratch, const Rect& changed,
                          const std::vector<std::uint32_t>& stamped,
                          const std::vector<std::uint32_t>& candidates, std::vector<Warning>* out);

// Warns when the texel-weighted median footprint exceeds 2 detail pixels per texel.
void report_texel_density(const std::vector<FaceResult>& faces, const std::string& label, int image,
                          std::vector<Warning>* out);

}  // namespace texstitch::internal
