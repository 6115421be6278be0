// Internal: the wrap mode of the detail projection (detail_projection.h), and the faces it
// stamps. The geometry is exponential_map's: each corner of a mapped triangle has geodesic polar
// coordinates (x, y) in the anchor's frame, and its detail pixel is box mode's formula applied to
// them, (x / w + 0.5, 0.5 - y / h) times the detail's size. Interpolated across the face, that is
// one affine map per face, as the texel loop needs.
#pragma once

#include <vector>

#include "detail_projection.h"
#include "exponential_map.h"
#include "face_selection.h"
#include "texstitch/stitch.h"

namespace texstitch::internal {

// The wrap projection of `map` (computed over `surface` for the box `frame`) onto a detail of
// `width` x `height` pixels (level 0). Reads only face.triangle and face.uv: a face's detail
// pixels are its corners' (x, y), whatever its box-space corners. Requires every face it is
// asked about to be in map.region. `map` and `surface` must outlive it.
class WrapProjection final : public DetailProjection {
  public:
    WrapProjection(const WrapMap& map, const WeldedSurface& surface, const BoxFrame& frame,
                   int width, int height);
    DetailAffine face_map(const FaceSetup& face) const override;
    glm::vec2 point(const FaceSetup& face, const glm::vec3& p_box,
                    const glm::vec3& w) const override;
    // The detail pixel of corner k (0..2) of `triangle`.
    glm::vec2 corner_pixel(std::uint32_t triangle, int k) const;

  private:
    const WrapMap& map_;
    const WeldedSurface& surface_;
    glm::vec2 to_px_;    // (x, y) scene units to detail pixels (y down)
    glm::vec2 centre_;   // detail pixel of (0, 0)
};

// The faces a wrap stamps: the Mapped triangles of `map` (connected to the anchor's triangle,
// every corner reached, not folded) whose wrapped corners meet the wrapped box, in ascending
// order. Their `box` corners are in *wrapped* box space: (x, y) of the map and the real box-space
// depth z. So the texel loop's box test is the detail rectangle in surface lengths, bounded by
// the box's depth, and box mode's containment rules (inside_box, the border pass) hold as they
// are. `facing` is true for every face: in wrap mode nothing faces away.
std::vector<SelectedFace> select_wrapped_faces(const Geometry& g, const BoxFrame& frame,
                                               const WrapMap& map, const WeldedSurface& surface);

// Where the detail lands: the border of the detail rectangle (|x| = w/2 or |y| = h/2 of the map)
// traced over the faces select_wrapped_faces stamps, as scene-space line segments (two points
// each, in `out`). The editor draws it so the artist sees the wrapped front face.
void wrap_outline(const Geometry& g, const BoxFrame& frame, const WrapMap& map,
                  const WeldedSurface& surface, std::vector<glm::vec3>* out);

// The map's warnings for the artist, as report warnings: WrapFolded for folded faces that meet
// the detail, WrapDisconnected for faces in the box that the wrap cannot reach from the anchor,
// each naming its faces (at most kMaxWarningFaces) and where they are.
void wrap_warnings(const Geometry& g, const BoxFrame& frame, const WrapMap& map,
                   const WeldedSurface& surface, std::vector<Warning>* out);

}  // namespace texstitch::internal
