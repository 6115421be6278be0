#include "render_judge.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <deque>
#include <limits>
#include <unordered_map>

#include <glm/gtc/quaternion.hpp>

namespace texstitch::test::judge {

float srgb_to_linear(float v) {
    return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
}
float linear_to_srgb(float v) {
    v = std::clamp(v, 0.0f, 1.0f);
    return v <= 0.0031308f ? v * 12.92f : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
}

namespace {

// Channel c of pixel i as stored, in [0, 1].
float raw(const Image& img, std::size_t i, int c) {
    const std::size_t k = i * static_cast<std::size_t>(img.channels) + static_cast<std::size_t>(c);
    switch (img.type) {
        case PixelType::U8:
            return img.pixels[k] / 255.0f;
        case PixelType::U16: {
            std::uint16_t v;
            std::memcpy(&v, img.pixels.data() + 2 * k, 2);
            return v / 65535.0f;
        }
        case PixelType::F32: {
            float v;
            std::memcpy(&v, img.pixels.data() + 4 * k, 4);
            return v;
        }
    }
    return 0.0f;
}

void put_raw(Image& img, std::size_t i, int c, float v) {
    const std::size_t k = i * static_cast<std::size_t>(img.channels) + static_cast<std::size_t>(c);
    switch (img.type) {
        case PixelType::U8:
            img.pixels[k] = static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
            return;
        case PixelType::U16: {
            const auto u =
                static_cast<std::uint16_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 65535.0f));
            std::memcpy(img.pixels.data() + 2 * k, &u, 2);
            return;
        }
        case PixelType::F32:
            std::memcpy(img.pixels.data() + 4 * k, &v, 4);
            return;
    }
}

struct SrgbTable {
    float v[256];
    SrgbTable() {
        for (int i = 0; i < 256; ++i) v[i] = srgb_to_linear(static_cast<float>(i) / 255.0f);
    }
};
const SrgbTable kSrgb;

// Linear RGB of texel i of a colour texture.
glm::vec3 texel_linear(const Image& img, std::size_t i) {
    if (img.type == PixelType::U8 && img.encoding == Encoding::SRGB && img.channels >= 3) {
        const std::uint8_t* p = img.pixels.data() + i * static_cast<std::size_t>(img.channels);
        return {kSrgb.v[p[0]], kSrgb.v[p[1]], kSrgb.v[p[2]]};
    }
    glm::vec3 out;
    const bool srgb = img.encoding == Encoding::SRGB && img.type != PixelType::F32;
    const int colour_channels = img.channels >= 3 ? 3 : 1;
    for (int c = 0; c < 3; ++c) {
        const float v = raw(img, i, std::min(c, colour_channels - 1));
        out[c] = srgb ? srgb_to_linear(v) : v;
    }
    return out;
}

void put_texel_linear(Image& img, std::size_t i, const glm::vec3& rgb) {
    const bool srgb = img.encoding == Encoding::SRGB && img.type != PixelType::F32;
    if (img.channels < 3) {
        const float grey = 0.2126f * rgb.r + 0.7152f * rgb.g + 0.0722f * rgb.b;
        put_raw(img, i, 0, srgb ? linear_to_srgb(grey) : grey);
        return;
    }
    for (int c = 0; c < 3; ++c) put_raw(img, i, c, srgb ? linear_to_srgb(rgb[c]) : rgb[c]);
}

float edge(const glm::vec2& a, const glm::vec2& b, const glm::vec2& p) {
    return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
}

// Barycentrics of p in triangle (a, b, c) (extended past the edges); false if degenerate.
bool barycentric(const glm::vec2& a, const glm::vec2& b, const glm::vec2& c, const glm::vec2& p,
                 glm::vec3* w) {
    const float area = edge(a, b, c);
    if (std::fabs(area) < 1e-20f) return false;
    w->x = edge(b, c, p) / area;
    w->y = edge(c, a, p) / area;
    w->z = 1.0f - w->x - w->y;
    return true;
}

struct SampleGrid {
    int width = 0, height = 0;
    std::vector<int> tri;
    std::vector<glm::vec3> bary;
};

// Rasterises every triangle of the model into the view at width x height samples (sample (i, j)
// at the centre of its cell) with a z-buffer: the nearest surface (highest view z) wins.
SampleGrid raster_view(const Model& model, const View& view, int width, int height) {
    SampleGrid g;
    g.width = width;
    g.height = height;
    const std::size_t n = static_cast<std::size_t>(width) * height;
    g.tri.assign(n, -1);
    g.bary.assign(n, glm::vec3(0.0f));
    std::vector<float> depth(n, -std::numeric_limits<float>::infinity());
    const glm::mat3 view_from_world =
        glm::transpose(glm::mat3_cast(glm::normalize(view.frame.rotation)));
    const glm::vec2 ext(view.frame.size.x, view.frame.size.y);
    for (std::size_t t = 0; t < model.triangles.size(); ++t) {
        const Triangle& tr = model.triangles[t];
        glm::vec2 q[3];
        float z[3];
        for (int k = 0; k < 3; ++k) {
            const glm::vec3 p = view_from_world * (tr.p[k] - view.frame.center);
            q[k] = glm::vec2((p.x / ext.x + 0.5f) * width, (0.5f - p.y / ext.y) * height);
            z[k] = p.z;
        }
        const float area = edge(q[0], q[1], q[2]);
        if (std::fabs(area) < 1e-12f) continue;
        const int x0 = std::max(0, static_cast<int>(std::floor(std::min({q[0].x, q[1].x, q[2].x}))));
        const int x1 = std::min(width, static_cast<int>(std::ceil(std::max({q[0].x, q[1].x, q[2].x}))));
        const int y0 = std::max(0, static_cast<int>(std::floor(std::min({q[0].y, q[1].y, q[2].y}))));
        const int y1 = std::min(height, static_cast<int>(std::ceil(std::max({q[0].y, q[1].y, q[2].y}))));
        for (int y = y0; y < y1; ++y) {
            for (int x = x0; x < x1; ++x) {
                const glm::vec2 c(x + 0.5f, y + 0.5f);
                const float w0 = edge(q[1], q[2], c) / area, w1 = edge(q[2], q[0], c) / area;
                const float w2 = 1.0f - w0 - w1;
                if (w0 < 0 || w1 < 0 || w2 < 0) continue;
                const float zz = w0 * z[0] + w1 * z[1] + w2 * z[2];
                const std::size_t i = static_cast<std::size_t>(y) * width + x;
                if (zz <= depth[i]) continue;
                depth[i] = zz;
                g.tri[i] = static_cast<int>(t);
                g.bary[i] = glm::vec3(w0, w1, w2);
            }
        }
    }
    return g;
}

