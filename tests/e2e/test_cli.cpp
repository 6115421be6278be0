// The texstitch executable as a pipeline script sees it: exit codes, one-line errors on standard
// error, --json on standard output, and nothing written next to the sources or half-written.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <thread>

#include "support/cli_run.h"
#include "support/temp_dir.h"
#include "support/write_faults.h"
#include "texstitch/io/files.h"
#include "texstitch/io/image_io.h"

namespace texstitch {
namespace {

using Result = test::CliResult;

// `env`: "NAME=value " assignments put before the command.

int lines(const std::string& s) {
    int n = 0;
    for (char c : s) n += c == '\n';
    return n;
}


// Is `s` well-formed UTF-8 with no control byte but the line ends? (Decoded here by code point:
// a sequence must not be overlong, a surrogate or above U+10FFFF.)
bool readable_lines(const std::string& s, std::string* why) {
    for (std::size_t i = 0; i < s.size();) {
        const unsigned char c = static_cast<unsigned char>(s[i]);
        if (c == '\n') {
            ++i;
            continue;
        }
        if (c < 0x20 || c == 0x7F) {
            *why = "control byte " + std::to_string(c) + " at " + std::to_string(i);
            return false;
        }
        int n = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 0;
        if (n == 0 || i + n > s.size()) {
            *why = "bad UTF-8 lead byte at " + std::to_string(i);
            return false;
        }
        std::uint32_t cp = n == 1 ? c : c & (0x7F >> n);
        for (int k = 1; k < n; ++k) {
            const unsigned char d = static_cast<unsigned char>(s[i + k]);
            if ((d >> 6) != 2) {
                *why = "bad UTF-8 continuation at " + std::to_string(i + k);
                return false;
            }
            cp = (cp << 6) | (d & 0x3F);
        }
        const std::uint32_t least[] = {0, 0, 0x80, 0x800, 0x10000};
        if (cp < least[n] || (cp >= 0xD800 && cp <= 0xDFFF) || cp > 0x10FFFF) {
            *why = "ill-formed UTF-8 sequence at " + std::to_string(i);
            return false;
        }
        i += static_cast<std::size_t>(n);
    }
    return true;
}

std::vector<std::uint8_t> read_bytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::vector<std::uint8_t>(std::istreambuf_iterator<char>(in), {});
}

// Byte flips and truncations (fixed seed) of a GLB (Duck) and a .gltf (BoxTextured, its buffer
// and texture beside it) through `bake`: whatever the damage, every line on standard error is
// valid UTF-8 without control bytes, nothing says "json.exception", the exit code is 0 (the
// damage was harmless) or 3 (a malformed model) with one line naming the file, and nothing is
// written. A JSON syntax error says what and where in plain words: the issue's own case, a byte
// 0xBF flipped into a name, is named at its byte. (32 runs of the executable, about 0.3 s of CPU
// each; tests/io/test_text.cpp covers the messages themselves case by case.)
TEST(cli, damaged_models_get_one_readable_line_and_no_output) {
    test::TempDir t;
    {
        io::ImageFileInfo like;
        like.file_type = "uint8";
        Image tiny;
        tiny.width = tiny.height = 4;
        tiny.channels = 3;
        tiny.pixels.assign(4 * 4 * 3, 200);
        ASSERT_EQ(io::write_image_atomic(t.file("tiny.png"), tiny, like), "");
    }
    const std::string detail = test::shell_quote(t.file("tiny.png"));
    struct Source {
        const char* asset;
        const char* name;       // the damaged copy's file name
        std::size_t json_at;    // where the JSON starts in the file
    };
    const std::vector<std::uint8_t> glb = read_bytes(test::asset("Duck/Duck.glb"));
    ASSERT_GT(glb.size(), 20u);
    std::uint32_t json_length;
    std::memcpy(&json_length, glb.data() + 12, 4);
    for (const char* side : {"BoxTextured0.bin", "CesiumLogoFlat.png"})
        std::filesystem::copy_file(test::asset(std::string("BoxTextured/") + side), t.file(side));
    std::mt19937 rng(13);
    int errors = 0, syntax = 0, runs = 0;
    for (const Source& src : {Source{"Duck/Duck.glb", "damaged.glb", 20},
                              Source{"BoxTextured/BoxTextured.gltf", "damaged.gltf", 0}}) {
        SCOPED_TRACE(src.asset);
        const std::vector<std::uint8_t> good = read_bytes(test::asset(src.asset));
        const std::size_t json_end = src.json_at ? 20 + json_length : good.size();
        ASSERT_LE(json_end, good.size());
        // The issue's case: the byte after "com" of the first "componentType" becomes 0xBF.
        const std::string text(good.begin(), good.begin() + static_cast<long>(json_end));
        const std::size_t key = text.find("\"componentType\"");
        ASSERT_NE(key, std::string::npos);
        std::vector<std::vector<std::uint8_t>> damaged;
        damaged.push_back(good);
        damaged.back()[key + 4] = 0xBF;
        const std::uint8_t nasty[] = {0xBF, 0xFF, 0xC0, 0x00, 0x1B, 0x0A, '"', '{', ']', ','};
        for (int i = 0; i < 10; ++i) {  // flips in the JSON, half of them nasty bytes
            std::vector<std::uint8_t> d = good;
            const std::size_t at = src.json_at + rng() % (json_end - src.json_at);
            d[at] = (i % 2) ? nasty[rng() % sizeof nasty] : static_cast<std::uint8_t>(rng());
            damaged.push_back(d);
        }
        for (int i = 0; i < 1; ++i) {  // a flip anywhere
            std::vector<std::uint8_t> d = good;
            d[rng() % d.size()] ^= static_cast<std::uint8_t>(1 + rng() % 255);
            damaged.push_back(d);
        }
        for (int i = 0; i < 4; ++i) {  // cut short, half of them inside the JSON
            std::vector<std::uint8_t> d = good;
            d.resize((i % 2) ? rng() % json_end : rng() % d.size());
            damaged.push_back(d);
        }
        for (std::size_t k = 0; k < damaged.size(); ++k) {
            t.write(src.name, damaged[k]);
            const std::string out = t.file("out" + std::to_string(runs++));
            // A box far from the model: a harmless damage bakes nothing, quickly.
            const Result r = test::run_cli("bake --model " + test::shell_quote(t.file(src.name)) + " --detail " + detail +
                                     " --center 100,100,100 --size 1,1,1 -o " + test::shell_quote(out),
                                 t);
            std::string why;
            EXPECT_TRUE(readable_lines(r.err, &why)) << "mutation " << k << ": " << why;
            EXPECT_EQ(r.err.find("json.exception"), std::string::npos) << r.err;
            EXPECT_TRUE(r.code == 0 || r.code == 3) << "mutation " << k << " exit " << r.code;
            EXPECT_FALSE(std::filesystem::exists(out) && !std::filesystem::is_empty(out));
            if (r.code != 3) continue;
            ++errors;
            EXPECT_EQ(lines(r.err), 1) << r.err;
            EXPECT_EQ(r.err.rfind(std::string("texstitch bake: ") + src.name + ": ", 0), 0u)
                << r.err;
            syntax += r.err.find("the glTF JSON is not valid at byte ") != std::string::npos;
            if (k == 0) {
                EXPECT_EQ(r.err, std::string("texstitch bake: ") + src.name +
                                     ": the glTF JSON is not valid at byte " +
                                     std::to_string(key + 4) + " (a name is not valid UTF-8)\n");
            }
        }
    }
    EXPECT_GE(errors, 12) << "of " << runs;
    EXPECT_GE(syntax, 6) << "of " << runs;
}

TEST(cli, help_and_usage_errors) {
    test::TempDir t;
    Result r = test::run_cli("--help", t);
    EXPECT_EQ(r.code, 0);
    EXPECT_NE(r.out.find("texstitch bake PROJECT.json -o OUT_DIR"), std::string::npos);
    r = test::run_cli("bake --help", t);
    EXPECT_EQ(r.code, 0);
    r = test::run_cli("bake", t);
    EXPECT_EQ(r.code, 2);
    EXPECT_EQ(lines(r.err), 1) << r.err;
    r = test::run_cli("bake project.json", t);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("-o OUT_DIR"), std::string::npos) << r.err;
    r = test::run_cli("bake --frobnicate -o x", t);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--frobnicate"), std::string::npos);
    r = test::run_cli("bake --model m.glb --detail d.png --center 0,0 --size 1,1,1 -o x", t);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--center"), std::string::npos);
    r = test::run_cli("bake --model m.glb --detail d.png --center 0,0,0 --size 1,nan,1 -o x", t);
    EXPECT_EQ(r.code, 2);
    r = test::run_cli("bake --model m.glb --detail d.png --center 0,0,0 --size 1,0,1 -o x", t);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("'size'"), std::string::npos) << r.err;
}

