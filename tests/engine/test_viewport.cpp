// The engine, drawing into an OSMesa context through the same code path as the editor.
// Screenshots are compared with baselines in tests/baselines/, each named after its test
// (SUITE.TEST[.VARIANT].png, as ctest lists the test): at most 0.1 % of the pixels may
// differ by more than 5/255 (filament's tolerance), since llvmpipe's rasterisation is exact but
// a future Mesa may round differently at triangle edges. Baselines are refreshed only after a
// person has looked at the new image (written to build/tests/screenshots/ on failure).
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "support/image_compare.h"
#include "support/osmesa_context.h"
#include "support/scenes.h"
#include "texstitch/engine/renderer.h"
#include "texstitch/io/image_io.h"
#include "texstitch/io/model.h"
#include "texstitch/io/project.h"

namespace texstitch {
namespace {

constexpr int kWidth = 320, kHeight = 240;
const std::string kSample = std::string(TEXSTITCH_SOURCE_DIR) + "/resources/samples/cesium-man";
const std::string kBaselines = std::string(TEXSTITCH_SOURCE_DIR) + "/tests/baselines";
const std::string kOutput = std::string(TEXSTITCH_BINARY_DIR) + "/screenshots";

std::vector<Image> load_images(const io::Model& m) {
    std::vector<Image> images(m.images.size());
    for (std::size_t i = 0; i < m.images.size(); ++i) {
        if (!m.images[i].used) continue;
        io::ImageFileInfo info;
        const std::string e =
            m.images[i].path.empty()
                ? io::read_image(m.images[i].embedded, m.images[i].name, &images[i], &info)
                : io::read_image(m.images[i].path, &images[i], &info);
        EXPECT_EQ(e, "");
    }
    return images;
}

engine::OrbitCamera framed(const engine::Renderer& r, float yaw) {
    engine::OrbitCamera camera;
    camera.aspect = static_cast<float>(kWidth) / static_cast<float>(kHeight);
    camera.yaw = yaw;
    camera.pitch = 0.15f;
    camera.frame(r.bounds_min(), r.bounds_max());
    return camera;
}

// The running test's baseline name: "engine_viewport.TEST", and ".VARIANT" for a test with more
// than one picture.
std::string baseline_name(const std::string& variant = "") {
    const ::testing::TestInfo* t = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string(t->test_suite_name()) + "." + t->name();
    return variant.empty() ? name : name + "." + variant;
}

// The screenshot matches the running test's baseline within the tolerance above.
void expect_matches_baseline(const Image& shot, const std::string& variant = "") {
    const std::string name = baseline_name(variant);
    const test::CompareResult r = test::compare_with_baseline(
        shot, kBaselines + "/" + name + ".png", kOutput, name, 5, 0.001);
    EXPECT_TRUE(r.ok) << r.message;
}

// A context that cannot be made fails the test (never a skip: a GL test that vanished would
// leave the suite green).
#define REQUIRE_GL(ctx) ASSERT_TRUE((ctx).ok()) << "no OSMesa GL 3.3 context: " << (ctx).error()

TEST(engine_viewport, sample_model_matches_its_baseline_lit_and_unlit) {
    test::OffscreenContext ctx(kWidth, kHeight);
    REQUIRE_GL(ctx);
    io::Model model;
    ASSERT_EQ(io::load_model(kSample + "/model/CesiumMan.gltf", &model), "");
    engine::Renderer renderer;
    ASSERT_EQ(renderer.init(), "");
    renderer.set_scene(model.scene, load_images(model));
    for (bool lit : {true, false}) {
        engine::ViewSettings view;
        view.lit = lit;
        renderer.draw(framed(renderer, 0.0f), kWidth, kHeight, view);
        ASSERT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
        expect_matches_baseline(engine::read_framebuffer(kWidth, kHeight), lit ? "lit" : "unlit");
    }
}

// The stitched sample, drawn after the preview texture was updated from the stitch module's
// output: the texture read back from GL equals that output, texel for texel, and the viewport
// from behind shows the F on the back.
TEST(engine_viewport, preview_texture_equals_the_stitch_output) {
    test::OffscreenContext ctx(kWidth, kHeight);
    REQUIRE_GL(ctx);
    io::Project project;
    ASSERT_EQ(io::load_project(kSample + "/tattoo.json", &project, nullptr), "");
    io::Model model;
    ASSERT_EQ(io::load_model(io::resolve_path(project, project.model), &model), "");
    // The sample's stitches, stitched by the stitch module (each its detail as colour).
    std::vector<Image> images = load_images(model);
    Stitcher stitcher(model.scene);
    std::vector<DetailPyramid> details(project.stitches.size());
    std::vector<StitchLayer> layers;
    for (std::size_t i = 0; i < project.stitches.size(); ++i) {
        Image d;
        io::ImageFileInfo info;
        ASSERT_EQ(io::read_image(io::resolve_path(project, project.stitches[i].detail), &d, &info),
                  "");
        ASSERT_EQ(prepare_detail(d, true, &details[i]), "");
        layers.push_back({&details[i], project.stitches[i].box, project.stitches[i].options});
    }
    const std::vector<Image> sources = images;
    const StackReport report = stitcher.apply(images, layers);
    ASSERT_EQ(report.changed_images.size(), 1u);
    const int image = report.changed_images[0];

    engine::Renderer renderer;
    ASSERT_EQ(renderer.init(), "");
    renderer.set_scene(model.scene, sources);
    const Image& stitched = images[static_cast<std::size_t>(image)];
    renderer.update_image(image, stitched, Rect{0, 0, stitched.width, stitched.height});
    // Read the texture back: GL hands back the sRGB bytes it was given.
    std::vector<std::uint8_t> back(static_cast<std::size_t>(stitched.width) * stitched.height * 4);
    GLint bound = 0;
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &bound);
    ASSERT_NE(bound, 0);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back.data());
    // The expectation written here: an 8-bit sRGB RGB texture is uploaded as its own bytes,
    // alpha 255.
    ASSERT_EQ(stitched.type, PixelType::U8);
    ASSERT_EQ(stitched.channels, 3);
    std::vector<std::uint8_t> want(back.size());
    for (std::size_t p = 0; p < want.size() / 4; ++p) {
        for (int c = 0; c < 3; ++c) want[p * 4 + c] = stitched.pixels[p * 3 + c];
        want[p * 4 + 3] = 255;
    }
    EXPECT_TRUE(back == want);

