// UDIM tile sets through the whole bake: a cylinder whose side runs over tiles 1001, 1002 and 1003
// (120 degrees each) and whose top cap sits in tile 1011. A box from the front (+Z) covers 157
// degrees of the side, so its detail crosses the 1001|1002 and 1002|1003 borders. The detail is a
// horizontal ramp (R = detail column), so every stamped texel has an analytic value: the texel's
// point on the cylinder's flat segment, projected to the box's s, read from the ramp. Texels
// either side of each border are compared against it: the stamp runs on continuously across the
// border, though each tile is its own image. Tile 1011 is untouched and not written; each written
// tile keeps its own pixel type and channel count.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "bake.h"
#include "support/scenes.h"
#include "support/temp_dir.h"
#include "texstitch/io/image_io.h"

namespace fs = std::filesystem;

namespace texstitch {
namespace {

constexpr int kSegments = 48;  // 16 per tile: tile borders fall on segment borders
constexpr float kRadius = 0.5f;
constexpr int kTile = 64;                // every tile is 64 x 64
constexpr int kRampWidth = 256;          // detail: R = column
constexpr float kBoxWidth = 0.98f;       // box X: -0.49 .. 0.49
constexpr float kPi = 3.14159265358979f;

glm::vec3 ring_point(int k, float y) {
    const float theta = 2.0f * kPi * static_cast<float>(k) / kSegments;
    return {-kRadius * std::sin(theta), y, -kRadius * std::cos(theta)};
}

// The cylinder: side u = k / 16 (0..3 over the circumference), v 0.1 (bottom) .. 0.9 (top), as an
// OBJ stores it (v up); the top cap a disc in tile 1011 around uv (0.5, 1.5). Outward winding.
std::string cylinder_obj(const std::string& mtl, const std::string& material) {
    std::ostringstream o;
    o << "mtllib " << mtl << "\n";
    for (int k = 0; k < kSegments; ++k) {
        const glm::vec3 b = ring_point(k, 0.0f), t = ring_point(k, 1.0f);
        o << "v " << b.x << " " << b.y << " " << b.z << "\nv " << t.x << " " << t.y << " " << t.z
          << "\n";
    }
    o << "v 0 1 0\n";  // cap centre: vertex 2 * kSegments + 1
    for (int k = 0; k <= kSegments; ++k)
        o << "vt " << static_cast<float>(k) / 16.0f << " 0.1\nvt "
          << static_cast<float>(k) / 16.0f << " 0.9\n";
    for (int k = 0; k < kSegments; ++k) {
        const float phi = 2.0f * kPi * static_cast<float>(k) / kSegments;
        o << "vt " << 0.5f + 0.4f * std::sin(phi) << " " << 1.5f + 0.4f * std::cos(phi) << "\n";
    }
    o << "vt 0.5 1.5\n";
    o << "usemtl " << material << "\n";
    const auto vb = [](int k) { return 2 * (k % kSegments) + 1; };
    const auto vtop = [](int k) { return 2 * (k % kSegments) + 2; };
    const auto tb = [](int k) { return 2 * k + 1; };
    const auto tt = [](int k) { return 2 * k + 2; };
    for (int k = 0; k < kSegments; ++k) {
        o << "f " << vb(k) << "/" << tb(k) << " " << vb(k + 1) << "/" << tb(k + 1) << " "
          << vtop(k + 1) << "/" << tt(k + 1) << "\n";
        o << "f " << vb(k) << "/" << tb(k) << " " << vtop(k + 1) << "/" << tt(k + 1) << " "
          << vtop(k) << "/" << tt(k) << "\n";
    }
    const int cap_vt = 2 * (kSegments + 1);  // the ring's first vt is cap_vt + 1
    for (int k = 0; k < kSegments; ++k) {
        o << "f " << 2 * kSegments + 1 << "/" << cap_vt + kSegments + 1 << " " << vtop(k) << "/"
          << cap_vt + 1 + k << " " << vtop(k + 1) << "/" << cap_vt + 1 + (k + 1) % kSegments
          << "\n";
    }
    return o.str();
}

Image grey_tile(int channels, PixelType type) {
    Image im;
    im.width = im.height = kTile;
    im.channels = channels;
    im.type = type;
    im.encoding = Encoding::SRGB;
    im.pixels.assign(static_cast<std::size_t>(kTile) * kTile * channels * bytes_per_channel(type),
                     0);
    for (std::size_t p = 0; p < static_cast<std::size_t>(kTile) * kTile; ++p) {
        for (int c = 0; c < channels; ++c) {
            const std::size_t at = p * channels + c;
            if (type == PixelType::U16) {
                const std::uint16_t v = c == 3 ? 65535 : 128 * 257;
                std::memcpy(&im.pixels[at * 2], &v, 2);
            } else {
                im.pixels[at] = c == 3 ? 255 : 128;
            }
        }
    }
    return im;
}

float red_of(const Image& im, int x, int y) {
    const std::size_t at = (static_cast<std::size_t>(y) * im.width + x) * im.channels;
    if (im.type == PixelType::U16) {
        std::uint16_t v;
        std::memcpy(&v, &im.pixels[at * 2], 2);
        return static_cast<float>(v) / 257.0f;
    }
    return im.pixels[at];
}

// What the ramp puts at texel column x of tile `tile` (1001..1003): the texel centre's point on
// the flat segment it lies in, its box s, the ramp's bilinear value there (R = column).
float analytic_red(int tile, int x) {
    const float u = static_cast<float>(tile - 1001) + (static_cast<float>(x) + 0.5f) / kTile;
    const int k = static_cast<int>(std::floor(u * 16.0f));
    const float f = u * 16.0f - static_cast<float>(k);
    const float px = (1.0f - f) * ring_point(k, 0).x + f * ring_point(k + 1, 0).x;
    const float s = px / kBoxWidth + 0.5f;
    return std::clamp(s * kRampWidth - 0.5f, 0.0f, 255.0f);
}

struct TileFile {
    int tile;
    int channels;
    PixelType type;
    const char* file_type;
};

TEST(udim_bake, detail_across_two_tile_borders_is_continuous_and_only_changed_tiles_are_written) {
    test::TempDir src, out;
    const TileFile tiles[] = {{1001, 3, PixelType::U8, "uint8"},
                              {1002, 3, PixelType::U16, "uint16"},
                              {1003, 4, PixelType::U8, "uint8"},
                              {1011, 3, PixelType::U8, "uint8"}};
    for (const TileFile& t : tiles) {
        io::ImageFileInfo info;
        info.format = "png";
        info.extension = ".png";
        info.file_type = t.file_type;
        ASSERT_EQ(io::write_image_atomic(src.file("skin." + std::to_string(t.tile) + ".png"),
                                         grey_tile(t.channels, t.type), info),
                  "");
    }
    src.write("cyl.mtl", std::string("newmtl skin\nmap_Kd skin.<UDIM>.png\n"));
    src.write("cyl.obj", cylinder_obj("cyl.mtl", "skin"));
    Image ramp = test::solid_image(kRampWidth, 16, 0, 0, 0, 255);
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < kRampWidth; ++x)
            ramp.pixels[(static_cast<std::size_t>(y) * kRampWidth + x) * 4] =
                static_cast<std::uint8_t>(x);
    io::ImageFileInfo ramp_info;
    ramp_info.format = "png";
    ramp_info.extension = ".png";
    ramp_info.file_type = "uint8";
    ASSERT_EQ(io::write_image_atomic(src.file("ramp.png"), ramp, ramp_info), "");