// An empty path is a missing one, not a crash: `--mask ""` once aborted on an exception from
// std::filesystem::absolute.
TEST(cli, an_empty_mask_path_is_a_usage_error) {
    test::TempDir t;
    const Result r = test::run_cli("bake --model " + test::shell_quote(test::asset("Duck/Duck.glb")) + " --detail " +
                             test::shell_quote(test::asset("details/orientation_F.png")) +
                             " --center 0,0,0 --size 1,1,1 --mask '' -o " + test::shell_quote(t.file("out")),
                         t);
    EXPECT_EQ(r.code, 2);
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("--mask needs an image file"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(t.file("out")));
}

TEST(cli, bad_inputs_exit_3_with_one_line_naming_the_file) {
    test::TempDir t;
    t.write("broken.json", std::string("{ \"version\": 1, "));
    Result r = test::run_cli("bake " + test::shell_quote(t.file("broken.json")) + " -o " + test::shell_quote(t.file("out")), t);
    EXPECT_EQ(r.code, 3);
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("broken.json"), std::string::npos) << r.err;
    t.write("v2.json", std::string(R"({"version": 2, "model": "m.glb"})"));
    r = test::run_cli("bake " + test::shell_quote(t.file("v2.json")) + " -o " + test::shell_quote(t.file("out")), t);
    EXPECT_EQ(r.code, 3);
    EXPECT_NE(r.err.find("version 2"), std::string::npos) << r.err;
    t.write("nomodel.json",
            std::string(R"({"version": 1, "model": "absent.glb", "stitches": []})"));
    r = test::run_cli("bake " + test::shell_quote(t.file("nomodel.json")) + " -o " + test::shell_quote(t.file("out")), t);
    EXPECT_EQ(r.code, 3);
    EXPECT_NE(r.err.find("absent.glb"), std::string::npos) << r.err;
    r = test::run_cli("bake --model " + test::shell_quote(test::asset("Duck/Duck.glb")) + " --detail " +
                test::shell_quote(t.file("nope.png")) + " --center 0,1,0.5 --size 0.5,0.5,0.5 -o " +
                test::shell_quote(t.file("out")),
            t);
    EXPECT_EQ(r.code, 3);
    EXPECT_NE(r.err.find("nope.png"), std::string::npos) << r.err;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_FALSE(std::filesystem::exists(t.file("out")) &&
                 !std::filesystem::is_empty(t.file("out")));
}