glm::vec3 original_at(const Model& model, const std::vector<LinearImage>& sources, int t,
                      const glm::vec2& uv) {
    const Triangle& tr = model.triangles[static_cast<std::size_t>(t)];
    if (tr.image < 0 || sources[static_cast<std::size_t>(tr.image)].px.empty())
        return glm::vec3(0.5f);
    return glm::vec3(
        bilinear(sources[static_cast<std::size_t>(tr.image)], uv, tr.wrap_s, tr.wrap_t));
}

// Texels whose centre some face of the model covers, per image (wrapped as the sampler wraps).
std::vector<std::vector<std::uint8_t>> coverage(const Model& model) {
    std::vector<std::vector<std::uint8_t>> cov(model.image_sizes.size());
    for (const Triangle& tr : model.triangles) {
        if (tr.image < 0) continue;
        const ImageSize sz = model.image_sizes[static_cast<std::size_t>(tr.image)];
        auto& c = cov[static_cast<std::size_t>(tr.image)];
        if (c.empty()) c.assign(static_cast<std::size_t>(sz.width) * sz.height, 0);
        glm::vec2 q[3];
        for (int k = 0; k < 3; ++k) q[k] = tr.uv[k] * glm::vec2(sz.width, sz.height);
        const int x0 = static_cast<int>(std::floor(std::min({q[0].x, q[1].x, q[2].x})));
        const int x1 = static_cast<int>(std::ceil(std::max({q[0].x, q[1].x, q[2].x})));
        const int y0 = static_cast<int>(std::floor(std::min({q[0].y, q[1].y, q[2].y})));
        const int y1 = static_cast<int>(std::ceil(std::max({q[0].y, q[1].y, q[2].y})));
        for (int y = y0; y < y1; ++y)
            for (int x = x0; x < x1; ++x) {
                glm::vec3 w;
                if (!barycentric(q[0], q[1], q[2], glm::vec2(x + 0.5f, y + 0.5f), &w)) continue;
                if (w.x < 0 || w.y < 0 || w.z < 0) continue;
                const int wx = wrap_index(x, sz.width, tr.wrap_s),
                          wy = wrap_index(y, sz.height, tr.wrap_t);
                if (wx != x && tr.wrap_s == Wrap::ClampToEdge) continue;
                if (wy != y && tr.wrap_t == Wrap::ClampToEdge) continue;
                c[static_cast<std::size_t>(wy) * sz.width + wx] = 1;
            }
    }
    return cov;
}

// Grows each image's changed texels `margin` texels into its gutter: a gutter texel takes the value
// of the nearest covered texel (chessboard distance, breadth first), written only if that texel
// was changed. Returned as the copies to make; sources are never padded texels, so their order
// does not matter.
std::vector<PadCopy> pad_plan(const Model& model,
                              const std::vector<std::vector<std::uint8_t>>& changed, int margin) {
    std::vector<PadCopy> copies;
    if (margin <= 0) return copies;
    const auto cov = coverage(model);
    for (std::size_t im = 0; im < changed.size(); ++im) {
        if (changed[im].empty() || im >= cov.size() || cov[im].empty()) continue;
        const int W = model.image_sizes[im].width, H = model.image_sizes[im].height;
        int x0 = W, y0 = H, x1 = -1, y1 = -1;
        for (int y = 0; y < H; ++y)
            for (int x = 0; x < W; ++x)
                if (changed[im][static_cast<std::size_t>(y) * W + x]) {
                    x0 = std::min(x0, x), x1 = std::max(x1, x);
                    y0 = std::min(y0, y), y1 = std::max(y1, y);
                }
        if (x1 < 0) continue;
        x0 = std::max(0, x0 - 2 * margin), y0 = std::max(0, y0 - 2 * margin);
        x1 = std::min(W - 1, x1 + 2 * margin), y1 = std::min(H - 1, y1 + 2 * margin);
        const int rw = x1 - x0 + 1, rh = y1 - y0 + 1;
        std::vector<int> dist(static_cast<std::size_t>(rw) * rh, -1), from(dist.size(), -1);
        std::deque<int> queue;
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) {
                const std::size_t gi = static_cast<std::size_t>(y) * W + x;
                if (!cov[im][gi]) continue;
                const int r = (y - y0) * rw + (x - x0);
                dist[static_cast<std::size_t>(r)] = 0;
                from[static_cast<std::size_t>(r)] = static_cast<int>(gi);
                queue.push_back(r);
            }
        while (!queue.empty()) {
            const int r = queue.front();
            queue.pop_front();
            const int d = dist[static_cast<std::size_t>(r)];
            if (d >= margin) continue;
            const int rx = r % rw, ry = r / rw;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const int nx = rx + dx, ny = ry + dy;
                    if (nx < 0 || ny < 0 || nx >= rw || ny >= rh) continue;
                    const int nr = ny * rw + nx;
                    if (dist[static_cast<std::size_t>(nr)] >= 0) continue;
                    dist[static_cast<std::size_t>(nr)] = d + 1;
                    const int src = from[static_cast<std::size_t>(r)];
                    from[static_cast<std::size_t>(nr)] = src;
                    queue.push_back(nr);
                    if (changed[im][static_cast<std::size_t>(src)])
                        copies.push_back({static_cast<int>(im),
                                          static_cast<std::size_t>(ny + y0) * W +
                                              static_cast<std::size_t>(nx + x0),
                                          static_cast<std::size_t>(src)});
                }
        }
    }
    return copies;
}

void apply_pad(std::vector<Image>& images, const std::vector<PadCopy>& copies) {
    for (const PadCopy& c : copies) {
        Image& img = images[static_cast<std::size_t>(c.image)];
        const std::size_t bpp = pixel_bytes(img);
        std::memcpy(img.pixels.data() + c.dst * bpp, img.pixels.data() + c.src * bpp, bpp);
    }
}

