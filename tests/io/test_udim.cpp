// UDIM tile sets at load time (io/src/udim.cpp): which texture names are sets, one image per
// tile, primitives split by the tile of each triangle with their UVs offset into the tile.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "support/scenes.h"
#include "support/temp_dir.h"
#include "texstitch/io/image_io.h"
#include "texstitch/io/model.h"

namespace texstitch {
namespace {

void write_png(const test::TempDir& dir, const std::string& name, int size) {
    io::ImageFileInfo info;
    info.format = "png";
    info.extension = ".png";
    info.file_type = "uint8";
    ASSERT_EQ(io::write_image_atomic(dir.file(name), test::solid_image(size, size, 9, 9, 9, 255),
                                     info),
              "");
}

// Two quads side by side in u: one in tile 1001 (u 0..1), one in tile 1002 (u 1..2), and a
// triangle in tile 1011 (v 1..2), as an OBJ stores them (v up).
void write_model(const test::TempDir& dir, const std::string& map) {
    dir.write("m.mtl", "newmtl skin\nmap_Kd " + map + "\n");
    dir.write("m.obj", std::string("mtllib m.mtl\n"
                                   "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 2 1 0\n"
                                   "vt 0.1 0.2\nvt 0.9 0.2\nvt 0.9 0.8\nvt 0.1 0.8\n"
                                   "vt 1.1 0.2\nvt 1.9 0.2\nvt 1.9 0.8\nvt 1.1 0.8\n"
                                   "vt 0.2 1.2\nvt 0.8 1.2\nvt 0.5 1.7\n"
                                   "usemtl skin\n"
                                   "f 1/1 2/2 3/3\nf 1/1 3/3 4/4\n"
                                   "f 2/5 5/6 6/7\nf 2/5 6/7 3/8\n"
                                   "f 1/9 2/10 4/11\n"));
}

TEST(udim, a_udim_path_loads_one_image_per_tile_and_splits_faces_by_tile) {
    test::TempDir dir;
    write_png(dir, "skin.1001.png", 8);
    write_png(dir, "skin.1002.png", 16);
    write_png(dir, "skin.1011.png", 32);
    write_model(dir, "skin.<UDIM>.png");
    io::Model m;
    ASSERT_EQ(io::load_model(dir.file("m.obj"), &m), "");
    ASSERT_EQ(m.images.size(), 3u);
    std::map<int, int> image_of_tile;
    for (std::size_t i = 0; i < m.images.size(); ++i) {
        EXPECT_EQ(m.images[i].udim_set, "skin.<UDIM>.png");
        EXPECT_EQ(m.images[i].name, "skin." + std::to_string(m.images[i].udim_tile) + ".png");
        image_of_tile[m.images[i].udim_tile] = static_cast<int>(i);
    }
    EXPECT_EQ(m.scene.image_sizes[static_cast<std::size_t>(image_of_tile[1002])].width, 16);
    EXPECT_EQ(m.scene.image_sizes[static_cast<std::size_t>(image_of_tile[1011])].width, 32);
    // One primitive per tile, each bound to its tile's image, its UVs in the tile's 0..1 square
    // (top-left origin: v' = 1 - (v - row)).
    ASSERT_EQ(m.scene.primitives.size(), 3u);
    std::set<int> seen;
    for (const Primitive& p : m.scene.primitives) {
        const int image =
            m.scene.materials[static_cast<std::size_t>(p.material)].channels[0].image;
        const int tile = m.images[static_cast<std::size_t>(image)].udim_tile;
        seen.insert(tile);
        for (const glm::vec2& uv : p.uv_sets[0]) {
            EXPECT_GE(uv.x, 0.0f) << tile;
            EXPECT_LE(uv.x, 1.0f) << tile;
            EXPECT_GE(uv.y, 0.0f) << tile;
            EXPECT_LE(uv.y, 1.0f) << tile;
        }
        if (tile == 1002) {
            // vt (1.1, 0.2) of vertex 2 (1, 0, 0) -> (0.1, 0.8) in tile 1002.
            bool found = false;
            for (std::size_t k = 0; k < p.positions.size(); ++k)
                found |= p.positions[k] == glm::vec3(1, 0, 0) &&
                         std::fabs(p.uv_sets[0][k].x - 0.1f) < 1e-5f &&
                         std::fabs(p.uv_sets[0][k].y - 0.8f) < 1e-5f;
            EXPECT_TRUE(found);
            EXPECT_EQ(p.indices.size(), 6u);
        }
        if (tile == 1011) {
            // vt (0.5, 1.7) of vertex 4 (0, 1, 0) -> (0.5, 0.3) in tile 1011.
            ASSERT_EQ(p.indices.size(), 3u);
            EXPECT_NEAR(p.uv_sets[0][p.indices[2]].y, 0.3f, 1e-5f);
        }
    }
    EXPECT_EQ(seen, (std::set<int>{1001, 1002, 1011}));
}

TEST(udim, a_1001_file_with_siblings_is_a_set_and_alone_is_a_plain_texture) {
    test::TempDir dir;
    write_png(dir, "skin.1001.png", 8);
    write_model(dir, "skin.1001.png");
    io::Model m;
    // Alone: today's rule, one image that wraps; nothing split.
    ASSERT_EQ(io::load_model(dir.file("m.obj"), &m), "");
    ASSERT_EQ(m.images.size(), 1u);
    EXPECT_EQ(m.images[0].udim_tile, 0);
    EXPECT_EQ(m.scene.primitives.size(), 1u);
    // With a sibling: a set. Tile 1011 has no file: a warning, and nothing is bound there.
    write_png(dir, "skin.1002.png", 8);
    ASSERT_EQ(io::load_model(dir.file("m.obj"), &m), "");
    EXPECT_EQ(m.images.size(), 2u);
    EXPECT_EQ(m.scene.primitives.size(), 3u);
    ASSERT_EQ(m.warnings.size(), 1u);
    EXPECT_NE(m.warnings[0].find("skin.<UDIM>.png has no file for tile 1011"), std::string::npos)
        << m.warnings[0];
}

TEST(udim, a_udim_path_without_tiles_is_an_error_naming_it) {
    test::TempDir dir;
    write_model(dir, "skin.<UDIM>.png");
    io::Model m;
    const std::string err = io::load_model(dir.file("m.obj"), &m);
    EXPECT_NE(err.find("m.obj: texture"), std::string::npos) << err;
    EXPECT_NE(err.find("skin.<UDIM>.png"), std::string::npos) << err;
}

}  // namespace
}  // namespace texstitch
