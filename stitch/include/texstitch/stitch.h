// texstitch stitch module: the entry points.
//
// The pipeline follows the paper's steps (Fig. 6), one stage per source file in stitch/src:
//   box_projection     step 1: scene point -> box space -> detail (s, t), the texture cube
//   face_selection     step 3: exact triangle/box overlap, facing rule
//   occlusion          first surface along each projection ray (a depth map on the front face)
//   face_setup         step 4: per face, the affine maps texel_xy -> box space -> detail pixels
//   uv_raster          the texels a UV triangle covers, including partly covered border texels
//   stamp              steps 5 and 6, the texel loop: centre pass, then border pass
//   detail_sampling    step 5: footprint-matched filtering of the detail (bilinear or mips)
//   compositing        step 6: blend modes in linear light, written in the target's encoding
//   seam_padding       grow the stamp into the gutter, never into another island
//   report             step 7: faces, texels and the warnings an artist needs
// detail_projection.h is the interface "face point -> detail (s, t)" that box_projection and
// wrap_projection implement (wrap: welded_surface and exponential_map give the geodesic polar
// coordinates, wrap_projection the faces and the affine map per face); image_state keeps per-image coverage and lookups between stitches; stitch.cpp
// chains the stages (Stitcher::Impl::stamp); live_preview.cpp re-stitches incrementally.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <glm/gtc/type_precision.hpp>

#include "texstitch/types.h"

namespace texstitch {

// Half-open texel rectangle [x0, x1) x [y0, y1). Empty when x0 >= x1 or y0 >= y1.
struct Rect {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    bool empty() const { return x0 >= x1 || y0 >= y1; }
    long long area() const { return empty() ? 0 : 1LL * (x1 - x0) * (y1 - y0); }
};
// A rect of texels in one image of the scene (an index into Scene::image_sizes): how the stitch
// module names "these texels of that texture" everywhere a list spans several images.
struct ImageRect {
    int image = -1;
    Rect texels;
};

Rect rect_union(const Rect& a, const Rect& b);
Rect rect_intersection(const Rect& a, const Rect& b);
Rect rect_grow(const Rect& r, int by, int width, int height);  // clamped to the image
// Adds `r` to the entry for `image` in a per-image list of rects (their union), or appends one.
void add_image_rect(std::vector<ImageRect>& list, int image, const Rect& r);
// Adds `r` to a per-image list of disjoint rects: it is merged with every rect of that image it
// overlaps (their bounding rect), until it overlaps none; rects far apart stay apart.
void merge_image_rect(std::vector<ImageRect>& list, int image, Rect r);
// `r` grown by a stitch's seam padding, clamped to the image; the whole image for kPaddingFill.
Rect grow_by_padding(const Rect& r, int padding, ImageSize size);

// What a prepared detail holds: linear colour, raw data, or unit normals (OpenGL convention,
// stored as (n + 1) / 2).
enum class DetailValues : std::uint8_t { Colour, Data, Normals };

// The detail prepared for sampling: linear light (colour), raw data, or normals, premultiplied by
// its straight alpha (times the stitch's mask), as a box-filtered mip pyramid, level 0 first.
// Stored as 16-bit unsigned normalised RGBA (8 bytes a pixel): ample precision for 8- and 16-bit
// targets, half the memory and bandwidth of floats. Values are clamped to [0, 1].
struct DetailPyramid {
    struct Level {
        int width = 0;
        int height = 0;
        std::vector<glm::u16vec4> texels;  // row-major, row 0 = top of the detail image
        glm::vec4 at(std::size_t i) const { return glm::vec4(texels[i]) * (1.0f / 65535.0f); }
    };
    std::vector<Level> levels;
    DetailValues values = DetailValues::Colour;
};

// How a detail image is turned into a pyramid for one kind of layer.
struct DetailPrepare {
    DetailValues values = DetailValues::Colour;
    // Normals only: the image is a height map to convert (else a normal map), its strength (the
    // height of white over black in percent of the detail's width), and whether a normal map's
    // green channel points down (DirectX).
    bool from_height = false;
    float bump_strength = 1.0f;
    bool directx = false;
    // Optional coverage mask, multiplied into the detail's own alpha: the mask's alpha, or its
    // first channel when it has no alpha, resampled to the detail's size.
    const Image* mask = nullptr;
};
// What a layer with these options needs (a height detail into a normal map: converted normals).
DetailPrepare detail_prepare_for(const StitchOptions& options);

// Decodes `detail` into `out`. Colour: sRGB decoded into linear light. Data: values as they are
// (a grey value in every component). Normals: 8-bit 128 and 16-bit 32768 are exactly flat, as
// normal-map painters write them. Returns "" or an error sentence.
std::string prepare_detail(const Image& detail, const DetailPrepare& how, DetailPyramid* out);
// The same with values Colour (as_colour) or Data.
std::string prepare_detail(const Image& detail, bool as_colour, DetailPyramid* out);

// What a texel of an image is to the triangles that sample it (Stitcher::coverage).
enum class Coverage : std::uint8_t {
    Gutter = 0,  // no triangle touches the texel
    Partly = 1,  // a triangle touches its square, but no triangle contains its centre
    Centre = 2,  // a triangle contains its centre
};

// A triangle of the scene: primitive index and triangle index inside it.
struct FaceRef {
    std::uint32_t primitive = 0;
    std::uint32_t triangle = 0;
};

enum class WarningKind : std::uint8_t {
    NothingHit,       // the box touches no face that uses the target channel
    SharedTexels,     // stamped texels are also used by faces that were not stamped
    LowTexelDensity,  // the target is much coarser than the detail: the stamp will blur
    NothingStamped,   // faces were hit but every one was rejected (facing, occlusion, fades)
    // Wrap projection only:
    WrapFolded,        // the wrapped detail overlaps itself there; those faces are not stamped
    WrapDisconnected,  // faces in the box not connected to the anchor's surface: not stamped
};
const char* warning_kind_name(WarningKind kind);  // "nothing-hit", ...

struct Warning {
    WarningKind kind = WarningKind::NothingHit;
    std::string message;  // one sentence for the artist
    int image = -1;       // image concerned, or -1
    // SharedTexels: the unstamped faces using stamped texels, their count, and where they are.
    std::vector<FaceRef> faces;  // at most kMaxWarningFaces
    std::size_t face_count = 0;
    std::size_t texel_count = 0;
    glm::vec3 where{0.0f};                       // scene-space centroid of those faces
    glm::vec3 where_min{0.0f}, where_max{0.0f};  // and their bounds
    // LowTexelDensity: detail pixels per target texel, along the footprint's longer axis.
    float factor = 0.0f;
};
inline constexpr std::size_t kMaxWarningFaces = 65536;

struct ImageReport {
    int image = -1;
    std::size_t faces_stamped = 0;   // faces that wrote at least one texel into this image
    std::size_t texels_written = 0;  // texels stamped (padding not included)
    Rect changed;                    // bounding rect of the stamped texels
    // The stamped texels as disjoint rects (one per group of overlapping face bounds, so a
    // stamp on two distant UV islands gives two), entries of this image only.
    std::vector<ImageRect> parts;
};

// What became of one layer. The first three kinds applied it (error empty); the others did not,
// and StitchReport::error says why in a sentence.
enum class StitchStatus : std::uint8_t {
    Stamped,         // at least one texel was written
    NothingHit,      // the box touches no face that has a texture in the target channel
    NothingStamped,  // faces were hit but none wrote a texel (facing, occlusion, fades, opacity 0,
                     // or a clip that leaves them out)
    InvalidLayer,    // the box or the options fail validate_layer; the error names the field
    NoDetail,        // the layer has no prepared detail
    WrongDetail,     // the detail was prepared for another kind of channel
    ImageNotLoaded,  // a target image is missing, malformed, or not at the size the scene declares
    TooFewChannels,  // a normal map with fewer than three colour channels
};

struct StitchReport {
    StitchStatus status = StitchStatus::NothingStamped;
    std::size_t faces_selected = 0;  // faces using the target channel that intersect the box
    std::size_t faces_facing = 0;    // of those, the ones passing the facing rule
    std::size_t texels_written = 0;
    std::vector<ImageReport> images;
    std::vector<Warning> warnings;
    // Non-empty exactly when the layer was not applied (status InvalidLayer and after): one
    // sentence for the artist. An image error can come after earlier images were stamped.
    std::string error;
};

struct StackReport {
    std::vector<StitchReport> stitches;
    std::size_t texels_padded = 0;
    std::vector<int> changed_images;  // images with at least one texel changed
};

// One layer of the stack. `detail` must outlive the call and have been prepared with
// detail_prepare_for(options) (its values are checked).
struct StitchLayer {
    const DetailPyramid* detail = nullptr;
    Box box;
    StitchOptions options;
};

// Checks a box and options: finite values, positive size, unit-length rotation (within 1e-3),
// opacity in [0,1], fade angles in [0,180], depth fade in [0,1], padding >= -1, a source kind
// that fits the target, bump strength in [0,1000], a known projection.
// Returns "" or a sentence naming the field.
std::string validate_layer(const Box& box, const StitchOptions& options);

// Stitches layers onto images. Construct once per scene: it flattens the geometry and caches
// per-image UV coverage, so several bakes (or the editor's live preview) reuse that work.
class Stitcher {
  public:
    // The scene is copied into a flat triangle list; `scene` need not outlive the Stitcher.
    explicit Stitcher(const Scene& scene);
    ~Stitcher();
    Stitcher(const Stitcher&) = delete;
    Stitcher& operator=(const Stitcher&) = delete;

