// End-to-end behaviour of Stitcher::apply on hand-built meshes with analytic expectations.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "support/scenes.h"
#include "texstitch/live_preview.h"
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

// A UV seam: the quad's two triangles are two islands with a gutter between them.
//   uv:  (0.1,0.1)+-----+          +       The upper-left triangle sits at uv x in [0.1, 0.45],
//                |   /          /  |       the lower-right one is shifted right by 0.45.
//                | /          /    |
//                +          +------+
TEST(stitch, uv_seam_has_no_crack_and_padding_hides_it_at_every_mip_level) {
    Primitive p;
    p.name = "seamed quad";
    p.uv_sets.resize(1);
    p.positions = {{-0.5f, -0.5f, 0}, {0.5f, -0.5f, 0}, {-0.5f, 0.5f, 0},
                   {0.5f, 0.5f, 0},   {0.5f, -0.5f, 0}, {-0.5f, 0.5f, 0}};
    p.uv_sets[0] = {{0.1f, 0.45f}, {0.45f, 0.45f}, {0.1f, 0.1f},
                    {0.9f, 0.1f},  {0.9f, 0.45f},  {0.55f, 0.1f}};
    p.indices = {0, 1, 2, 5, 4, 3};
    Scene scene = test::scene_of({p}, 128, 128);
    Stitcher stitcher(scene);
    std::vector<Image> images{test::solid_image(128, 128, 0, 255, 0)};
    DetailPyramid d;
    ASSERT_EQ(prepare_detail(test::solid_image(16, 16, 255, 0, 0), true, &d), "");
    StitchOptions o;
    o.padding = 16;
    const StackReport r =
        stitcher.apply(images, {layer(d, box_at({0, 0, 0}, {1.2f, 1.2f, 0.2f}), o)});
    ASSERT_GT(r.texels_padded, 0u);
    const std::vector<Coverage>& cov = stitcher.coverage(0);
    // Every texel any triangle touches is stamped: no crack along the island borders.
    for (int j = 0; j < 128; ++j) {
        for (int i = 0; i < 128; ++i) {
            if (cov[j * 128 + i] == Coverage::Gutter) continue;
            const std::uint8_t* px = test::u8_at(images[0], i, j);
            ASSERT_EQ(px[0], 255) << i << "," << j;
            ASSERT_EQ(px[1], 0) << i << "," << j;
        }
    }
    // Bilinear sampling of box-filtered mip levels 0..3 at every covered texel sees only red.
    std::vector<std::vector<float>> green{std::vector<float>(128 * 128)};
    for (int k = 0; k < 128 * 128; ++k) green[0][k] = images[0].pixels[k * 4 + 1] / 255.0f;
    for (int level = 1, size = 64; level <= 3; ++level, size /= 2) {
        std::vector<float> next(static_cast<std::size_t>(size) * size);
        const std::vector<float>& prev = green.back();
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x)
                next[y * size + x] = 0.25f * (prev[(2 * y) * size * 2 + 2 * x] +
                                              prev[(2 * y) * size * 2 + 2 * x + 1] +
                                              prev[(2 * y + 1) * size * 2 + 2 * x] +
                                              prev[(2 * y + 1) * size * 2 + 2 * x + 1]);
        green.push_back(next);
    }
    for (int level = 0; level <= 3; ++level) {
        const int size = 128 >> level;
        for (int j = 0; j < 128; ++j) {
            for (int i = 0; i < 128; ++i) {
                if (cov[j * 128 + i] == Coverage::Gutter) continue;
                const float x = (i + 0.5f) / 128.0f * size - 0.5f,
                            y = (j + 0.5f) / 128.0f * size - 0.5f;
                const int x0 = std::clamp(static_cast<int>(std::floor(x)), 0, size - 1);
                const int y0 = std::clamp(static_cast<int>(std::floor(y)), 0, size - 1);
                const int x1 = std::min(x0 + 1, size - 1), y1 = std::min(y0 + 1, size - 1);
                const float g =
                    std::max({green[level][y0 * size + x0], green[level][y0 * size + x1],
                              green[level][y1 * size + x0], green[level][y1 * size + x1]});
                ASSERT_EQ(g, 0.0f)
                    << "original colour shows at level " << level << " near " << i << "," << j;
            }
        }
    }
    // Far from the islands the gutter keeps its original colour.
    EXPECT_EQ(test::u8_at(images[0], 64, 120)[1], 255);
}