// Runs `per_texel(t, wx, wy, texel-space centre)` for every texel (wrapped index wx, wy) whose
// centre lies in a projector-facing textured triangle t that may reach the box.
template <typename F>
void for_each_candidate_texel(const Model& model, const Projector& projector, F&& per_texel) {
    const glm::vec3 half = projector.box().size * 0.5f;
    for (std::size_t t = 0; t < model.triangles.size(); ++t) {
        const Triangle& tr = model.triangles[t];
        if (tr.image < 0 || !projector.facing(static_cast<int>(t))) continue;
        // Quick reject: the triangle's box-space bounds miss the box.
        glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
        for (int k = 0; k < 3; ++k) {
            const glm::vec3 b = projector.to_box(tr.p[k]);
            lo = glm::min(lo, b);
            hi = glm::max(hi, b);
        }
        if (glm::any(glm::greaterThan(lo, half)) || glm::any(glm::lessThan(hi, -half))) continue;
        const ImageSize sz = model.image_sizes[static_cast<std::size_t>(tr.image)];
        glm::vec2 q[3];
        for (int k = 0; k < 3; ++k) q[k] = tr.uv[k] * glm::vec2(sz.width, sz.height);
        const int x0 = static_cast<int>(std::floor(std::min({q[0].x, q[1].x, q[2].x})));
        const int x1 = static_cast<int>(std::ceil(std::max({q[0].x, q[1].x, q[2].x})));
        const int y0 = static_cast<int>(std::floor(std::min({q[0].y, q[1].y, q[2].y})));
        const int y1 = static_cast<int>(std::ceil(std::max({q[0].y, q[1].y, q[2].y})));
        for (int y = y0; y < y1; ++y)
            for (int x = x0; x < x1; ++x) {
                glm::vec3 w;
                if (!barycentric(q[0], q[1], q[2], glm::vec2(x + 0.5f, y + 0.5f), &w)) continue;
                if (w.x < 0 || w.y < 0 || w.z < 0) continue;
                const int wx = wrap_index(x, sz.width, tr.wrap_s),
                          wy = wrap_index(y, sz.height, tr.wrap_t);
                if (wx != x && tr.wrap_s == Wrap::ClampToEdge) continue;
                if (wy != y && tr.wrap_t == Wrap::ClampToEdge) continue;
                per_texel(static_cast<int>(t), wx, wy, q, glm::vec2(x, y));
            }
    }
}

glm::vec3 composite(const LinearImage& detail, const glm::vec2& st, const glm::vec3& under) {
    const glm::vec4 d = bilinear(detail, st, Wrap::ClampToEdge, Wrap::ClampToEdge);
    return glm::vec3(d) + (1.0f - d.a) * under;
}

std::uint32_t hash32(std::uint32_t x) {
    x ^= x >> 16;
    x *= 0x7feb352dU;
    x ^= x >> 15;
    x *= 0x846ca68bU;
    x ^= x >> 16;
    return x;
}

// Triangles binned by their texel-space bounds (unwrapped: an island shifted by whole tiles keeps
// its shift), per image, to find the face under a point of a texture.
class UvGrid {
  public:
    explicit UvGrid(const Model& model) : model_(&model) {
        for (std::size_t t = 0; t < model.triangles.size(); ++t) {
            const Triangle& tr = model.triangles[t];
            if (tr.image < 0) continue;
            glm::vec2 lo, hi;
            bounds(static_cast<int>(t), &lo, &hi);
            for (long long cy = cell(lo.y); cy <= cell(hi.y); ++cy)
                for (long long cx = cell(lo.x); cx <= cell(hi.x); ++cx)
                    bins_[key(tr.image, cx, cy)].push_back(static_cast<int>(t));
        }
    }
    // The face of `image` whose texel-space triangle contains `xy`, nearest in space to `near`
    // (a point on the face a sample started from), with its barycentrics; -1 if none.
    int find(int image, const glm::vec2& xy, const glm::vec3& near, glm::vec3* bary) const {
        const auto it = bins_.find(key(image, cell(xy.x), cell(xy.y)));
        if (it == bins_.end()) return -1;
        int best = -1;
        float best_d = std::numeric_limits<float>::max();
        for (int t : it->second) {
            const Triangle& tr = model_->triangles[static_cast<std::size_t>(t)];
            const glm::vec2 s(model_->image_sizes[static_cast<std::size_t>(image)].width,
                              model_->image_sizes[static_cast<std::size_t>(image)].height);
            glm::vec3 w;
            if (!barycentric(tr.uv[0] * s, tr.uv[1] * s, tr.uv[2] * s, xy, &w)) continue;
            if (w.x < 0 || w.y < 0 || w.z < 0) continue;
            const glm::vec3 p = w.x * tr.p[0] + w.y * tr.p[1] + w.z * tr.p[2];
            const float d = glm::length(p - near);
            if (d < best_d) best = t, best_d = d, *bary = w;
        }
        return best;
    }

  private:
    static constexpr float kCell = 16.0f;  // texels
    static long long cell(float v) { return static_cast<long long>(std::floor(v / kCell)); }
    static long long key(int image, long long cx, long long cy) {
        return (static_cast<long long>(image) << 48) ^ ((cx & 0xFFFFFF) << 24) ^ (cy & 0xFFFFFF);
    }
    void bounds(int t, glm::vec2* lo, glm::vec2* hi) const {
        const Triangle& tr = model_->triangles[static_cast<std::size_t>(t)];
        const ImageSize sz = model_->image_sizes[static_cast<std::size_t>(tr.image)];
        const glm::vec2 s(sz.width, sz.height);
        *lo = glm::min(tr.uv[0] * s, glm::min(tr.uv[1] * s, tr.uv[2] * s));
        *hi = glm::max(tr.uv[0] * s, glm::max(tr.uv[1] * s, tr.uv[2] * s));
    }
    const Model* model_;
    std::unordered_map<long long, std::vector<int>> bins_;
};

}  // namespace

int wrap_index(int i, int n, Wrap w) {
    switch (w) {
        case Wrap::Repeat:
            return ((i % n) + n) % n;
        case Wrap::ClampToEdge:
            return std::clamp(i, 0, n - 1);
        case Wrap::MirroredRepeat: {
            const int m = ((i % (2 * n)) + 2 * n) % (2 * n);
            return m < n ? m : 2 * n - 1 - m;
        }
    }
    return 0;
}

LinearImage to_linear(const Image& image, bool colour, bool premultiply) {
    LinearImage out;
    out.width = image.width;
    out.height = image.height;
    const std::size_t n = static_cast<std::size_t>(image.width) * image.height;
    out.px.resize(n);
    const bool srgb = colour && image.encoding == Encoding::SRGB && image.type != PixelType::F32;
    const bool has_alpha = image.channels == 2 || image.channels == 4;
    const int colour_channels = image.channels >= 3 ? 3 : 1;
    // 8-bit sRGB through a table: the big textures decode in a blink.
    float lut[256];
    for (int v = 0; v < 256; ++v) lut[v] = srgb ? srgb_to_linear(v / 255.0f) : v / 255.0f;
    for (std::size_t i = 0; i < n; ++i) {
        glm::vec4 p;
        for (int c = 0; c < 3; ++c) {
            const int ch = std::min(c, colour_channels - 1);
            if (image.type == PixelType::U8) {
                p[c] = lut[image.pixels[i * static_cast<std::size_t>(image.channels) +
                                        static_cast<std::size_t>(ch)]];
            } else {
                const float v = raw(image, i, ch);
                p[c] = srgb ? srgb_to_linear(v) : v;
            }
        }
        p.a = has_alpha ? raw(image, i, image.channels - 1) : 1.0f;
        if (premultiply) p = glm::vec4(glm::vec3(p) * p.a, p.a);
        out.px[i] = p;
    }
    return out;
}

