// The render-back judge of issue 11 (docs/quality.md, "The judge"): how good a baked texture
// looks, measured the way a viewer sees it.
//
// A baked texture is rendered back on its model from the projector and from two oblique views at
// one pixel per texel (bilinear lookups in linear light, a z-buffer, no mipmaps), and compared
// with the reference: the live box projection itself, rendered with 16 samples a pixel, each the
// visible surface point with the detail sampled bilinearly at its (s, t) and composited over the
// original texture when the point is inside the box, faces the projector and is the first surface
// along the projection ray.
//
// Plain CPU code written for the test: it uses the stitch module's public types (Scene, Box,
// Image) and nothing of its internals, so the reference and the two baseline bakes (point
// sampled, supersampled: Blender Cycles' EMIT bake at 1 and 16 samples) are independent of the
// code under test.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "texstitch/stitch.h"

namespace texstitch::test::judge {

// sRGB transfer functions on [0, 1].
float srgb_to_linear(float v);
float linear_to_srgb(float v);

// An image in linear light, RGBA as floats, row 0 at the top.
struct LinearImage {
    int width = 0, height = 0;
    std::vector<glm::vec4> px;
    const glm::vec4& at(int x, int y) const {
        return px[static_cast<std::size_t>(y) * width + x];
    }
};
// Decodes an 8- or 16-bit or float image: colour channels from sRGB when `colour` and the image is
// sRGB-encoded; a grey image fills R, G and B; alpha 1 where there is none. With `premultiply`, RGB
// is multiplied by alpha (details are sampled premultiplied, so bilinear lookups do not fringe).
LinearImage to_linear(const Image& image, bool colour, bool premultiply = false);
// Bilinear lookup at texture uv (texel (i, j) centred at ((i + .5) / W, (j + .5) / H)).
glm::vec4 bilinear(const LinearImage& image, glm::vec2 uv, Wrap wrap_s, Wrap wrap_t);
// A texel index wrapped into [0, n) as the sampler does (ClampToEdge clamps).
int wrap_index(int i, int n, Wrap w);

// One triangle of the model as the judge sees it: scene-space corners, texture uv of the target
// channel (uv_transform applied), the image it samples (-1: untextured, drawn mid grey) and its
// sampler's wrap modes.
struct Triangle {
    glm::vec3 p[3];
    glm::vec2 uv[3];
    int image = -1;
    Wrap wrap_s = Wrap::Repeat, wrap_t = Wrap::Repeat;
};
struct Model {
    std::vector<Triangle> triangles;
    std::vector<ImageSize> image_sizes;
};
Model model_from_scene(const Scene& scene, Channel channel = Channel::BaseColor);

// The projector of a box: which surface points the live projection puts the detail on, and where.
class Projector {
  public:
    Projector(const Model& model, const Box& box);
    const Box& box() const { return box_; }
    glm::vec3 to_box(const glm::vec3& p_world) const;
    bool inside(const glm::vec3& p_box) const;
    // Detail (s, t) of a box-space point: s = x / w + 0.5, t = 0.5 - y / h.
    glm::vec2 st(const glm::vec3& p_box) const;
    // The facing rule of docs/stitch-contract.md: geometric normal . box +Z > 0.
    bool facing(int triangle) const { return facing_[static_cast<std::size_t>(triangle)]; }
    // True if no other surface inside the box lies in front of box-space point p (on `triangle`)
    // along the projection ray: an exact ray cast against the triangles overlapping the box.
    bool first_hit(const glm::vec3& p_box, int triangle) const;
    // All three: the live projection puts the detail on this point.
    bool stamps(const glm::vec3& p_world, int triangle) const {
        if (!facing(triangle)) return false;
        const glm::vec3 b = to_box(p_world);
        return inside(b) && first_hit(b, triangle);
    }

  private:
    Box box_;
    glm::mat3 box_from_world_{1.0f};
    const Model* model_;
    std::vector<bool> facing_;
    // Triangles overlapping the box, binned into a grid over the front face (box xy).
    int grid_ = 1;
    glm::vec2 cell_{1.0f};
    std::vector<std::vector<int>> bins_;
    std::vector<std::array<glm::vec3, 3>> box_corners_;  // per triangle of the model, box space
    float eps_ = 0.0f;
};

// Texels per unit of surface length over the faces of the box: sqrt(UV area in texels / surface
// area) summed over the textured, projector-facing faces whose centroid lies inside the box.
// 0 when there are none.
float texel_density(const Model& model, const Projector& projector);

// The texels the live projection stamps, each with the face point it belongs to. Where another
// face samples such a texel at another place (mirrored or overlapping UVs, BoxTextured's six
// faces on one picture), no bake can be right for both faces: the judge leaves the pixels that
// show such a face out of the score, and counts them.
class StampedTexels {
  public:
    StampedTexels(const Model& model, const Projector& projector);
    // True if a bilinear lookup at `uv` on face `triangle` reads a stamped texel that belongs to
    // another place of the surface (or to two places).
    bool foreign(int triangle, const glm::vec2& uv) const;
    std::size_t stamped() const;
    std::size_t contested() const;  // stamped texels two places of the surface claim

