// texstitch stitch module: plain data types shared by every stage.
//
// The stitch module depends on glm and the C++ standard library only: no GL, no window, no file
// formats. Everything here is a plain struct owned by the caller.
//
// Spaces (see docs/stitch-contract.md):
//   scene space   - the model's rest pose, node transforms applied, file units.
//   box space     - the texture cube's local frame: +X detail right, +Y detail up, +Z out of the
//                   front face; the box spans [-w/2,w/2] x [-h/2,h/2] x [-d/2,d/2].
//   texture uv    - glTF convention: origin top-left, texel (i,j) centre at ((i+.5)/W, (j+.5)/H).
//   texel_xy      - uv scaled by the texture size: texel (i,j) covers [i,i+1] x [j,j+1].
//   detail st     - s = x/w + 0.5 (0 left, 1 right), t = 0.5 - y/h (0 top row, 1 bottom row).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace texstitch {

// Storage type of one channel of one pixel. Half-float files are held as F32 in memory; the io
// layer remembers the file's own type and writes it back.
enum class PixelType : std::uint8_t { U8, U16, F32 };

// How colour values are encoded in an image. Data textures (normal, metallic-roughness,
// occlusion, height) are always treated as Linear whatever this says.
enum class Encoding : std::uint8_t { Linear, SRGB };

// A decoded image. Row 0 is the first row of the file (the top of the picture). Pixels are
// tightly packed: row stride = width * channels * bytes_per_channel(type).
struct Image {
    int width = 0;
    int height = 0;
    int channels = 0;  // 1 to 4
    PixelType type = PixelType::U8;
    Encoding encoding = Encoding::SRGB;
    std::vector<std::uint8_t> pixels;
};

int bytes_per_channel(PixelType type);
std::size_t pixel_bytes(const Image& image);  // bytes per pixel
// Returns an empty string if the image is well formed (sizes, channel count and buffer agree),
// otherwise a sentence saying what is wrong.
std::string validate_image(const Image& image);

// Material channels a stitch can target: the glTF ones, and a height (bump) map, which glTF has no
// slot for and OBJ materials bind with `bump` or `disp`.
enum class Channel : std::uint8_t {
    BaseColor,
    Normal,
    MetallicRoughness,
    Occlusion,
    Emissive,
    Height
};
inline constexpr int kChannelCount = 6;
const char* channel_name(Channel channel);  // "baseColor", "normal", ...
bool parse_channel(const std::string& name, Channel* out);
// Colour channels are blended in linear light; the others are data and never gamma-converted.
bool is_colour_channel(Channel channel);

// What a detail image holds, and so how it is read and where it lands (docs/detail-maps.md).
//   Color, Emissive      sRGB colour (with straight alpha) -> the colour channel itself
//   Normal               tangent-space normals, +X right, +Y up (OpenGL) unless DirectX is set
//                        -> the normal map, combined by reoriented normal mapping
//   Height               greyscale height, 0 = low -> a height map (add, max or replace), or a
//                        normal map (converted to normals with a strength)
//   Roughness, Metallic  greyscale -> metallicRoughness G, B
//   MetallicRoughness    glTF layout (G roughness, B metallic) -> metallicRoughness G and B
//   Occlusion            greyscale -> occlusion R
// Auto takes the kind that matches the stitch's target channel.
enum class MapKind : std::uint8_t {
    Auto,
    Color,
    Normal,
    Height,
    Roughness,
    Metallic,
    MetallicRoughness,
    Occlusion,
    Emissive
};
inline constexpr int kMapKindCount = 9;
const char* map_kind_name(MapKind kind);  // "auto", "baseColor", "normal", "height", ...
bool parse_map_kind(const std::string& name, MapKind* out);
// The kind a map of `kind` is read as when it lands in `target`: Auto resolved from the target.
MapKind resolve_map_kind(MapKind kind, Channel target);
// Whether a map of (resolved) kind `kind` can land in `target`.
bool map_fits_channel(MapKind kind, Channel target);
// The channel a map of `kind` lands in by default (Height: the height map).
Channel default_channel(MapKind kind);

enum class Wrap : std::uint8_t { Repeat, ClampToEdge, MirroredRepeat };

// How a material channel samples its texture.
struct TextureBinding {
    int image = -1;  // index into Scene::image_sizes and the caller's image array; -1 = none
    int uv_set = 0;  // TEXCOORD_n
    // KHR_texture_transform as a 3x3 matrix acting on (u, v, 1); identity when absent.
    glm::mat3 uv_transform{1.0f};
    Wrap wrap_s = Wrap::Repeat;
    Wrap wrap_t = Wrap::Repeat;
};