glm::vec4 bilinear(const LinearImage& img, glm::vec2 uv, Wrap wrap_s, Wrap wrap_t) {
    const float x = uv.x * static_cast<float>(img.width) - 0.5f,
                y = uv.y * static_cast<float>(img.height) - 0.5f;
    const float fx = std::floor(x), fy = std::floor(y);
    const int x0 = static_cast<int>(fx), y0 = static_cast<int>(fy);
    const float tx = x - fx, ty = y - fy;
    const int xa = wrap_index(x0, img.width, wrap_s), xb = wrap_index(x0 + 1, img.width, wrap_s);
    const int ya = wrap_index(y0, img.height, wrap_t), yb = wrap_index(y0 + 1, img.height, wrap_t);
    const glm::vec4 top = img.at(xa, ya) * (1.0f - tx) + img.at(xb, ya) * tx;
    const glm::vec4 bottom = img.at(xa, yb) * (1.0f - tx) + img.at(xb, yb) * tx;
    return top * (1.0f - ty) + bottom * ty;
}

Model model_from_scene(const Scene& scene, Channel channel) {
    Model m;
    m.image_sizes = scene.image_sizes;
    for (const Primitive& prim : scene.primitives) {
        const Material* mat = prim.material >= 0 &&
                                      static_cast<std::size_t>(prim.material) < scene.materials.size()
                                  ? &scene.materials[static_cast<std::size_t>(prim.material)]
                                  : nullptr;
        const TextureBinding* b = mat ? &mat->channels[static_cast<int>(channel)] : nullptr;
        const bool textured = b && b->image >= 0 &&
                              static_cast<std::size_t>(b->image) < scene.image_sizes.size() &&
                              b->uv_set >= 0 &&
                              static_cast<std::size_t>(b->uv_set) < prim.uv_sets.size();
        for (std::size_t i = 0; i + 2 < prim.indices.size(); i += 3) {
            Triangle t;
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t v = prim.indices[i + static_cast<std::size_t>(k)];
                t.p[k] = prim.positions[v];
                t.uv[k] = textured ? glm::vec2(b->uv_transform *
                                               glm::vec3(prim.uv_sets[static_cast<std::size_t>(
                                                             b->uv_set)][v],
                                                         1.0f))
                                   : glm::vec2(0.0f);
            }
            if (textured) {
                t.image = b->image;
                t.wrap_s = b->wrap_s;
                t.wrap_t = b->wrap_t;
            }
            m.triangles.push_back(t);
        }
    }
    return m;
}

Projector::Projector(const Model& model, const Box& box) : box_(box), model_(&model) {
    box_from_world_ = glm::transpose(glm::mat3_cast(glm::normalize(box.rotation)));
    const glm::vec3 half = box.size * 0.5f;
    eps_ = 1e-4f * std::max({box.size.x, box.size.y, box.size.z});
    const std::size_t n = model.triangles.size();
    facing_.resize(n);
    box_corners_.resize(n);
    std::vector<int> overlapping;
    for (std::size_t t = 0; t < n; ++t) {
        const Triangle& tr = model.triangles[t];
        for (int k = 0; k < 3; ++k) box_corners_[t][static_cast<std::size_t>(k)] = to_box(tr.p[k]);
        const glm::vec3 normal = glm::cross(tr.p[1] - tr.p[0], tr.p[2] - tr.p[0]);
        facing_[t] = glm::dot(box_from_world_ * normal, glm::vec3(0, 0, 1)) > 0.0f;
        const auto& c = box_corners_[t];
        const glm::vec3 lo = glm::min(c[0], glm::min(c[1], c[2])),
                        hi = glm::max(c[0], glm::max(c[1], c[2]));
        if (glm::any(glm::greaterThan(lo, half)) || glm::any(glm::lessThan(hi, -half))) continue;
        overlapping.push_back(static_cast<int>(t));
    }
    grid_ = std::clamp(static_cast<int>(std::sqrt(static_cast<double>(overlapping.size()))), 1, 128);
    cell_ = glm::vec2(box.size.x, box.size.y) / static_cast<float>(grid_);
    bins_.assign(static_cast<std::size_t>(grid_) * grid_, {});
    for (int t : overlapping) {
        const auto& c = box_corners_[static_cast<std::size_t>(t)];
        const glm::vec2 lo = glm::min(glm::vec2(c[0]), glm::min(glm::vec2(c[1]), glm::vec2(c[2])));
        const glm::vec2 hi = glm::max(glm::vec2(c[0]), glm::max(glm::vec2(c[1]), glm::vec2(c[2])));
        const glm::vec2 h2(half.x, half.y);
        const int gx0 = std::clamp(static_cast<int>(std::floor((lo.x + h2.x) / cell_.x)), 0, grid_ - 1);
        const int gx1 = std::clamp(static_cast<int>(std::floor((hi.x + h2.x) / cell_.x)), 0, grid_ - 1);
        const int gy0 = std::clamp(static_cast<int>(std::floor((lo.y + h2.y) / cell_.y)), 0, grid_ - 1);
        const int gy1 = std::clamp(static_cast<int>(std::floor((hi.y + h2.y) / cell_.y)), 0, grid_ - 1);
        for (int gy = gy0; gy <= gy1; ++gy)
            for (int gx = gx0; gx <= gx1; ++gx)
                bins_[static_cast<std::size_t>(gy) * grid_ + gx].push_back(t);
    }
}

glm::vec3 Projector::to_box(const glm::vec3& p_world) const {
    return box_from_world_ * (p_world - box_.center);
}

bool Projector::inside(const glm::vec3& p) const {
    const glm::vec3 h = box_.size * 0.5f;
    return std::fabs(p.x) <= h.x && std::fabs(p.y) <= h.y && std::fabs(p.z) <= h.z;
}

glm::vec2 Projector::st(const glm::vec3& p) const {
    return {p.x / box_.size.x + 0.5f, 0.5f - p.y / box_.size.y};
}

