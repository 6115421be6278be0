// The model copy (io/src/gltf_writer.cpp) on hand-written files: the writer edits the source's
// JSON and copies files, it never reads a mesh, so the files need no real geometry. What the copy
// must hold is worked out here from the source, independently of the writer.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cstring>
#include <filesystem>

#include "support/temp_dir.h"
#include "texstitch/io/files.h"
#include "texstitch/io/gltf_writer.h"

namespace texstitch {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string text_of(const std::string& path) {
    std::vector<std::uint8_t> bytes;
    EXPECT_EQ(io::read_file(path, &bytes), "") << path;
    return std::string(bytes.begin(), bytes.end());
}

void put_u32(std::vector<std::uint8_t>* out, std::uint32_t v) {
    const auto* p = reinterpret_cast<const std::uint8_t*>(&v);
    out->insert(out->end(), p, p + 4);
}

std::uint32_t u32_at(const std::vector<std::uint8_t>& b, std::size_t at) {
    std::uint32_t v;
    std::memcpy(&v, b.data() + at, 4);
    return v;
}

// A GLB: header, the JSON chunk padded with spaces, the BIN chunk padded with zeros.
std::vector<std::uint8_t> make_glb(const json& doc, const std::vector<std::uint8_t>& bin) {
    std::string text = doc.dump();
    while (text.size() % 4) text += ' ';
    std::vector<std::uint8_t> padded = bin;
    while (padded.size() % 4) padded.push_back(0);
    std::vector<std::uint8_t> out;
    put_u32(&out, 0x46546C67);
    put_u32(&out, 2);
    put_u32(&out, static_cast<std::uint32_t>(12 + 8 + text.size() + 8 + padded.size()));
    put_u32(&out, static_cast<std::uint32_t>(text.size()));
    put_u32(&out, 0x4E4F534A);
    out.insert(out.end(), text.begin(), text.end());
    put_u32(&out, static_cast<std::uint32_t>(padded.size()));
    put_u32(&out, 0x004E4942);
    out.insert(out.end(), padded.begin(), padded.end());
    return out;
}

// A two-image glTF with an external buffer, beside its files, and things a copy must keep.
json write_source(const test::TempDir& dir) {
    fs::create_directories(dir.file("src"));
    fs::create_directories(dir.file("elsewhere"));
    dir.write("src/tex.png", std::string("old texture"));
    dir.write("src/data.bin", std::string("BBBB"));
    dir.write("elsewhere/far.png", std::string("far texture"));
    const json doc = {
        {"asset", {{"version", "2.0"}, {"generator", "hand"}}},
        {"nodes", {{{"name", "root"}, {"extras", {{"rig", 7}}}}}},
        {"images",
         {{{"uri", "tex.png"}},
          {{"uri", "../elsewhere/far.png"}},
          {{"uri", "data:image/png;base64,AAAA"}}}},
        {"buffers", {{{"uri", "data.bin"}, {"byteLength", 4}}}},
        {"extensionsUsed", {"KHR_materials_variants"}},
    };
    dir.write("src/model.gltf", doc.dump());
    return doc;
}

TEST(gltf_writer, a_gltf_copy_changes_only_the_stitched_images_uri) {
    test::TempDir dir;
    const json source = write_source(dir);
    fs::create_directories(dir.file("out"));
    dir.write("out/tex.png", std::string("stitched"));
    ASSERT_EQ(io::write_gltf_copy(dir.file("src/model.gltf"), dir.file("out/copy.gltf"),
                                  {{0, dir.file("out/tex.png")}}),
              "");
    const json copy = json::parse(text_of(dir.file("out/copy.gltf")));
    json expected = source;
    expected["images"][0]["uri"] = "tex.png";  // the stitched file, relative to the copy
    expected["images"][1]["uri"] = "far.png";  // left the source's folder: carried by its name
    EXPECT_EQ(copy, expected);
    EXPECT_EQ(text_of(dir.file("out/tex.png")), "stitched");
    EXPECT_EQ(text_of(dir.file("out/far.png")), "far texture");
    EXPECT_EQ(text_of(dir.file("out/data.bin")), "BBBB");
    EXPECT_EQ(text_of(dir.file("src/tex.png")), "old texture");
}

TEST(gltf_writer, a_stitched_file_outside_the_copys_folder_is_copied_beside_it) {
    test::TempDir dir;
    write_source(dir);
    dir.write("baked.png", std::string("stitched"));
    ASSERT_EQ(io::write_gltf_copy(dir.file("src/model.gltf"), dir.file("out/copy.gltf"),
                                  {{2, dir.file("baked.png")}}),
              "");
    const json copy = json::parse(text_of(dir.file("out/copy.gltf")));
    EXPECT_EQ(copy["images"][2], json({{"uri", "baked.png"}}));  // the data: uri replaced
    EXPECT_EQ(text_of(dir.file("out/baked.png")), "stitched");
}

TEST(gltf_writer, a_glb_copy_appends_stitched_images_behind_the_sources_bytes) {
    test::TempDir dir;
    const std::vector<std::uint8_t> bin = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
    const json source = {
        {"asset", {{"version", "2.0"}}},
        {"buffers", {{{"byteLength", 10}}}},
        {"bufferViews", {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 10}}}},
        {"images",
         {{{"bufferView", 0}, {"mimeType", "image/png"}},
          {{"bufferView", 0}, {"mimeType", "image/png"}}}},
    };
    dir.write("model.glb", make_glb(source, bin));
    fs::create_directories(dir.file("out"));
    dir.write("out/new.png", std::string("xyz"));
    dir.write("out/two.png", std::string("ab"));
    ASSERT_EQ(io::write_gltf_copy(dir.file("model.glb"), dir.file("out/copy.glb"),
                                  {{0, dir.file("out/new.png")}, {1, dir.file("out/two.png")}}),
              "");
    std::vector<std::uint8_t> glb;
    ASSERT_EQ(io::read_file(dir.file("out/copy.glb"), &glb), "");
    ASSERT_GE(glb.size(), 20u);
    EXPECT_EQ(u32_at(glb, 8), glb.size());
    const std::uint32_t json_len = u32_at(glb, 12);
    const json copy = json::parse(glb.begin() + 20, glb.begin() + 20 + json_len);
    // The source's 10 bytes, padding to 12, image 0's 3 bytes at offset 12, padding to 16,
    // image 1's 2 bytes at offset 16: 18 bytes, the chunk padded to 20.
    json expected = source;
    expected["buffers"][0]["byteLength"] = 18;
    expected["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", 12}, {"byteLength", 3}});
    expected["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", 16}, {"byteLength", 2}});
    expected["images"][0] = {{"bufferView", 1}, {"mimeType", "image/png"}};
    expected["images"][1] = {{"bufferView", 2}, {"mimeType", "image/png"}};
    EXPECT_EQ(copy, expected);
    const std::size_t chunk = 20 + json_len;
    ASSERT_EQ(u32_at(glb, chunk + 4), 0x004E4942u);
    EXPECT_EQ(u32_at(glb, chunk), 20u);
    const std::vector<std::uint8_t> want = {1, 2, 3,   4,   5,   6, 7,   8,   9, 10,
                                            0, 0, 'x', 'y', 'z', 0, 'a', 'b', 0, 0};
    EXPECT_EQ(
        std::vector<std::uint8_t>(glb.begin() + static_cast<std::ptrdiff_t>(chunk + 8), glb.end()),
        want);
}