TEST(cli, single_stitch_bake_writes_only_the_changed_texture_with_a_json_summary) {
    test::TempDir t;
    const std::string duck = test::asset("Duck/Duck.glb");
    std::vector<std::uint8_t> before;
    ASSERT_EQ(io::read_file(duck, &before), "");
    Result r =
        test::run_cli("bake --model " + test::shell_quote(duck) + " --detail " + test::shell_quote(test::asset("details/orientation_F.png")) +
                " --center 0.1,0.9,0.5 --size 0.5,0.5,0.8 --name F --json -o " + test::shell_quote(t.file("out")),
            t);
    ASSERT_EQ(r.code, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_TRUE(j["ok"].get<bool>());
    ASSERT_EQ(j["stitches"].size(), 1u);
    EXPECT_EQ(j["stitches"][0]["name"], "F");
    EXPECT_GT(j["stitches"][0]["texelsWritten"].get<int>(), 100);
    // The Duck's halves share texels: the summary says so, and where.
    bool shared = false;
    for (const auto& w : j["stitches"][0]["warnings"])
        shared = shared || w["kind"] == "shared-texels";
    EXPECT_TRUE(shared);
    ASSERT_EQ(j["outputs"].size(), 1u);
    EXPECT_TRUE(std::filesystem::exists(t.file("out/Duck_image0.png")));
    // Nothing else in the output folder: no temporary files.
    std::size_t files = 0;
    for (const auto& e : std::filesystem::directory_iterator(t.file("out"))) {
        ++files;
        EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos);
    }
    EXPECT_EQ(files, 1u);
    // The source is untouched.
    std::vector<std::uint8_t> after;
    ASSERT_EQ(io::read_file(duck, &after), "");
    EXPECT_EQ(before, after);
}