bool Projector::first_hit(const glm::vec3& p, int triangle) const {
    const glm::vec3 half = box_.size * 0.5f;
    const int gx = std::clamp(static_cast<int>(std::floor((p.x + half.x) / cell_.x)), 0, grid_ - 1);
    const int gy = std::clamp(static_cast<int>(std::floor((p.y + half.y) / cell_.y)), 0, grid_ - 1);
    const glm::vec2 q(p);
    for (int t : bins_[static_cast<std::size_t>(gy) * grid_ + gx]) {
        if (t == triangle) continue;
        const auto& c = box_corners_[static_cast<std::size_t>(t)];
        glm::vec3 w;
        if (!barycentric(glm::vec2(c[0]), glm::vec2(c[1]), glm::vec2(c[2]), q, &w)) continue;
        if (w.x < 0 || w.y < 0 || w.z < 0) continue;
        const float z = w.x * c[0].z + w.y * c[1].z + w.z * c[2].z;
        if (z > p.z + eps_ && z <= half.z) return false;
    }
    return true;
}

float texel_density(const Model& model, const Projector& projector) {
    double uv_area = 0.0, area = 0.0;
    for (std::size_t t = 0; t < model.triangles.size(); ++t) {
        const Triangle& tr = model.triangles[t];
        if (tr.image < 0 || !projector.facing(static_cast<int>(t))) continue;
        const glm::vec3 centroid = (tr.p[0] + tr.p[1] + tr.p[2]) / 3.0f;
        if (!projector.inside(projector.to_box(centroid))) continue;
        const ImageSize sz = model.image_sizes[static_cast<std::size_t>(tr.image)];
        const glm::vec2 s(sz.width, sz.height);
        uv_area += 0.5 * static_cast<double>(std::fabs(edge(tr.uv[0] * s, tr.uv[1] * s, tr.uv[2] * s)));
        area += 0.5 * static_cast<double>(glm::length(glm::cross(tr.p[1] - tr.p[0], tr.p[2] - tr.p[0])));
    }
    return area > 0.0 ? static_cast<float>(std::sqrt(uv_area / area)) : 0.0f;
}

std::vector<View> judge_views(const Box& box, float density) {
    std::vector<View> views;
    const auto make = [&](const std::string& name, const glm::quat& turn) {
        View v;
        v.name = name;
        v.frame.center = box.center;
        v.frame.rotation = glm::normalize(box.rotation) * turn;
        // The box's outline in the view: its eight corners turned into view space.
        const glm::mat3 view_from_box = glm::transpose(glm::mat3_cast(turn));
        glm::vec2 ext(0.0f);
        for (int k = 0; k < 8; ++k) {
            const glm::vec3 c((k & 1) ? 0.5f : -0.5f, (k & 2) ? 0.5f : -0.5f,
                              (k & 4) ? 0.5f : -0.5f);
            const glm::vec3 p = view_from_box * (c * box.size);
            ext = glm::max(ext, 2.0f * glm::abs(glm::vec2(p)));
        }
        if (name == "projector") ext = glm::vec2(box.size.x, box.size.y);
        v.width = std::max(8, static_cast<int>(std::ceil(ext.x * density)));
        v.height = std::max(8, static_cast<int>(std::ceil(ext.y * density)));
        // Whole pixels of 1 / density each.
        v.frame.size = glm::vec3(v.width / density, v.height / density, box.size.z);
        views.push_back(v);
    };
    const float a = glm::radians(35.0f);
    make("projector", glm::quat(1, 0, 0, 0));
    make("tilt-x35", glm::angleAxis(a, glm::vec3(1, 0, 0)));
    make("turn-y35", glm::angleAxis(a, glm::vec3(0, 1, 0)));
    return views;
}

StampedTexels::StampedTexels(const Model& model, const Projector& projector) : model_(&model) {
    owners_.resize(model.image_sizes.size());
    for_each_candidate_texel(
        model, projector, [&](int t, int wx, int wy, const glm::vec2* q, glm::vec2 xy) {
            const Triangle& tr = model.triangles[static_cast<std::size_t>(t)];
            glm::vec3 w;
            barycentric(q[0], q[1], q[2], xy + 0.5f, &w);
            const glm::vec3 p = w.x * tr.p[0] + w.y * tr.p[1] + w.z * tr.p[2];
            if (!projector.stamps(p, t)) return;
            const float texel_world =
                std::sqrt(glm::length(glm::cross(tr.p[1] - tr.p[0], tr.p[2] - tr.p[0])) /
                          std::max(1e-30f, std::fabs(edge(q[0], q[1], q[2]))));
            auto& map = owners_[static_cast<std::size_t>(tr.image)];
            const std::size_t i = static_cast<std::size_t>(wy) *
                                      static_cast<std::size_t>(
                                          model.image_sizes[static_cast<std::size_t>(tr.image)].width) +
                                  static_cast<std::size_t>(wx);
            const auto it = map.find(i);
            if (it == map.end())
                map.emplace(i, Owner{p, false});
            else if (glm::length(it->second.p - p) > texel_world)
                it->second.contested = true;
        });
}

bool StampedTexels::foreign(int triangle, const glm::vec2& uv) const {
    const Triangle& tr = model_->triangles[static_cast<std::size_t>(triangle)];
    if (tr.image < 0) return false;
    const auto& map = owners_[static_cast<std::size_t>(tr.image)];
    if (map.empty()) return false;
    const ImageSize sz = model_->image_sizes[static_cast<std::size_t>(tr.image)];
    const glm::vec2 s(sz.width, sz.height);
    const glm::vec2 q[3] = {tr.uv[0] * s, tr.uv[1] * s, tr.uv[2] * s};
    const float texel_world =
        std::sqrt(glm::length(glm::cross(tr.p[1] - tr.p[0], tr.p[2] - tr.p[0])) /
                  std::max(1e-30f, std::fabs(edge(q[0], q[1], q[2]))));
    const int x0 = static_cast<int>(std::floor(uv.x * s.x - 0.5f)),
              y0 = static_cast<int>(std::floor(uv.y * s.y - 0.5f));
    for (int k = 0; k < 4; ++k) {
        const int x = x0 + (k & 1), y = y0 + (k >> 1);
        const std::size_t i =
            static_cast<std::size_t>(wrap_index(y, sz.height, tr.wrap_t)) *
                static_cast<std::size_t>(sz.width) +
            static_cast<std::size_t>(wrap_index(x, sz.width, tr.wrap_s));
        const auto it = map.find(i);
        if (it == map.end()) continue;
        if (it->second.contested) return true;
        glm::vec3 w;
        if (!barycentric(q[0], q[1], q[2], glm::vec2(x + 0.5f, y + 0.5f), &w)) return true;
        const glm::vec3 p = w.x * tr.p[0] + w.y * tr.p[1] + w.z * tr.p[2];
        if (glm::length(p - it->second.p) > 2.0f * texel_world) return true;
    }
    return false;
}