// Padding never grows into another island, even one the stitch did not touch.
TEST(stitch, padding_stops_at_other_islands) {
    Primitive p = test::unit_quad();
    // A second, unrelated island right next to the stamped one in UV, far away in space.
    test::add_quad(p, {5, 5, 0}, {6, 5, 0}, {5, 6, 0}, {6, 6, 0}, {0.0f, 1.0f}, {0.05f, 1.0f},
                   {0.0f, 0.95f}, {0.05f, 0.95f});
    // Shrink the unit quad's UVs to the right part of the texture.
    for (int k = 0; k < 4; ++k) p.uv_sets[0][k] = p.uv_sets[0][k] * 0.5f + glm::vec2(0.45f, 0.45f);
    Scene scene = test::scene_of({p}, 64, 64);
    Stitcher stitcher(scene);
    std::vector<Image> images{test::solid_image(64, 64, 0, 255, 0)};
    const Image before = images[0];
    DetailPyramid d;
    ASSERT_EQ(prepare_detail(test::solid_image(4, 4, 255, 0, 0), true, &d), "");
    StitchOptions o;
    o.padding = kPaddingFill;
    stitcher.apply(images, {layer(d, box_at({0, 0, 0}, {1, 1, 0.2f}), o)});
    const std::vector<Coverage>& cov = stitcher.coverage(0);
    int other_island = 0;
    for (int j = 0; j < 64; ++j) {
        for (int i = 0; i < 5; ++i) {
            if (j < 60 || cov[j * 64 + i] == Coverage::Gutter) continue;
            ++other_island;
            ASSERT_EQ(std::memcmp(test::u8_at(images[0], i, j), test::u8_at(before, i, j), 4), 0)
                << i << "," << j;
        }
    }
    EXPECT_GT(other_island, 0);
    // With fill, the gutter near the stamped island is red, far corners too.
    EXPECT_EQ(test::u8_at(images[0], 63, 0)[0], 255);
}

// Two quads share one UV island, the left one mirrored (u flipped). The box covers only the right
// quad: the detail lands in the texels, and the warning says the left quad uses them too.
TEST(stitch, mirrored_uv_pair_is_stamped_once_and_reported) {
    Primitive p;
    p.name = "mirrored pair";
    test::add_quad(p, {0.5f, -0.5f, 0}, {1.5f, -0.5f, 0}, {0.5f, 0.5f, 0}, {1.5f, 0.5f, 0}, {0, 1},
                   {1, 1}, {0, 0}, {1, 0});
    test::add_quad(p, {-1.5f, -0.5f, 0}, {-0.5f, -0.5f, 0}, {-1.5f, 0.5f, 0}, {-0.5f, 0.5f, 0},
                   {1, 1}, {0, 1}, {1, 0}, {0, 0});
    Scene scene = test::scene_of({p}, 32, 32);
    Stitcher stitcher(scene);
    std::vector<Image> images{test::solid_image(32, 32, 0, 0, 0)};
    const Image detail_image = test::random_image(32, 32, 11);
    DetailPyramid d;
    ASSERT_EQ(prepare_detail(detail_image, true, &d), "");
    const StackReport r = stitcher.apply(images, {layer(d, box_at({1, 0, 0}, {1, 1, 0.2f}))});
    EXPECT_EQ(r.stitches[0].faces_selected, 2u);
    EXPECT_EQ(test::max_byte_difference(images[0], detail_image), 0);
    ASSERT_EQ(r.stitches[0].warnings.size(), 1u);
    const Warning& w = r.stitches[0].warnings[0];
    EXPECT_EQ(w.kind, WarningKind::SharedTexels);
    EXPECT_EQ(w.face_count, 2u);
    EXPECT_EQ(w.texel_count, 32u * 32u);
    EXPECT_NEAR(w.where_min.x, -1.5f, 1e-6f);
    EXPECT_NEAR(w.where_max.x, -0.5f, 1e-6f);
    EXPECT_NE(w.message.find("(-1, 0, 0)"), std::string::npos) << w.message;
}

