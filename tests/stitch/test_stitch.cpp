// The whole pipeline (Stitcher::apply) on hand-built meshes with analytic expectations.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "support/scenes.h"
#include "texstitch/stitch.h"

namespace texstitch {
namespace {

using test::box_at;
using test::layer;

//  +-------+   The unit quad at z = 0 with identity UVs, a 64 x 64 target and a 64 x 64 detail,
//  | \     |   and a box exactly over the quad: every texel must equal the detail texel with the
//  |   \   |   same index (the detail appears upright and unmirrored).
//  +-------+
TEST(stitch, quad_with_identity_uvs_reproduces_the_detail_texel_for_texel) {
    for (int channels : {3, 4}) {
        Scene scene = test::scene_of({test::unit_quad()}, 64, 64);
        Stitcher stitcher(scene);
        std::vector<Image> images{test::solid_image(64, 64, 10, 20, 30, 255, channels)};
        const Image detail_image = test::random_image(64, 64, 7, channels);
        DetailPyramid d;
        ASSERT_EQ(prepare_detail(detail_image, true, &d), "");
        const StackReport r = stitcher.apply(images, {layer(d, box_at({0, 0, 0}, {1, 1, 0.2f}))});
        ASSERT_EQ(r.stitches.size(), 1u);
        EXPECT_EQ(r.stitches[0].faces_selected, 2u);
        EXPECT_EQ(r.stitches[0].texels_written, 64u * 64u);
        EXPECT_EQ(test::max_byte_difference(images[0], detail_image), 0) << channels << " channels";
        EXPECT_TRUE(r.stitches[0].warnings.empty());
    }
}

TEST(stitch, identity_quad_is_exact_for_16_bit_and_float_targets) {
    for (PixelType type : {PixelType::U16, PixelType::F32}) {
        Scene scene = test::scene_of({test::unit_quad()}, 32, 32);
        Stitcher stitcher(scene);
        Image target = test::gradient_image(32, 32);
        if (type == PixelType::U16) {
            Image t16;
            t16.width = t16.height = 32;
            t16.channels = 4;
            t16.type = PixelType::U16;
            t16.encoding = Encoding::Linear;
            t16.pixels.assign(32 * 32 * 4 * 2, 0);
            target = t16;
        }
        const Image detail_image = test::gradient_image(32, 32);
        DetailPyramid d;
        ASSERT_EQ(prepare_detail(detail_image, true, &d), "");
        std::vector<Image> images{target};
        stitcher.apply(images, {layer(d, box_at({0, 0, 0}, {1, 1, 0.2f}))});
        for (int y = 0; y < 32; ++y) {
            for (int x = 0; x < 32; ++x) {
                const float expected_r = (static_cast<float>(x) + 0.5f) / 32.0f;
                float got;
                if (type == PixelType::F32) {
                    got = test::f32_at(images[0], x, y, 0);
                } else {
                    const auto* p = reinterpret_cast<const std::uint16_t*>(images[0].pixels.data());
                    got = p[(y * 32 + x) * 4] / 65535.0f;
                }
                // Exact up to the detail pyramid's 16-bit precision.
                ASSERT_NEAR(got, expected_r, 1.0f / 65535.0f) << x << "," << y;
            }
        }
    }
}

// The same quad, the box turned 90 degrees about Z: box +X (detail right) points along scene +Y.
// Texel (i, j) then shows detail pixel (W-1-j, i): the image turned a quarter turn anticlockwise.
TEST(stitch, rotated_box_turns_the_detail) {
    Scene scene = test::scene_of({test::unit_quad()}, 32, 32);
    Stitcher stitcher(scene);
    std::vector<Image> images{test::solid_image(32, 32, 0, 0, 0)};
    const Image detail_image = test::random_image(32, 32, 3);
    DetailPyramid d;
    ASSERT_EQ(prepare_detail(detail_image, true, &d), "");
    const glm::quat q = glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 0, 1));
    stitcher.apply(images, {layer(d, box_at({0, 0, 0}, {1, 1, 0.2f}, q))});
    for (int j = 0; j < 32; ++j) {
        for (int i = 0; i < 32; ++i) {
            // Scene point (x, y) = (u - .5, .5 - v); box x = y, box y = -x.
            // s = y + .5 = 1 - v -> pixel 31 - j ; t = .5 + x = u -> pixel i.
            const std::uint8_t* got = test::u8_at(images[0], i, j);
            const std::uint8_t* want = test::u8_at(detail_image, 31 - j, i);
            ASSERT_EQ(std::memcmp(got, want, 3), 0) << i << "," << j;
        }
    }
}

