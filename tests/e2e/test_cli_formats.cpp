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

#include "support/temp_dir.h"
#include "texstitch/io/files.h"

namespace fs = std::filesystem;

namespace texstitch {
namespace {

std::string fixture(const std::string& rel) {
    return std::string(TEXSTITCH_FIXTURES_DIR) + "/dcc/" + rel;
}

struct Outcome {
    int code = -1;
    std::string out, err;
};

Outcome run(const std::string& args, const test::TempDir& scratch) {
    const std::string out = scratch.file("stdout.txt"), err = scratch.file("stderr.txt");
    const std::string cmd =
        std::string(TEXSTITCH_EXE) + " " + args + " >" + out + " 2>" + err + " </dev/null";
    const int status = std::system(cmd.c_str());
    Outcome r;
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::ifstream o(out), e(err);
    std::stringstream so, se;
    so << o.rdbuf();
    se << e.rdbuf();
    r.out = so.str();
    r.err = se.str();
    return r;
}

std::string text_of(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

TEST(cli_formats, info_lists_an_fbx_and_its_embedded_texture) {
    test::TempDir t;
    Outcome r = run("info '" + fixture("sphere_embedded.fbx") + "'", t);
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("224 triangles"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("sphere_color.png 64x64 (embedded)"), std::string::npos) << r.out;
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
        Outcome r = run("bake --model '" + src.file(c.name) + "' --detail '" +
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