std::size_t StampedTexels::stamped() const {
    std::size_t n = 0;
    for (const auto& m : owners_) n += m.size();
    return n;
}

std::size_t StampedTexels::contested() const {
    std::size_t n = 0;
    for (const auto& m : owners_)
        for (const auto& e : m) n += e.second.contested ? 1 : 0;
    return n;
}

ViewGeometry prepare_view(const Model& model, const std::vector<LinearImage>& sources,
                          const Projector& projector, const View& view, int ss,
                          const StampedTexels* stamped) {
    ViewGeometry g;
    g.view = view;
    g.ss = ss;
    const int W = view.width, H = view.height;
    const std::size_t n = static_cast<std::size_t>(W) * H;
    const SampleGrid centre = raster_view(model, view, W, H);
    g.centre_tri = centre.tri;
    g.centre_uv.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const int t = centre.tri[i];
        if (t < 0) continue;
        const Triangle& tr = model.triangles[static_cast<std::size_t>(t)];
        const glm::vec3& w = centre.bary[i];
        g.centre_uv[i] = w.x * tr.uv[0] + w.y * tr.uv[1] + w.z * tr.uv[2];
    }
    const SampleGrid sub = raster_view(model, view, W * ss, H * ss);
    const std::size_t per = static_cast<std::size_t>(ss) * ss;
    g.object.assign(n, false);
    g.sample_original.assign(n * per, glm::vec3(0.0f));
    g.sample_stamped.assign(n * per, 0);
    g.sample_st.assign(n * per, glm::vec2(0.0f));
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            const std::size_t pix = static_cast<std::size_t>(y) * W + x;
            bool all = centre.tri[pix] >= 0;
            for (int sy = 0; sy < ss; ++sy)
                for (int sx = 0; sx < ss; ++sx) {
                    const std::size_t si =
                        static_cast<std::size_t>(y * ss + sy) * (static_cast<std::size_t>(W) * ss) +
                        static_cast<std::size_t>(x * ss + sx);
                    const std::size_t k = pix * per + static_cast<std::size_t>(sy * ss + sx);
                    const int t = sub.tri[si];
                    if (t < 0) {
                        all = false;
                        continue;
                    }
                    const Triangle& tr = model.triangles[static_cast<std::size_t>(t)];
                    const glm::vec3& w = sub.bary[si];
                    const glm::vec2 uv = w.x * tr.uv[0] + w.y * tr.uv[1] + w.z * tr.uv[2];
                    const glm::vec3 p = w.x * tr.p[0] + w.y * tr.p[1] + w.z * tr.p[2];
                    g.sample_original[k] = original_at(model, sources, t, uv);
                    if (tr.image >= 0 && projector.stamps(p, t)) {
                        g.sample_stamped[k] = 1;
                        g.sample_st[k] = projector.st(projector.to_box(p));
                    }
                }
            if (all && stamped && stamped->foreign(centre.tri[pix], g.centre_uv[pix])) {
                all = false;
                ++g.shared_pixels;
            }
            g.object[pix] = all;
        }
    return g;
}

Render render_reference(const ViewGeometry& g, const LinearImage& detail) {
    Render r;
    r.width = g.view.width;
    r.height = g.view.height;
    const std::size_t n = static_cast<std::size_t>(r.width) * r.height;
    const std::size_t per = static_cast<std::size_t>(g.ss) * g.ss;
    r.px.assign(n, glm::vec3(0.0f));
    for (std::size_t i = 0; i < n; ++i) {
        glm::vec3 acc(0.0f);
        for (std::size_t k = i * per; k < (i + 1) * per; ++k)
            acc += g.sample_stamped[k] ? composite(detail, g.sample_st[k], g.sample_original[k])
                                       : g.sample_original[k];
        r.px[i] = acc / static_cast<float>(per);
    }
    return r;
}

Render render_textures(const ViewGeometry& g, const Model& model,
                       const std::vector<LinearImage>& textures) {
    Render r;
    r.width = g.view.width;
    r.height = g.view.height;
    const std::size_t n = static_cast<std::size_t>(r.width) * r.height;
    r.px.assign(n, glm::vec3(0.0f));
    for (std::size_t i = 0; i < n; ++i)
        if (g.centre_tri[i] >= 0)
            r.px[i] = original_at(model, textures, g.centre_tri[i], g.centre_uv[i]);
    return r;
}

Render render_textures(const ViewGeometry& g, const Model& model,
                       const std::vector<Image>& textures) {
    Render r;
    r.width = g.view.width;
    r.height = g.view.height;
    const std::size_t n = static_cast<std::size_t>(r.width) * r.height;
    r.px.assign(n, glm::vec3(0.0f));
    for (std::size_t i = 0; i < n; ++i) {
        const int t = g.centre_tri[i];
        if (t < 0) continue;
        const Triangle& tr = model.triangles[static_cast<std::size_t>(t)];
        if (tr.image < 0 || textures[static_cast<std::size_t>(tr.image)].pixels.empty()) {
            r.px[i] = glm::vec3(0.5f);
            continue;
        }
        const Image& img = textures[static_cast<std::size_t>(tr.image)];
        const float x = g.centre_uv[i].x * static_cast<float>(img.width) - 0.5f,
                    y = g.centre_uv[i].y * static_cast<float>(img.height) - 0.5f;
        const float fx = std::floor(x), fy = std::floor(y);
        const int x0 = static_cast<int>(fx), y0 = static_cast<int>(fy);
        const float tx = x - fx, ty = y - fy;
        const auto at = [&](int xx, int yy) {
            return texel_linear(img, static_cast<std::size_t>(wrap_index(yy, img.height, tr.wrap_t)) *
                                         static_cast<std::size_t>(img.width) +
                                     static_cast<std::size_t>(wrap_index(xx, img.width, tr.wrap_s)));
        };
        r.px[i] = (at(x0, y0) * (1.0f - tx) + at(x0 + 1, y0) * tx) * (1.0f - ty) +
                  (at(x0, y0 + 1) * (1.0f - tx) + at(x0 + 1, y0 + 1) * tx) * ty;
    }
    return r;
}

