// Step 6, compositing (compositing.h, pixel_codec.*): the sRGB codec, blend modes in linear
// light, and data channels written one component at a time.
#include <gtest/gtest.h>

#include <cmath>

#include "pixel_codec.h"
#include "support/scenes.h"
#include "texstitch/stitch.h"

namespace texstitch {
namespace {

using test::box_at;
using test::layer;

// A 4-channel RGBA8 image with every texel (r, g, b, a).
Image rgba(int w, int h, std::uint8_t r, std::uint8_t g, std::uint8_t b, std::uint8_t a = 255) {
    return test::solid_image(w, h, r, g, b, a, 4);
}

TEST(pixel_codec, srgb8_round_trips_every_byte_and_rounds_like_the_formula) {
    const internal::Srgb8& s = internal::srgb8();
    for (int i = 0; i < 256; ++i) EXPECT_EQ(s.encode(s.decode[i]), i);
    for (int k = 0; k <= 1000; ++k) {
        const float l = static_cast<float>(k) / 1000.0f;
        const long expected = std::lround(255.0 * static_cast<double>(internal::linear_to_srgb(l)));
        EXPECT_NEAR(static_cast<long>(s.encode(l)), expected, 1) << l;
    }
}

TEST(compositing, blend_modes_work_in_linear_light) {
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

TEST(compositing, roughness_and_metallic_write_only_their_own_component) {
    Scene scene = test::scene_of({test::unit_quad()}, 8, 8, Channel::MetallicRoughness);
    const Box box = box_at({0, 0, 0}, {1, 1, 0.2f});
    struct Case {
        MapKind kind;
        std::uint8_t expect[4];
    } cases[] = {{MapKind::Roughness, {10, 200, 30, 40}},
                 {MapKind::Metallic, {10, 20, 200, 40}},
                 {MapKind::MetallicRoughness, {10, 90, 60, 40}}};
    for (const Case& c : cases) {
        StitchOptions o;
        o.target = Channel::MetallicRoughness;
        o.source = c.kind;
        DetailPyramid d;
        // Grey 200 for the single-component kinds; a glTF-layout (R unused, G 90, B 60) image.
        const Image img = c.kind == MapKind::MetallicRoughness ? rgba(4, 4, 250, 90, 60)
                                                               : rgba(4, 4, 200, 200, 200);
        ASSERT_EQ(prepare_detail(img, detail_prepare_for(o), &d), "");
        std::vector<Image> images{rgba(8, 8, 10, 20, 30, 40)};
        Stitcher stitcher(scene);
        const StackReport r = stitcher.apply(images, {layer(d, box, o)});
        ASSERT_EQ(r.stitches[0].error, "");
        const std::uint8_t* t = test::u8_at(images[0], 3, 4);
        for (int k = 0; k < 4; ++k) EXPECT_EQ(t[k], c.expect[k]) << map_kind_name(c.kind) << k;
    }
}

TEST(compositing, occlusion_and_roughness_share_one_packed_texture) {
    // WaterBottle-style ORM: occlusion in R and metallicRoughness in G and B of one image.
    Scene scene = test::scene_of({test::unit_quad()}, 8, 8, Channel::Occlusion);
    scene.materials[0].channels[static_cast<int>(Channel::MetallicRoughness)] =
        scene.materials[0].channels[static_cast<int>(Channel::Occlusion)];
    const Box box = box_at({0, 0, 0}, {1, 1, 0.2f});
    StitchOptions occ, rough;
    occ.target = Channel::Occlusion;
    rough.target = Channel::MetallicRoughness;
    rough.source = MapKind::Roughness;
    DetailPyramid a, b;
    ASSERT_EQ(prepare_detail(rgba(4, 4, 50, 50, 50), detail_prepare_for(occ), &a), "");
    ASSERT_EQ(prepare_detail(rgba(4, 4, 220, 220, 220), detail_prepare_for(rough), &b), "");
    std::vector<Image> images{rgba(8, 8, 255, 128, 0)};
    Stitcher stitcher(scene);
    stitcher.apply(images, {layer(a, box, occ), layer(b, box, rough)});
    const std::uint8_t* t = test::u8_at(images[0], 4, 4);
    EXPECT_EQ(t[0], 50);
    EXPECT_EQ(t[1], 220);
    EXPECT_EQ(t[2], 0);
}

TEST(compositing, height_into_a_height_map_adds_keeps_the_max_or_replaces) {
    Scene scene = test::scene_of({test::unit_quad()}, 8, 8, Channel::Height);
    const Box box = box_at({0, 0, 0}, {1, 1, 0.2f});
    struct Case {
        BlendMode mode;
        std::uint8_t expect;
    } cases[] = {{BlendMode::Add, 160}, {BlendMode::Max, 100}, {BlendMode::Over, 60}};
    for (const Case& c : cases) {
        StitchOptions o;
        o.target = Channel::Height;
        o.blend = c.mode;
        DetailPyramid d;
        ASSERT_EQ(
            prepare_detail(test::solid_image(4, 4, 60, 60, 60, 255, 1), detail_prepare_for(o), &d),
            "");
        std::vector<Image> images{test::solid_image(8, 8, 100, 100, 100, 255, 1)};
        images[0].encoding = Encoding::Linear;
        Stitcher stitcher(scene);
        stitcher.apply(images, {layer(d, box, o)});
        EXPECT_EQ(images[0].pixels[4 * 8 + 4], c.expect) << blend_mode_name(c.mode);
    }
}

TEST(compositing, data_details_are_never_gamma_converted) {
    // An sRGB-tagged grey 128 roughness detail writes 128, not its linear-light value.
    Scene scene = test::scene_of({test::unit_quad()}, 8, 8, Channel::MetallicRoughness);
    StitchOptions o;
    o.target = Channel::MetallicRoughness;
    o.source = MapKind::Roughness;
    Image grey = rgba(4, 4, 128, 128, 128);
    grey.encoding = Encoding::SRGB;
    DetailPyramid d;
    ASSERT_EQ(prepare_detail(grey, detail_prepare_for(o), &d), "");
    std::vector<Image> images{rgba(8, 8, 0, 0, 0)};
    images[0].encoding = Encoding::SRGB;
    Stitcher stitcher(scene);
    stitcher.apply(images, {layer(d, box_at({0, 0, 0}, {1, 1, 0.2f}), o)});
    EXPECT_EQ(test::u8_at(images[0], 2, 2)[1], 128);
}

}  // namespace
}  // namespace texstitch
