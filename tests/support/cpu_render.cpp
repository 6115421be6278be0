#include "cpu_render.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace texstitch::test {

namespace {

int wrap(int i, int n, Wrap w) {
    switch (w) {
        case Wrap::Repeat:
            return ((i % n) + n) % n;
        case Wrap::ClampToEdge:
            return std::clamp(i, 0, n - 1);
        case Wrap::MirroredRepeat: {
            int m = ((i % (2 * n)) + 2 * n) % (2 * n);
            return m < n ? m : 2 * n - 1 - m;
        }
    }
    return 0;
}

void sample(const Image& img, const TextureBinding& b, glm::vec2 uv, std::uint8_t out[4]) {
    const float x = uv.x * img.width - 0.5f, y = uv.y * img.height - 0.5f;
    const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
    const float tx = x - x0, ty = y - y0;
    float acc[4] = {0, 0, 0, 0};
    for (int k = 0; k < 4; ++k) {
        const int xi = wrap(x0 + (k & 1), img.width, b.wrap_s),
                  yi = wrap(y0 + (k >> 1), img.height, b.wrap_t);
        const float w = ((k & 1) ? tx : 1 - tx) * ((k >> 1) ? ty : 1 - ty);
        const std::uint8_t* p =
            img.pixels.data() + (static_cast<std::size_t>(yi) * img.width + xi) * img.channels;
        for (int c = 0; c < 3; ++c) acc[c] += w * p[std::min(c, img.channels - 1)];
        acc[3] += w * (img.channels == 4 ? p[3] : 255);
    }
    for (int c = 0; c < 4; ++c)
        out[c] = static_cast<std::uint8_t>(std::lround(std::clamp(acc[c], 0.0f, 255.0f)));
}

}  // namespace

Render render_ortho(const Scene& scene, const std::vector<Image>& images, Channel channel,
                    const OrthoView& view) {
    Render r;
    const int W = view.width, H = view.height;
    r.colour.width = W;
    r.colour.height = H;
    r.colour.channels = 4;
    r.colour.pixels.assign(static_cast<std::size_t>(W) * H * 4, 0);
    r.depth.assign(static_cast<std::size_t>(W) * H, -std::numeric_limits<float>::infinity());
    r.triangle.assign(static_cast<std::size_t>(W) * H, -1);
    r.facing.assign(static_cast<std::size_t>(W) * H, 0.0f);
    const glm::mat3 view_from_world =
        glm::transpose(glm::mat3_cast(glm::normalize(view.frame.rotation)));
    const glm::vec3 size = view.frame.size;
    int flat = 0;
    for (const Primitive& prim : scene.primitives) {
        const Material* mat = prim.material >= 0
                                  ? &scene.materials[static_cast<std::size_t>(prim.material)]
                                  : nullptr;
        const TextureBinding* b = mat ? &mat->channels[static_cast<int>(channel)] : nullptr;
        const bool textured = b && b->image >= 0 &&
                              b->uv_set < static_cast<int>(prim.uv_sets.size()) &&
                              !images[static_cast<std::size_t>(b->image)].pixels.empty();
        for (std::size_t t = 0; t + 2 < prim.indices.size(); t += 3, ++flat) {
            glm::vec3 v[3];
            glm::vec2 uv[3];
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t i = prim.indices[t + static_cast<std::size_t>(k)];
                const glm::vec3 p = view_from_world * (prim.positions[i] - view.frame.center);
                // Pixel coordinates: s = x / w + .5 across, t = .5 - y / h down.
                v[k] = glm::vec3((p.x / size.x + 0.5f) * W, (0.5f - p.y / size.y) * H, p.z);
                uv[k] =
                    textured
                        ? glm::vec2(
                              b->uv_transform *
                              glm::vec3(prim.uv_sets[static_cast<std::size_t>(b->uv_set)][i], 1.0f))
                        : glm::vec2(0.0f);
            }
            const float area =
                (v[1].x - v[0].x) * (v[2].y - v[0].y) - (v[2].x - v[0].x) * (v[1].y - v[0].y);
            if (std::fabs(area) < 1e-12f) continue;
            // Facing in view space: pixel y runs down, so a counter-clockwise triangle seen from
            // +Z has negative area here.
            const glm::vec3 n =
                glm::normalize(glm::cross(view_from_world * (prim.positions[prim.indices[t + 1]] -
                                                             prim.positions[prim.indices[t]]),
                                          view_from_world * (prim.positions[prim.indices[t + 2]] -
                                                             prim.positions[prim.indices[t]])));
            const int x0 =
                std::max(0, static_cast<int>(std::floor(std::min({v[0].x, v[1].x, v[2].x}))));
            const int x1 =
                std::min(W, static_cast<int>(std::ceil(std::max({v[0].x, v[1].x, v[2].x}))));
            const int y0 =
                std::max(0, static_cast<int>(std::floor(std::min({v[0].y, v[1].y, v[2].y}))));
            const int y1 =
                std::min(H, static_cast<int>(std::ceil(std::max({v[0].y, v[1].y, v[2].y}))));
            for (int y = y0; y < y1; ++y) {
                for (int x = x0; x < x1; ++x) {
                    const float px = x + 0.5f, py = y + 0.5f;
                    const float w0 =
                        ((v[1].x - px) * (v[2].y - py) - (v[2].x - px) * (v[1].y - py)) / area;
                    const float w1 =
                        ((v[2].x - px) * (v[0].y - py) - (v[0].x - px) * (v[2].y - py)) / area;
                    const float w2 = 1.0f - w0 - w1;
                    if (w0 < 0 || w1 < 0 || w2 < 0) continue;
                    const float z = w0 * v[0].z + w1 * v[1].z + w2 * v[2].z;
                    const std::size_t idx = static_cast<std::size_t>(y) * W + x;
                    if (z <= r.depth[idx]) continue;
                    r.depth[idx] = z;
                    r.triangle[idx] = flat;
                    r.facing[idx] = n.z;
                    std::uint8_t* out = r.colour.pixels.data() + idx * 4;
                    if (textured) {
                        sample(images[static_cast<std::size_t>(b->image)], *b,
                               w0 * uv[0] + w1 * uv[1] + w2 * uv[2], out);
                        out[3] = 255;
                    } else {
                        out[0] = out[1] = out[2] = 128;
                        out[3] = 255;
                    }
                }
            }
        }
    }
    return r;
}

double psnr(const Image& a, const Image& b, const std::vector<bool>& mask) {
    double se = 0.0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < mask.size(); ++i) {
        if (!mask[i]) continue;
        for (int c = 0; c < 3; ++c) {
            const double d = double(a.pixels[i * 4 + c]) - double(b.pixels[i * 4 + c]);
            se += d * d;
        }
        n += 3;
    }
    if (n == 0) return 0.0;
    const double mse = se / static_cast<double>(n);
    if (mse == 0.0) return 99.0;
    return 10.0 * std::log10(255.0 * 255.0 / mse);
}

}  // namespace texstitch::test
