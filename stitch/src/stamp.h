// Internal: steps 5 and 6 of the paper, the texel loop. For each texel a set-up face reaches: its
// point on the surface, the rules (inside the box, first surface, fades, opacity), the detail
// sampled there through the face's filter (detail_sampling.h TexelFilter), composited into the
// target in its own encoding.
//
// The target is worked in tiles of written texels; each tile runs three passes over the tile
// grown by the layer's reach (the texels its values read):
//   claim   face by face in selection order, which face owns each texel, and its sample:
//           centre   texels whose centre lies in a stamped face. Overlapping (mirrored) UVs give a
//                    centre several owners: the first whose detail is not transparent there wins;
//                    one that declines (outside the box, hidden) only keeps the border pass away.
//           border   texels whose centre lies outside every stamped face but which bilinear
//                    sampling inside a face with an open UV edge reads. Each takes the face's
//                    nearest point, so the stamp continues across the island border, no crack.
//   cross   the Sharp filter only: its inverse Gram filter along rows, then columns, within
//           each UV island's claimed texels (docs/quality.md).
//   write   the tile's own texels within the limits: composited, marked (texel_mark.h).
// Tiles are independent: worker threads take them in turn, and the result does not depend on the
// thread count or on the clip (a clipped re-stitch claims the apron it reads, writes only inside).
#pragma once

#include <cstddef>
#include <vector>

#include "face_setup.h"
#include "image_state.h"

namespace texstitch::internal {

// Stamps `layer` through `faces` (set up for target's image, open edges and islands marked) into
// target.image, within target.limits. Clears st->marks where the faces may write, then marks
// every texel it decides (texel_mark.h) and raises st->changed to layer.code where it writes.
// Returns, per face, the texels it wrote. Runs on up to `threads` threads.
std::vector<std::size_t> stamp_texels(const PreparedLayer& layer,
                                      const std::vector<FaceSetup>& faces,
                                      const TargetImage& target, ImageState* st, int threads);

}  // namespace texstitch::internal
