// Internal: how a point of a face becomes a point of the detail, the one stage a projection mode
// supplies. The box projection (box_projection.h) is the paper's: straight along the box's -Z,
// s = x / w + 0.5, t = 0.5 - y / h of the box-space point. Another mode (a wrap that follows the
// surface) implements the same two calls; face selection, the texel loop, sampling, compositing,
// padding and the report use only these.
//
// Results are detail pixel coordinates: (s * width, t * height) of the detail's level 0, pixel
// centres at +0.5, as detail_sampling reads them. Every mode's map is affine on each face, so a
// face has one Jacobian (texel_xy -> detail pixels), which sizes the sampling footprint.
#pragma once

#include <glm/glm.hpp>

namespace texstitch::internal {

struct FaceSetup;

// The detail pixel of texel_xy (x, y) on one face is origin + x * dx + y * dy: dx and dy are the
// columns of the face's Jacobian, detail pixels per texel step in x and in y.
struct DetailAffine {
    glm::vec2 origin{0.0f};
    glm::vec2 dx{0.0f};
    glm::vec2 dy{0.0f};
};

class DetailProjection {
  public:
    virtual ~DetailProjection() = default;

    // The face's affine map from texel_xy to detail pixels. Requires of `face` its triangle, a
    // non-degenerate uv, its box-space corners (box) and its texel_xy -> box-space map (origin,
    // dx, dy); reads nothing else. Called once per face and image, from several threads at once.
    virtual DetailAffine face_map(const FaceSetup& face) const = 0;

    // The detail pixel of one point of `face` (set up as for face_map): p_box its box-space
    // position, w its barycentrics (w.x + w.y + w.z = 1). The texel loop's border pass calls it
    // for the point of the face nearest a texel centre that lies outside every stamped face.
    // Agrees with face_map at the face's points up to float rounding.
    virtual glm::vec2 point(const FaceSetup& face, const glm::vec3& p_box,
                            const glm::vec3& w) const = 0;
};

}  // namespace texstitch::internal
