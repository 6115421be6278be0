// Internal: the state a Stitcher keeps between calls, shared with live_preview.cpp.
#pragma once

#include <array>
#include <utility>
#include <vector>

#include "box_projection.h"
#include "detail_sampling.h"
#include "face_selection.h"
#include "geometry.h"
#include "occlusion.h"
#include "texstitch/stitch.h"
#include "uv_raster.h"

namespace texstitch {

namespace internal {
// Everything the per-texel loop needs about one face, computed once (step 4: the affine map from
// texel_xy to box space and to detail pixels).
struct FaceSetup {
    std::uint32_t triangle;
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
    // The box-space point of texel_xy (x, y): origin + x * dx + y * dy (affine on the face), and
    // its detail pixel coordinates: detail_origin + x * detail_dx + y * detail_dy.
    glm::vec3 origin, dx, dy;
    glm::vec2 detail_origin, detail_dx, detail_dy;
    bool inside_box;  // all corners inside, so every point of the face is
    float bias;       // occlusion bias for its slope
    bool depth_test;  // some point of it may be hidden: test each texel
    bool open_edges;  // a UV edge not shared with another stamped face: border texels may need it
    internal::Footprint footprint;
    Rect bounds;  // stored texels it may touch
};

}  // namespace internal

inline constexpr int kGutterTile = 32;
inline constexpr int kBin = 64;

struct Stitcher::Impl {
    internal::Geometry geo;
    std::vector<std::string> image_names;
    int threads = 1;

    struct ImageState {
        bool coverage_built = false;
        std::vector<std::uint8_t> coverage;  // 0 gutter, 1 partly covered, 2 centre covered
        std::vector<std::uint8_t> changed;   // seam_padding radius codes, 0 = unchanged
        std::vector<std::uint8_t>
            scratch;                // per stitch: 1 written, 3 decided unchanged (stitch.cpp)
        Rect changed_extent;        // where `changed` may be non-zero
        std::uint8_t max_code = 0;  // largest radius code in `changed`
        std::vector<std::uint8_t> gutter_tiles;  // per kGutterTile^2 tile: holds a gutter texel
        int tiles_x = 0;
        // Per channel, built on first use: the triangles whose texel bounds meet each
        // kBin x kBin bin of this image, as compressed rows (bin_start has bins + 1 entries).
        struct Bins {
            bool built = false;
            int bins_x = 0, bins_y = 0;
            std::vector<std::uint32_t> bin_start, triangles;
        };
        std::array<Bins, kChannelCount> bins;
        // Per channel, built on first use: for edge k of triangle t (index 3t + k), the triangles
        // sampling this image that share that UV edge from its other side, as compressed rows.
        struct Across {
            bool built = false;
            std::vector<std::uint32_t> start, triangles;
        };
        std::array<Across, kChannelCount> across;
    };
    std::vector<ImageState> states;

    // Buffers reused from stitch to stitch: fresh large allocations cost a page fault per 4 KiB.
    internal::DepthMap depth_map;
    std::vector<std::uint8_t> pad_state;
    std::vector<internal::FaceSetup> face_setups;

    // The faces in the last box asked about (plan() then stamp() of the same box select once).
    std::vector<internal::SelectedFace> selection;
    Box selection_box;
    bool selection_valid = false;
    const std::vector<internal::SelectedFace>& faces_in_box(const Box& box,
                                                          const internal::BoxFrame& frame);

    // Ascending indices of the triangles sampling `image` in `channel` whose texel bounds may
    // meet `rect` (from the image's bins).
    std::vector<std::uint32_t> triangles_near(int image, int channel, const Rect& rect);
    // Flags the faces with a UV edge not interior to the stamped set (see stitch.cpp).
    void mark_open_edges(int image, int channel, std::vector<internal::FaceSetup>& faces);
    std::vector<std::uint32_t> stamped_in;  // per triangle: the stitch query that stamps it
    std::vector<std::uint32_t> seen;        // per triangle: the query that last listed it
    std::uint32_t query = 0;                // marks in seen and stamped_in equal to it are current
    void next_query();

    const std::vector<std::uint8_t>& coverage(int image);
    ImageState& state(int image);  // coverage built, masks sized

    // Texel rects (per image) a layer may write, its seam padding included. Empty if it hits
    // nothing or is invalid.
    std::vector<ImageRect> plan(const StitchLayer& layer);

    // Stamps one layer. clip: only texels inside the rect of their image are touched (nullptr:
    // everywhere). Marks changed texels in the changed masks; does not pad.
    StitchReport stamp(std::vector<Image>& images, const StitchLayer& layer,
                       const std::vector<ImageRect>* clip);

    // Pads the seams of `image` inside `region` from the changed masks.
    std::size_t pad(Image& image, int index, const Rect& region);

    std::string image_label(int image) const;
};

}  // namespace texstitch
