// The engine, drawing into an OSMesa context through the same code path as the editor.
// Screenshots are compared with baselines in tests/baselines/: at most 0.1 % of the pixels may
// differ by more than 5/255 (filament's tolerance), since llvmpipe's rasterisation is exact but
// a future Mesa may round differently at triangle edges. Baselines are refreshed only after a
// person has looked at the new image (written to build/tests/screenshots/ on failure).
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "bake.h"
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

#define REQUIRE_GL(ctx)                             \
    if (!(ctx).ok()) GTEST_SKIP() << (ctx).error(); \
    do {                                            \
    } while (false)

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
        const Image shot = engine::read_framebuffer(kWidth, kHeight);
        const std::string name = lit ? "viewport_cesium_man_lit" : "viewport_cesium_man_unlit";
        const test::CompareResult r = test::compare_with_baseline(
            shot, kBaselines + "/" + name + ".png", kOutput, name, 5, 0.001);
        EXPECT_TRUE(r.ok) << r.message;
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
    const std::string out = kOutput + "/baked-sample";
    std::filesystem::remove_all(out);
    app::BakeResult baked;
    app::BakeOptions options;
    options.out_dir = out;
    app::ExitCode code;
    ASSERT_EQ(app::bake(project, options, &baked, &code), "");
    ASSERT_EQ(baked.outputs.size(), 1u);
    // The stitched texels, exactly as the stitch module produced them (before JPEG encoding).
    io::Model& model = baked.model;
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
    EXPECT_EQ(back,
              engine::to_display_rgba8(stitched, Rect{0, 0, stitched.width, stitched.height}));

    renderer.draw(framed(renderer, 3.14159265f), kWidth, kHeight, engine::ViewSettings{});
    const Image shot = engine::read_framebuffer(kWidth, kHeight);
    const test::CompareResult r =
        test::compare_with_baseline(shot, kBaselines + "/viewport_cesium_man_stitched_back.png",
                                    kOutput, "viewport_cesium_man_stitched_back", 5, 0.001);
    EXPECT_TRUE(r.ok) << r.message;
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

}  // namespace
}  // namespace texstitch