TEST(cli, one_stitch_with_several_maps_lands_each_in_its_channel) {
    test::TempDir t;
    const std::string bottle = test::asset("WaterBottle/glTF/WaterBottle.gltf");
    Result r =
        test::run_cli("bake --model " + test::shell_quote(bottle) + " --detail " + test::shell_quote(test::asset("details/scar_height.png")) +
                " --target normal --kind height --strength 3 --map roughness=" +
                test::shell_quote(test::asset("details/scar_height.png")) + " --mask " +
                test::shell_quote(test::asset("details/scar_height.png")) +
                " --center 0,0,0.06 --size 0.03,0.12,0.05 --json -o " + test::shell_quote(t.file("out")),
            t);
    ASSERT_EQ(r.code, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    ASSERT_EQ(j["stitches"].size(), 2u);
    EXPECT_EQ(j["stitches"][0]["target"], "normal");
    EXPECT_EQ(j["stitches"][0]["kind"], "height");
    EXPECT_EQ(j["stitches"][1]["target"], "metallicRoughness");
    EXPECT_EQ(j["stitches"][1]["kind"], "roughness");
    EXPECT_TRUE(std::filesystem::exists(t.file("out/WaterBottle_normal.png")));
    EXPECT_TRUE(std::filesystem::exists(t.file("out/WaterBottle_occlusionRoughnessMetallic.png")));
    EXPECT_FALSE(std::filesystem::exists(t.file("out/WaterBottle_baseColor.png")));
    // Maps that do not fit, or do not parse, are usage errors.
    r = test::run_cli("bake --model " + test::shell_quote(bottle) + " --detail " + test::shell_quote(test::asset("details/scar_normal.png")) +
                " --kind normal --center 0,0,0.06 --size 0.03,0.12,0.05 -o " + test::shell_quote(t.file("out2")),
            t);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("cannot be stamped into the baseColor channel"), std::string::npos)
        << r.err;
    r = test::run_cli("bake --model " + test::shell_quote(bottle) +
                " --detail x.png --map shiny=x.png --center 0,0,0 "
                "--size 1,1,1 -o " +
                test::shell_quote(t.file("out3")),
            t);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--map must be KIND=IMAGE"), std::string::npos) << r.err;
}

TEST(cli, project_bake_refuses_the_sources_folder_unless_told) {
    test::TempDir t;
    // A project next to copies of BoxTextured's files.
    for (const char* f : {"BoxTextured.gltf", "BoxTextured0.bin", "CesiumLogoFlat.png"}) {
        std::filesystem::copy_file(test::asset(std::string("BoxTextured/") + f), t.file(f));
    }
    std::filesystem::copy_file(test::asset("details/orientation_F.png"), t.file("F.png"));
    t.write("shot.json", std::string(R"({"version": 1, "model": "BoxTextured.gltf", "stitches": [
        {"name": "front", "detail": "F.png", "target": "baseColor", "center": [0, 0, 0.5],
         "rotation": [0, 0, 0, 1], "size": [1, 1, 0.2], "opacity": 1.0}]})"));
    std::vector<std::uint8_t> logo;
    ASSERT_EQ(io::read_file(t.file("CesiumLogoFlat.png"), &logo), "");
    Result r = test::run_cli("bake " + test::shell_quote(t.file("shot.json")) + " -o " + test::shell_quote(t.path()), t);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("folder of the source files"), std::string::npos) << r.err;
    std::vector<std::uint8_t> same;
    ASSERT_EQ(io::read_file(t.file("CesiumLogoFlat.png"), &same), "");
    EXPECT_EQ(logo, same);
    r = test::run_cli("bake " + test::shell_quote(t.file("shot.json")) + " -o " + test::shell_quote(t.file("baked")), t);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(std::filesystem::exists(t.file("baked/CesiumLogoFlat.png")));
    EXPECT_NE(r.err.find("warning: stitch 'front'"), std::string::npos)
        << "the shared-texel warning reaches the artist";
    r = test::run_cli("bake " + test::shell_quote(t.file("shot.json")) + " --allow-source-dir -o " + test::shell_quote(t.path()), t);
    EXPECT_EQ(r.code, 0) << r.err;
}

