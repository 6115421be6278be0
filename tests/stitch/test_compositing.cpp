// Step 6, compositing (compositing.h, pixel_codec.*): the sRGB codec, blend modes in linear
// light, data channels written one component at a time, and normals combined by reorientation.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/gtc/quaternion.hpp>

#include "compositing.h"
#include "pixel_codec.h"
#include "support/scenes.h"
#include "texstitch/stitch.h"

namespace texstitch {
namespace {

using test::box_at;
using test::layer;

// The sRGB curve (IEC 61966-2-1), written out here so that no expectation comes from the codec.
double srgb_to_linear_ref(double c) {
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}
double linear_to_srgb_ref(double l) {
    return l <= 0.0031308 ? l * 12.92 : 1.055 * std::pow(l, 1.0 / 2.4) - 0.055;
}

float degrees_between(glm::vec3 a, glm::vec3 b) {
    const float c = glm::dot(glm::normalize(a), glm::normalize(b));
    return glm::degrees(std::acos(std::clamp(c, -1.0f, 1.0f)));
}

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

TEST(compositing, partial_coverage_mixes_colours_in_linear_light_and_keeps_the_alpha) {
    // An sRGB texel under a detail of straight colour (0.1, 0.6, 0.9), alpha 0.5, at coverage
    // 0.8: each channel moves 40 % of the way to the detail, in linear light.
    std::uint8_t texel[4] = {200, 100, 50, 77};
    const glm::vec3 colour(0.1f, 0.6f, 0.9f);
    const glm::vec4 premultiplied(colour * 0.5f, 0.5f);
    ASSERT_TRUE(internal::composite_texel<PixelType::U8>(texel, 4, true, BlendMode::Over,
                                                         premultiplied, 0.8f));
    const std::uint8_t before[3] = {200, 100, 50};
    for (int c = 0; c < 3; ++c) {
        const double dst = srgb_to_linear_ref(before[c] / 255.0);
        const double mixed = dst + (static_cast<double>(colour[c]) - dst) * 0.4;
        EXPECT_NEAR(texel[c], std::lround(255.0 * linear_to_srgb_ref(mixed)), 1) << c;
    }
    EXPECT_EQ(texel[3], 77) << "the material's alpha is never changed";
}

TEST(compositing, every_blend_mode_follows_its_formula) {
    // Linear float texels, an opaque detail: B(dst, src) exactly.
    struct Case {
        BlendMode mode;
        float dst, src, expected;
    } cases[] = {
        {BlendMode::Over, 0.5f, 0.4f, 0.4f},     {BlendMode::Multiply, 0.5f, 0.4f, 0.2f},
        {BlendMode::Screen, 0.5f, 0.4f, 0.7f},   {BlendMode::Overlay, 0.5f, 0.4f, 0.4f},
        {BlendMode::Overlay, 0.8f, 0.4f, 0.76f}, {BlendMode::Add, 0.5f, 0.4f, 0.9f},
        {BlendMode::Max, 0.5f, 0.4f, 0.5f},      {BlendMode::Min, 0.5f, 0.4f, 0.4f},
    };
    for (const Case& c : cases) {
        float texel[4] = {c.dst, c.dst, c.dst, 1.0f};
        ASSERT_TRUE(internal::composite_texel<PixelType::F32>(
            texel, 4, false, c.mode, glm::vec4(c.src, c.src, c.src, 1.0f), 1.0f));
        EXPECT_NEAR(texel[0], c.expected, 1e-6f) << blend_mode_name(c.mode) << " over " << c.dst;
    }
}

TEST(compositing, a_grey_target_takes_the_luminance_of_a_colour_detail) {
    // Rec. 709 luminance of opaque linear red: 0.2126.
    float grey[1] = {0.0f};
    ASSERT_TRUE(internal::composite_texel<PixelType::F32>(grey, 1, false, BlendMode::Over,
                                                          glm::vec4(1, 0, 0, 1), 1.0f));
    EXPECT_NEAR(grey[0], 0.2126f, 1e-6f);
}

TEST(compositing, zero_coverage_writes_nothing) {
    std::uint8_t texel[4] = {1, 2, 3, 4};
    EXPECT_FALSE(internal::composite_texel<PixelType::U8>(texel, 4, true, BlendMode::Over,
                                                          glm::vec4(0.5f, 0.5f, 0.5f, 1.0f), 0.0f));
    EXPECT_FALSE(internal::composite_texel<PixelType::U8>(texel, 4, true, BlendMode::Over,
                                                          glm::vec4(0.0f), 1.0f));
    const std::uint8_t same[4] = {1, 2, 3, 4};
    EXPECT_TRUE(std::equal(texel, texel + 4, same));
}

TEST(compositing, a_data_route_writes_only_its_components) {
    // Roughness (detail component 0) into G of a linear RGBA8 texel, at coverage 0.5: G goes
    // halfway to 200/255, R, B and A stay.
    std::uint8_t texel[4] = {10, 20, 30, 40};
    internal::DataRoute route;
    route.count = 1;
    route.dst[0] = 1;
    route.src[0] = 0;
    const float v = 200.0f / 255.0f;
    ASSERT_TRUE(internal::composite_data<PixelType::U8>(texel, route, BlendMode::Over,
                                                        glm::vec4(v, v, v, 1.0f), 0.5f));
    EXPECT_EQ(texel[0], 10);
    EXPECT_EQ(texel[1], std::lround((20.0 + 200.0) / 2.0));
    EXPECT_EQ(texel[2], 30);
    EXPECT_EQ(texel[3], 40);
}

TEST(compositing, reoriented_normal_mapping_turns_the_detail_by_the_rotation_to_the_base) {
    // The detail, relative to +Z, turned by the rotation that takes +Z onto the base normal.
    const glm::vec3 detail = glm::normalize(glm::vec3(0.3f, -0.2f, 0.9f));
    for (const glm::vec3 base : {glm::vec3(0, 0, 1), glm::normalize(glm::vec3(0.4f, 0.1f, 0.8f)),
                                 glm::normalize(glm::vec3(-0.6f, 0.5f, 0.3f))}) {
        const glm::vec3 z(0, 0, 1);
        const glm::vec3 axis = glm::cross(z, base);
        const glm::quat turn = glm::length(axis) > 0.0f
                                   ? glm::angleAxis(std::acos(base.z), glm::normalize(axis))
                                   : glm::quat(1, 0, 0, 0);
        EXPECT_LT(degrees_between(internal::reorient_normal(base, detail), turn * detail), 0.01f)
            << base.x << "," << base.y << "," << base.z;
    }
}

TEST(compositing, the_detail_frame_follows_the_box_x_axis_in_the_tangent_plane) {
    // On a surface facing +Z whose tangent is turned by a from the box's X, the detail's +X (the
    // box's X) is cos(a) T - sin(a) B in the mesh frame (T, B = w N x T); mirrored (w = -1), B
    // flips, and so does that component.
    const glm::vec3 N(0, 0, 1);
    for (float degrees : {0.0f, 30.0f, 135.0f}) {
        const float a = glm::radians(degrees);
        const glm::vec3 t(std::cos(a), std::sin(a), 0.0f);
        for (float w : {1.0f, -1.0f}) {
            glm::vec3 out;
            ASSERT_TRUE(internal::detail_in_tangent_space({1, 0, 0}, N, t, w, &out));
            const glm::vec3 B = w * glm::cross(N, t);
            const glm::vec3 box_x(1, 0, 0);
            const glm::vec3 expected(glm::dot(box_x, t), glm::dot(box_x, B), 0.0f);
            EXPECT_LT(degrees_between(out, expected), 0.01f) << degrees << " w " << w;
        }
    }
}

TEST(compositing, a_normal_that_does_not_change_keeps_its_bytes) {
    // A flat detail over a flat normal texel changes nothing: the texel is not written.
    std::uint8_t texel[3] = {128, 128, 255};
    EXPECT_FALSE(internal::composite_normal<PixelType::U8>(texel, {0, 0, 1}, 1.0f));
    EXPECT_EQ(texel[0], 128);
    EXPECT_EQ(texel[1], 128);
    EXPECT_EQ(texel[2], 255);
}

}  // namespace
}  // namespace texstitch
