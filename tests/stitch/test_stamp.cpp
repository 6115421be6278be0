// Steps 5 and 6, the texel loop (stamp.*): what decides the coverage of each texel.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "support/scenes.h"
#include "texstitch/stitch.h"

namespace texstitch {
namespace {

using test::box_at;
using test::layer;

TEST(stamp, opacity_angle_fade_and_depth_fade_scale_coverage) {
    Scene scene = test::scene_of({test::unit_quad()}, 8, 8);
    Stitcher stitcher(scene);
    Image white = test::gradient_image(4, 4);
    for (std::size_t i = 0; i < 4 * 4 * 4; ++i)
        reinterpret_cast<float*>(white.pixels.data())[i] = 1.0f;
    DetailPyramid d;
    ASSERT_EQ(prepare_detail(white, true, &d), "");
    auto run = [&](StitchOptions o, Box b) {
        Image t = test::gradient_image(8, 8);
        std::fill(t.pixels.begin(), t.pixels.end(), 0);
        std::vector<Image> images{t};
        stitcher.apply(images, {layer(d, b, o)});
        return test::f32_at(images[0], 4, 4, 0);
    };
    StitchOptions o;
    o.opacity = 0.25f;
    EXPECT_NEAR(run(o, box_at({0, 0, 0}, {1, 1, 0.2f})), 0.25f, 1e-6f);
    // Surface tilted 60 degrees from the box axis: fade from 45 (full) to 75 (none) gives the
    // smoothstep of (cos60 - cos75) / (cos45 - cos75).
    StitchOptions fade;
    fade.angle_fade_start = 45.0f;
    fade.angle_fade_end = 75.0f;
    const glm::quat tilt = glm::angleAxis(glm::radians(60.0f), glm::vec3(0, 1, 0));
    const float t = (0.5f - std::cos(glm::radians(75.0f))) /
                    (std::cos(glm::radians(45.0f)) - std::cos(glm::radians(75.0f)));
    EXPECT_NEAR(run(fade, box_at({0, 0, 0}, {3, 3, 3}, tilt)), t * t * (3 - 2 * t), 1e-4f);
    // Depth fade over the back half: the quad at box z = -0.25 of depth 1 (a quarter from the
    // back face) gets half coverage.
    StitchOptions depth;
    depth.depth_fade = 0.5f;
    EXPECT_NEAR(run(depth, box_at({0, 0, 0.25f}, {1, 1, 1})), 0.5f, 1e-5f);
}

// The edge case of issue 11: a 1x1 quad with identity UVs, a black 256^2 sRGB texture, a 640^2
// detail black left of pixel 333 and white from it on (an edge at 333 / 2.5 = 133.2 texels),
// the box exactly over the quad, no occlusion. Row 128, texels 131..136.
std::array<int, 6> edge_row(DetailFilter filter) {
    Scene scene = test::scene_of({test::unit_quad()}, 256, 256);
    Stitcher stitcher(scene);
    Image detail = test::solid_image(640, 640, 0, 0, 0);
    for (int y = 0; y < 640; ++y)
        for (int x = 333; x < 640; ++x) {
            std::uint8_t* p = detail.pixels.data() + (static_cast<std::size_t>(y) * 640 + x) * 4;
            p[0] = p[1] = p[2] = 255;
        }
    DetailPyramid d;
    EXPECT_EQ(prepare_detail(detail, true, &d), "");
    std::vector<Image> images{test::solid_image(256, 256, 0, 0, 0)};
    StitchOptions o;
    o.occlusion = false;
    o.filter = filter;
    stitcher.apply(images, {layer(d, box_at({0, 0, 0}, {1, 1, 0.2f}), o)});
    std::array<int, 6> row{};
    for (int i = 0; i < 6; ++i) row[i] = test::u8_at(images[0], 131 + i, 128)[0];
    return row;
}

// sRGB encoding of a linear value, to the nearest byte.
int srgb_byte(double v) {
    v = std::clamp(v, 0.0, 1.0);
    const double e = v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
    return static_cast<int>(std::lround(e * 255.0));
}

TEST(stamp, box_filter_puts_a_hard_edge_into_one_texel) {
    // The bilinear detail is 0 up to pixel coordinate 332.5, 1 from 333.5, linear between.
    // Texel 133 covers detail x 332.5..335: its mean is (0.5 + 1.5) / 2.5 = 0.8, sRGB 231;
    // texel 132 (330..332.5) is all black, 134 on all white.
    EXPECT_EQ(edge_row(DetailFilter::Box), (std::array<int, 6>{0, 0, 231, 255, 255, 255}));
}

TEST(stamp, point_filter_reads_the_detail_at_each_texel_centre) {
    // The bilinear detail at x = 2.5 * (i + 0.5): texel 133 reads x = 333.75, already white;
    // 132 reads 331.25, black.
    EXPECT_EQ(edge_row(DetailFilter::Point), (std::array<int, 6>{0, 0, 255, 255, 255, 255}));
}

TEST(stamp, sharp_filter_is_the_least_squares_fit_of_a_hard_edge) {
    // The reference, independent of the stitch module: g_n, the bilinear detail integrated against
    // the hat of texel n (radius one texel) by a fine midpoint sum, then the texel values c that
    // make the bilinear reconstruction sum c_n hat_n the least-squares fit, by solving the Gram
    // system (1/6, 2/3, 1/6) c = g exactly (Thomas algorithm) over the whole row, ends free.
    const int n = 256;
    const auto detail = [](double x) { return std::clamp(x - 332.5, 0.0, 1.0); };
    std::vector<double> g(n), c(n);
    const int steps = 20000;
    for (int i = 0; i < n; ++i) {
        double sum = 0.0;
        for (int k = 0; k < steps; ++k) {
            const double u = -1.0 + (k + 0.5) * 2.0 / steps;
            sum += (1.0 - std::fabs(u)) * detail(2.5 * (i + 0.5 + u));
        }
        g[i] = sum * 2.0 / steps;
    }
    std::vector<double> diag(n, 2.0 / 3.0), cp(n), dp(n);
    diag[0] = diag[n - 1] = 5.0 / 6.0;  // the texture repeats its edge texels past the row's ends
    cp[0] = (1.0 / 6.0) / diag[0];
    dp[0] = g[0] / diag[0];
    for (int i = 1; i < n; ++i) {
        const double m = diag[i] - (1.0 / 6.0) * cp[i - 1];
        cp[i] = (1.0 / 6.0) / m;
        dp[i] = (g[i] - (1.0 / 6.0) * dp[i - 1]) / m;
    }
    c[n - 1] = dp[n - 1];
    for (int i = n - 2; i >= 0; --i) c[i] = dp[i] - cp[i] * c[i + 1];
    const std::array<int, 6> got = edge_row(DetailFilter::Sharp);
    for (int i = 0; i < 6; ++i) {
        // Within 0.015 in linear light: the inverse Gram filter is truncated at three texels and
        // the hat integrated by taps (three a texel here); then clamped to [0, 1].
        EXPECT_NEAR(test::decode_srgb8(static_cast<std::uint8_t>(got[i])),
                    std::clamp(c[131 + i], 0.0, 1.0), 0.015)
            << "texel " << 131 + i << " (reference byte " << srgb_byte(c[131 + i]) << ")";
    }
    // The one mixed texel is the edge's: 133 (0.8 white) comes out brighter than the box's 231,
    // and the overshoot beside it is clamped away.
    EXPECT_EQ(got[1], 0);
    EXPECT_GT(got[2], 231);
    EXPECT_EQ(got[3], 255);
}

// The Sharp filter's cross-texel pass runs within a UV island only. Two quads far apart on the
// surface, a white and a black part of the detail, their UV islands two texels apart in a grey
// texture: each island's border texels (the border pass grows each by one texel into the gap)
// sit side by side. Every texel of each island must be exactly its own colour: a constant detail
// stays constant under the filter, so any other value was read across from the other island.
TEST(stamp, sharp_filter_reads_nothing_across_uv_islands) {
    Primitive p;
    p.name = "two islands";
    p.material = 0;
    // Left quad x in [-0.45, -0.1] -> u in [0, 14/32]; right quad x in [0.1, 0.45] -> u in
    // [16/32, 30/32]. Both v in [0, 1].
    test::add_quad(p, {-0.45f, -0.5f, 0}, {-0.1f, -0.5f, 0}, {-0.45f, 0.5f, 0}, {-0.1f, 0.5f, 0},
                   {0, 1}, {14.0f / 32, 1}, {0, 0}, {14.0f / 32, 0});
    test::add_quad(p, {0.1f, -0.5f, 0}, {0.45f, -0.5f, 0}, {0.1f, 0.5f, 0}, {0.45f, 0.5f, 0},
                   {16.0f / 32, 1}, {30.0f / 32, 1}, {16.0f / 32, 0}, {30.0f / 32, 0});
    Scene scene = test::scene_of({p}, 32, 32);
    Stitcher stitcher(scene);
    // 64 px across the unit box: 22.4 detail pixels over 14 texels, minified (1.6 : 1).
    Image detail = test::solid_image(64, 64, 0, 0, 0);
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 32; ++x) {
            std::uint8_t* q = detail.pixels.data() + (static_cast<std::size_t>(y) * 64 + x) * 4;
            q[0] = q[1] = q[2] = 255;
        }
    DetailPyramid d;
    ASSERT_EQ(prepare_detail(detail, true, &d), "");
    std::vector<Image> images{test::solid_image(32, 32, 128, 128, 128)};
    StitchOptions o;
    o.filter = DetailFilter::Sharp;
    o.padding = 0;
    stitcher.apply(images, {layer(d, box_at({0, 0, 0}, {1, 1.2f, 0.2f}), o)});
    for (int j = 0; j < 32; ++j) {
        for (int i = 0; i <= 14; ++i) ASSERT_EQ(test::u8_at(images[0], i, j)[0], 255) << i << "," << j;
        for (int i = 15; i <= 30; ++i) ASSERT_EQ(test::u8_at(images[0], i, j)[0], 0) << i << "," << j;
    }
}

}  // namespace
}  // namespace texstitch