  private:
    struct Owner {
        glm::vec3 p;
        bool contested = false;
    };
    const Model* model_;
    std::vector<std::unordered_map<std::size_t, Owner>> owners_;  // per image, by texel index
};

// An orthographic view: looks along frame's -Z, covers frame.size.x x frame.size.y, width x height
// pixels (pixel centre (i + .5, j + .5) at x = ((i + .5) / W - .5) * size.x, y = (.5 - ...) * size.y).
struct View {
    std::string name;
    Box frame;
    int width = 0, height = 0;
};
// The three views of the judge: the projector (the box's front face), and the box turned 35°
// about its X and about its Y, each covering the box's outline, at `density` pixels per unit.
std::vector<View> judge_views(const Box& box, float density);

// Where every pixel (and every sub-sample) of a view lands: independent of any texture, so a view
// is prepared once and renders many bakes and details.
struct ViewGeometry {
    View view;
    int ss = 4;                    // reference samples per pixel along each axis
    std::vector<int> centre_tri;   // per pixel: triangle at the pixel centre, -1 for background
    std::vector<glm::vec2> centre_uv;
    std::vector<bool> object;      // centre and every sub-sample hit the model, not shared
    std::size_t shared_pixels = 0;  // pixels left out because they show a foreign stamped texel
    // Per sub-sample (pixel-major, ss * ss per pixel): the original texture's bilinear value in
    // linear light, whether the live projection stamps the point, and its detail (s, t).
    std::vector<glm::vec3> sample_original;
    std::vector<std::uint8_t> sample_stamped;
    std::vector<glm::vec2> sample_st;
};
// `sources` are the model's original images in linear light (to_linear; only those the triangles
// use need be filled). With `stamped`, pixels that show a texel foreign to their face are not
// object pixels.
ViewGeometry prepare_view(const Model& model, const std::vector<LinearImage>& sources,
                          const Projector& projector, const View& view, int ss = 4,
                          const StampedTexels* stamped = nullptr);

// A rendered view in linear light, RGB per pixel.
struct Render {
    int width = 0, height = 0;
    std::vector<glm::vec3> px;
};
// The reference: the live projection of `detail` (premultiplied, from to_linear(d, true, true)),
// averaged over the view's sub-samples.
Render render_reference(const ViewGeometry& g, const LinearImage& detail);
// A bake rendered back: one bilinear lookup of `textures` in linear light at each pixel centre
// (the baked images as they are, sRGB decoded per texel, or already in linear light).
Render render_textures(const ViewGeometry& g, const Model& model,
                       const std::vector<Image>& textures);
Render render_textures(const ViewGeometry& g, const Model& model,
                       const std::vector<LinearImage>& textures);

struct Score {
    double psnr = 0.0;      // dB on sRGB-encoded values in [0, 1], capped at kPsnrCap
    double bad_share = 0.0;  // share of pixels whose largest channel error exceeds 0.1 (sRGB)
    std::size_t pixels = 0;  // object pixels scored
};
inline constexpr double kPsnrCap = 99.0;
// Scores `render` against `reference` over the view's object pixels.
Score score(const ViewGeometry& g, const Render& reference, const Render& render);
// PSNR of two sRGB-encoded value lists of equal length (mse 0 gives kPsnrCap).
double psnr_from_mse(double mse);

// An sRGB-encoded RGBA8 picture of a render (background black), for people to look at.
Image to_srgb8(const Render& r);

// The baseline bakes, written for the test, independent of the stitch module. Both stamp the
// texels whose centre lies in a textured face (UV raster, texel (i, j) centre (i + .5, j + .5))
// that faces the projector, and write them in the source's own encoding and type:
//  - point: the face point at the texel centre (barycentric), the detail sampled bilinearly at
//    its (s, t) and composited "over" the texel in linear light where the projection stamps it;
//  - supersampled: 16 jittered samples over the texel's square (4 x 4 strata), each mapped
//    through the face's barycentrics (extended past its edges), composited or left original,
//    averaged in linear light.
// Then `margin` texels of padding grow into the gutter (texels whose centre no face of the model
// covers), each gutter texel taking the nearest covered texel's value, as Blender's bake margin.
std::vector<Image> point_bake(const Model& model, const std::vector<Image>& sources,
                              const Projector& projector, const LinearImage& detail,
                              int margin = 16);
std::vector<Image> supersampled_bake(const Model& model, const std::vector<Image>& sources,
                                     const Projector& projector, const LinearImage& detail,
                                     int margin = 16, unsigned seed = 1);

// One texel the bake margin copies into the gutter (image, destination and source texel index).
struct PadCopy {
    int image;
    std::size_t dst, src;
};

// Both baselines for one model and box, planned once: where each texel's samples land does not
// depend on the detail, so a plan bakes many details cheaply. `sources` must outlive it.
class BaselineBakes {
  public:
    BaselineBakes(const Model& model, const std::vector<Image>& sources,
                  const Projector& projector, int margin = 16, unsigned seed = 1);
    std::vector<Image> point(const LinearImage& detail) const;
    std::vector<Image> supersampled(const LinearImage& detail) const;

  private:
    struct PointTexel {
        int image;
        std::size_t index;
        glm::vec2 st;
    };
    struct SuperTexel {
        int image;
        std::size_t index;
        std::size_t first;  // its 16 samples' (s, t) in super_st_, NaN where not stamped
    };
    const std::vector<Image>* sources_;
    std::vector<PointTexel> point_;
    std::vector<SuperTexel> super_;
    std::vector<glm::vec2> super_st_;
    std::vector<PadCopy> point_pad_, super_pad_;
};

// The judge's details: RGBA8, sRGB, straight alpha, n x n pixels.
//  - bold: a blue disc holding a yellow five-pointed star and a red centre dot, transparent
//    outside the disc; hard edges (each pixel is one point sample of the shapes).
//  - fine: thin concentric rings (1.5 px lines every 5 px), small 5 x 7 bitmap text, and stripes
//    `stripe_px` pixels wide (half transparent), transparent between them.
Image bold_detail(int n);
Image fine_detail(int n, float stripe_px);

}  // namespace texstitch::test::judge
