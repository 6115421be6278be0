// The OBJ + MTL loader (io/src/obj_loader.cpp).
#include <gtest/gtest.h>

#include "support/temp_dir.h"
#include "texstitch/io/files.h"
#include "texstitch/io/model.h"

namespace texstitch {
namespace {

TEST(obj_loader, with_mtl_flips_v_and_binds_map_kd) {
    test::TempDir dir;
    std::vector<std::uint8_t> png;
    ASSERT_EQ(io::read_file(test::asset("details/TinyGrid.png"), &png), "");
    dir.write("grid.png", png);
    dir.write("quad.mtl", std::string("newmtl skin\nmap_Kd grid.png\n"));
    dir.write(
        "quad.obj",
        std::string("mtllib quad.mtl\nv -0.5 -0.5 0\nv 0.5 -0.5 0\nv -0.5 0.5 0\nv 0.5 0.5 0\n"
                    "vt 0 0\nvt 1 0\nvt 0 1\nvt 1 1\nusemtl skin\nf 1/1 2/2 3/3\nf 3/3 2/2 4/4\n"));
    io::Model m;
    ASSERT_EQ(io::load_model(dir.file("quad.obj"), &m), "");
    ASSERT_EQ(m.scene.primitives.size(), 1u);
    const Primitive& p = m.scene.primitives[0];
    // The corner at y = -0.5 had vt v = 0 (bottom); in texture space it is v = 1 (bottom row).
    EXPECT_FLOAT_EQ(p.uv_sets[0][0].y, 1.0f);
    EXPECT_EQ(m.scene.materials[0].channels[0].image, 0);
    EXPECT_EQ(m.images[0].name, "grid.png");
    EXPECT_EQ(m.scene.image_sizes[0].width, 64);
    dir.write("bad.obj", std::string("v 0 0 0\nf 1 2 3\n"));
    EXPECT_NE(io::load_model(dir.file("bad.obj"), &m), "");
}

TEST(obj_loader, bump_is_a_height_map_unless_it_holds_normals) {
    test::TempDir dir;
    std::vector<std::uint8_t> height, normal;
    ASSERT_EQ(io::read_file(test::asset("details/scar_height.png"), &height), "");
    ASSERT_EQ(io::read_file(test::asset("details/RibsNormal.png"), &normal), "");
    dir.write("h.png", height);
    dir.write("n.png", normal);
    const std::string obj =
        "mtllib m.mtl\nv -0.5 -0.5 0\nv 0.5 -0.5 0\nv -0.5 0.5 0\nvt 0 0\nvt 1 0\nvt 0 1\n"
        "usemtl a\nf 1/1 2/2 3/3\n";
    dir.write("q.obj", obj);
    const int normal_slot = static_cast<int>(Channel::Normal);
    const int height_slot = static_cast<int>(Channel::Height);
    struct Case {
        const char* mtl;
        bool normal, height;
    } cases[] = {{"newmtl a\nbump h.png\n", false, true},
                 {"newmtl a\nbump n.png\n", true, false},
                 {"newmtl a\nnorm n.png\nbump h.png\n", true, true},
                 {"newmtl a\nmap_Bump -bm 1 n.png\n", true, false},
                 {"newmtl a\nnorm n.png\ndisp h.png\n", true, true}};
    for (const Case& c : cases) {
        dir.write("m.mtl", std::string(c.mtl));
        io::Model m;
        ASSERT_EQ(io::load_model(dir.file("q.obj"), &m), "") << c.mtl;
        const Material& mat = m.scene.materials[0];
        const auto name_of = [&](int slot) {
            const int i = mat.channels[static_cast<std::size_t>(slot)].image;
            return i < 0 ? std::string() : m.images[static_cast<std::size_t>(i)].name;
        };
        EXPECT_EQ(name_of(normal_slot), c.normal ? "n.png" : "") << c.mtl;
        EXPECT_EQ(name_of(height_slot), c.height ? "h.png" : "") << c.mtl;
        EXPECT_EQ(m.scene.primitives[0].corner_tangents.empty(), !c.normal) << c.mtl;
    }
}

}  // namespace
}  // namespace texstitch