    renderer.draw(framed(renderer, 3.14159265f), kWidth, kHeight, engine::ViewSettings{});
    expect_matches_baseline(engine::read_framebuffer(kWidth, kHeight));
}

// Normal maps under the viewport's lighting, analytically: a unit quad facing the camera, white,
// with a constant tangent-space normal map. The centre pixel must show the key + fill shading of
// the normal carried into the world through T = +u, B = up the image (glTF: -v), N: a flat map
// changes nothing, +X tilts towards +u, +Y towards the image's top, and a mirrored island (u
// running the other way) tilts the other way. Unlit, the normal map changes nothing.
TEST(engine_viewport, normal_maps_bend_the_lighting_as_the_tangent_frame_says) {
    test::OffscreenContext ctx(kWidth, kHeight);
    REQUIRE_GL(ctx);
    auto encode = [](float v) {
        return static_cast<std::uint8_t>(std::lround((v + 1.0f) * 127.5f));
    };
    auto decode = [](std::uint8_t b) { return static_cast<float>(b) / 255.0f * 2.0f - 1.0f; };
    auto shade = [&](glm::vec3 tangent_normal, bool mirrored, bool with_map, bool lit) {
        Primitive quad = test::unit_quad();
        quad.normals.assign(quad.positions.size(), glm::vec3(0.0f, 0.0f, 1.0f));
        if (mirrored)
            for (glm::vec2& uv : quad.uv_sets[0]) uv.x = 1.0f - uv.x;
        Scene scene = test::scene_of({quad}, 4, 4);
        scene.image_sizes.push_back({4, 4});
        if (with_map) scene.materials[0].channels[static_cast<int>(Channel::Normal)].image = 1;
        std::vector<Image> images = {
            test::solid_image(4, 4, 255, 255, 255),
            test::solid_image(4, 4, encode(tangent_normal.x), encode(tangent_normal.y),
                              encode(tangent_normal.z))};
        images[1].encoding = Encoding::Linear;
        engine::Renderer renderer;
        EXPECT_EQ(renderer.init(), "");
        renderer.set_scene(scene, images);
        engine::OrbitCamera camera;
        camera.aspect = static_cast<float>(kWidth) / static_cast<float>(kHeight);
        camera.frame(glm::vec3(-0.5f, -0.5f, 0.0f), glm::vec3(0.5f, 0.5f, 0.0f));
        engine::ViewSettings view;
        view.lit = lit;
        renderer.draw(camera, kWidth, kHeight, view);
        const Image shot = engine::read_framebuffer(kWidth, kHeight);
        return static_cast<int>(
            shot.pixels[(static_cast<std::size_t>(kHeight / 2) * kWidth + kWidth / 2) * 4]);
    };
    // mesh.frag's lighting at the centre, where the eye is straight in front (+Z).
    auto expected = [&](glm::vec3 tangent_normal, float t_sign) {
        const glm::vec3 m(decode(encode(tangent_normal.x)), decode(encode(tangent_normal.y)),
                          decode(encode(tangent_normal.z)));
        const glm::vec3 n = glm::normalize(glm::vec3(t_sign * m.x, m.y, m.z));
        const glm::vec3 key = glm::normalize(glm::vec3(0.3f, 0.6f, 1.2f));
        const float l = 0.25f * (0.5f + 0.5f * n.y) + 0.85f * std::max(glm::dot(n, key), 0.0f);
        const float c = std::clamp(l, 0.0f, 1.0f);
        const float e = c <= 0.0031308f ? c * 12.92f : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
        return static_cast<int>(std::lround(e * 255.0f));
    };
    const glm::vec3 flat(0.0f, 0.0f, 1.0f), right(0.6f, 0.0f, 0.8f), up(0.0f, 0.6f, 0.8f);
    EXPECT_NEAR(shade(flat, false, false, true), expected(flat, 1.0f), 2);
    EXPECT_NEAR(shade(flat, false, true, true), shade(flat, false, false, true), 2);
    EXPECT_NEAR(shade(right, false, true, true), expected(right, 1.0f), 2);
    EXPECT_NEAR(shade(up, false, true, true), expected(up, 1.0f), 2);
    EXPECT_NEAR(shade(right, true, true, true), expected(right, -1.0f), 2);
    // The three tilts really are different pictures, and unlit ignores the map.
    EXPECT_GT(std::abs(expected(right, 1.0f) - expected(right, -1.0f)), 10);
    EXPECT_GT(std::abs(expected(up, 1.0f) - expected(flat, 1.0f)), 10);
    EXPECT_EQ(shade(right, false, true, false), shade(flat, false, false, false));
}