TEST(gltf_writer, bad_requests_are_refused_with_one_line_naming_the_file) {
    test::TempDir dir;
    write_source(dir);
    dir.write("new.png", std::string("stitched"));
    const std::string src = dir.file("src/model.gltf");
    const std::map<int, std::string> one = {{0, dir.file("new.png")}};
    EXPECT_EQ(io::write_gltf_copy(src, dir.file("out/copy.fbx"), one),
              dir.file("out/copy.fbx") + ": the model copy must be named .gltf or .glb");
    EXPECT_EQ(io::write_gltf_copy(src, src, one), src + ": would overwrite the source model");
    EXPECT_EQ(io::write_gltf_copy(src, dir.file("out/copy.gltf"), {{3, dir.file("new.png")}}),
              "model.gltf: has no image 3");
    dir.write("src/plain.gltf", json({{"asset", {{"version", "2.0"}}}}).dump());
    EXPECT_EQ(io::write_gltf_copy(dir.file("src/plain.gltf"), dir.file("out/copy.gltf"), one),
              "plain.gltf: has no images to replace");
    dir.write("src/broken.gltf", std::string("{\"asset\": "));
    const std::string e =
        io::write_gltf_copy(dir.file("src/broken.gltf"), dir.file("out/c.gltf"), {});
    EXPECT_EQ(e.rfind("broken.gltf: not valid glTF JSON", 0), 0u) << e;
    EXPECT_FALSE(fs::exists(dir.file("out/copy.gltf")));
    EXPECT_FALSE(fs::exists(dir.file("out/copy.fbx")));
    EXPECT_FALSE(fs::exists(dir.file("out/c.gltf")));
}

}  // namespace
}  // namespace texstitch