    io::Project project;
    project.directory = "/";
    project.model = src.file("cyl.obj");
    io::ProjectStitch s;
    s.name = "ramp";
    s.detail = src.file("ramp.png");
    s.box = test::box_at({0.0f, 0.5f, 0.5f}, {kBoxWidth, 0.4f, 1.1f});
    project.stitches.push_back(s);
    app::BakeOptions bo;
    bo.out_dir = out.path();
    app::BakeResult result;
    app::ExitCode code;
    ASSERT_EQ(app::bake(project, bo, &result, &code), "");

    // Only the three side tiles the box reaches are written, each under its own name.
    std::vector<std::string> written = out.files();
    std::sort(written.begin(), written.end());
    EXPECT_EQ(written,
              (std::vector<std::string>{"skin.1001.png", "skin.1002.png", "skin.1003.png"}));

    Image baked[3];
    for (int i = 0; i < 3; ++i) {
        io::ImageFileInfo info;
        ASSERT_EQ(io::read_image(out.file("skin." + std::to_string(1001 + i) + ".png"), &baked[i],
                                 &info),
                  "");
        // Its own format: pixel type and channels as its source had them.
        EXPECT_EQ(info.file_type, tiles[i].file_type) << 1001 + i;
        EXPECT_EQ(info.channels, tiles[i].channels) << 1001 + i;
    }
    // Rows well inside the box (box y 0.3..0.7 is v 0.34..0.66, rows 22..42).
    int compared = 0;
    for (int y = 26; y <= 38; ++y) {
        // Four texel columns either side of each border: 1001 | 1002 and 1002 | 1003.
        for (int border = 0; border < 2; ++border) {
            for (int d = 0; d < 4; ++d) {
                const int left_tile = 1001 + border, right_tile = 1002 + border;
                const int lx = kTile - 1 - d, rx = d;
                const float left = red_of(baked[border], lx, y);
                const float right = red_of(baked[border + 1], rx, y);
                EXPECT_NEAR(left, analytic_red(left_tile, lx), 2.0f)
                    << "tile " << left_tile << " column " << lx << " row " << y;
                EXPECT_NEAR(right, analytic_red(right_tile, rx), 2.0f)
                    << "tile " << right_tile << " column " << rx << " row " << y;
                compared += 2;
            }
        }
    }
    EXPECT_EQ(compared, 13 * 16);
    // Across the border the ramp steps by what one texel of arc moves it (about 2 levels at
    // 120 degrees), no jump.
    for (int border = 0; border < 2; ++border) {
        const float step = red_of(baked[border + 1], 0, 32) - red_of(baked[border], kTile - 1, 32);
        EXPECT_NEAR(step, analytic_red(1002 + border, 0) - analytic_red(1001 + border, kTile - 1),
                    2.0f);
    }
}

}  // namespace
}  // namespace texstitch