TEST(cli, obj_models_bake_too_and_keep_a_16_bit_texture_16_bit) {
    test::TempDir t;
    // A quad facing +Z whose material samples a 16-bit RGB PNG.
    Image grey;
    grey.width = grey.height = 32;
    grey.channels = 3;
    grey.type = PixelType::U16;
    grey.pixels.assign(32 * 32 * 3 * 2, 0x80);
    io::ImageFileInfo like;
    like.file_type = "uint16";
    ASSERT_EQ(io::write_image_atomic(t.file("skin16.png"), grey, like), "");
    t.write("quad.mtl", std::string("newmtl skin\nmap_Kd skin16.png\n"));
    t.write(
        "quad.obj",
        std::string("mtllib quad.mtl\nv -0.5 -0.5 0\nv 0.5 -0.5 0\nv -0.5 0.5 0\nv 0.5 0.5 0\n"
                    "vt 0 0\nvt 1 0\nvt 0 1\nvt 1 1\nusemtl skin\nf 1/1 2/2 3/3\nf 3/3 2/2 4/4\n"));
    Result r = test::run_cli("bake --model " + test::shell_quote(t.file("quad.obj")) + " --detail " +
                       test::shell_quote(test::asset("details/orientation_F.png")) +
                       " --center 0,0,0 --size 1,1,0.2 -o " + test::shell_quote(t.file("out")),
                   t);
    ASSERT_EQ(r.code, 0) << r.err;
    Image out;
    io::ImageFileInfo info;
    ASSERT_EQ(io::read_image(t.file("out/skin16.png"), &out, &info), "");
    EXPECT_EQ(info.file_type, "uint16");
    EXPECT_EQ(out.channels, 3);
    // The F's dark stem (detail x ~ 0.27, y ~ 0.5) lands where the OBJ's flipped v puts it:
    // upright.
    const auto* p = reinterpret_cast<const std::uint16_t*>(out.pixels.data());
    EXPECT_LT(p[(16 * 32 + 9) * 3], 0x3000) << "stem missing";
    EXPECT_EQ(p[(16 * 32 + 28) * 3], 0x8080)
        << "transparent part of the detail changed the texture";
}

TEST(cli, info_describes_a_model) {
    test::TempDir t;
    Result r = test::run_cli("info --json " + test::shell_quote(test::asset("WaterBottle/glTF/WaterBottle.gltf")), t);
    ASSERT_EQ(r.code, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["triangles"], 4510);
    EXPECT_EQ(j["images"].size(), 4u);
    r = test::run_cli("info " + test::shell_quote(t.file("none.glb")), t);
    EXPECT_EQ(r.code, 3);
}

