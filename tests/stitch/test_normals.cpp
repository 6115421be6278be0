// Normal maps (tangents.cpp, and the normal path of stamp and compositing): tangent frames,
// generated tangents, reoriented normal mapping, height to normals, masks, against analytic
// expectations.
//
// The normal tests recover the world-space normal a renderer would see from each stamped texel
// (its tangent-space value carried through the mesh's tangent frame, B = w * cross(N, T)) and
// compare it with the detail's normal carried into world space through the frame the contract
// defines: Z the surface normal, X the box's X axis projected into the tangent plane.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "support/scenes.h"
#include "texstitch/stitch.h"
#include "texstitch/tangents.h"

namespace texstitch {
namespace {

using test::box_at;
using test::layer;

constexpr float kPi = 3.14159265358979f;

float degrees_between(glm::vec3 a, glm::vec3 b) {
    const float c = glm::dot(glm::normalize(a), glm::normalize(b));
    return glm::degrees(std::acos(std::clamp(c, -1.0f, 1.0f)));
}

// An 8-bit RGB normal detail holding `n` everywhere, encoded as normal-map painters do (128 flat).
Image normal_detail(int w, int h, glm::vec3 n) {
    n = glm::normalize(n);
    Image img;
    img.width = w;
    img.height = h;
    img.channels = 3;
    img.encoding = Encoding::Linear;
    img.pixels.resize(static_cast<std::size_t>(w) * h * 3);
    for (std::size_t i = 0; i < img.pixels.size(); i += 3) {
        for (int c = 0; c < 3; ++c)
            img.pixels[i + c] = static_cast<std::uint8_t>(std::lround(n[c] * 127.0f + 128.0f));
    }
    return img;
}

// A 16-bit RGB normal map (glTF encoding v * 2 - 1) holding `n` everywhere.
Image normal_target16(int w, int h, glm::vec3 n = {0, 0, 1}) {
    n = glm::normalize(n);
    Image img;
    img.width = w;
    img.height = h;
    img.channels = 3;
    img.type = PixelType::U16;
    img.encoding = Encoding::Linear;
    img.pixels.resize(static_cast<std::size_t>(w) * h * 3 * 2);
    auto* p = reinterpret_cast<std::uint16_t*>(img.pixels.data());
    for (std::size_t i = 0; i < static_cast<std::size_t>(w) * h; ++i) {
        for (int c = 0; c < 3; ++c)
            p[i * 3 + c] = static_cast<std::uint16_t>(std::lround((n[c] * 0.5f + 0.5f) * 65535.0f));
    }
    return img;
}

glm::vec3 texel_normal16(const Image& img, int x, int y) {
    const auto* p = reinterpret_cast<const std::uint16_t*>(img.pixels.data()) +
                    (static_cast<std::size_t>(y) * img.width + x) * 3;
    return glm::normalize(glm::vec3(p[0], p[1], p[2]) * (2.0f / 65535.0f) - 1.0f);
}

// The unit quad facing +Z with tangents given: u = x + 0.5 (T = +X) or mirrored u = 0.5 - x
// (T = -X, w = -1); v = 0.5 - y in both, so the normal map's +Y is the scene's +Y.
Primitive quad_with_tangents(bool mirrored) {
    Primitive p = test::unit_quad();
    if (mirrored) {
        for (glm::vec2& uv : p.uv_sets[0]) uv.x = 1.0f - uv.x;
    }
    p.corner_tangents.assign(p.indices.size(),
                             mirrored ? glm::vec4(-1, 0, 0, -1) : glm::vec4(1, 0, 0, 1));
    return p;
}

// The world normal the texel at (x, y) of a flat +Z quad shows, given its tangent frame.
glm::vec3 world_normal(glm::vec3 t, glm::vec3 T, float w) {
    const glm::vec3 N(0, 0, 1);
    const glm::vec3 B = w * glm::cross(N, T);
    return glm::normalize(t.x * T + t.y * B + t.z * N);
}

struct Stamp {
    std::vector<Image> images;
    StackReport report;
};

Stamp stamp_normal(const Scene& scene, const Image& target, const Image& detail_image, Box box,
                   StitchOptions o = {}) {
    o.target = Channel::Normal;
    DetailPyramid d;
    EXPECT_EQ(prepare_detail(detail_image, detail_prepare_for(o), &d), "");
    Stitcher stitcher(scene);
    Stamp s;
    s.images = {target};
    s.report = stitcher.apply(s.images, {layer(d, box, o)});
    EXPECT_EQ(s.report.stitches[0].error, "");
    return s;
}

TEST(normals, flat_surface_shows_the_detail_normal_in_world_space) {
    const glm::vec3 d = glm::normalize(glm::vec3(0.35f, -0.2f, 0.9f));
    for (bool mirrored : {false, true}) {
        Scene scene = test::scene_of({quad_with_tangents(mirrored)}, 32, 32, Channel::Normal);
        const Stamp s = stamp_normal(scene, normal_target16(32, 32), normal_detail(16, 16, d),
                                     box_at({0, 0, 0}, {1, 1, 0.2f}));
        EXPECT_EQ(s.report.stitches[0].texels_written, 32u * 32u);
        const glm::vec3 T = mirrored ? glm::vec3(-1, 0, 0) : glm::vec3(1, 0, 0);
        float worst = 0.0f;
        for (int y = 0; y < 32; ++y)
            for (int x = 0; x < 32; ++x)
                worst =
                    std::max(worst, degrees_between(world_normal(texel_normal16(s.images[0], x, y),
                                                                 T, mirrored ? -1.0f : 1.0f),
                                                    d));
        EXPECT_LT(worst, 1.0f) << (mirrored ? "mirrored UVs" : "plain UVs");
    }
}

TEST(normals, generated_tangents_flip_handedness_on_a_mirrored_island) {
    for (bool mirrored : {false, true}) {
        Primitive p = quad_with_tangents(mirrored);
        const std::vector<glm::vec4> t = generate_corner_tangents(p, 0);
        ASSERT_EQ(t.size(), p.indices.size());
        for (const glm::vec4& v : t) {
            EXPECT_LT(
                degrees_between(glm::vec3(v), mirrored ? glm::vec3(-1, 0, 0) : glm::vec3(1, 0, 0)),
                0.01f);
            EXPECT_EQ(v.w, mirrored ? -1.0f : 1.0f);
        }
        // Stitching without tangents makes the same ones: the result is identical.
        const glm::vec3 d = glm::normalize(glm::vec3(0.5f, 0.3f, 0.8f));
        Scene given = test::scene_of({p}, 16, 16, Channel::Normal);
        p.corner_tangents.clear();
        Scene made = test::scene_of({p}, 16, 16, Channel::Normal);
        const Box box = box_at({0, 0, 0}, {1, 1, 0.2f});
        const Stamp a = stamp_normal(given, normal_target16(16, 16), normal_detail(8, 8, d), box);
        const Stamp b = stamp_normal(made, normal_target16(16, 16), normal_detail(8, 8, d), box);
        EXPECT_EQ(test::max_byte_difference(a.images[0], b.images[0]), 0);
    }
}

TEST(normals, turning_the_box_about_z_turns_the_stamped_normals) {
    const float tilt = 30.0f;
    const glm::vec3 d(std::sin(glm::radians(tilt)), 0.0f, std::cos(glm::radians(tilt)));
    Scene scene = test::scene_of({quad_with_tangents(false)}, 32, 32, Channel::Normal);
    for (float theta : {0.0f, 30.0f, 90.0f, 200.0f, 315.0f}) {
        const glm::quat q = glm::angleAxis(glm::radians(theta), glm::vec3(0, 0, 1));
        // Big enough to cover the quad in every turn.
        const Stamp s = stamp_normal(scene, normal_target16(32, 32), normal_detail(8, 8, d),
                                     box_at({0, 0, 0}, {1.5f, 1.5f, 0.2f}, q));
        for (int y = 0; y < 32; y += 5) {
            for (int x = 0; x < 32; x += 5) {
                const glm::vec3 t = texel_normal16(s.images[0], x, y);
                float azimuth = glm::degrees(std::atan2(t.y, t.x));
                float diff = std::fmod(azimuth - theta + 720.0f, 360.0f);
                if (diff > 180.0f) diff -= 360.0f;
                EXPECT_NEAR(diff, 0.0f, 1.0f) << "theta " << theta;
                EXPECT_NEAR(glm::degrees(std::acos(t.z)), tilt, 1.0f) << "theta " << theta;
            }
        }
    }
}

TEST(normals, curved_surface_follows_the_projected_box_frame) {
    // A cylinder around +Y, radius 1, with exact tangents along +u; the box faces +Z and is
    // tilted 20 degrees about Y, so the projected X axis differs from the tangent off centre.
    const float r = 1.0f, h = 2.0f;
    Primitive cyl = test::cylinder(r, h, 96);
    for (std::uint32_t v : cyl.indices) {
        const glm::vec3 n = cyl.normals[v];
        cyl.corner_tangents.push_back(glm::vec4(n.z, 0.0f, -n.x, 1.0f));
    }
    Scene scene = test::scene_of({cyl}, 512, 128, Channel::Normal);
    const glm::vec3 d = glm::normalize(glm::vec3(-0.3f, 0.4f, 0.85f));
    const glm::quat q = glm::angleAxis(glm::radians(20.0f), glm::vec3(0, 1, 0));
    const Stamp s = stamp_normal(scene, normal_target16(512, 128), normal_detail(8, 8, d),
                                 box_at({0, 0, 0.5f}, {1.6f, 1.2f, 1.2f}, q));
    const glm::vec3 box_x = q * glm::vec3(1, 0, 0);
    int checked = 0;
    float worst = 0.0f;
    for (int j = 0; j < 128; ++j) {
        const float y = (0.5f - (static_cast<float>(j) + 0.5f) / 128.0f) * h;
        if (std::fabs(y) > 0.5f) continue;
        for (int i = 0; i < 512; ++i) {
            const float phi = (static_cast<float>(i) + 0.5f) / 512.0f * 2.0f * kPi;
            const glm::vec3 N(std::sin(phi), 0.0f, std::cos(phi));
            const glm::vec3 p = r * N + glm::vec3(0, y, 0);
            const glm::vec3 local = glm::inverse(q) * (p - glm::vec3(0, 0, 0.5f));
            // Well inside the box, and facing it.
            if (std::fabs(local.x) > 0.7f || std::fabs(local.z) > 0.55f) continue;
            if (glm::dot(N, q * glm::vec3(0, 0, 1)) < 0.2f) continue;
            const glm::vec3 T(N.z, 0.0f, -N.x);
            const glm::vec3 B = glm::cross(N, T);
            const glm::vec3 t = texel_normal16(s.images[0], i, j);
            const glm::vec3 got = t.x * T + t.y * B + t.z * N;
            const glm::vec3 xd = glm::normalize(box_x - N * glm::dot(box_x, N));
            const glm::vec3 yd = glm::cross(N, xd);
            const glm::vec3 expected = d.x * xd + d.y * yd + d.z * N;
            worst = std::max(worst, degrees_between(got, expected));
            ++checked;
        }
    }
    EXPECT_GT(checked, 1000);
    EXPECT_LT(worst, 1.0f);
}

TEST(normals, flat_detail_leaves_every_byte_of_the_target) {
    // An 8-bit target of assorted, not quite unit-length normals (as real maps are).
    Image target = test::random_image(32, 32, 5, 3);
    for (std::size_t i = 0; i < target.pixels.size(); i += 3) target.pixels[i + 2] |= 0xC0;
    Scene scene = test::scene_of({quad_with_tangents(false)}, 32, 32, Channel::Normal);
    for (float opacity : {1.0f, 0.4f}) {
        StitchOptions o;
        o.opacity = opacity;
        o.angle_fade_start = 10.0f;
        o.angle_fade_end = 80.0f;
        const Stamp s = stamp_normal(scene, target, normal_detail(16, 16, {0, 0, 1}),
                                     box_at({0.1f, 0, 0}, {0.7f, 0.9f, 0.2f}), o);
        EXPECT_EQ(test::max_byte_difference(s.images[0], target), 0) << "opacity " << opacity;
        EXPECT_EQ(s.report.stitches[0].texels_written, 0u);
    }
}

TEST(normals, combines_with_the_existing_normal_by_reorientation) {
    // The target already leans 25 degrees towards +Y; a detail leaning 30 degrees towards +X must
    // come out as that detail turned by the rotation that takes +Z to the existing normal.
    const glm::vec3 base = glm::normalize(
        glm::vec3(0.0f, std::sin(glm::radians(25.0f)), std::cos(glm::radians(25.0f))));
    const glm::vec3 d(std::sin(glm::radians(30.0f)), 0.0f, std::cos(glm::radians(30.0f)));
    Scene scene = test::scene_of({quad_with_tangents(false)}, 16, 16, Channel::Normal);
    const glm::quat turn =
        glm::angleAxis(std::acos(base.z), glm::normalize(glm::cross(glm::vec3(0, 0, 1), base)));
    const glm::vec3 expected = turn * d;
    for (float opacity : {1.0f, 0.5f}) {
        StitchOptions o;
        o.opacity = opacity;
        const Stamp s = stamp_normal(scene, normal_target16(16, 16, base), normal_detail(8, 8, d),
                                     box_at({0, 0, 0}, {1, 1, 0.2f}), o);
        const glm::vec3 t = texel_normal16(s.images[0], 7, 9);
        if (opacity == 1.0f) {
            EXPECT_LT(degrees_between(t, expected), 1.0f);
        } else {
            // Half opacity: halfway between the old and the combined normal.
            EXPECT_LT(degrees_between(t, glm::normalize(base + expected)), 1.0f);
        }
    }
}

TEST(normals, directx_detail_gives_the_same_result_as_its_opengl_twin) {
    const glm::vec3 d = glm::normalize(glm::vec3(0.2f, 0.5f, 0.8f));
    Scene scene = test::scene_of({quad_with_tangents(false)}, 16, 16, Channel::Normal);
    const Box box = box_at({0, 0, 0}, {1, 1, 0.2f});
    const Stamp gl = stamp_normal(scene, normal_target16(16, 16), normal_detail(8, 8, d), box);
    StitchOptions dx;
    dx.normal_directx = true;
    const Stamp flipped = stamp_normal(scene, normal_target16(16, 16),
                                       normal_detail(8, 8, {d.x, -d.y, d.z}), box, dx);
    EXPECT_EQ(test::max_byte_difference(gl.images[0], flipped.images[0]), 0);
    EXPECT_GT(texel_normal16(gl.images[0], 8, 8).y, 0.4f);  // +Y up: leans to the scene's +Y
}

TEST(normals, height_detail_becomes_normals_with_its_strength) {
    // A ramp rising to the right across the detail: white over black is `strength` percent of the
    // stamp's width, so the slope is strength / 100 and the normals lean left by atan of it.
    Image ramp;
    ramp.width = 64;
    ramp.height = 8;
    ramp.channels = 1;
    ramp.type = PixelType::U16;
    ramp.encoding = Encoding::Linear;
    ramp.pixels.resize(64 * 8 * 2);
    auto* px = reinterpret_cast<std::uint16_t*>(ramp.pixels.data());
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 64; ++x)
            px[y * 64 + x] = static_cast<std::uint16_t>(std::lround(x / 63.0 * 65535.0));
    Scene scene = test::scene_of({quad_with_tangents(false)}, 32, 32, Channel::Normal);
    for (float strength : {20.0f, 60.0f}) {
        StitchOptions o;
        o.source = MapKind::Height;
        o.bump_strength = strength;
        const Stamp s =
            stamp_normal(scene, normal_target16(32, 32), ramp, box_at({0, 0, 0}, {1, 1, 0.2f}), o);
        // Detail pixels step by 1/63 of height per pixel: slope = strength/100 * 64/63.
        const float slope = strength / 100.0f * 64.0f / 63.0f;
        const glm::vec3 expected = glm::normalize(glm::vec3(-slope, 0.0f, 1.0f));
        EXPECT_LT(degrees_between(texel_normal16(s.images[0], 16, 16), expected), 1.0f);
    }
}

TEST(normals, a_mask_shapes_a_map_that_has_no_alpha) {
    // Left half of the mask opaque, right half clear: only the left half of the quad changes.
    Image mask = test::solid_image(8, 8, 0, 0, 0, 255, 1);
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 4; ++x) mask.pixels[static_cast<std::size_t>(y) * 8 + x] = 255;
    Scene scene = test::scene_of({quad_with_tangents(false)}, 16, 16, Channel::Normal);
    StitchOptions o;
    o.target = Channel::Normal;
    DetailPrepare how = detail_prepare_for(o);
    how.mask = &mask;
    DetailPyramid d;
    ASSERT_EQ(prepare_detail(normal_detail(8, 8, {0.5f, 0, 0.8f}), how, &d), "");
    const Image target = normal_target16(16, 16);
    std::vector<Image> images{target};
    Stitcher stitcher(scene);
    stitcher.apply(images, {layer(d, box_at({0, 0, 0}, {1, 1, 0.2f}), o)});
    EXPECT_GT(texel_normal16(images[0], 3, 8).x, 0.4f);
    EXPECT_LT(std::fabs(texel_normal16(images[0], 12, 8).x), 1e-3f);
}

}  // namespace
}  // namespace texstitch
