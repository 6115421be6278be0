// `texstitch --screenshot`: the editor rendered offscreen (EGL, no display) into a PNG.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "support/temp_dir.h"
#include "texstitch/io/image_io.h"

namespace texstitch {
namespace {

const std::string kExe = TEXSTITCH_EXE;
const std::string kSample = std::string(TEXSTITCH_SOURCE_DIR) + "/resources/samples/cesium-man";

int run(const std::string& args) {
    const int status = std::system((kExe + " " + args + " 2>/dev/null").c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(screenshot, renders_the_editor_on_a_project_into_a_png) {
    test::TempDir tmp;
    const std::string out = tmp.file("editor.png");
    ASSERT_EQ(run("--screenshot " + out + " --size 960x600 " + kSample + "/tattoo.json"), 0);
    Image shot;
    io::ImageFileInfo info;
    ASSERT_EQ(io::read_image(out, &shot, &info), "");
    EXPECT_EQ(shot.width, 960);
    EXPECT_EQ(shot.height, 600);
    // Not one flat colour: panels, text and the model are there.
    std::size_t distinct = 0;
    std::vector<bool> seen(1 << 15, false);
    for (std::size_t i = 0; i + 3 < shot.pixels.size();
         i += static_cast<std::size_t>(shot.channels)) {
        const int key = (shot.pixels[i] >> 3) << 10 | (shot.pixels[i + 1] >> 3) << 5 |
                        (shot.pixels[i + 2] >> 3);
        if (!seen[static_cast<std::size_t>(key)]) {
            seen[static_cast<std::size_t>(key)] = true;
            ++distinct;
        }
    }
    EXPECT_GT(distinct, 200u);
}

TEST(screenshot, a_file_that_does_not_open_fails_and_writes_nothing) {
    test::TempDir tmp;
    const std::string out = tmp.file("editor.png");
    EXPECT_EQ(run("--screenshot " + out + " " + tmp.file("missing.gltf")), 3);
    EXPECT_FALSE(std::filesystem::exists(out));
    EXPECT_EQ(run("--screenshot " + out + " --size 10x10"), 2);
    EXPECT_EQ(run("--screenshot"), 2);
    EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace texstitch
