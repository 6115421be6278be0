#include "detail_sampling.h"

#include <algorithm>
#include <cmath>

#include "pixel_codec.h"

namespace texstitch {

std::string prepare_detail(const Image& img, bool as_colour, DetailPyramid* out) {
    const std::string problem = validate_image(img);
    if (!problem.empty()) return "detail " + problem;
    DetailPyramid d;
    d.as_colour = as_colour;
    const bool decode = as_colour && img.encoding == Encoding::SRGB;
    const auto quantise = [](const glm::vec4& v) {
        const glm::vec4 c = glm::clamp(v, 0.0f, 1.0f) * 65535.0f + 0.5f;
        return glm::u16vec4(c);
    };
    // Level 0 from the image; each next level a 2 x 2 box filter of the one before (computed in
    // float from the float level above, so rounding does not accumulate down the chain).
    std::vector<glm::vec4> level(static_cast<std::size_t>(img.width) * img.height);
    for (std::size_t i = 0; i < level.size(); ++i) {
        float v[4] = {0.0f, 0.0f, 0.0f, 1.0f};
        detail::read_pixel(img, i, decode, v);
        glm::vec4 rgba;
        switch (img.channels) {
            case 1:
                rgba = {v[0], v[0], v[0], 1.0f};
                break;
            case 2:
                rgba = {v[0], v[0], v[0], v[1]};
                break;
            case 3:
                rgba = {v[0], v[1], v[2], 1.0f};
                break;
            default:
                rgba = {v[0], v[1], v[2], v[3]};
                break;
        }
        rgba = glm::clamp(rgba, 0.0f, 1.0f);
        level[i] = glm::vec4(glm::vec3(rgba) * rgba.a, rgba.a);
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

namespace detail {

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

}  // namespace detail
}  // namespace texstitch
