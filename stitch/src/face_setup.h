// Internal: step 4 of the paper, the texel-to-detail correspondence. Each stamping face is set up
// once per image: the affine maps from texel_xy to box space and (through the layer's detail
// projection) to detail pixels, the sampling footprint, and the per-face answers that spare the
// texel loop work (inside the box, needs a depth test, needs the border pass).
#pragma once

#include <cstdint>
#include <vector>

#include "box_projection.h"
#include "compositing.h"
#include "detail_projection.h"
#include "detail_sampling.h"
#include "face_selection.h"
#include "geometry.h"
#include "image_state.h"
#include "occlusion.h"
#include "uv_raster.h"

namespace texstitch::internal {

// How a layer's detail lands in a texel: colour in linear light, data one component at a time,
// or normals in the mesh's tangent frame.
enum class TexelWrite : std::uint8_t { Colour, Data, Normal };

// One layer as the per-image stages see it, fixed for the whole stitch. The referenced objects
// outlive the stitch.
struct PreparedLayer {
    const BoxFrame& frame;
    const StitchOptions& options;
    const DetailPyramid& detail;
    const DetailProjection& projection;
    const DepthMap& depth;  // empty when occlusion is off
    TexelWrite write;
    bool corner_tangents;  // Normal: the geometry carries a tangent per corner
    float cos_start;       // cos of options.angle_fade_start
    float cos_end;         // cos of options.angle_fade_end
    bool fades;            // an angle or depth fade is on
    std::uint8_t code;     // the layer's padding as a radius code (seam_padding.h)
    // How far a written texel's value reaches for its neighbours' samples: kCrossReach for the
    // Sharp filter (its cross-texel pass), else 0.
    int reach;
};

// The image a layer stamps, checked: its size is the scene's, a normal map has 3 colour channels.
struct TargetImage {
    int index = -1;
    Image* image = nullptr;
    ImageSize size;
    // Where the layer may write: the whole image, or the clip's rects for this image (several
    // disjoint ones when a re-stitch redoes separate UV islands), each inside the image; and
    // their bounding rect.
    std::vector<Rect> limits;
    Rect limit;
    // The limits grown by the layer's reach (clamped to the image), and their bounding rect:
    // texels whose samples the cross-texel pass reads for a texel within the limits.
    std::vector<Rect> reach_limits;
    Rect reach_limit;
    DataRoute route;    // Data: which components the detail writes, from which of its own
    bool srgb = false;  // a colour layer into an sRGB-encoded image
};

// Everything the texel loop needs about one face, computed once.
struct FaceSetup {
    std::uint32_t triangle;
    std::uint8_t wrap;  // the texture's wrap modes, packed (wrap_s_of, wrap_t_of)
    UvTriangle uv;
    glm::vec3 box[3];     // corners in box space
    glm::vec3 normal[3];  // shading normals in box space
    // Normal-map layers only: the shading normal and the tangent at texel_xy (x, y), both box
    // space and affine on the face (origin + x * dx + y * dy), the corner tangents, and the
    // face's handedness.
    glm::vec3 n_origin, n_dx, n_dy, t_origin, t_dx, t_dy;
    glm::vec3 tangent[3];
    float handedness;
    glm::vec3 geometric;  // unit geometric normal in box space
    // The box-space point of texel_xy (x, y): origin + x * dx + y * dy (affine on the face).
    glm::vec3 origin, dx, dy;
    DetailAffine detail;  // texel_xy -> detail pixels, from the layer's projection
    bool inside_box;      // all corners inside, so every point of the face is
    float bias;           // occlusion bias for its slope
    bool depth_test;      // some point of it may be hidden: test each texel
    bool open_edges;  // a UV edge not shared with another stamped face: border texels may need it
    TexelFilter filter;       // from the layer's filter and the face's Jacobian (detail.dx, dy)
    Rect bounds;              // stored texels it may write, within target.limit (may be empty)
    Rect reach_bounds;        // stored texels it may sample, within target.reach_limit
    std::uint32_t island;     // its UV island among the stamped faces (mark_open_edges)
};

// Sets up `candidates` (faces in the box that stamp target's image) into `faces`, in candidate
// order, dropping degenerate UV triangles and faces whose texel bounds meet no reach limit rect. Runs on
// up to `threads` threads. open_edges is left for mark_open_edges.
void setup_faces(const Geometry& geo, const PreparedLayer& layer,
                 const std::vector<const SelectedFace*>& candidates, const TargetImage& target,
                 int threads, std::vector<FaceSetup>* faces);

// Sets open_edges on each of `faces` (set up for `image` in `channel`): whether one of its UV
// edges is not interior to the stamped region, i.e. no face of `faces` lies on the edge's other
// side in UV (across_uv_edges). Only such faces need the border pass. Also numbers the islands:
// faces joined through shared UV edges get one `island` (the smallest index among them), which
// bounds the cross-texel pass. Starts a query of `q`.
void mark_open_edges(const Geometry& geo, int image, int channel, ImageState* st, TriangleQuery* q,
                     std::vector<FaceSetup>* faces);

}  // namespace texstitch::internal
