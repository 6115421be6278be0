// The round trip into the pipeline: `bake --gltf` writes a copy of the model that differs from
// its source only in the images it references. For every glTF and GLB model in ../shared/assets
// (the skinned, animated CesiumMan included), written both as .gltf and as .glb, the copy's JSON
// with the images left out equals the source's (nodes, meshes, accessors, skins, animations,
// morph targets, extensions, extras), every buffer keeps every byte, the copy loads, and its
// stitched images are the baked textures.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "bake.h"
#include "support/scenes.h"
#include "support/temp_dir.h"
#include "support/write_faults.h"
#include "texstitch/io/files.h"
#include "texstitch/io/image_io.h"
#include "texstitch/io/model.h"

namespace texstitch {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// A glTF or GLB file as the test reads it, independently of texstitch's writer.
struct Gltf {
    json doc;
    std::vector<std::uint8_t> bin;  // GLB binary chunk
    std::string dir;
};

Gltf read_gltf(const std::string& path) {
    Gltf g;
    g.dir = fs::path(path).parent_path().string();
    std::vector<std::uint8_t> bytes;
    EXPECT_EQ(io::read_file(path, &bytes), "");
    if (bytes.size() >= 12 && std::memcmp(bytes.data(), "glTF", 4) == 0) {
        std::uint32_t json_len, bin_len = 0;
        std::memcpy(&json_len, bytes.data() + 12, 4);
        g.doc = json::parse(bytes.begin() + 20, bytes.begin() + 20 + json_len);
        const std::size_t at = 20 + json_len;
        if (at + 8 <= bytes.size()) {
            std::memcpy(&bin_len, bytes.data() + at, 4);
            g.bin.assign(bytes.begin() + static_cast<std::ptrdiff_t>(at + 8),
                         bytes.begin() + static_cast<std::ptrdiff_t>(at + 8 + bin_len));
        }
    } else {
        g.doc = json::parse(bytes.begin(), bytes.end());
    }
    return g;
}

std::string percent_decode(const std::string& s) {
    std::string out;
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (s[i] == '%' && i + 2 < s.size()) {
            out += static_cast<char>(std::stoi(s.substr(i + 1, 2), nullptr, 16));
            i += 2;
        } else {
            out += s[i];
        }
    }
    return out;
}

// The bytes of buffer b: its file, or the GLB chunk. (No shared model uses data: buffers.)
std::vector<std::uint8_t> buffer_bytes(const Gltf& g, std::size_t b) {
    const json& buffer = g.doc["buffers"][b];
    if (!buffer.contains("uri")) {  // the GLB chunk, which may be padded past the buffer
        std::vector<std::uint8_t> bytes = g.bin;
        bytes.resize(std::min(bytes.size(), buffer["byteLength"].get<std::size_t>()));
        return bytes;
    }
    std::vector<std::uint8_t> bytes;
    EXPECT_EQ(io::read_file(g.dir + "/" + percent_decode(buffer["uri"].get<std::string>()), &bytes),
              "");
    return bytes;
}

class RoundTrip : public ::testing::TestWithParam<const char*> {};

