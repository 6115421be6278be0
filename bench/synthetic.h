// Synthetic workloads for the benchmarks: a finely tessellated, gently curved sheet ("cloth")
// with one unique UV island over the whole texture, and random RGBA details.
#pragma once

#include <cmath>
#include <random>

#include "texstitch/stitch.h"

namespace texstitch::bench {

// n x n quads (2 n^2 triangles) over [-0.5, 0.5]^2, bulged along +Z by up to 0.1, uv = identity.
inline Scene cloth(int n, int texture_size) {
    Primitive p;
    p.name = "cloth";
    p.material = 0;
    p.uv_sets.resize(1);
    for (int y = 0; y <= n; ++y) {
        for (int x = 0; x <= n; ++x) {
            const float u = static_cast<float>(x) / n, v = static_cast<float>(y) / n;
            const float px = u - 0.5f, py = 0.5f - v;
            const float z = 0.1f * std::cos(px * 3.0f) * std::cos(py * 3.0f);
            p.positions.push_back({px, py, z});
            p.normals.push_back(
                glm::normalize(glm::vec3(0.3f * std::sin(px * 3.0f) * std::cos(py * 3.0f),
                                         0.3f * std::cos(px * 3.0f) * std::sin(py * 3.0f), 1.0f)));
            p.uv_sets[0].push_back({u, v});
        }
    }
    for (int y = 0; y < n; ++y) {
        for (int x = 0; x < n; ++x) {
            const auto a = static_cast<std::uint32_t>(y * (n + 1) + x), b = a + 1,
                       c = a + static_cast<std::uint32_t>(n + 1), d = c + 1;
            // Row y runs down the sheet: c, d are below a, b. Counter-clockwise seen from +Z.
            p.indices.insert(p.indices.end(), {a, c, b, b, c, d});
        }
    }
    Scene s;
    s.primitives.push_back(std::move(p));
    Material m;
    m.channels[0].image = 0;
    s.materials.push_back(m);
    s.image_sizes.push_back({texture_size, texture_size});
    s.image_names.push_back("cloth.png");
    return s;
}

inline Image random_rgba(int w, int h, unsigned seed) {
    Image img;
    img.width = w;
    img.height = h;
    img.channels = 4;
    img.pixels.resize(static_cast<std::size_t>(w) * h * 4);
    std::mt19937 rng(seed);
    for (std::size_t i = 0; i < img.pixels.size(); ++i)
        img.pixels[i] = static_cast<std::uint8_t>(rng() >> 24);
    for (std::size_t i = 3; i < img.pixels.size(); i += 4) img.pixels[i] = 255;
    return img;
}

inline Box box(glm::vec3 center, glm::vec3 size) {
    Box b;
    b.center = center;
    b.size = size;
    return b;
}

}  // namespace texstitch::bench