struct Material {
    std::string name;
    std::array<TextureBinding, kChannelCount> channels{};
    glm::vec4 base_color_factor{1.0f};  // linear RGBA; for display (the stitch does not use it)
};

// One triangle list in scene space.
struct Primitive {
    std::string name;  // for messages: "mesh 'Body' primitive 2"
    int material = -1;
    std::vector<glm::vec3> positions;             // scene space
    std::vector<glm::vec3> normals;               // scene space, unit; empty if the file has none
    std::vector<std::vector<glm::vec2>> uv_sets;  // texture uv before uv_transform, per set
    std::vector<std::uint32_t> indices;           // 3 per triangle, each < positions.size()
    // The normal map's tangent frame, one per corner (3 per triangle, indices order): xyz in scene
    // space, w = handedness (+1 or -1, B = w * cross(N, T)). From the file's TANGENT, or made by
    // generate_corner_tangents (tangents.h); empty when the loader had no normal map to make them
    // for, and then the stitch makes them itself.
    std::vector<glm::vec4> corner_tangents;
};

struct ImageSize {
    int width = 0;
    int height = 0;
};

// A model as the stitch module sees it. image_sizes[i] is the size of the caller's image i.
struct Scene {
    std::vector<Primitive> primitives;
    std::vector<Material> materials;
    std::vector<ImageSize> image_sizes;
    std::vector<std::string> image_names;  // optional, for messages ("Duck0.png")
};

// The texture cube (projector). rotation turns box axes into scene axes (glTF order x,y,z,w is
// glm::quat(w, x, y, z)).
struct Box {
    glm::vec3 center{0.0f};
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
    glm::vec3 size{1.0f};  // full extents along box X, Y, Z
};
inline bool operator==(const Box& a, const Box& b) {
    return a.center == b.center && a.rotation == b.rotation && a.size == b.size;
}
inline bool operator!=(const Box& a, const Box& b) {
    return !(a == b);
}

// Over replaces ("replace" is accepted for it); Max and Min keep the larger or smaller value
// (height maps: a raised scar over existing relief).
enum class BlendMode : std::uint8_t { Over, Multiply, Screen, Overlay, Add, Max, Min };
inline constexpr int kBlendModeCount = 7;
const char* blend_mode_name(BlendMode mode);
bool parse_blend_mode(const std::string& name, BlendMode* out);

inline constexpr int kPaddingFill = -1;  // grow into the whole gutter

// How a face point becomes a detail point (docs/stitch-contract.md, "Projection").
//   Box   the paper's projector: straight along the box's -Z, s = x / w + 0.5 of the box-space x.
//   Wrap  a sticker: the detail laid onto the surface by geodesic polar coordinates around the
//         anchor (the first surface on the ray from the centre of the front face along -Z), so
//         lengths along the surface are kept; facing and occlusion do not apply (docs/wrap.md).
enum class Projection : std::uint8_t { Box, Wrap };
inline constexpr int kProjectionCount = 2;
const char* projection_name(Projection projection);  // "box", "wrap"
bool parse_projection(const std::string& name, Projection* out);

struct StitchOptions {
    Channel target = Channel::BaseColor;
    float opacity = 1.0f;  // 0..1
    BlendMode blend = BlendMode::Over;
    bool facing = true;     // stamp only triangles whose geometric normal . box +Z > 0
    bool occlusion = true;  // stamp only the first surface along each projection ray
    // Angle fade between the surface normal and box +Z, in degrees: full strength up to start,
    // none from end on. start >= end switches the fade off (the default).
    float angle_fade_start = 90.0f;
    float angle_fade_end = 90.0f;
    // Fade towards the back face, as a fraction of the box depth: 0.25 fades the stamp out over
    // the back quarter of the box. 0 = off.
    float depth_fade = 0.0f;
    // Seam padding in texels grown into the gutter after stamping; kPaddingFill = unlimited.
    int padding = 16;
    // What the detail holds (Auto: what the target channel holds). Blend modes apply to colour,
    // height and the scalar channels; normals always combine by reoriented normal mapping.
    MapKind source = MapKind::Auto;
    // Normal details: the detail's green channel points down (DirectX) instead of up (OpenGL).
    bool normal_directx = false;
    // Height details stamped into a normal map: the height of white over black, in percent of
    // the box's width.
    float bump_strength = 1.0f;
    // Box: the paper's projector. Wrap: the detail follows the surface from the anchor; facing
    // and occlusion are then ignored (a sticker goes round the arm).
    Projection projection = Projection::Box;
};
bool operator==(const StitchOptions& a, const StitchOptions& b);
inline bool operator!=(const StitchOptions& a, const StitchOptions& b) {
    return !(a == b);
}

}  // namespace texstitch