// Every kind of bad input the studio's artists produce, through the executable: a one-line error
// naming the file, exit code 3, and no output file at all (and with --gltf, no model copy).
TEST(cli, each_bad_input_names_its_file_exits_3_and_writes_nothing) {
    test::TempDir t;
    std::vector<std::uint8_t> duck, png;
    ASSERT_EQ(io::read_file(test::asset("Duck/Duck.glb"), &duck), "");
    ASSERT_EQ(io::read_file(test::asset("details/orientation_F.png"), &png), "");
    std::string box_text;
    ASSERT_EQ(io::read_file(test::asset("BoxTextured/BoxTextured.gltf"), &png), "");
    const nlohmann::json box = nlohmann::json::parse(png.begin(), png.end());
    ASSERT_EQ(io::read_file(test::asset("details/orientation_F.png"), &png), "");
    std::vector<std::uint8_t> bytes;
    ASSERT_EQ(io::read_file(test::asset("BoxTextured/BoxTextured0.bin"), &bytes), "");
    t.write("BoxTextured0.bin", bytes);
    ASSERT_EQ(io::read_file(test::asset("BoxTextured/CesiumLogoFlat.png"), &bytes), "");
    t.write("CesiumLogoFlat.png", bytes);
    const auto gltf_with = [&](const std::string& name, auto change) {
        nlohmann::json d = box;
        change(d);
        t.write(name, d.dump());
        return t.file(name);
    };
    struct Case {
        std::string what, model, file_named, detail, needle;
    };
    std::vector<Case> cases;
    t.write("truncated.glb", std::vector<std::uint8_t>(duck.begin(), duck.begin() + 5000));
    cases.push_back({"truncated GLB", t.file("truncated.glb"), "truncated.glb", "", "truncated"});
    cases.push_back(
        {"accessor out of bounds",
         gltf_with("oob.gltf", [](nlohmann::json& d) { d["accessors"][0]["count"] = 99999; }),
         "oob.gltf", "", "past the end"});
    cases.push_back(
        {"missing buffer",
         gltf_with("nobuf.gltf", [](nlohmann::json& d) { d["buffers"][0]["uri"] = "gone.bin"; }),
         "nobuf.gltf", "", "gone.bin"});
    cases.push_back(
        {"missing image",
         gltf_with("noimg.gltf", [](nlohmann::json& d) { d["images"][0]["uri"] = "gone.png"; }),
         "noimg.gltf", "", "gone.png"});
    cases.push_back(
        {"node cycle",
         gltf_with("cycle.gltf", [](nlohmann::json& d) { d["nodes"][0]["children"] = {0}; }),
         "cycle.gltf", "", "node"});
    cases.push_back({"Draco",
                     gltf_with("draco.gltf",
                               [](nlohmann::json& d) {
                                   d["extensionsUsed"] = {"KHR_draco_mesh_compression"};
                                   d["extensionsRequired"] = {"KHR_draco_mesh_compression"};
                               }),
                     "draco.gltf", "", "Draco"});
    cases.push_back(
        {"lines, not triangles",
         gltf_with("lines.gltf",
                   [](nlohmann::json& d) { d["meshes"][0]["primitives"][0]["mode"] = 1; }),
         "lines.gltf", "", "points or lines"});
    cases.push_back({"no UVs",
                     gltf_with("nouv.gltf",
                               [](nlohmann::json& d) {
                                   d["meshes"][0]["primitives"][0]["attributes"].erase(
                                       "TEXCOORD_0");
                               }),
                     "nouv.gltf", "", "TEXCOORD_0"});
    t.write("corrupt.png", std::vector<std::uint8_t>(png.begin(), png.begin() + 200));
    cases.push_back({"corrupt detail image", test::asset("Duck/Duck.glb"), "corrupt.png",
                     t.file("corrupt.png"), "corrupt"});
    cases.push_back({"corrupt texture",
                     gltf_with("badtex.gltf",
                               [&](nlohmann::json& d) { d["images"][0]["uri"] = "corrupt.png"; }),
                     "corrupt.png", "", "corrupt"});
    for (const Case& c : cases) {
        SCOPED_TRACE(c.what);
        const std::string out = t.file("out-" + std::to_string(&c - cases.data()));
        const std::string detail =
            c.detail.empty() ? test::asset("details/orientation_F.png") : c.detail;
        Result r = test::run_cli("bake --model " + test::shell_quote(c.model) + " --detail " + test::shell_quote(detail) +
                           " --center 0,0,0 --size 2,2,2 -o " + test::shell_quote(out) + " --gltf " +
                           test::shell_quote(out + "/copy.gltf"),
                       t);
        EXPECT_EQ(r.code, 3) << r.err;
        EXPECT_EQ(lines(r.err), 1) << r.err;
        EXPECT_NE(r.err.find(c.file_named), std::string::npos) << r.err;
        EXPECT_NE(r.err.find(c.needle), std::string::npos) << r.err;
        std::size_t files = 0;
        if (std::filesystem::exists(out))
            for (const auto& e : std::filesystem::recursive_directory_iterator(out)) {
                (void)e;
                ++files;
            }
        EXPECT_EQ(files, 0u) << "bad input left files in " << out;
    }
}