double psnr_from_mse(double mse) {
    if (mse <= 0.0) return kPsnrCap;
    return std::min(kPsnrCap, 10.0 * std::log10(1.0 / mse));
}

Score score(const ViewGeometry& g, const Render& reference, const Render& render) {
    Score s;
    double se = 0.0;
    std::size_t bad = 0;
    for (std::size_t i = 0; i < g.object.size(); ++i) {
        if (!g.object[i]) continue;
        float worst = 0.0f;
        for (int c = 0; c < 3; ++c) {
            const float d = linear_to_srgb(render.px[i][c]) - linear_to_srgb(reference.px[i][c]);
            se += static_cast<double>(d) * static_cast<double>(d);
            worst = std::max(worst, std::fabs(d));
        }
        if (worst > 0.1f) ++bad;
        ++s.pixels;
    }
    if (s.pixels == 0) return s;
    s.psnr = psnr_from_mse(se / (3.0 * static_cast<double>(s.pixels)));
    s.bad_share = static_cast<double>(bad) / static_cast<double>(s.pixels);
    return s;
}

Image to_srgb8(const Render& r) {
    Image img;
    img.width = r.width;
    img.height = r.height;
    img.channels = 4;
    img.pixels.resize(static_cast<std::size_t>(r.width) * r.height * 4);
    for (std::size_t i = 0; i < r.px.size(); ++i) {
        for (int c = 0; c < 3; ++c)
            img.pixels[i * 4 + static_cast<std::size_t>(c)] =
                static_cast<std::uint8_t>(std::lround(linear_to_srgb(r.px[i][c]) * 255.0f));
        img.pixels[i * 4 + 3] = 255;
    }
    return img;
}

BaselineBakes::BaselineBakes(const Model& model, const std::vector<Image>& sources,
                             const Projector& projector, int margin, unsigned seed)
    : sources_(&sources) {
    std::vector<std::vector<std::uint8_t>> point_changed(sources.size()),
        super_changed(sources.size());
    const auto mark = [&](std::vector<std::vector<std::uint8_t>>& changed, int image,
                          std::size_t i) {
        auto& ch = changed[static_cast<std::size_t>(image)];
        if (ch.empty())
            ch.assign(static_cast<std::size_t>(model.image_sizes[static_cast<std::size_t>(image)].width) *
                          static_cast<std::size_t>(model.image_sizes[static_cast<std::size_t>(image)].height),
                      0);
        ch[i] = 1;
    };
    const UvGrid uv_grid(model);
    const glm::vec2 none(std::numeric_limits<float>::quiet_NaN());
    for_each_candidate_texel(
        model, projector, [&](int t, int wx, int wy, const glm::vec2* q, glm::vec2 xy) {
            const Triangle& tr = model.triangles[static_cast<std::size_t>(t)];
            const std::size_t i =
                static_cast<std::size_t>(wy) *
                    static_cast<std::size_t>(model.image_sizes[static_cast<std::size_t>(tr.image)].width) +
                static_cast<std::size_t>(wx);
            // Point: the face point at the texel centre.
            glm::vec3 w;
            barycentric(q[0], q[1], q[2], xy + 0.5f, &w);
            const glm::vec3 pc = w.x * tr.p[0] + w.y * tr.p[1] + w.z * tr.p[2];
            if (projector.stamps(pc, t)) {
                point_.push_back({tr.image, i, projector.st(projector.to_box(pc))});
                mark(point_changed, tr.image, i);
            }
            // Supersampled: 16 jittered samples over the texel's square.
            // One texel's length on this face in scene units.
            const float texel_world =
                std::sqrt(glm::length(glm::cross(tr.p[1] - tr.p[0], tr.p[2] - tr.p[0])) /
                          std::max(1e-30f, std::fabs(edge(q[0], q[1], q[2]))));
            const std::size_t first = super_st_.size();
            bool any = false;
            std::uint32_t h = hash32(static_cast<std::uint32_t>(i) * 2654435761U ^ seed);
            for (int sy = 0; sy < 4; ++sy)
                for (int sx = 0; sx < 4; ++sx) {
                    h = hash32(h + 0x9e3779b9U);
                    const float jx = static_cast<float>(h & 0xFFFF) / 65536.0f,
                                jy = static_cast<float>(h >> 16) / 65536.0f;
                    const glm::vec2 c = xy + glm::vec2((sx + jx) / 4.0f, (sy + jy) / 4.0f);
                    // The sample lands on the face under it (this one, or the neighbour its
                    // square reaches into, as a bake that ray-casts each sample finds it); only
                    // where no face is under it, on this face's plane extended.
                    barycentric(q[0], q[1], q[2], c, &w);
                    glm::vec3 p = w.x * tr.p[0] + w.y * tr.p[1] + w.z * tr.p[2];
                    int on = t;
                    if (w.x < 0 || w.y < 0 || w.z < 0) {
                        glm::vec3 wn;
                        const int f = uv_grid.find(tr.image, c, p, &wn);
                        if (f >= 0) {
                            const Triangle& nt = model.triangles[static_cast<std::size_t>(f)];
                            const glm::vec3 pn = wn.x * nt.p[0] + wn.y * nt.p[1] + wn.z * nt.p[2];
                            // The same surface (a neighbour in the island), not a mirrored twin.
                            if (glm::length(pn - p) < 2.0f * texel_world) on = f, p = pn;
                        }
                    }
                    if (projector.stamps(p, on)) {
                        super_st_.push_back(projector.st(projector.to_box(p)));
                        any = true;
                    } else {
                        super_st_.push_back(none);
                    }
                }
            if (!any) {
                super_st_.resize(first);
                return;
            }
            super_.push_back({tr.image, i, first});
            mark(super_changed, tr.image, i);
        });
    point_pad_ = pad_plan(model, point_changed, margin);
    super_pad_ = pad_plan(model, super_changed, margin);
}

std::vector<Image> BaselineBakes::point(const LinearImage& detail) const {
    std::vector<Image> out = *sources_;
    for (const PointTexel& p : point_) {
        const Image& src = (*sources_)[static_cast<std::size_t>(p.image)];
        put_texel_linear(out[static_cast<std::size_t>(p.image)], p.index,
                         composite(detail, p.st, texel_linear(src, p.index)));
    }
    apply_pad(out, point_pad_);
    return out;
}

std::vector<Image> BaselineBakes::supersampled(const LinearImage& detail) const {
    std::vector<Image> out = *sources_;
    for (const SuperTexel& p : super_) {
        const glm::vec3 under = texel_linear((*sources_)[static_cast<std::size_t>(p.image)], p.index);
        glm::vec3 acc(0.0f);
        for (std::size_t k = p.first; k < p.first + 16; ++k)
            acc += std::isnan(super_st_[k].x) ? under : composite(detail, super_st_[k], under);
        put_texel_linear(out[static_cast<std::size_t>(p.image)], p.index, acc / 16.0f);
    }
    apply_pad(out, super_pad_);
    return out;
}