// The bytes the viewport uploads for 16-bit and float images, against the sRGB formula written
// here: linear colour is encoded (clamped to [0, 1], rounded), alpha and data are not; grey and
// grey + alpha expand to RGBA.
TEST(engine_upload, display_bytes_follow_the_srgb_formula) {
    const auto srgb = [](double l) {
        l = std::clamp(l, 0.0, 1.0);
        const double e = l <= 0.0031308 ? 12.92 * l : 1.055 * std::pow(l, 1.0 / 2.4) - 0.055;
        return static_cast<int>(std::lround(e * 255.0));
    };
    const auto unit = [](double v) {
        return static_cast<int>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0));
    };
    // Float grey + alpha, linear.
    const float grey[] = {0.0f, 1.0f, 0.002f, 0.5f, 0.214f, 0.25f, 0.5f, 1.0f, 1.0f, 0.0f, -0.5f, 2.0f};
    Image f;
    f.width = 6;
    f.height = 1;
    f.channels = 2;
    f.type = PixelType::F32;
    f.encoding = Encoding::Linear;
    f.pixels.resize(sizeof grey);
    std::memcpy(f.pixels.data(), grey, sizeof grey);
    for (bool as_data : {false, true}) {
        const std::vector<std::uint8_t> got = engine::to_display_rgba8(f, Rect{0, 0, 6, 1}, as_data);
        ASSERT_EQ(got.size(), 24u);
        for (int p = 0; p < 6; ++p) {
            const double g = grey[p * 2], a = grey[p * 2 + 1];
            for (int c = 0; c < 3; ++c)
                EXPECT_EQ(got[static_cast<std::size_t>(p * 4 + c)], as_data ? unit(g) : srgb(g))
                    << "pixel " << p << (as_data ? " as data" : "");
            EXPECT_EQ(got[static_cast<std::size_t>(p * 4 + 3)], unit(a)) << "pixel " << p;
        }
    }
    // 16-bit RGB, linear: encoded; the same values tagged sRGB: kept.
    const std::uint16_t rgb[] = {0, 32768, 65535, 1000, 20000, 50000};
    Image u;
    u.width = 2;
    u.height = 1;
    u.channels = 3;
    u.type = PixelType::U16;
    u.encoding = Encoding::Linear;
    u.pixels.resize(sizeof rgb);
    std::memcpy(u.pixels.data(), rgb, sizeof rgb);
    for (Encoding e : {Encoding::Linear, Encoding::SRGB}) {
        u.encoding = e;
        const std::vector<std::uint8_t> got = engine::to_display_rgba8(u, Rect{0, 0, 2, 1});
        for (int p = 0; p < 2; ++p) {
            for (int c = 0; c < 3; ++c) {
                const double v = rgb[p * 3 + c] / 65535.0;
                EXPECT_EQ(got[static_cast<std::size_t>(p * 4 + c)],
                          e == Encoding::Linear ? srgb(v) : unit(v))
                    << "pixel " << p << " channel " << c;
            }
            EXPECT_EQ(got[static_cast<std::size_t>(p * 4 + 3)], 255);
        }
    }
}

