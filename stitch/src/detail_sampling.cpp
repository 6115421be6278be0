#include "detail_sampling.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "pixel_codec.h"

namespace texstitch {

DetailPrepare detail_prepare_for(const StitchOptions& o) {
    DetailPrepare p;
    const MapKind kind = resolve_map_kind(o.source, o.target);
    if (o.target == Channel::Normal) {
        p.values = DetailValues::Normals;
        p.from_height = kind == MapKind::Height;
        p.bump_strength = o.bump_strength;
        p.directx = o.normal_directx;
    } else {
        p.values = is_colour_channel(o.target) ? DetailValues::Colour : DetailValues::Data;
    }
    return p;
}

std::string prepare_detail(const Image& img, bool as_colour, DetailPyramid* out) {
    DetailPrepare p;
    p.values = as_colour ? DetailValues::Colour : DetailValues::Data;
    return prepare_detail(img, p, out);
}

namespace {

// Raw values of pixel i as RGBA floats (grey expanded, alpha 1 when absent).
glm::vec4 read_rgba(const Image& img, std::size_t i, bool decode) {
    float v[4] = {0.0f, 0.0f, 0.0f, 1.0f};
    internal::read_pixel(img, i, decode, v);
    switch (img.channels) {
        case 1:
            return {v[0], v[0], v[0], 1.0f};
        case 2:
            return {v[0], v[0], v[0], v[1]};
        case 3:
            return {v[0], v[1], v[2], 1.0f};
        default:
            return {v[0], v[1], v[2], v[3]};
    }
}

// A normal-map component as a signed value: integer maps put flat at 128 (or 32768), so a
// painter's flat colour is exactly flat; float maps use 2v - 1.
float signed_component(float v, PixelType type) {
    switch (type) {
        case PixelType::U8:
            return std::clamp((std::round(v * 255.0f) - 128.0f) / 127.0f, -1.0f, 1.0f);
        case PixelType::U16:
            return std::clamp((std::round(v * 65535.0f) - 32768.0f) / 32767.0f, -1.0f, 1.0f);
        case PixelType::F32:
            return std::clamp(v * 2.0f - 1.0f, -1.0f, 1.0f);
    }
    return 0.0f;
}

// Bilinear coverage of `mask` at the centre of detail pixel (x, y) of a w x h detail.
float mask_at(const Image& mask, int x, int y, int w, int h) {
    const float mx = (static_cast<float>(x) + 0.5f) / static_cast<float>(w) * mask.width - 0.5f;
    const float my = (static_cast<float>(y) + 0.5f) / static_cast<float>(h) * mask.height - 0.5f;
    const float fx = std::clamp(mx, 0.0f, static_cast<float>(mask.width - 1));
    const float fy = std::clamp(my, 0.0f, static_cast<float>(mask.height - 1));
    const int x0 = static_cast<int>(fx), y0 = static_cast<int>(fy);
    const int x1 = std::min(x0 + 1, mask.width - 1), y1 = std::min(y0 + 1, mask.height - 1);
    const int c = (mask.channels == 2 || mask.channels == 4) ? mask.channels - 1 : 0;
    const auto value = [&](int px, int py) {
        float v[4] = {0.0f, 0.0f, 0.0f, 0.0f};
        internal::read_pixel(mask, static_cast<std::size_t>(py) * mask.width + px, false, v);
        return v[c];
    };
    const float tx = fx - static_cast<float>(x0), ty = fy - static_cast<float>(y0);
    const float top = value(x0, y0) + (value(x1, y0) - value(x0, y0)) * tx;
    const float bottom = value(x0, y1) + (value(x1, y1) - value(x0, y1)) * tx;
    return std::clamp(top + (bottom - top) * ty, 0.0f, 1.0f);
}

}  // namespace

std::string prepare_detail(const Image& img, const DetailPrepare& how, DetailPyramid* out) {
    std::string problem = validate_image(img);
    if (!problem.empty()) return "detail " + problem;
    if (how.mask && !(problem = validate_image(*how.mask)).empty()) return "mask " + problem;
    if (!(std::isfinite(how.bump_strength) && how.bump_strength >= 0.0f))
        return "the bump strength must be a finite number >= 0";
    DetailPyramid d;
    d.values = how.values;
    const bool decode = how.values == DetailValues::Colour && img.encoding == Encoding::SRGB;
    const auto quantise = [](const glm::vec4& v) {
        const glm::vec4 c = glm::clamp(v, 0.0f, 1.0f) * 65535.0f + 0.5f;
        return glm::u16vec4(c);
    };
    // Level 0 from the image; each next level a 2 x 2 box filter of the one before (computed in
    // float from the float level above, so rounding does not accumulate down the chain).
    const int W = img.width, H = img.height;
    std::vector<glm::vec4> level(static_cast<std::size_t>(W) * H);
    const bool from_height = how.values == DetailValues::Normals && how.from_height;
    std::vector<float> height(from_height ? level.size() : 0, 0.0f);
    for (std::size_t i = 0; i < height.size(); ++i) height[i] = read_rgba(img, i, false).r;
    // Slope of the height field per unit of height difference between neighbouring pixels, in
    // units of the stamp's width: white over black is bump_strength percent of the width.
    const float slope = how.bump_strength * 0.01f * static_cast<float>(W);
    for (int y = 0; y < H; ++y) {
        for (int x = 0; x < W; ++x) {
            const std::size_t i = static_cast<std::size_t>(y) * W + x;
            glm::vec4 rgba = read_rgba(img, i, decode);
            if (how.values == DetailValues::Normals) {
                glm::vec3 n;
                if (how.from_height) {
                    const auto h = [&](int px, int py) {
                        px = std::clamp(px, 0, W - 1);
                        py = std::clamp(py, 0, H - 1);
                        return height[static_cast<std::size_t>(py) * W + px];
                    };
                    const float gx = 0.5f * (h(x + 1, y) - h(x - 1, y));
                    const float gy = 0.5f * (h(x, y + 1) - h(x, y - 1));  // rows run down
                    n = glm::vec3(-slope * gx, slope * gy, 1.0f);
                } else {
                    n = glm::vec3(signed_component(rgba.r, img.type),
                                  signed_component(rgba.g, img.type),
                                  signed_component(rgba.b, img.type));
                    if (how.directx) n.y = -n.y;
                }
                const float len = glm::length(n);
                n = len > 1e-6f ? n / len : glm::vec3(0.0f, 0.0f, 1.0f);
                rgba = glm::vec4(n * 0.5f + 0.5f, rgba.a);
            }
            if (how.mask) rgba.a *= mask_at(*how.mask, x, y, W, H);
            for (int c = 0; c < 4; ++c)
                if (std::isnan(rgba[c])) rgba[c] = 0.0f;  // float files may hold NaNs
            rgba = glm::clamp(rgba, 0.0f, 1.0f);
            level[i] = glm::vec4(glm::vec3(rgba) * rgba.a, rgba.a);
        }
    }
    int w = img.width, h = img.height;
    for (;;) {
        DetailPyramid::Level out_level;
        out_level.width = w;
        out_level.height = h;
        out_level.texels.assign(level.size(), glm::u16vec4(0));
        for (std::size_t i = 0; i < level.size(); ++i) out_level.texels[i] = quantise(level[i]);
        d.levels.push_back(std::move(out_level));
        if (w == 1 && h == 1) break;
        // Odd sizes fold their last row/column into the neighbour.
        const int nw = std::max(1, w / 2), nh = std::max(1, h / 2);
        std::vector<glm::vec4> next(static_cast<std::size_t>(nw) * nh, glm::vec4(0.0f));
        std::vector<float> weight(next.size(), 0.0f);
        for (int y = 0; y < h; ++y) {
            const int ny = std::min(y / 2, nh - 1);
            for (int x = 0; x < w; ++x) {
                const std::size_t ni = static_cast<std::size_t>(ny) * nw + std::min(x / 2, nw - 1);
                next[ni] += level[static_cast<std::size_t>(y) * w + x];
                weight[ni] += 1.0f;
            }
        }
        for (std::size_t i = 0; i < next.size(); ++i) next[i] /= weight[i];
        level.swap(next);
        w = nw;
        h = nh;
    }
    *out = std::move(d);
    return {};
}

namespace internal {

Footprint make_footprint(const glm::vec2& dx, const glm::vec2& dy, const DetailPyramid& pyramid) {
    const int levels = static_cast<int>(pyramid.levels.size());
    Footprint fp;
    // Singular values of J = [dx dy] from the eigenvalues of J J^T.
    const float a = dx.x * dx.x + dy.x * dy.x;
    const float b = dx.x * dx.y + dy.x * dy.y;
    const float c = dx.y * dx.y + dy.y * dy.y;
    const float mean = 0.5f * (a + c);
    const float disc = std::sqrt(std::fmax(0.0f, 0.25f * (a - c) * (a - c) + b * b));
    const float major = std::sqrt(std::fmax(0.0f, mean + disc));
    const float minor = std::sqrt(std::fmax(0.0f, mean - disc));
    fp.major = major;
    if (!(major > 1.0f) || !std::isfinite(major)) return fp;  // magnification: bilinear
    // Direction of the major axis: eigenvector of J J^T for the larger eigenvalue.
    glm::vec2 dir = std::fabs(b) > 1e-12f ? glm::vec2(b, mean + disc - a)
                                          : (a >= c ? glm::vec2(1, 0) : glm::vec2(0, 1));
    dir = glm::normalize(dir);
    constexpr int kMaxTaps = 16;
    float width = std::fmax(minor, 1.0f);
    int taps = static_cast<int>(std::ceil(major / width));
    if (taps > kMaxTaps) {
        taps = kMaxTaps;
        width = major / kMaxTaps;
    }
    fp.taps = std::max(taps, 1);
    fp.level = std::fmin(std::log2(width), static_cast<float>(levels - 1));
    fp.step = dir * (major / static_cast<float>(fp.taps));
    fp.level0 = static_cast<int>(fp.level);
    fp.blend = fp.level - static_cast<float>(fp.level0);
    fp.level1 = std::min(fp.level0 + 1, levels - 1);
    if (fp.level1 == fp.level0) fp.blend = 0.0f;
    const DetailPyramid::Level& base = pyramid.levels[0];
    const auto scale = [&](int li) {
        const DetailPyramid::Level& l = pyramid.levels[static_cast<std::size_t>(li)];
        return glm::vec2(static_cast<float>(l.width) / static_cast<float>(base.width),
                         static_cast<float>(l.height) / static_cast<float>(base.height));
    };
    fp.scale0 = scale(fp.level0);
    fp.scale1 = scale(fp.level1);
    return fp;
}

namespace {

// Weight of tap k (offset k / n texels, k = -n..n) in the integral of the hat 1 - |x| against the
// linear interpolation of taps spaced 1/n: the integral of hat(x) * phi_k(x), phi_k the tap's own
// hat of radius 1/n. Both are piecewise linear, so Simpson's rule on each 1/n interval (where the
// product is a quadratic) is exact. The weights sum to 1.
float hat_tap_weight(int k, int n) {
    const double h = 1.0 / n, c = k * h;
    const auto hat = [](double x) { return std::fmax(0.0, 1.0 - std::fabs(x)); };
    const auto phi = [&](double x) { return std::fmax(0.0, 1.0 - std::fabs(x - c) / h); };
    double sum = 0.0;
    for (const double a : {c - h, c}) {
        const double b = a + h, m = 0.5 * (a + b);
        sum += (b - a) / 6.0 * (hat(a) * phi(a) + 4.0 * hat(m) * phi(m) + hat(b) * phi(b));
    }
    return static_cast<float>(sum);
}

}  // namespace

// g_k = sqrt(3) * (sqrt(3) - 2)^|k|, the inverse of the hat's Gram matrix (1/6, 2/3, 1/6),
// truncated at |k| = 3 and normalised so a constant stays constant.
const float kCrossWeights[kCrossReach + 1] = {
    static_cast<float>(1.7320508075688772 / 0.98601797), static_cast<float>(-0.4641016151377546 / 0.98601797),
    static_cast<float>(0.12435565298214105 / 0.98601797), static_cast<float>(-0.033320996790809 / 0.98601797)};

TexelFilter make_texel_filter(DetailFilter filter, const glm::vec2& dx, const glm::vec2& dy,
                              const DetailPyramid& pyramid) {
    TexelFilter f;
    const Footprint fp = make_footprint(dx, dy, pyramid);
    f.major = fp.major;
    if (filter == DetailFilter::Mipmap) {
        f.kind = fp.bilinear_only() ? TexelFilter::Kind::Bilinear : TexelFilter::Kind::Mip;
        f.mip = fp;
        return f;
    }
    // Up to one detail pixel per texel (within float rounding of an exact 1:1) the texel's
    // bilinear sample is the detail itself: nothing to integrate.
    if (filter == DetailFilter::Point || !(fp.major > 1.0f + 1e-3f) || !std::isfinite(fp.major))
        return f;
    const int levels = static_cast<int>(pyramid.levels.size());
    f.kind = TexelFilter::Kind::Taps;
    f.dx = dx;
    f.dy = dy;
    const float lx = glm::length(dx), ly = glm::length(dy);
    // The finest level whose pixels are at most half the footprint's longer side, so that taps
    // one level pixel apart (at most) need no more than 4 steps per texel along either axis.
    const bool sharp = filter == DetailFilter::Sharp;
    const float span = 0.5f * std::fmax(lx, ly);
    int level = span > 1.0f ? static_cast<int>(std::floor(std::log2(span))) : 0;
    level = std::clamp(level, 0, levels - 1);
    const DetailPyramid::Level& base = pyramid.levels[0];
    const DetailPyramid::Level& l = pyramid.levels[static_cast<std::size_t>(level)];
    f.level = level;
    f.scale = glm::vec2(static_cast<float>(l.width) / static_cast<float>(base.width),
                        static_cast<float>(l.height) / static_cast<float>(base.height));
    const float pixel = static_cast<float>(1 << level);  // level pixel in level-0 pixels
    const auto steps = [&](float len, int most) {
        return std::clamp(static_cast<int>(std::ceil(len / pixel - 1e-4f)), 1, most);
    };
    if (sharp) {
        f.cross = true;
        const int mx = std::max(2, steps(lx, (TexelFilter::kMaxTaps - 1) / 2));
        const int my = std::max(2, steps(ly, (TexelFilter::kMaxTaps - 1) / 2));
        f.nx = 2 * mx + 1;
        f.ny = 2 * my + 1;
        for (int k = -mx; k <= mx; ++k) {
            f.ox[k + mx] = static_cast<float>(k) / static_cast<float>(mx);
            f.wx[k + mx] = hat_tap_weight(k, mx);
        }
        for (int k = -my; k <= my; ++k) {
            f.oy[k + my] = static_cast<float>(k) / static_cast<float>(my);
            f.wy[k + my] = hat_tap_weight(k, my);
        }
    } else {
        // Two taps a level pixel: the midpoint rule on the bilinear detail is then within
        // a fraction of a percent of the exact mean (exact on a ramp across the footprint).
        f.nx = steps(2.0f * lx, TexelFilter::kMaxTaps);
        f.ny = steps(2.0f * ly, TexelFilter::kMaxTaps);
        for (int i = 0; i < f.nx; ++i) {
            f.ox[i] = (static_cast<float>(i) + 0.5f) / static_cast<float>(f.nx) - 0.5f;
            f.wx[i] = 1.0f / static_cast<float>(f.nx);
        }
        for (int j = 0; j < f.ny; ++j) {
            f.oy[j] = (static_cast<float>(j) + 0.5f) / static_cast<float>(f.ny) - 0.5f;
            f.wy[j] = 1.0f / static_cast<float>(f.ny);
        }
    }
    return f;
}

}  // namespace internal
}  // namespace texstitch
