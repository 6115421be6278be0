// Internal: step 7 (beyond the paper), what a stitch did, and the warnings an artist needs before
// a result surprises them.
#pragma once

#include <string>
#include <vector>

#include "face_setup.h"
#include "geometry.h"
#include "image_state.h"
#include "texel_mark.h"

namespace texstitch::internal {

struct FaceResult {
    std::uint32_t triangle;
    std::size_t texels;
    float detail_per_texel;  // footprint major axis, detail pixels per texel
};

// Faces that use `image` in `channel`, were not stamped, and own (by texel centre) texels whose
// centre a stamped face wrote (marks Written): mirrored or overlapping UVs, where the detail will
// appear too. Only `candidates` (ascending triangle indices whose UVs may reach `changed`) are
// examined. Appends one SharedTexels warning if there are any. Marks counted texels Counted and
// restores them to Written before returning.
void report_shared_texels(const Geometry& g, int channel, int image, const std::string& label,
                          std::vector<TexelMark>& marks, const Rect& changed,
                          const std::vector<std::uint32_t>& stamped,
                          const std::vector<std::uint32_t>& candidates, std::vector<Warning>* out);

// Warns when the texel-weighted median footprint exceeds 2 detail pixels per texel.
void report_texel_density(const std::vector<FaceResult>& faces, const std::string& label, int image,
                          std::vector<Warning>* out);

// The NothingHit warning: the box touches no face that has a `target` texture.
Warning nothing_hit(Channel target);

// What stamping `faces` into `image` did, given written[f] = texels face f wrote: faces and
// texels, the changed rect and its parts (the bounds of the faces that wrote), and, when any texel
// was written, the SharedTexels and LowTexelDensity warnings appended to `out`. Reads st's marks
// as stamp_texels left them (and its bins, built on first use); starts a query of `q`.
ImageReport report_image(const Geometry& geo, int channel, int image, const std::string& label,
                         const std::vector<FaceSetup>& faces,
                         const std::vector<std::size_t>& written, ImageState* st, TriangleQuery* q,
                         std::vector<Warning>* out);

// Completes the report of a layer applied with `options` once every image is stamped: its status
// (Stamped when a texel was written, else NothingStamped) and, when faces were selected but
// none wrote, the NothingStamped warning.
void finish_report(const StitchOptions& options, StitchReport* report);

}  // namespace texstitch::internal