// A tilted box (30 degrees about Y) over the quad: each stamped texel must show the detail at the
// box coordinates of its scene point, read here from a gradient detail (bilinear is exact on it).
TEST(stitch, tilted_box_reads_the_detail_where_the_projection_says) {
    Scene scene = test::scene_of({test::unit_quad()}, 64, 64);
    Stitcher stitcher(scene);
    Image target = test::gradient_image(64, 64);
    for (std::size_t i = 0; i < target.pixels.size(); ++i) target.pixels[i] = 0;
    std::vector<Image> images{target};
    DetailPyramid d;
    ASSERT_EQ(prepare_detail(test::gradient_image(128, 128), true, &d), "");
    const float angle = glm::radians(30.0f);
    const glm::quat q = glm::angleAxis(angle, glm::vec3(0, 1, 0));
    const Box box = box_at({0.05f, 0, 0}, {0.6f, 0.8f, 0.5f}, q);
    const StackReport r = stitcher.apply(images, {layer(d, box, StitchOptions{})});
    ASSERT_GT(r.stitches[0].texels_written, 500u);
    int checked = 0;
    for (int j = 0; j < 64; ++j) {
        for (int i = 0; i < 64; ++i) {
            const glm::vec3 p((i + 0.5f) / 64.0f - 0.5f, 0.5f - (j + 0.5f) / 64.0f, 0.0f);
            const glm::vec3 local = glm::conjugate(q) * (p - box.center);
            const bool inside = std::fabs(local.x) < 0.3f - 0.01f &&
                                std::fabs(local.y) < 0.4f - 0.01f &&
                                std::fabs(local.z) < 0.25f - 0.01f;
            const float alpha = test::f32_at(images[0], i, j, 3);
            if (!inside) continue;
            ASSERT_EQ(alpha, 0.0f) << "the target's alpha must not change";
            const float s = local.x / 0.6f + 0.5f, t = 0.5f - local.y / 0.8f;
            ASSERT_NEAR(test::f32_at(images[0], i, j, 0), s, 2e-3f) << i << "," << j;
            ASSERT_NEAR(test::f32_at(images[0], i, j, 1), t, 2e-3f) << i << "," << j;
            ++checked;
        }
    }
    EXPECT_GT(checked, 500);
}

// A cylinder (radius 0.5, 128 segments) and a box looking at it from +Z. The front is stamped
// with s = x / w + 0.5 of the surface point; the back faces away and stays untouched.
TEST(stitch, cylinder_front_is_stamped_by_the_projection_and_the_back_is_not) {
    Scene scene = test::scene_of({test::cylinder(0.5f, 1.0f, 128)}, 256, 64);
    Stitcher stitcher(scene);
    Image target = test::gradient_image(256, 64);
    std::fill(target.pixels.begin(), target.pixels.end(), 0);
    std::vector<Image> images{target};
    DetailPyramid d;
    ASSERT_EQ(prepare_detail(test::gradient_image(256, 256), true, &d), "");
    const StackReport r =
        stitcher.apply(images, {layer(d, box_at({0, 0, 0}, {0.8f, 0.8f, 2.0f}), StitchOptions{})});
    ASSERT_GT(r.stitches[0].texels_written, 1000u);
    int front = 0;
    for (int j = 0; j < 64; ++j) {
        for (int i = 0; i < 256; ++i) {
            const float u = (i + 0.5f) / 256.0f, v = (j + 0.5f) / 64.0f;
            const float phi = u * 6.28318530718f;
            const glm::vec3 p(0.5f * std::sin(phi), 0.5f - v, 0.5f * std::cos(phi));
            const float a = test::f32_at(images[0], i, j, 2);
            if (p.z < -0.02f) {
                ASSERT_EQ(a, 0.0f) << "back of the cylinder stamped at " << i << "," << j;
                continue;
            }
            if (std::fabs(p.x) > 0.38f || std::fabs(p.y) > 0.38f || p.z < 0.1f) continue;
            ASSERT_NEAR(test::f32_at(images[0], i, j, 0), p.x / 0.8f + 0.5f, 3e-3f)
                << i << "," << j;
            ASSERT_NEAR(test::f32_at(images[0], i, j, 1), 0.5f - p.y / 0.8f, 3e-3f)
                << i << "," << j;
            ++front;
        }
    }
    EXPECT_GT(front, 1000);
}

