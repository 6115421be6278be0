// Internal: what a Stitcher keeps per image of the scene from stitch to stitch: the UV coverage,
// the changed mask that seam padding reads, the per-stitch texel marks, and two lookups built on
// first use per channel: the triangles near a texel rect (bins) and the triangles across each UV
// edge. All texel arrays are row-major and image-sized, in stored texel coordinates.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "geometry.h"
#include "texel_mark.h"
#include "texstitch/stitch.h"

namespace texstitch::internal {

inline constexpr int kGutterTile = 32;  // side of a gutter_tiles tile, in texels
inline constexpr int kBin = 64;         // side of a Bins bin, in texels

struct ImageState {
    bool coverage_built = false;
    std::vector<Coverage> coverage;
    std::vector<std::uint8_t> changed;       // seam_padding radius codes, 0 = unchanged
    std::vector<TexelMark> marks;            // the stitch being applied (texel_mark.h)
    Rect changed_extent;                     // where `changed` may be non-zero
    std::uint8_t max_code = 0;               // largest radius code in `changed`
    std::vector<std::uint8_t> gutter_tiles;  // per kGutterTile^2 tile: 1 if it holds a gutter texel
    int tiles_x = 0;
    // Per channel: the triangles whose texel bounds meet each kBin x kBin bin of this image, as
    // compressed rows (bin_start has bins + 1 entries).
    struct Bins {
        bool built = false;
        int bins_x = 0, bins_y = 0;
        std::vector<std::uint32_t> bin_start, triangles;
    };
    std::array<Bins, kChannelCount> bins;
    // Per channel: for edge k of triangle t (slot 3t + k), the triangles sampling this image that
    // share that UV edge from its other side, as compressed rows (start has 3 t + 1 entries).
    struct Across {
        bool built = false;
        std::vector<std::uint32_t> start, triangles;
    };
    std::array<Across, kChannelCount> across;
};

// Fills `st` for `image` (requires !st->coverage_built): the coverage of every triangle sampling
// it in any channel, changed and marks all zero, the gutter tiles; sets coverage_built.
void build_image_state(const Geometry& geo, int image, ImageState* st);

// Sets of triangles without clearing per-triangle arrays: a triangle belongs to the current
// query's set when its entry equals `query`.
struct TriangleQuery {
    std::vector<std::uint32_t> stamped_in;  // per triangle: the query whose stitch stamps it
    std::vector<std::uint32_t> seen;        // per triangle: the query that last listed it
    std::vector<std::uint32_t> face_of;     // per triangle in stamped_in: its index in the query's faces
    std::uint32_t query = 0;
    // Starts a new query over `triangle_count` triangles (sizing the arrays); when the counter
    // wraps, every entry is forgotten.
    void next(std::size_t triangle_count);
};

// Ascending indices of the triangles sampling `image` in `channel` whose texel bounds may meet
// `rect` (from st's bins for the channel, built on first use). Starts a query of `q`.
std::vector<std::uint32_t> triangles_near(const Geometry& geo, int image, int channel,
                                          const Rect& rect, ImageState* st, TriangleQuery* q);

// st's across-edge adjacency for `channel`, built on first use: triangles on the two sides of a
// UV edge share its exact texel_xy endpoints and have their third corners on opposite sides.
// Mirrored twins have the very same UV triangle, on the same side, so they are not neighbours.
const ImageState::Across& across_uv_edges(const Geometry& geo, int image, int channel,
                                          ImageState* st);

}  // namespace texstitch::internal