// An interrupted write leaves the previous file intact: bakes into a folder that already holds
// an older result are killed (SIGKILL, no chance to clean up), and one runs to the end.
// Afterwards each texture under its final name is either the old one or the complete new one,
// byte for byte, never a mix or a truncated file. Writes are slowed
// (TEXSTITCH_TEST_WRITE_FAULT=none,slow:25: a pause after each 64 KiB, so the texture's write
// lasts about a second) and the kills come two ways: at moments spread over the bake's measured
// time, and, so that kills land during the write however loaded the machine is, 0, 150 and 400 ms
// after the texture's hidden temporary appears (the test polls the folder for it). At least one
// kill must have landed during the write: a hidden temporary beside the texture afterwards shows
// it did.
TEST(cli, a_bake_killed_mid_write_leaves_the_previous_file_intact) {
    test::TempDir t;
    const std::string bottle = test::asset("WaterBottle/glTF/WaterBottle.gltf");
    const std::string rose = test::asset("details/tattoo_rose.png");
    const std::string slow = "none,slow:25";
    const std::string args = "bake --model " + test::shell_quote(bottle) + " --detail " + test::shell_quote(rose) +
                             " --center 0,0,0.06 --size 0.08,0.08,0.05 -o ";  // as below
    // The new result, and how long a (slowed) bake takes.
    const auto start = std::chrono::steady_clock::now();
    Result r = test::run_cli(args + test::shell_quote(t.file("new")), t, "TEXSTITCH_TEST_WRITE_FAULT=" + slow + " ");
    ASSERT_EQ(r.code, 0) << r.err;
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const std::string name = "WaterBottle_baseColor.png";
    std::vector<std::uint8_t> fresh, old;
    ASSERT_EQ(io::read_file(t.file("new/" + name), &fresh), "");
    ASSERT_EQ(io::read_file(test::asset("WaterBottle/glTF/" + name), &old), "");
    ASSERT_NE(fresh, old);
    // Timed kills at 10 %, 55 % and 100 % of a bake; one to the end; three after the temporary
    // appears.
    struct Kill {
        double at = -1;          // seconds after the start, or
        double after_temp = -1;  // seconds after the temporary appears
    };
    const std::vector<Kill> kills = {{0.1 * seconds, -1}, {0.55 * seconds, -1}, {seconds, -1},
                                     {-1, -1},            {-1, 0.0},            {-1, 0.15},
                                     {-1, 0.4}};
    int saw_old = 0, saw_new = 0, mid_write = 0;
    for (std::size_t k = 0; k < kills.size(); ++k) {
        const std::string dir = t.file("out" + std::to_string(k));
        std::filesystem::create_directories(dir);
        t.write("out" + std::to_string(k) + "/" + name, old);
        const pid_t pid = fork();
        ASSERT_GE(pid, 0);
        if (pid == 0) {
            const std::string out = dir;
            if (!std::freopen("/dev/null", "w", stderr)) _exit(126);
            setenv("TEXSTITCH_TEST_WRITE_FAULT", slow.c_str(), 1);
            execl(TEXSTITCH_EXE, TEXSTITCH_EXE, "bake", "--model", bottle.c_str(), "--detail",
                  rose.c_str(), "--center", "0,0,0.06", "--size", "0.08,0.08,0.05", "-o",
                  out.c_str(), static_cast<char*>(nullptr));
            _exit(127);
        }
        const Kill& kill_at = kills[k];
        bool killed = false;
        if (kill_at.at >= 0) {
            std::this_thread::sleep_for(std::chrono::duration<double>(kill_at.at));
            killed = true;
        } else if (kill_at.after_temp >= 0) {
            // Poll (bounded: the bake's own end stops it) until a temporary of the texture shows.
            for (;;) {
                bool temp = false;
                std::error_code ec;
                for (const auto& e : std::filesystem::directory_iterator(dir, ec))
                    temp = temp || io::is_temp_name_for(dir + "/" + name,
                                                        e.path().filename().string());
                int status = 0;
                if (temp || waitpid(pid, &status, WNOHANG) != 0) {
                    killed = temp;
                    break;
                }
                std::this_thread::sleep_for(std::chrono::milliseconds(1));
            }
            ASSERT_TRUE(killed) << "the bake ended without its write ever showing";
            std::this_thread::sleep_for(std::chrono::duration<double>(kill_at.after_temp));
        }
        if (killed) kill(pid, SIGKILL);
        int status = 0;
        waitpid(pid, &status, 0);
        if (!killed) {
            EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
        }
        std::vector<std::uint8_t> now;
        ASSERT_EQ(io::read_file(dir + "/" + name, &now), "");
        const bool is_old = now == old, is_new = now == fresh;
        EXPECT_TRUE(is_old || is_new) << "kill " << k << ": the file is neither";
        saw_old += is_old;
        saw_new += is_new;
        // A kill during the write leaves only a hidden temporary file beside it.
        for (const auto& e : std::filesystem::directory_iterator(dir)) {
            const std::string f = e.path().filename().string();
            if (f != name) {
                EXPECT_TRUE(io::is_temp_name_for(dir + "/" + name, f)) << f;
            }
            mid_write += f != name;
        }
    }
    // The first kill, a tenth into the bake, comes before any write; the bake left to finish
    // writes the new file; kills landed during the write.
    EXPECT_GT(saw_old, 0);
    EXPECT_GT(saw_new, 0);
    EXPECT_GE(mid_write, 1) << "no kill landed during a write";
    RecordProperty("killed_mid_write", mid_write);
}