TEST(engine_camera, orbit_pan_zoom_and_frame) {
    engine::OrbitCamera c;
    c.frame(glm::vec3(-1.0f), glm::vec3(1.0f));
    EXPECT_NEAR(glm::length(c.target), 0.0f, 1e-6f);
    // Looking along -Z from +Z at yaw 0.
    EXPECT_GT(c.eye().z, 1.0f);
    const float d = c.distance;
    c.zoom(0.5f);
    EXPECT_FLOAT_EQ(c.distance, 0.5f * d);
    c.orbit(0.0f, 10.0f);
    EXPECT_LE(c.pitch, glm::radians(89.0f) + 1e-6f);
    const glm::vec3 before = c.target;
    c.pan(0.1f, 0.0f);
    EXPECT_GT(glm::length(c.target - before), 0.0f);
    EXPECT_NEAR(c.target.y, before.y, 1e-5f) << "a horizontal pan at this pitch stays level";
}

// The wireframe draws the meshes' own vertex arrays with the overlay program and a constant dark
// grey: the overlay's inputs must not alias any mesh attribute (tangents, the metallic-roughness
// uv, ...), or the lines take those values as their colour.
TEST(engine_viewport, wireframe_stays_grey_over_every_material_channel) {
    test::OffscreenContext ctx(kWidth, kHeight);
    REQUIRE_GL(ctx);
    Primitive quad = test::unit_quad();
    quad.normals.assign(quad.positions.size(), glm::vec3(0.0f, 0.0f, 1.0f));
    Scene scene = test::scene_of({quad}, 4, 4);
    for (Channel c : {Channel::Normal, Channel::MetallicRoughness, Channel::Occlusion})
        scene.materials[0].channels[static_cast<int>(c)].image = 0;
    std::vector<Image> images = {test::solid_image(4, 4, 255, 255, 255)};
    engine::Renderer renderer;
    ASSERT_EQ(renderer.init(), "");
    renderer.set_scene(scene, images);
    engine::OrbitCamera camera;
    camera.aspect = static_cast<float>(kWidth) / static_cast<float>(kHeight);
    camera.frame(glm::vec3(-0.5f, -0.5f, 0.0f), glm::vec3(0.5f, 0.5f, 0.0f));
    engine::ViewSettings view;
    view.lit = false;
    view.wireframe = true;
    renderer.draw(camera, kWidth, kHeight, view);
    const Image shot = engine::read_framebuffer(kWidth, kHeight);
    // The quad's diagonal edge crosses the centre: grey lines over white, so R = G = B there.
    std::size_t line = 0;
    for (int d = -20; d <= 20; ++d) {
        const std::size_t i =
            (static_cast<std::size_t>(kHeight / 2 + d) * kWidth + kWidth / 2 + d) * 4;
        const std::uint8_t* p = shot.pixels.data() + i;
        if (p[0] > 250) continue;  // off the line
        ++line;
        EXPECT_LE(std::abs(p[0] - p[1]), 2) << d;
        EXPECT_LE(std::abs(p[1] - p[2]), 2) << d;
    }
    EXPECT_GT(line, 0u);
}

