// Bakes through the DCC formats (Assimp): one model as glTF, FBX and Collada stamps the same
// texture; an FBX with embedded textures writes them back under their embedded names.
// Fixtures: tests/fixtures/dcc (tests/fixtures/make_dcc_fixtures.py).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "bake.h"
#include "support/scenes.h"
#include "support/temp_dir.h"
#include "texstitch/io/image_io.h"

namespace fs = std::filesystem;

namespace texstitch {
namespace {

std::string fixture(const std::string& rel) {
    return std::string(TEXSTITCH_FIXTURES_DIR) + "/dcc/" + rel;
}

// Bakes the rose onto the front (+Z) of the sphere in `model`; returns the error, or "" with the
// written texture decoded into *out (and its file's info into *info).
std::string bake_sphere(const std::string& model, const test::TempDir& dir, Image* out,
                        io::ImageFileInfo* info, app::BakeResult* result) {
    io::Project project;
    project.directory = "/";
    project.model = fixture(model);
    io::ProjectStitch s;
    s.name = "rose";
    s.detail = test::asset("details/tattoo_rose.png");
    s.box = test::box_at({0.0f, 0.05f, 0.4f}, {0.5f, 0.5f, 0.4f});
    project.stitches.push_back(s);
    app::BakeOptions bo;
    bo.out_dir = dir.path();
    app::ExitCode code;
    std::string err = app::bake(project, bo, result, &code);
    if (!err.empty()) return err;
    if (result->outputs.size() != 1) return "expected one output";
    return io::read_image(result->outputs[0].path, out, info);
}

TEST(formats_bake, same_model_as_gltf_fbx_and_collada_bakes_to_the_same_texture) {
    Image source;
    io::ImageFileInfo source_info;
    ASSERT_EQ(io::read_image(fixture("sphere_color.png"), &source, &source_info), "");
    Image reference;
    for (const char* model : {"sphere.gltf", "sphere.fbx", "sphere.dae"}) {
        test::TempDir dir;
        Image baked;
        io::ImageFileInfo info;
        app::BakeResult result;
        ASSERT_EQ(bake_sphere(model, dir, &baked, &info, &result), "") << model;
        EXPECT_EQ(fs::path(result.outputs[0].path).filename(), "sphere_color.png") << model;
        ASSERT_EQ(baked.width, source.width);
        ASSERT_EQ(baked.pixels.size(), source.pixels.size());
        // The stamp changed a good part of the texture's front half (not a vacuous compare).
        std::size_t changed = 0;
        for (std::size_t i = 0; i < baked.pixels.size(); ++i)
            changed += baked.pixels[i] != source.pixels[i];
        EXPECT_GT(changed, baked.pixels.size() / 40) << model;
        if (reference.pixels.empty()) {
            reference = baked;
            continue;
        }
        // The same stamp. The FBX holds the very floats the glTF file does: identical up to 1 of
        // 255. Collada holds text with 7 significant digits (Blender writes 0.2499999702 as
        // 0.25), which moves UV edges by a millionth of a texel: texels on those edges can be
        // decided by the neighbouring face (centre or border pass) and filtered with its
        // footprint, a few levels apart. Seen: 77 of the 12288 components, at most 8 of 255.
        const bool text_floats = std::string(model) == "sphere.dae";
        int worst = 0;
        std::size_t differing = 0;
        for (std::size_t i = 0; i < baked.pixels.size(); ++i) {
            const int d = std::abs(int(baked.pixels[i]) - int(reference.pixels[i]));
            worst = std::max(worst, d);
            differing += d != 0;
        }
        EXPECT_LE(worst, text_floats ? 12 : 1) << model;
        EXPECT_LT(differing, text_floats ? baked.pixels.size() / 100 : 1) << model;
    }
}

TEST(formats_bake, embedded_fbx_textures_are_written_back_under_their_embedded_names) {
    test::TempDir embedded_dir, external_dir;
    Image embedded, external;
    io::ImageFileInfo ei, xi;
    app::BakeResult er, xr;
    ASSERT_EQ(bake_sphere("sphere_embedded.fbx", embedded_dir, &embedded, &ei, &er), "");
    ASSERT_EQ(bake_sphere("sphere.fbx", external_dir, &external, &xi, &xr), "");
    // Written as the file it was embedded as (sphere_embedded.fbm/sphere_color.png), in its
    // format, and stamped exactly as the same texture next to the file is.
    EXPECT_EQ(er.outputs[0].path, embedded_dir.file("sphere_color.png"));
    EXPECT_EQ(ei.format, "png");
    EXPECT_EQ(ei.channels, xi.channels);
    EXPECT_EQ(embedded.pixels, external.pixels);
    EXPECT_EQ(embedded_dir.files().size(), 1u);
}

}  // namespace
}  // namespace texstitch