// An occluder: a smaller quad 0.05 in front of the left half of the receiving quad, on its own
// image. With occlusion on, the receiver is stamped only where the occluder does not hide it.
TEST(stitch, occluder_hides_the_surface_behind_it) {
    Scene scene;
    scene.primitives = {test::unit_quad(0.0f), test::unit_quad(0.05f)};
    for (int k = 0; k < 4; ++k)
        scene.primitives[1].positions[k].x = scene.primitives[1].positions[k].x * 0.5f - 0.25f;
    scene.primitives[0].material = 0;
    scene.primitives[1].material = 1;
    scene.materials = {test::material_for(0), test::material_for(1)};
    scene.image_sizes = {{32, 32}, {32, 32}};
    DetailPyramid d;
    ASSERT_EQ(prepare_detail(test::solid_image(8, 8, 255, 255, 255), true, &d), "");
    for (bool occlusion : {true, false}) {
        Stitcher stitcher(scene);
        std::vector<Image> images{test::solid_image(32, 32, 0, 0, 0),
                                  test::solid_image(32, 32, 0, 0, 0)};
        StitchOptions o;
        o.occlusion = occlusion;
        stitcher.apply(images, {layer(d, box_at({0, 0, 0}, {1, 1, 0.4f}), o)});
        int hidden_stamped = 0, open_stamped = 0;
        for (int j = 0; j < 32; ++j) {
            for (int i = 0; i < 32; ++i) {
                const bool white = test::u8_at(images[0], i, j)[0] == 255;
                if (i < 15) hidden_stamped += white ? 1 : 0;
                if (i > 16) open_stamped += white ? 1 : 0;
            }
        }
        EXPECT_EQ(open_stamped, 15 * 32);
        EXPECT_EQ(hidden_stamped, occlusion ? 0 : 15 * 32) << "occlusion " << occlusion;
        // The occluder itself is the first surface and is stamped everywhere.
        EXPECT_EQ(test::u8_at(images[1], 16, 16)[0], 255);
    }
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

TEST(stitch, blend_modes_work_in_linear_light) {
    Scene scene = test::scene_of({test::unit_quad()}, 8, 8);
    Stitcher stitcher(scene);
    DetailPyramid d;
    ASSERT_EQ(prepare_detail(test::solid_image(4, 4, 188, 188, 188), true, &d), "");  // ~0.5 linear
    const float half = 0.50289f;  // sRGB 188 decoded
    const float base = 0.21586f;  // sRGB 128 decoded
    struct Case {
        BlendMode mode;
        float expected;
    } cases[] = {{BlendMode::Over, half},
                 {BlendMode::Multiply, base * half},
                 {BlendMode::Screen, base + half - base * half},
                 {BlendMode::Overlay, 2 * base * half},
                 {BlendMode::Add, base + half}};
    for (const Case& c : cases) {
        std::vector<Image> images{test::solid_image(8, 8, 128, 128, 128)};
        StitchOptions o;
        o.blend = c.mode;
        stitcher.apply(images, {layer(d, box_at({0, 0, 0}, {1, 1, 0.2f}), o)});
        const float got = test::decode_srgb8(test::u8_at(images[0], 3, 3)[0]);
        EXPECT_NEAR(got, c.expected, 0.006f) << blend_mode_name(c.mode);
    }
}

TEST(stitch, opacity_angle_fade_and_depth_fade_scale_coverage) {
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

TEST(stitch, large_detail_into_coarse_texture_is_area_averaged_and_warned) {
    Scene scene = test::scene_of({test::unit_quad()}, 16, 16);
    Stitcher stitcher(scene);
    // A 256 x 256 one-pixel checkerboard of black and white: each texel spans 16 x 16 detail
    // pixels, so the result must be the average (linear 0.5), not aliased black or white.
    Image checker = test::solid_image(256, 256, 0, 0, 0);
    for (int y = 0; y < 256; ++y)
        for (int x = 0; x < 256; ++x)
            if ((x + y) % 2) std::memset(checker.pixels.data() + (y * 256 + x) * 4, 255, 3);
    DetailPyramid d;
    ASSERT_EQ(prepare_detail(checker, true, &d), "");
    std::vector<Image> images{test::solid_image(16, 16, 0, 0, 0)};
    const StackReport r = stitcher.apply(images, {layer(d, box_at({0, 0, 0}, {1, 1, 0.2f}))});
    for (int j = 0; j < 16; ++j)
        for (int i = 0; i < 16; ++i)
            EXPECT_NEAR(test::decode_srgb8(test::u8_at(images[0], i, j)[0]), 0.5f, 0.01f);
    bool warned = false;
    for (const Warning& w : r.stitches[0].warnings) {
        if (w.kind != WarningKind::LowTexelDensity) continue;
        warned = true;
        EXPECT_NEAR(w.factor, 16.0f, 1e-3f);
        EXPECT_NE(w.message.find("16.0x"), std::string::npos) << w.message;
    }
    EXPECT_TRUE(warned);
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
    struct Case {
        const char* what;
        StitchLayer layer;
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
        {"nan center", layer(colour, box_at({nan, 0, 0}, {1, 1, 1})), "'center'"},
        {"infinite size", layer(colour, box_at({0, 0, 0}, {INFINITY, 1, 1})), "'size'"},
        {"zero size", layer(colour, box_at({0, 0, 0}, {1, 0, 1})), "'size'"},
        {"bad quaternion", layer(colour, box_at({0, 0, 0}, {1, 1, 1}, glm::quat(2, 0, 0, 0))),
         "'rotation'"},
        {"opacity", layer(colour, good, opacity), "'opacity'"},
        {"angles", layer(colour, good, angles), "'angleFade'"},
        {"depth fade", layer(colour, good, depth), "'depthFade'"},
        {"padding", layer(colour, good, pad), "'padding'"},
        {"no detail", no_detail, "no detail"},
        {"wrong preparation", layer(colour, good, normal_target), "wrong kind"},
    };
    for (const Case& c : cases) {
        std::vector<Image> images{test::solid_image(8, 8, 1, 2, 3)};
        const Image before = images[0];
        const StackReport r = stitcher.apply(images, {c.layer, layer(colour, good)});
        EXPECT_NE(r.stitches[0].error.find(c.needle), std::string::npos)
            << c.what << ": " << r.stitches[0].error;
        EXPECT_EQ(r.stitches[1].error, "") << c.what;
        EXPECT_EQ(test::u8_at(images[0], 4, 4)[0], 255)
            << "the good layer after " << c.what << " still applies";
    }
    // An image that is not loaded at the declared size.
    std::vector<Image> wrong{test::solid_image(4, 4, 0, 0, 0)};
    const StackReport r = stitcher.apply(wrong, {layer(colour, good)});
    EXPECT_NE(r.stitches[0].error.find("not loaded at the size"), std::string::npos);
    EXPECT_EQ(test::u8_at(wrong[0], 1, 1)[0], 0);
}

// The editor's incremental path must give exactly what a full bake gives.
TEST(live_preview, moving_a_box_restitches_to_the_same_bytes_as_a_full_apply) {
    Primitive p = test::cylinder(0.5f, 1.0f, 64);
    Scene scene = test::scene_of({p}, 256, 128);
    Stitcher stitcher(scene);
    const Image source = test::random_image(256, 128, 21);
    DetailPyramid a, b;
    ASSERT_EQ(prepare_detail(test::random_image(64, 64, 22), true, &a), "");
    ASSERT_EQ(prepare_detail(test::random_image(32, 32, 23), true, &b), "");
    LivePreview preview(stitcher, {source});
    std::vector<StitchLayer> stack{layer(a, box_at({0, 0, 0.3f}, {0.5f, 0.5f, 0.6f})),
                                   layer(b, box_at({0.2f, 0.1f, 0.3f}, {0.4f, 0.3f, 0.6f}))};
    auto check = [&](const char* step) {
        preview.update(stack);
        std::vector<Image> full{source};
        stitcher.apply(full, stack);
        EXPECT_EQ(preview.images()[0].pixels, full[0].pixels) << step;
    };
    check("first update");
    stack[0].box.center.x += 0.1f;
    check("moved the lower layer");
    stack[1].box.rotation = glm::angleAxis(glm::radians(20.0f), glm::vec3(0, 0, 1));
    check("turned the upper layer");
    stack[0].options.opacity = 0.5f;
    check("changed opacity");
    std::swap(stack[0], stack[1]);
    check("reordered");
    stack.pop_back();
    check("deleted a layer");
    std::vector<ImageRect> dirty;
    preview.update(stack, &dirty);
    EXPECT_TRUE(dirty.empty()) << "nothing changed, nothing redone";
}

}  // namespace
}  // namespace texstitch