// The write layer's fault hook reaches the real executable (TEXSTITCH_TEST_WRITE_FAULT), and a
// bake that fails or dies mid-write leaves every file old or new: a .gltf copy of BoxTextured
// with one more, untouched image writes four files (the stitched texture, the carried image and
// buffer, the JSON), into a folder holding older files under those names. The whole sweep, every
// fault at every write of every writer, runs in-process in RoundTrip (test_round_trip.cpp);
// here: a failed rename at the second write (exit 1, one line naming the file, no temporary),
// a death after 100 bytes of the third (only a hidden temporary of ours left), and the next
// bake, once that temporary is old, removing it.
TEST(cli, a_bake_failing_or_dying_mid_write_leaves_old_or_new_files) {
    test::TempDir t;
    namespace fs = std::filesystem;
    fs::create_directories(t.file("src"));
    for (const char* f : {"BoxTextured0.bin", "CesiumLogoFlat.png"})
        fs::copy_file(test::asset(std::string("BoxTextured/") + f), t.file(std::string("src/") + f));
    fs::copy_file(test::asset("details/orientation_F.png"), t.file("src/extra.png"));
    {
        std::ifstream in(test::asset("BoxTextured/BoxTextured.gltf"));
        nlohmann::json d = nlohmann::json::parse(in);
        d["images"].push_back({{"uri", "extra.png"}});
        t.write("src/BoxTextured.gltf", d.dump(2));
    }
    const std::string out = t.file("out");
    const std::string args = "bake --model " + test::shell_quote(t.file("src/BoxTextured.gltf")) + " --detail " +
                             test::shell_quote(test::asset("details/orientation_F.png")) +
                             " --center 0,0,0 --size 2,2,2 -o " + test::shell_quote(out) + " --gltf " +
                             test::shell_quote(out + "/copy.gltf");
    Result r = test::run_cli(args, t);
    ASSERT_EQ(r.code, 0) << r.err;
    // In the order the bake writes them.
    const std::vector<std::string> names = {"CesiumLogoFlat.png", "extra.png", "BoxTextured0.bin",
                                            "copy.gltf"};
    std::map<std::string, std::vector<std::uint8_t>> fresh, old;
    std::size_t files = 0;
    for (const auto& e : fs::directory_iterator(out)) {
        (void)e;
        ++files;
    }
    ASSERT_EQ(files, names.size());
    for (const std::string& n : names) {
        ASSERT_EQ(io::read_file(out + "/" + n, &fresh[n]), "") << n;
        const std::string o = "an older " + n;
        old[n].assign(o.begin(), o.end());
    }
    const auto put_old = [&] {
        fs::remove_all(out);
        fs::create_directories(out);
        for (const std::string& n : names) t.write("out/" + n, old[n]);
    };
    // How many of the files are new; each is old or new.
    const auto check = [&](std::size_t expect_new, const std::string& what) {
        for (std::size_t i = 0; i < names.size(); ++i) {
            std::vector<std::uint8_t> now;
            EXPECT_EQ(io::read_file(out + "/" + names[i], &now), "") << what;
            EXPECT_EQ(now, i < expect_new ? fresh[names[i]] : old[names[i]])
                << what << ": " << names[i];
        }
    };
    const auto temps = [&] {
        std::vector<std::string> found;
        for (const auto& e : fs::directory_iterator(out)) {
            const std::string n = e.path().filename().string();
            if (std::find(names.begin(), names.end(), n) == names.end())
                found.push_back(e.path().string());
        }
        return found;
    };

    put_old();
    r = test::run_cli(args, t, "TEXSTITCH_TEST_WRITE_FAULT=fail-before-rename,skip:1 ");
    EXPECT_EQ(r.code, 1) << r.err;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("extra.png: cannot move the finished file into place (injected fault)"),
              std::string::npos)
        << r.err;
    check(1, "failed rename of the second file");
    EXPECT_TRUE(temps().empty());

    put_old();
    r = test::run_cli(args, t, "TEXSTITCH_TEST_WRITE_FAULT=abort-after:100,skip:2 ");
    EXPECT_EQ(r.code, 128 + SIGKILL) << r.err;  // as the shell reports a killed child
    check(2, "died writing the third file");
    const std::vector<std::string> left = temps();
    ASSERT_EQ(left.size(), 1u);
    EXPECT_TRUE(io::is_temp_name_for(out + "/BoxTextured0.bin", fs::path(left[0]).filename().string()))
        << left[0];
    EXPECT_EQ(fs::file_size(left[0]), 100u);
    test::age_files(left);
    r = test::run_cli(args, t);
    EXPECT_EQ(r.code, 0) << r.err;
    check(names.size(), "the next bake");
    EXPECT_TRUE(temps().empty()) << "the stale temporary stayed";
}

}  // namespace
}  // namespace texstitch