// A lit, normal-mapped stitch on a real model: WaterBottle with a scar material (its normal map,
// and a roughness map, both shaped by the scar's height as mask). The relief must show: the
// render differs from the unstitched bottle inside the box and nowhere else, and it matches its
// baseline.
TEST(engine_viewport, scar_material_on_the_water_bottle_shows_its_relief) {
    test::OffscreenContext ctx(kWidth, kHeight);
    REQUIRE_GL(ctx);
    const std::string assets = TEXSTITCH_ASSETS_DIR;
    io::Model model;
    ASSERT_EQ(io::load_model(assets + "/WaterBottle/glTF/WaterBottle.gltf", &model), "");
    // The scar material's layers as a project's stitch with a roughness map makes them
    // (docs/detail-maps.md): its normal map into the normal texture, then its height map as
    // roughness with Max, both shaped by the height map as the stitch's mask.
    Box box;
    box.center = {0.0f, 0.0f, 0.06f};
    box.rotation = glm::angleAxis(glm::radians(30.0f), glm::vec3(0, 0, 1));
    box.size = {0.025f, 0.1f, 0.05f};
    Image normals, height;
    io::ImageFileInfo info;
    ASSERT_EQ(io::read_image(assets + "/details/scar_normal.png", &normals, &info), "");
    ASSERT_EQ(io::read_image(assets + "/details/scar_height.png", &height, &info), "");
    StitchOptions normal_options;
    normal_options.target = Channel::Normal;
    StitchOptions rough_options;
    rough_options.source = MapKind::Roughness;
    rough_options.target = default_channel(MapKind::Roughness);
    rough_options.blend = BlendMode::Max;
    DetailPyramid normal_detail, rough_detail;
    DetailPrepare how = detail_prepare_for(normal_options);
    how.mask = &height;
    ASSERT_EQ(prepare_detail(normals, how, &normal_detail), "");
    how = detail_prepare_for(rough_options);
    how.mask = &height;
    ASSERT_EQ(prepare_detail(height, how, &rough_detail), "");
    const std::vector<StitchLayer> layers = {{&normal_detail, box, normal_options},
                                             {&rough_detail, box, rough_options}};
    std::vector<Image> images = load_images(model);
    const std::vector<Image> sources = images;
    Stitcher stitcher(model.scene);
    const StackReport report = stitcher.apply(images, layers);
    ASSERT_EQ(report.changed_images.size(), 2u);  // the normal map and the packed ORM texture

    engine::Renderer renderer;
    ASSERT_EQ(renderer.init(), "");
    renderer.set_scene(model.scene, sources);
    engine::OrbitCamera camera;
    camera.aspect = static_cast<float>(kWidth) / static_cast<float>(kHeight);
    camera.target = box.center - glm::vec3(0.0f, 0.0f, 0.006f);
    camera.distance = 0.16f;
    camera.pitch = 0.0f;
    camera.yaw = 0.0f;
    renderer.draw(camera, kWidth, kHeight, engine::ViewSettings{});
    const Image plain = engine::read_framebuffer(kWidth, kHeight);
    for (int image : report.changed_images) {
        const Image& img = images[static_cast<std::size_t>(image)];
        renderer.update_image(image, img, Rect{0, 0, img.width, img.height});
    }
    renderer.draw(camera, kWidth, kHeight, engine::ViewSettings{});
    const Image shot = engine::read_framebuffer(kWidth, kHeight);

    // Where the render changed: inside the box's outline on screen, and there a lot.
    const glm::mat4 vp = camera.projection() * camera.view();
    const glm::mat3 to_box = glm::mat3_cast(glm::inverse(box.rotation));
    std::size_t inside_changed = 0, outside_changed = 0;
    for (int y = 0; y < kHeight; ++y) {
        for (int x = 0; x < kWidth; ++x) {
            const std::size_t i = (static_cast<std::size_t>(y) * kWidth + x) * 4;
            int diff = 0;
            for (int c = 0; c < 3; ++c)
                diff = std::max(diff, std::abs(int(shot.pixels[i + c]) - int(plain.pixels[i + c])));
            if (diff <= 2) continue;
            // The pixel's ray at the box's depth, in box space (rows run down the image).
            const glm::vec2 ndc((x + 0.5f) / kWidth * 2.0f - 1.0f,
                                1.0f - (y + 0.5f) / kHeight * 2.0f);
            const glm::vec4 clip_centre = vp * glm::vec4(box.center, 1.0f);
            const glm::vec4 world =
                glm::inverse(vp) * glm::vec4(ndc, clip_centre.z / clip_centre.w, 1.0f);
            const glm::vec3 local = to_box * (glm::vec3(world) / world.w - box.center);
            const bool inside = std::fabs(local.x) <= 0.5f * box.size.x * 1.1f &&
                                std::fabs(local.y) <= 0.5f * box.size.y * 1.1f;
            (inside ? inside_changed : outside_changed) += 1;
        }
    }
    EXPECT_GT(inside_changed, 500u);
    EXPECT_EQ(outside_changed, 0u);
    expect_matches_baseline(shot);
}

}  // namespace
}  // namespace texstitch
