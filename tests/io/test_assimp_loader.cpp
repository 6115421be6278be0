// The Assimp loader (io/src/assimp_loader.cpp): FBX (binary and ASCII) and Collada into the same
// scene space as glTF, textures found by the paths the files name, embedded FBX textures, and
// malformed files refused with one line. Fixtures: tests/fixtures/dcc (make_dcc_fixtures.py,
// make_ascii_fbx.py).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/temp_dir.h"
#include "texstitch/io/files.h"
#include "texstitch/io/image_io.h"
#include "texstitch/io/model.h"

namespace fs = std::filesystem;

namespace texstitch {
namespace {

std::string fixture(const std::string& rel) {
    return std::string(TEXSTITCH_FIXTURES_DIR) + "/dcc/" + rel;
}

std::string text_of(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

void bounds(const io::Model& m, glm::vec3* lo, glm::vec3* hi) {
    *lo = glm::vec3(1e30f);
    *hi = glm::vec3(-1e30f);
    for (const Primitive& p : m.scene.primitives) {
        for (const glm::vec3& v : p.positions) {
            *lo = glm::min(*lo, v);
            *hi = glm::max(*hi, v);
        }
    }
}

// A 3ds Max style file: Z up, front -Y, centimetres. make_ascii_fbx.py wrote a box spanning
// x -20..20, y -10..5, z 0..180 cm; in scene space (Y up, +Z front, metres) that is X -0.2..0.2,
// Y 0..1.8 (upright: its height is along Y), Z -0.05..0.1 (file -y is the front, scene +Z).
TEST(assimp_loader, zup_centimetre_fbx_lands_upright_and_to_scale) {
    io::Model m;
    ASSERT_EQ(io::load_model(fixture("zup_cm.fbx"), &m), "");
    glm::vec3 lo, hi;
    bounds(m, &lo, &hi);
    const float eps = 1e-5f;
    EXPECT_NEAR(lo.x, -0.2f, eps);
    EXPECT_NEAR(hi.x, 0.2f, eps);
    EXPECT_NEAR(lo.y, 0.0f, eps);
    EXPECT_NEAR(hi.y, 1.8f, eps);
    EXPECT_NEAR(lo.z, -0.05f, eps);
    EXPECT_NEAR(hi.z, 0.1f, eps);
    // Twelve triangles of six outward quads: every geometric normal points away from the centre.
    ASSERT_EQ(m.scene.primitives.size(), 1u);
    const Primitive& p = m.scene.primitives[0];
    ASSERT_EQ(p.indices.size(), 36u);
    const glm::vec3 centre = (lo + hi) * 0.5f;
    for (std::size_t t = 0; t < p.indices.size(); t += 3) {
        const glm::vec3 a = p.positions[p.indices[t]], b = p.positions[p.indices[t + 1]],
                        c = p.positions[p.indices[t + 2]];
        EXPECT_GT(glm::dot(glm::cross(b - a, c - a), (a + b + c) / 3.0f - centre), 0.0f) << t;
    }
    // The texture named relative to the file (textures/zup_color.png), UV v flipped to the
    // top-left origin: the file's first corner has uv (0.02, 0.02), so v = 0.98 here.
    ASSERT_EQ(m.images.size(), 1u);
    EXPECT_EQ(m.images[0].name, "zup_color.png");
    EXPECT_EQ(m.scene.image_sizes[0].width, 32);
    EXPECT_EQ(m.scene.materials[0].channels[static_cast<int>(Channel::BaseColor)].image, 0);
    bool found = false;
    for (const glm::vec2& uv : p.uv_sets[0])
        found |= std::fabs(uv.x - 0.02f) < 1e-6f && std::fabs(uv.y - 0.98f) < 1e-6f;
    EXPECT_TRUE(found);
}

// The same sphere as Blender wrote it in glTF, FBX (Y up, unit cm with a x100 node scale) and
// Collada (Z up, metres): one surface in one space, up to the exporters' float rounding.
TEST(assimp_loader, gltf_fbx_and_collada_of_one_model_share_scene_space) {
    io::Model gltf, fbx, dae;
    ASSERT_EQ(io::load_model(fixture("sphere.gltf"), &gltf), "");
    ASSERT_EQ(io::load_model(fixture("sphere.fbx"), &fbx), "");
    ASSERT_EQ(io::load_model(fixture("sphere.dae"), &dae), "");
    // Every triangle of the FBX and the Collada file has a triangle of the glTF file with the
    // same corners (positions and uvs), in any rotation of its corner order.
    struct Corner {
        glm::vec3 p;
        glm::vec2 uv;
    };
    const auto triangles = [](const io::Model& m) {
        std::vector<std::array<Corner, 3>> out;
        for (const Primitive& p : m.scene.primitives) {
            for (std::size_t t = 0; t + 2 < p.indices.size(); t += 3) {
                std::array<Corner, 3> tri;
                for (int k = 0; k < 3; ++k)
                    tri[k] = {p.positions[p.indices[t + k]], p.uv_sets[0][p.indices[t + k]]};
                out.push_back(tri);
            }
        }
        return out;
    };
    const auto same = [](const std::array<Corner, 3>& a, const std::array<Corner, 3>& b) {
        for (int r = 0; r < 3; ++r) {
            bool all = true;
            for (int k = 0; k < 3 && all; ++k) {
                const Corner& x = a[k];
                const Corner& y = b[(k + r) % 3];
                all = glm::length(x.p - y.p) < 1e-4f && glm::length(x.uv - y.uv) < 1e-4f;
            }
            if (all) return true;
        }
        return false;
    };
    const auto reference = triangles(gltf);
    ASSERT_EQ(reference.size(), 224u);  // 16 segments x 8 rings: 2 x 16 caps + 12 x 16 quads
    for (const io::Model* m : {&fbx, &dae}) {
        const auto tris = triangles(*m);
        ASSERT_EQ(tris.size(), reference.size()) << m->path;
        std::size_t matched = 0;
        for (const auto& t : tris)
            matched += std::any_of(reference.begin(), reference.end(),
                                   [&](const std::array<Corner, 3>& r) { return same(t, r); });
        EXPECT_EQ(matched, tris.size()) << m->path;
        ASSERT_EQ(m->images.size(), 1u);
        EXPECT_EQ(m->images[0].name, "sphere_color.png") << m->path;
        EXPECT_EQ(m->images[0].path, fs::path(fixture("sphere_color.png")).lexically_normal())
            << m->path;
    }
}

// Blender's FBX with the texture embedded: the image is the embedded bytes, named by the file
// name it was embedded under, and decodes to the very pixels of the texture it was made from.
TEST(assimp_loader, embedded_fbx_texture_is_extracted_under_its_embedded_name) {
    io::Model m;
    ASSERT_EQ(io::load_model(fixture("sphere_embedded.fbx"), &m), "");
    ASSERT_EQ(m.images.size(), 1u);
    EXPECT_EQ(m.images[0].name, "sphere_color.png");
    EXPECT_TRUE(m.images[0].path.empty());
    Image embedded, original;
    io::ImageFileInfo ei, oi;
    ASSERT_EQ(io::read_model_image(m, 0, &embedded, &ei), "");
    ASSERT_EQ(io::read_image(fixture("sphere_color.png"), &original, &oi), "");
    EXPECT_EQ(ei.format, "png");
    EXPECT_EQ(embedded.width, 64);
    EXPECT_EQ(embedded.pixels, original.pixels);
}

// A texture path that does not resolve relative to the file is looked for beside it by its file
// name (a Windows path from another machine); one found nowhere is an error naming the path.
TEST(assimp_loader, textures_are_found_relative_then_beside_by_name) {
    test::TempDir dir;
    std::vector<std::uint8_t> png;
    ASSERT_EQ(io::read_file(fixture("textures/zup_color.png"), &png), "");
    std::string fbx = text_of(fixture("zup_cm.fbx"));
    const std::string rel = "\"textures/zup_color.png\"";
    for (std::size_t at; (at = fbx.find(rel)) != std::string::npos;)
        fbx.replace(at, rel.size(), "\"C:\\\\art\\\\maps\\\\zup_color.png\"");
    dir.write("body.fbx", fbx);
    io::Model m;
    const std::string err = io::load_model(dir.file("body.fbx"), &m);
    ASSERT_NE(err, "");
    EXPECT_NE(err.find("body.fbx: material 'body' base colour texture"), std::string::npos) << err;
    EXPECT_NE(err.find("zup_color.png' not found (looked for"), std::string::npos) << err;
    EXPECT_NE(err.find(dir.file("zup_color.png")), std::string::npos) << err;
    EXPECT_EQ(err.find('\n'), std::string::npos);
    dir.write("zup_color.png", png);
    ASSERT_EQ(io::load_model(dir.file("body.fbx"), &m), "");
    EXPECT_EQ(m.images[0].path, dir.file("zup_color.png"));
}

// Malformed files: each is refused with one line naming the file (Assimp's reason or ours).
TEST(assimp_loader, malformed_files_get_one_line) {
    test::TempDir dir;
    std::vector<std::uint8_t> png;
    ASSERT_EQ(io::read_file(fixture("textures/zup_color.png"), &png), "");
    fs::create_directories(dir.file("textures"));
    dir.write("textures/zup_color.png", png);
    const std::string ascii = text_of(fixture("zup_cm.fbx"));
    const std::string binary = text_of(fixture("sphere.fbx"));
    const std::string dae = text_of(fixture("sphere.dae"));
    const auto replaced = [](std::string s, const std::string& from, const std::string& to) {
        const std::size_t at = s.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        if (at != std::string::npos) s.replace(at, from.size(), to);
        return s;
    };
    struct Case {
        const char* name;
        std::string bytes;
    } cases[] = {
        {"truncated.fbx", binary.substr(0, binary.size() / 2)},
        {"header_only.fbx", binary.substr(0, 27)},
        {"truncated_ascii.fbx", ascii.substr(0, ascii.size() / 2)},
        {"truncated.dae", dae.substr(0, dae.size() / 2)},
        // A polygon corner naming vertex 99 of 8.
        {"bad_index.fbx", replaced(ascii, "a: 0,2,3,-2,", "a: 0,2,99,-2,")},
        // Fewer vertex coordinates than the polygons use.
        {"short_vertices.fbx", replaced(ascii, "a: -20,-10,0,20,-10,0,", "a: -20,-10,")},
        // A Collada triangle list whose count says more than it holds.
        {"wrong_count.dae", replaced(dae, "<triangles material=\"skin-material\" count=\"224\"",
                                     "<triangles material=\"skin-material\" count=\"900\"")},
        {"empty.dae", ""},
        {"axes.fbx", replaced(ascii, "\"UpAxis\", \"int\", \"Integer\", \"\",2",
                              "\"UpAxis\", \"int\", \"Integer\", \"\",0")},
        {"unit.fbx", replaced(ascii, "\"UnitScaleFactor\", \"double\", \"Number\", \"\",1",
                              "\"UnitScaleFactor\", \"double\", \"Number\", \"\",-1")},
    };
    for (const Case& c : cases) {
        dir.write(c.name, c.bytes);
        io::Model m;
        const std::string err = io::load_model(dir.file(c.name), &m);
        EXPECT_NE(err, "") << c.name;
        EXPECT_EQ(err.rfind(std::string(c.name) + ": ", 0), 0u) << c.name << ": " << err;
        EXPECT_EQ(err.find('\n'), std::string::npos) << c.name << ": " << err;
    }
    // Missing texture: the FBX alone, without its textures folder.
    test::TempDir bare;
    bare.write("body.fbx", ascii);
    io::Model m;
    const std::string err = io::load_model(bare.file("body.fbx"), &m);
    EXPECT_NE(err.find("body.fbx: material 'body' base colour texture 'textures/zup_color.png' "
                       "not found (looked for " +
                       bare.file("textures/zup_color.png")),
              std::string::npos)
        << err;
}

}  // namespace
}  // namespace texstitch
