#include "scenes.h"

#include <cmath>
#include <cstdlib>
#include <cstring>

namespace texstitch::test {

Image solid_image(int w, int h, std::uint8_t r, std::uint8_t g, std::uint8_t b, std::uint8_t a,
                  int channels) {
    Image img;
    img.width = w;
    img.height = h;
    img.channels = channels;
    img.pixels.resize(static_cast<std::size_t>(w) * h * channels);
    const std::uint8_t v[4] = {r, g, b, a};
    for (std::size_t i = 0; i < static_cast<std::size_t>(w) * h; ++i) {
        for (int c = 0; c < channels; ++c) img.pixels[i * channels + c] = v[c];
    }
    return img;
}

Image random_image(int w, int h, unsigned seed, int channels) {
    Image img = solid_image(w, h, 0, 0, 0, 255, channels);
    std::mt19937 rng(seed);
    for (std::size_t i = 0; i < img.pixels.size(); ++i) {
        if (channels == 4 && i % 4 == 3) continue;
        img.pixels[i] = static_cast<std::uint8_t>(rng() & 0xFF);
    }
    return img;
}

Image gradient_image(int w, int h) {
    Image img;
    img.width = w;
    img.height = h;
    img.channels = 4;
    img.type = PixelType::F32;
    img.encoding = Encoding::Linear;
    img.pixels.resize(static_cast<std::size_t>(w) * h * 4 * sizeof(float));
    float* p = reinterpret_cast<float*>(img.pixels.data());
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            float* q = p + (static_cast<std::size_t>(y) * w + x) * 4;
            q[0] = (static_cast<float>(x) + 0.5f) / static_cast<float>(w);
            q[1] = (static_cast<float>(y) + 0.5f) / static_cast<float>(h);
            q[2] = 0.25f;
            q[3] = 1.0f;
        }
    }
    return img;
}

Material material_for(int image, Channel channel, Wrap wrap) {
    Material m;
    m.name = "test";
    TextureBinding& b = m.channels[static_cast<int>(channel)];
    b.image = image;
    b.wrap_s = wrap;
    b.wrap_t = wrap;
    return m;
}

void add_quad(Primitive& prim, glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d, glm::vec2 ua,
              glm::vec2 ub, glm::vec2 uc, glm::vec2 ud) {
    if (prim.uv_sets.empty()) prim.uv_sets.resize(1);
    const auto base = static_cast<std::uint32_t>(prim.positions.size());
    prim.positions.insert(prim.positions.end(), {a, b, c, d});
    prim.uv_sets[0].insert(prim.uv_sets[0].end(), {ua, ub, uc, ud});
    prim.indices.insert(prim.indices.end(),
                        {base, base + 1, base + 2, base + 2, base + 1, base + 3});
}

Primitive unit_quad(float z) {
    Primitive p;
    p.name = "quad";
    p.material = 0;
    add_quad(p, {-0.5f, -0.5f, z}, {0.5f, -0.5f, z}, {-0.5f, 0.5f, z}, {0.5f, 0.5f, z}, {0, 1},
             {1, 1}, {0, 0}, {1, 0});
    return p;
}

Scene scene_of(std::vector<Primitive> prims, int w, int h, Channel channel) {
    Scene s;
    for (Primitive& p : prims) p.material = 0;
    s.primitives = std::move(prims);
    s.materials.push_back(material_for(0, channel));
    s.image_sizes.push_back({w, h});
    return s;
}

Primitive cylinder(float r, float h, int segments) {
    Primitive p;
    p.name = "cylinder";
    p.material = 0;
    p.uv_sets.resize(1);
    const float two_pi = 6.28318530718f;
    for (int k = 0; k <= segments; ++k) {
        const float u = static_cast<float>(k) / static_cast<float>(segments);
        const float phi = u * two_pi;
        const glm::vec3 n(std::sin(phi), 0.0f, std::cos(phi));
        for (int row = 0; row < 2; ++row) {
            const float y = row == 0 ? -0.5f * h : 0.5f * h;
            p.positions.push_back(glm::vec3(r * n.x, y, r * n.z));
            p.normals.push_back(n);
            p.uv_sets[0].push_back({u, 0.5f - y / h});
        }
    }
    for (int k = 0; k < segments; ++k) {
        const auto a = static_cast<std::uint32_t>(2 * k), b = a + 2;
        // a, b bottom; a+1, b+1 top. Outward: (a, b, a+1) and (a+1, b, b+1).
        p.indices.insert(p.indices.end(), {a, b, a + 1, a + 1, b, b + 1});
    }
    return p;
}

int max_byte_difference(const Image& a, const Image& b) {
    if (a.pixels.size() != b.pixels.size()) return 256;
    int m = 0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i)
        m = std::max(m, std::abs(int(a.pixels[i]) - int(b.pixels[i])));
    return m;
}

float decode_srgb8(std::uint8_t v) {
    const float c = static_cast<float>(v) / 255.0f;
    return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

StitchLayer layer(const DetailPyramid& d, Box box, StitchOptions o) {
    StitchLayer l;
    l.detail = &d;
    l.box = box;
    l.options = o;
    return l;
}

Box box_at(glm::vec3 center, glm::vec3 size, glm::quat rotation) {
    Box b;
    b.center = center;
    b.size = size;
    b.rotation = rotation;
    return b;
}

}  // namespace texstitch::test
