// Internal: steps 5 and 6 of the paper, the texel loop. For each texel a set-up face reaches: its
// point on the surface, the rules (inside the box, first surface, fades, opacity), the detail
// sampled there with the face's footprint, composited into the target in its own encoding.
//
// Two passes, each over the faces in selection order:
//   centre pass  texels whose centre lies in a stamped face. Overlapping (mirrored) UVs give a
//                centre several owners: the first that stamps it wins; one that declines (outside
//                the box, hidden) only keeps the border pass away from it (TexelMark::Decided).
//   border pass  texels whose centre lies outside every stamped face but which bilinear sampling
//                inside a face with an open UV edge reads. Each takes the face's nearest point, so
//                the stamp continues across the island border with no crack.
// The target's rows are split into bands, one per thread; a band writes only its own rows.
#pragma once

#include <cstddef>
#include <vector>

#include "face_setup.h"
#include "image_state.h"

namespace texstitch::internal {

// Stamps `layer` through `faces` (set up for target's image, open edges marked) into
// target.image, within target.limits. Clears st->marks where the faces may write, then marks
// every texel it decides (texel_mark.h) and raises st->changed to layer.code where it writes.
// Returns, per face, the texels it wrote. Runs on up to `threads` threads.
std::vector<std::size_t> stamp_texels(const PreparedLayer& layer,
                                      const std::vector<FaceSetup>& faces,
                                      const TargetImage& target, ImageState* st, int threads);

}  // namespace texstitch::internal