TEST(stitch, opacity_zero_and_a_missing_box_leave_the_target_byte_identical) {
    Scene scene = test::scene_of({test::unit_quad()}, 32, 32);
    Stitcher stitcher(scene);
    const Image original = test::random_image(32, 32, 5);
    DetailPyramid d;
    ASSERT_EQ(prepare_detail(test::random_image(32, 32, 6), true, &d), "");
    StitchOptions zero;
    zero.opacity = 0.0f;
    std::vector<Image> images{original};
    StackReport r = stitcher.apply(images, {layer(d, box_at({0, 0, 0}, {1, 1, 0.2f}), zero)});
    EXPECT_EQ(images[0].pixels, original.pixels);
    EXPECT_TRUE(r.changed_images.empty());
    r = stitcher.apply(images, {layer(d, box_at({5, 5, 5}, {1, 1, 0.2f}))});
    EXPECT_EQ(images[0].pixels, original.pixels);
    ASSERT_EQ(r.stitches[0].warnings.size(), 1u);
    EXPECT_EQ(r.stitches[0].warnings[0].kind, WarningKind::NothingHit);
    // A box behind the quad, facing away from it: faces hit, none stamped.
    const glm::quat away = glm::angleAxis(glm::radians(180.0f), glm::vec3(0, 1, 0));
    r = stitcher.apply(images, {layer(d, box_at({0, 0, 0}, {1, 1, 0.2f}, away))});
    EXPECT_EQ(images[0].pixels, original.pixels);
    ASSERT_EQ(r.stitches[0].warnings.size(), 1u);
    EXPECT_EQ(r.stitches[0].warnings[0].kind, WarningKind::NothingStamped);
}

TEST(stitch, stack_applies_in_order) {
    Scene scene = test::scene_of({test::unit_quad()}, 8, 8);
    Stitcher stitcher(scene);
    DetailPyramid red, blue;
    ASSERT_EQ(prepare_detail(test::solid_image(2, 2, 255, 0, 0), true, &red), "");
    ASSERT_EQ(prepare_detail(test::solid_image(2, 2, 0, 0, 255), true, &blue), "");
    std::vector<Image> images{test::solid_image(8, 8, 0, 0, 0)};
    const Box b = box_at({0, 0, 0}, {1, 1, 0.2f});
    stitcher.apply(images, {layer(red, b), layer(blue, b)});
    EXPECT_EQ(test::u8_at(images[0], 4, 4)[2], 255);
    EXPECT_EQ(test::u8_at(images[0], 4, 4)[0], 0);
    images = {test::solid_image(8, 8, 0, 0, 0)};
    stitcher.apply(images, {layer(blue, b), layer(red, b)});
    EXPECT_EQ(test::u8_at(images[0], 4, 4)[0], 255);
}