TEST_P(RoundTrip, the_copy_differs_from_its_source_only_in_its_stitched_images) {
    const std::string source = test::asset(GetParam());
    io::Model loaded;
    ASSERT_EQ(io::load_model(source, &loaded), "");
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (const Primitive& p : loaded.scene.primitives)
        for (const glm::vec3& v : p.positions) {
            lo = glm::min(lo, v);
            hi = glm::max(hi, v);
        }
    for (const char* ext : {".gltf", ".glb"}) {
        SCOPED_TRACE(std::string(GetParam()) + " -> " + ext);
        test::TempDir dir;
        // A red square over the front of the model.
        const Image red = test::solid_image(32, 32, 255, 0, 0);
        ASSERT_EQ(io::write_image_atomic(dir.file("red.png"), red, io::ImageFileInfo{}), "");
        io::Project project;
        project.directory = dir.path();
        project.model = source;
        io::ProjectStitch s;
        s.name = "red";
        s.detail = "red.png";
        s.box.center = 0.5f * (lo + hi) + glm::vec3(0.0f, 0.0f, 0.25f * (hi.z - lo.z));
        s.box.size = glm::vec3(0.5f * (hi.x - lo.x), 0.5f * (hi.y - lo.y), hi.z - lo.z);
        project.stitches.push_back(s);
        app::BakeOptions options;
        options.out_dir = dir.file("out");
        options.gltf_out = dir.file(std::string("out/copy") + ext);
        app::BakeResult result;
        app::ExitCode code;
        ASSERT_EQ(app::bake(project, options, &result, &code), "");
        ASSERT_FALSE(result.outputs.empty());
        ASSERT_EQ(result.gltf_written, options.gltf_out);

        const Gltf a = read_gltf(source);
        const Gltf b = read_gltf(options.gltf_out);
        // The JSON with the images left out, and with the binary chunk's own bookkeeping
        // (a GLB's buffer 0 grows by the appended images, behind new buffer views) set aside.
        json ja = a.doc, jb = b.doc;
        ja.erase("images");
        jb.erase("images");
        const std::size_t views = ja.contains("bufferViews") ? ja["bufferViews"].size() : 0;
        if (jb.contains("bufferViews")) {
            ASSERT_GE(jb["bufferViews"].size(), views);
            jb["bufferViews"].erase(jb["bufferViews"].begin() + static_cast<std::ptrdiff_t>(views),
                                    jb["bufferViews"].end());
        }
        ASSERT_EQ(ja["buffers"].size(), jb["buffers"].size());
        for (std::size_t i = 0; i < ja["buffers"].size(); ++i) {
            json& x = ja["buffers"][i];
            json& y = jb["buffers"][i];
            // Keeps every byte: the copy's buffer starts with the source's bytes.
            const std::vector<std::uint8_t> sa = buffer_bytes(a, i), sb = buffer_bytes(b, i);
            ASSERT_GE(sb.size(), sa.size());
            EXPECT_TRUE(std::equal(sa.begin(), sa.end(), sb.begin())) << "buffer " << i;
            EXPECT_GE(y["byteLength"].get<std::size_t>(), x["byteLength"].get<std::size_t>());
            x.erase("byteLength");
            y.erase("byteLength");
            x.erase("uri");  // a GLB's chunk becomes copy.bin in a .gltf copy
            y.erase("uri");
        }
        EXPECT_EQ(ja, jb) << "the copy's JSON differs beyond its images";
        // The images: the same count, names and extras; the stitched ones point at new pixels.
        ASSERT_EQ(a.doc["images"].size(), b.doc["images"].size());
        for (std::size_t i = 0; i < a.doc["images"].size(); ++i) {
            const json& x = a.doc["images"][i];
            const json& y = b.doc["images"][i];
            for (const char* key : {"name", "extras", "extensions"}) {
                const json none;
                EXPECT_EQ(x.contains(key) ? x.at(key) : none, y.contains(key) ? y.at(key) : none)
                    << "image " << i << " " << key;
            }
        }

        // It loads, with the same geometry, and its stitched images are the baked textures.
        io::Model copy;
        ASSERT_EQ(io::load_model(options.gltf_out, &copy), "");
        ASSERT_EQ(copy.scene.primitives.size(), loaded.scene.primitives.size());
        for (std::size_t p = 0; p < copy.scene.primitives.size(); ++p) {
            EXPECT_EQ(copy.scene.primitives[p].indices, loaded.scene.primitives[p].indices);
            EXPECT_EQ(copy.scene.primitives[p].positions, loaded.scene.primitives[p].positions);
        }
        for (const app::BakeOutput& o : result.outputs) {
            Image baked, in_copy;
            io::ImageFileInfo info;
            ASSERT_EQ(io::read_image(o.path, &baked, &info), "");
            ASSERT_EQ(
                io::read_model_image(copy, static_cast<std::size_t>(o.image), &in_copy, &info), "");
            EXPECT_TRUE(baked.pixels == in_copy.pixels) << "image " << o.image;
            Image original;
            ASSERT_EQ(
                io::read_model_image(loaded, static_cast<std::size_t>(o.image), &original, &info),
                "");
            EXPECT_FALSE(original.pixels == in_copy.pixels) << "image " << o.image;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(shared_models, RoundTrip,
                         ::testing::Values("Avocado/glTF/Avocado.gltf",
                                           "BoxTextured/BoxTextured.gltf",
                                           "CesiumMan/glTF/CesiumMan.gltf",
                                           "CesiumMan/glTF-Binary/CesiumMan.glb",
                                           "DamagedHelmet/glTF/DamagedHelmet.gltf",
                                           "DamagedHelmet/glTF-Binary/DamagedHelmet.glb",
                                           "Duck/Duck.glb", "WaterBottle/glTF/WaterBottle.gltf"),
                         [](const ::testing::TestParamInfo<const char*>& param) {
                             std::string n = param.param;
                             n = n.substr(n.find_last_of('/') + 1);
                             for (char& c : n)
                                 if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                             return n;
                         });

TEST(round_trip, refuses_an_obj_a_bad_name_and_the_source_folder) {
    test::TempDir dir;
    io::Project project;
    project.directory = dir.path();
    project.model = test::asset("Duck/Duck.glb");
    io::ProjectStitch s;
    s.detail = test::asset("details/orientation_F.png");
    s.box.center = {0.1f, 0.9f, 0.5f};
    s.box.size = {0.5f, 0.5f, 0.8f};
    project.stitches.push_back(s);
    app::BakeOptions options;
    options.out_dir = dir.file("out");
    app::BakeResult result;
    app::ExitCode code;
    options.gltf_out = dir.file("out/copy.fbx");
    EXPECT_NE(app::bake(project, options, &result, &code).find("must be named .gltf or .glb"),
              std::string::npos);
    EXPECT_FALSE(fs::exists(dir.file("out/copy.fbx")));
    options.gltf_out = fs::path(test::asset("Duck/Duck.glb")).parent_path().string() + "/copy.glb";
    app::BakeResult again;
    EXPECT_NE(app::bake(project, options, &again, &code).find("source model's folder"),
              std::string::npos);
    EXPECT_FALSE(fs::exists(options.gltf_out));
    // An OBJ has no glTF to copy.
    std::vector<std::uint8_t> png;
    ASSERT_EQ(io::read_file(test::asset("details/TinyGrid.png"), &png), "");
    dir.write("grid.png", png);
    dir.write("quad.mtl", std::string("newmtl skin\nmap_Kd grid.png\n"));
    dir.write("quad.obj", std::string("mtllib quad.mtl\nv -0.5 -0.5 0\nv 0.5 -0.5 0\nv -0.5 0.5 0\n"
                                      "vt 0 0\nvt 1 0\nvt 0 1\nusemtl skin\nf 1/1 2/2 3/3\n"));
    project.model = dir.file("quad.obj");
    project.stitches[0].box.center = {0.0f, 0.0f, 0.0f};
    options.gltf_out = dir.file("out/quad.gltf");
    app::BakeResult obj;
    EXPECT_NE(app::bake(project, options, &obj, &code).find("only be written for a glTF or GLB"),
              std::string::npos);
    EXPECT_EQ(code, app::kExitUsage);
    EXPECT_FALSE(fs::exists(options.gltf_out));
}

// Every writer of a bake under every fault the write layer injects (failing after 0 or 100 bytes,
// before the fsync, before the rename; dying at each of those points, in a forked child), at the
// first, second, ... write until a bake runs clean: into a folder holding older files under every
// name the bake writes, each is afterwards its old bytes or its complete new ones, a failed write
// leaves no temporary, and the next bake removes a dying one's once it is old. The writers: the
// stitched texture, an untouched image and a buffer carried into the copy, the copy's JSON (a
// .gltf copy of a .gltf), the same into a .glb, and the GLB with the texture appended (a .glb
// copy of a .glb). The number of writes each bake makes is counted by hand.
TEST(round_trip, every_writer_leaves_old_or_new_files_under_every_fault) {
    test::TempDir t;
    // BoxTextured with one more image, referenced by nothing but the images array: it is carried.
    fs::create_directories(t.file("src"));
    for (const char* f : {"BoxTextured0.bin", "CesiumLogoFlat.png"})
        fs::copy_file(test::asset(std::string("BoxTextured/") + f), t.file(std::string("src/") + f));
    fs::copy_file(test::asset("details/orientation_F.png"), t.file("src/extra.png"));
    {
        std::ifstream in(test::asset("BoxTextured/BoxTextured.gltf"));
        json d = json::parse(in);
        d["images"].push_back({{"uri", "extra.png"}});
        t.write("src/BoxTextured.gltf", d.dump(2));
    }
    fs::copy_file(test::asset("details/orientation_F.png"), t.file("F.png"));
    struct Case {
        std::string model, copy;
        std::vector<std::string> names;  // what the bake writes, by hand
    };
    const Case cases[] = {
        {t.file("src/BoxTextured.gltf"), "copy.gltf",
         {"CesiumLogoFlat.png", "extra.png", "BoxTextured0.bin", "copy.gltf"}},
        {t.file("src/BoxTextured.gltf"), "copy.glb",
         {"CesiumLogoFlat.png", "extra.png", "BoxTextured0.bin", "copy.glb"}},
        {test::asset("Duck/Duck.glb"), "copy.glb", {"Duck_image0.png", "copy.glb"}},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.model + " -> " + c.copy);
        const std::string out = t.file("out");
        io::Project project;
        project.directory = t.path();
        project.model = c.model;
        io::ProjectStitch s;
        s.name = "F";
        s.detail = "F.png";
        s.box.center = glm::vec3(0.0f);
        s.box.size = glm::vec3(2.0f);
        project.stitches.push_back(s);
        app::BakeOptions options;
        options.out_dir = out;
        options.gltf_out = out + "/" + c.copy;
        options.threads = 1;
        std::vector<std::string> dests;
        for (const std::string& n : c.names) dests.push_back(out + "/" + n);
        const test::SweepResult r = test::sweep_write_faults(
            out, dests,
            [&] {
                fs::remove_all(out);
                fs::create_directories(out);
                for (const std::string& n : c.names) t.write("out/" + n, "an older " + n);
            },
            [&] {
                app::BakeResult result;
                app::ExitCode code;
                return app::bake(project, options, &result, &code);
            });
        EXPECT_EQ(r.writes, static_cast<int>(c.names.size()));
        std::size_t files = 0;
        for (const auto& e : fs::directory_iterator(out)) {
            (void)e;
            ++files;
        }
        EXPECT_EQ(files, c.names.size()) << "a bake wrote more than the files counted";
    }
}

}  // namespace
}  // namespace texstitch