std::vector<Image> point_bake(const Model& model, const std::vector<Image>& sources,
                              const Projector& projector, const LinearImage& detail, int margin) {
    return BaselineBakes(model, sources, projector, margin).point(detail);
}

std::vector<Image> supersampled_bake(const Model& model, const std::vector<Image>& sources,
                                     const Projector& projector, const LinearImage& detail,
                                     int margin, unsigned seed) {
    return BaselineBakes(model, sources, projector, margin, seed).supersampled(detail);
}

namespace {

void put_rgba(Image& img, int x, int y, std::uint8_t r, std::uint8_t g, std::uint8_t b,
              std::uint8_t a) {
    std::uint8_t* p = img.pixels.data() + (static_cast<std::size_t>(y) * img.width + x) * 4;
    p[0] = r, p[1] = g, p[2] = b, p[3] = a;
}

Image blank(int n) {
    Image img;
    img.width = img.height = n;
    img.channels = 4;
    img.pixels.assign(static_cast<std::size_t>(n) * n * 4, 0);
    return img;
}

bool in_polygon(const std::vector<glm::vec2>& poly, glm::vec2 p) {
    bool in = false;
    for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
        const glm::vec2 a = poly[i], b = poly[j];
        if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x)
            in = !in;
    }
    return in;
}

// A 5 x 7 bitmap font: rows top to bottom, bit 4 the leftmost column.
struct Glyph {
    char c;
    std::uint8_t rows[7];
};
constexpr Glyph kFont[] = {
    {'T', {0x1F, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04}},
    {'E', {0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x1F}},
    {'X', {0x11, 0x11, 0x0A, 0x04, 0x0A, 0x11, 0x11}},
    {'S', {0x0F, 0x10, 0x10, 0x0E, 0x01, 0x01, 0x1E}},
    {'I', {0x0E, 0x04, 0x04, 0x04, 0x04, 0x04, 0x0E}},
    {'C', {0x0E, 0x11, 0x10, 0x10, 0x10, 0x11, 0x0E}},
    {'H', {0x11, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11}},
    {'0', {0x0E, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0E}},
    {'1', {0x04, 0x0C, 0x04, 0x04, 0x04, 0x04, 0x0E}},
    {'2', {0x0E, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1F}},
    {'3', {0x1F, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0E}},
    {'4', {0x02, 0x06, 0x0A, 0x12, 0x1F, 0x02, 0x02}},
    {'5', {0x1F, 0x10, 0x1E, 0x01, 0x01, 0x11, 0x0E}},
    {'6', {0x06, 0x08, 0x10, 0x1E, 0x11, 0x11, 0x0E}},
    {'7', {0x1F, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08}},
    {'8', {0x0E, 0x11, 0x11, 0x0E, 0x11, 0x11, 0x0E}},
    {'9', {0x0E, 0x11, 0x11, 0x0F, 0x01, 0x02, 0x0C}},
};

bool glyph_bit(char c, int col, int row) {
    for (const Glyph& g : kFont)
        if (g.c == c) return (g.rows[row] >> (4 - col)) & 1;
    return false;  // space and anything unknown
}

}  // namespace

Image bold_detail(int n) {
    Image img = blank(n);
    std::vector<glm::vec2> star;
    for (int k = 0; k < 10; ++k) {
        const float a = glm::radians(90.0f + 36.0f * static_cast<float>(k));
        const float r = (k % 2 == 0) ? 0.75f : 0.3f;
        star.emplace_back(r * std::cos(a), r * std::sin(a));
    }
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            // Centred coordinates, +y up, the disc's radius 0.9 of the half size.
            const glm::vec2 p(2.0f * (x + 0.5f) / n - 1.0f, 1.0f - 2.0f * (y + 0.5f) / n);
            const float r = glm::length(p);
            if (r > 0.9f) {
                put_rgba(img, x, y, 40, 70, 170, 0);
            } else if (r < 0.12f) {
                put_rgba(img, x, y, 200, 30, 30, 255);
            } else if (in_polygon(star, p)) {
                put_rgba(img, x, y, 250, 205, 40, 255);
            } else {
                put_rgba(img, x, y, 40, 70, 170, 255);
            }
        }
    return img;
}

Image fine_detail(int n, float stripe_px) {
    Image img = blank(n);
    const float fn = static_cast<float>(n);
    const std::string text = "TEXSTITCH 0123456789 ";
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            const float u = (x + 0.5f) / fn, v = (y + 0.5f) / fn;
            // Rings: 1.5-pixel dark lines every 5 pixels in a disc at the top.
            const float rp = std::hypot(x + 0.5f - 0.5f * fn, y + 0.5f - 0.27f * fn);
            if (rp < 0.25f * fn) {
                if (std::fmod(rp, 5.0f) < 1.5f)
                    put_rgba(img, x, y, 30, 30, 30, 255);
                else
                    put_rgba(img, x, y, 235, 235, 220, 255);
                continue;
            }
            // Text: 5 x 7 glyphs, one pixel per font pixel, on a yellow panel bottom left.
            if (u >= 0.04f && u < 0.48f && v >= 0.56f && v < 0.95f) {
                const int tx = x - static_cast<int>(0.04f * fn) - 1,
                          ty = y - static_cast<int>(0.56f * fn) - 1;
                const int line = ty / 9, row = ty % 9, ch = tx / 6, col = tx % 6;
                const char c = text[static_cast<std::size_t>(ch + 3 * line) % text.size()];
                const bool ink = tx >= 0 && ty >= 0 && row < 7 && col < 5 && glyph_bit(c, col, row);
                if (ink)
                    put_rgba(img, x, y, 10, 10, 10, 255);
                else
                    put_rgba(img, x, y, 250, 230, 120, 255);
                continue;
            }
            // Stripes `stripe_px` wide, half transparent, bottom right.
            if (u >= 0.52f && u < 0.96f && v >= 0.56f && v < 0.95f) {
                const bool odd = static_cast<int>(std::floor((x + 0.5f) / stripe_px)) % 2 != 0;
                if (odd)
                    put_rgba(img, x, y, 200, 40, 200, 200);
                else
                    put_rgba(img, x, y, 30, 160, 60, 200);
                continue;
            }
        }
    return img;
}

}  // namespace texstitch::test::judge