TEST(stitch, every_bad_layer_is_reported_and_skipped) {
    Scene scene = test::scene_of({test::unit_quad()}, 8, 8);
    Stitcher stitcher(scene);
    DetailPyramid colour, data;
    ASSERT_EQ(prepare_detail(test::solid_image(2, 2, 255, 0, 0), true, &colour), "");
    ASSERT_EQ(prepare_detail(test::solid_image(2, 2, 255, 0, 0), false, &data), "");
    const Box good = box_at({0, 0, 0}, {1, 1, 0.2f});
    const float nan = std::nanf("");
    // An invalid layer's error names the field (needle); every failure has its status.
    struct Case {
        const char* what;
        StitchLayer layer;
        StitchStatus status;
        const char* needle;
    };
    StitchOptions opacity;
    opacity.opacity = 1.5f;
    StitchOptions angles;
    angles.angle_fade_start = -1;
    StitchOptions depth;
    depth.depth_fade = 2;
    StitchOptions pad;
    pad.padding = -5;
    StitchLayer no_detail = layer(colour, good);
    no_detail.detail = nullptr;
    StitchOptions normal_target;
    normal_target.target = Channel::Normal;
    const Case cases[] = {
        {"nan center", layer(colour, box_at({nan, 0, 0}, {1, 1, 1})), StitchStatus::InvalidLayer,
         "'center'"},
        {"infinite size", layer(colour, box_at({0, 0, 0}, {INFINITY, 1, 1})),
         StitchStatus::InvalidLayer, "'size'"},
        {"zero size", layer(colour, box_at({0, 0, 0}, {1, 0, 1})), StitchStatus::InvalidLayer,
         "'size'"},
        {"bad quaternion", layer(colour, box_at({0, 0, 0}, {1, 1, 1}, glm::quat(2, 0, 0, 0))),
         StitchStatus::InvalidLayer, "'rotation'"},
        {"opacity", layer(colour, good, opacity), StitchStatus::InvalidLayer, "'opacity'"},
        {"angles", layer(colour, good, angles), StitchStatus::InvalidLayer, "'angleFade'"},
        {"depth fade", layer(colour, good, depth), StitchStatus::InvalidLayer, "'depthFade'"},
        {"padding", layer(colour, good, pad), StitchStatus::InvalidLayer, "'padding'"},
        {"no detail", no_detail, StitchStatus::NoDetail, ""},
        {"wrong preparation", layer(colour, good, normal_target), StitchStatus::WrongDetail, ""},
    };
    for (const Case& c : cases) {
        std::vector<Image> images{test::solid_image(8, 8, 1, 2, 3)};
        const Image before = images[0];
        const StackReport r = stitcher.apply(images, {c.layer, layer(colour, good)});
        EXPECT_EQ(r.stitches[0].status, c.status) << c.what;
        EXPECT_NE(r.stitches[0].error, "") << c.what;
        EXPECT_NE(r.stitches[0].error.find(c.needle), std::string::npos)
            << c.what << ": " << r.stitches[0].error;
        EXPECT_EQ(r.stitches[1].status, StitchStatus::Stamped) << c.what;
        EXPECT_EQ(r.stitches[1].error, "") << c.what;
        EXPECT_EQ(test::u8_at(images[0], 4, 4)[0], 255)
            << "the good layer after " << c.what << " still applies";
    }
    // An image that is not loaded at the declared size.
    std::vector<Image> wrong{test::solid_image(4, 4, 0, 0, 0)};
    const StackReport r = stitcher.apply(wrong, {layer(colour, good)});
    EXPECT_EQ(r.stitches[0].status, StitchStatus::ImageNotLoaded);
    EXPECT_NE(r.stitches[0].error, "");
    EXPECT_EQ(test::u8_at(wrong[0], 1, 1)[0], 0);
}

TEST(stitch, a_map_that_does_not_fit_its_channel_is_refused) {
    StitchOptions o;
    o.target = Channel::BaseColor;
    o.source = MapKind::Normal;
    EXPECT_NE(validate_layer(box_at({0, 0, 0}, {1, 1, 1}), o), "");
    o.target = Channel::Normal;
    o.source = MapKind::Roughness;
    EXPECT_NE(validate_layer(box_at({0, 0, 0}, {1, 1, 1}), o), "");
    o.source = MapKind::Height;
    EXPECT_EQ(validate_layer(box_at({0, 0, 0}, {1, 1, 1}), o), "");
}

}  // namespace
}  // namespace texstitch
