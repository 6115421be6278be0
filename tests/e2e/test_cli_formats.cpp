// The executable on DCC files (Assimp): `info` lists an FBX's textures; malformed FBX and
// Collada files (truncated, wrong counts, missing textures) get one line on standard error,
// exit 3 and no output (the io tests try more kinds of damage without a process). The suite runs
// again under ASan + UBSan (scripts/test.sh).
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/scenes.h"
#include "support/cli_run.h"
#include "support/temp_dir.h"
#include "texstitch/io/files.h"
#include "texstitch/io/image_io.h"

namespace fs = std::filesystem;

namespace texstitch {
namespace {

std::string fixture(const std::string& rel) {
    return std::string(TEXSTITCH_FIXTURES_DIR) + "/dcc/" + rel;
}

using Outcome = test::CliResult;


std::string text_of(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

TEST(cli_formats, info_lists_an_fbx_and_its_embedded_texture) {
    test::TempDir t;
    Outcome r = test::run_cli("info '" + fixture("sphere_embedded.fbx") + "'", t);
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("224 triangles"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("sphere_color.png 64x64 (embedded)"), std::string::npos) << r.out;
}

// A UDIM set: `info` lists each tile as its own image, with the set and the tile number.
TEST(cli_formats, info_lists_udim_tiles) {
    test::TempDir src, t;
    io::ImageFileInfo info;
    info.format = "png";
    info.extension = ".png";
    info.file_type = "uint8";
    for (int tile : {1001, 1002})
        ASSERT_EQ(io::write_image_atomic(src.file("skin." + std::to_string(tile) + ".png"),
                                         test::solid_image(8 * (tile - 1000), 8, 1, 2, 3, 255),
                                         info),
                  "");
    src.write("m.mtl", std::string("newmtl skin\nmap_Kd skin.<UDIM>.png\n"));
    src.write("m.obj", std::string("mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 2 0 0\n"
                                   "vt 0.1 0.1\nvt 0.9 0.1\nvt 0.9 0.9\nvt 1.1 0.1\nvt 1.9 0.1\n"
                                   "vt 1.9 0.9\nusemtl skin\nf 1/1 2/2 3/3\nf 2/4 4/5 3/6\n"));
    Outcome r = test::run_cli("info '" + src.file("m.obj") + "'", t);
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("skin.1001.png 8x8 (UDIM skin.<UDIM>.png tile 1001)"), std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("skin.1002.png 16x8 (UDIM skin.<UDIM>.png tile 1002)"),
              std::string::npos)
        << r.out;
    r = test::run_cli("info --json '" + src.file("m.obj") + "'", t);
    EXPECT_NE(r.out.find("\"udimTile\": 1002"), std::string::npos) << r.out;
}

TEST(cli_formats, malformed_fbx_and_collada_one_line_exit_3_no_output) {
    test::TempDir src, scratch;
    const std::string binary = text_of(fixture("sphere.fbx"));
    const std::string ascii = text_of(fixture("zup_cm.fbx"));
    const std::string dae = text_of(fixture("sphere.dae"));
    std::string bad_count = dae;
    const std::string count = "count=\"224\"";
    bad_count.replace(bad_count.find(count), count.size(), "count=\"900\"");
    struct Case {
        const char* name;
        std::string bytes;
        const char* says;  // part of the one line
    } cases[] = {
        {"truncated.fbx", binary.substr(0, binary.size() * 2 / 3), "truncated.fbx: "},
        {"wrong_count.dae", bad_count, "wrong_count.dae: "},
        // The ASCII FBX without its textures folder next to it.
        {"no_texture.fbx", ascii, "texture 'textures/zup_color.png' not found"},
    };
    for (const Case& c : cases) {
        src.write(c.name, c.bytes);
        const std::string out = scratch.file(std::string("out_") + c.name);
        Outcome r = test::run_cli("bake --model '" + src.file(c.name) + "' --detail '" +
                        test::asset("details/tattoo_rose.png") +
                        "' --center 0,0,0.4 --size 0.5,0.5,0.4 -o '" + out + "'",
                    scratch);
        EXPECT_EQ(r.code, 3) << c.name << ": " << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << c.name << ": " << r.err;
        EXPECT_NE(r.err.find(c.says), std::string::npos) << c.name << ": " << r.err;
        EXPECT_EQ(r.out, "") << c.name;
        EXPECT_TRUE(!fs::exists(out) || fs::is_empty(out)) << c.name;
    }
}

}  // namespace
}  // namespace texstitch
