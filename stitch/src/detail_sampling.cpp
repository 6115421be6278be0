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
    DetailPyramid::Level base;
    base.width = img.width;
    base.height = img.height;
    base.texels.resize(static_cast<std::size_t>(img.width) * img.height);
    const bool decode = as_colour && img.encoding == Encoding::SRGB;
    const std::size_t count = base.texels.size();
    for (std::size_t i = 0; i < count; ++i) {
        float v[4] = {0.0f, 0.0f, 0.0f, 1.0f};
        detail::read_pixel(img, i, decode, v);
        glm::vec4 rgba;
        switch (img.channels) {
            case 1: rgba = {v[0], v[0], v[0], 1.0f}; break;
            case 2: rgba = {v[0], v[0], v[0], v[1]}; break;
            case 3: rgba = {v[0], v[1], v[2], 1.0f}; break;
            default: rgba = {v[0], v[1], v[2], v[3]}; break;
        }
        rgba.a = std::fmin(std::fmax(rgba.a, 0.0f), 1.0f);
        base.texels[i] = glm::vec4(glm::vec3(rgba) * rgba.a, rgba.a);
    }
    d.levels.push_back(std::move(base));
    // Box-filtered pyramid down to 1x1; odd sizes fold their last row/column into the neighbour.
    while (d.levels.back().width > 1 || d.levels.back().height > 1) {
        const DetailPyramid::Level& prev = d.levels.back();
        DetailPyramid::Level next;
        next.width = std::max(1, prev.width / 2);
        next.height = std::max(1, prev.height / 2);
        next.texels.assign(static_cast<std::size_t>(next.width) * next.height, glm::vec4(0.0f));
        std::vector<float> weight(next.texels.size(), 0.0f);
        for (int y = 0; y < prev.height; ++y) {
            const int ny = std::min(y / 2, next.height - 1);
            for (int x = 0; x < prev.width; ++x) {
                const int nx = std::min(x / 2, next.width - 1);
                const std::size_t ni = static_cast<std::size_t>(ny) * next.width + nx;
                next.texels[ni] += prev.texels[static_cast<std::size_t>(y) * prev.width + x];
                weight[ni] += 1.0f;
            }
        }
        for (std::size_t i = 0; i < next.texels.size(); ++i) next.texels[i] /= weight[i];
        d.levels.push_back(std::move(next));
    }
    *out = std::move(d);
    return {};
}

namespace detail {

Footprint make_footprint(const glm::vec2& dx, const glm::vec2& dy, int levels) {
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
    glm::vec2 dir = std::fabs(b) > 1e-12f ? glm::vec2(b, mean + disc - a) : (a >= c ? glm::vec2(1, 0) : glm::vec2(0, 1));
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
    return fp;
}

namespace {

glm::vec4 bilinear(const DetailPyramid::Level& l, float px, float py) {
    // Pixel centres at +0.5; clamp to the edge.
    const float fx = std::fmin(std::fmax(px - 0.5f, 0.0f), static_cast<float>(l.width - 1));
    const float fy = std::fmin(std::fmax(py - 0.5f, 0.0f), static_cast<float>(l.height - 1));
    const int x0 = static_cast<int>(fx), y0 = static_cast<int>(fy);
    const int x1 = std::min(x0 + 1, l.width - 1), y1 = std::min(y0 + 1, l.height - 1);
    const float tx = fx - static_cast<float>(x0), ty = fy - static_cast<float>(y0);
    const glm::vec4* row0 = l.texels.data() + static_cast<std::size_t>(y0) * l.width;
    const glm::vec4* row1 = l.texels.data() + static_cast<std::size_t>(y1) * l.width;
    const glm::vec4 top = row0[x0] + (row0[x1] - row0[x0]) * tx;
    const glm::vec4 bottom = row1[x0] + (row1[x1] - row1[x0]) * tx;
    return top + (bottom - top) * ty;
}

glm::vec4 trilinear(const DetailPyramid& d, float level, float px, float py) {
    const int l0 = static_cast<int>(level);
    const float t = level - static_cast<float>(l0);
    auto at = [&](int li) {
        const DetailPyramid::Level& l = d.levels[static_cast<std::size_t>(li)];
        const float scale_x = static_cast<float>(l.width) / static_cast<float>(d.levels[0].width);
        const float scale_y = static_cast<float>(l.height) / static_cast<float>(d.levels[0].height);
        return bilinear(l, px * scale_x, py * scale_y);
    };
    const glm::vec4 a = at(l0);
    if (t <= 0.0f || l0 + 1 >= static_cast<int>(d.levels.size())) return a;
    return a + (at(l0 + 1) - a) * t;
}

}  // namespace

glm::vec4 sample_detail(const DetailPyramid& d, const Footprint& fp, float px, float py) {
    if (fp.taps <= 1 && fp.level <= 0.0f) return bilinear(d.levels[0], px, py);
    glm::vec4 sum(0.0f);
    const float offset0 = -0.5f * static_cast<float>(fp.taps - 1);
    for (int k = 0; k < fp.taps; ++k) {
        const float o = offset0 + static_cast<float>(k);
        sum += trilinear(d, fp.level, px + fp.step.x * o, py + fp.step.y * o);
    }
    return sum / static_cast<float>(fp.taps);
}

}  // namespace detail
}  // namespace texstitch
