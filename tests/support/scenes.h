// Hand-built meshes and images for the unit tests. Each builder documents its layout.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "texstitch/stitch.h"

namespace texstitch::test {

// An RGBA8 image filled with one colour.
Image solid_image(int w, int h, std::uint8_t r, std::uint8_t g, std::uint8_t b,
                  std::uint8_t a = 255, int channels = 4);
// An RGBA8 image of random opaque colours (fixed seed).
Image random_image(int w, int h, unsigned seed, int channels = 4);
// A linear float RGBA image whose red is s (0 at the left edge, 1 at the right edge) and whose
// green is t (0 at the top, 1 at the bottom), sampled at pixel centres: bilinear interpolation of
// it is exact, so stamped values tell where the detail was read.
Image gradient_image(int w, int h);

// One material whose channel `channel` samples image `image` from TEXCOORD_0.
Material material_for(int image, Channel channel = Channel::BaseColor, Wrap wrap = Wrap::Repeat);

// Appends a quad to `prim`:
//     c ---- d      positions a..d, uv ua..ud (glTF uv, v down)
//     |  \   |      triangles (a, b, c) and (c, b, d), counter-clockwise seen from +normal
//     a ---- b
void add_quad(Primitive& prim, glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d, glm::vec2 ua,
              glm::vec2 ub, glm::vec2 uc, glm::vec2 ud);

// The unit quad [-0.5, 0.5]^2 at z, facing +Z, with identity UVs: u = x + 0.5, v = 0.5 - y.
Primitive unit_quad(float z = 0.0f);

// A scene of the given primitives, every one using material 0 on image 0 (w x h).
Scene scene_of(std::vector<Primitive> prims, int w, int h, Channel channel = Channel::BaseColor);

// Cylinder of radius r around +Y from y = -h/2 to h/2, `segments` around, outward facing.
// u = phi / (2 pi) with phi = atan2(x, z) in [0, 2 pi) (phi = 0 faces +Z), v = 0.5 - y / h.
Primitive cylinder(float r, float h, int segments);

// Maximum absolute byte difference between two images of the same layout.
int max_byte_difference(const Image& a, const Image& b);

inline float f32_at(const Image& img, int x, int y, int c) {
    return reinterpret_cast<const float*>(
        img.pixels.data())[(static_cast<std::size_t>(y) * img.width + x) * img.channels + c];
}
inline const std::uint8_t* u8_at(const Image& img, int x, int y) {
    return img.pixels.data() + (static_cast<std::size_t>(y) * img.width + x) * img.channels;
}

// sRGB byte to linear.
float decode_srgb8(std::uint8_t v);

StitchLayer layer(const DetailPyramid& d, Box box, StitchOptions o = {});
Box box_at(glm::vec3 center, glm::vec3 size, glm::quat rotation = glm::quat(1, 0, 0, 0));

}  // namespace texstitch::test