    // Number of worker threads for stamping (default: hardware concurrency, at most 8).
    void set_threads(int threads);

    std::size_t triangle_count() const;
    FaceRef face(std::size_t triangle) const;

    // Applies `layers` in order onto `images`, then pads the seams. images[i] must have the size
    // scene.image_sizes[i] wherever a layer stamps image i; images no face uses may be empty.
    // Texels no layer stamps are left byte-identical. Errors in one layer are reported in its
    // StitchReport::error and that layer is skipped; the others are applied.
    StackReport apply(std::vector<Image>& images, const std::vector<StitchLayer>& layers);

    // The images `layer` would stamp, each with the texel rects it may touch (its seam padding
    // included; an image appears once per group of overlapping face bounds). Cheap: face selection
    // only. Lets a caller decode just the textures it needs.
    std::vector<ImageRect> plan(const StitchLayer& layer);

    // Wrap projection: where the detail of a box lands, as scene-space line segments (two points
    // each): the border of the detail rectangle laid along the surface from the anchor, over the
    // faces a wrap stitch of `box` stamps. Empty when there is nothing to wrap round (or the box
    // is invalid). Computes the wrap map (cached for the last box, which stamp() shares).
    std::vector<glm::vec3> wrap_outline(const Box& box);

    // How the triangles sampling `image` cover each of its texels. Built on first use and
    // cached. Row-major, image-sized.
    const std::vector<Coverage>& coverage(int image);

  private:
    // The state kept between calls (stitcher_impl.h); the incremental re-stitcher reaches it.
    struct Impl;
    friend class LivePreview;
    std::unique_ptr<Impl> impl_;
};

}  // namespace texstitch
