// The glTF/GLB loader (io/src/gltf_loader.cpp): the shared real models, a hand-written glTF
// and every error path.
#include <gtest/gtest.h>

#include <cstring>
#include <functional>
#include <nlohmann/json.hpp>

#include "support/scenes.h"
#include "support/temp_dir.h"
#include "texstitch/io/files.h"
#include "texstitch/io/model.h"
#include "texstitch/tangents.h"

namespace texstitch {
namespace {

using nlohmann::json;

std::size_t triangles(const io::Model& m) {
    std::size_t n = 0;
    for (const Primitive& p : m.scene.primitives) n += p.indices.size() / 3;
    return n;
}

TEST(gltf_loader, loads_every_shared_model_with_its_triangles_and_textures) {
    struct Case {
        const char* path;
        std::size_t triangles;
        std::size_t images;
    } cases[] = {
        {"BoxTextured/BoxTextured.gltf", 12, 1},
        {"Duck/Duck.glb", 4212, 1},
        {"DamagedHelmet/glTF/DamagedHelmet.gltf", 15452, 5},
        {"DamagedHelmet/glTF-Binary/DamagedHelmet.glb", 15452, 5},
        {"CesiumMan/glTF/CesiumMan.gltf", 4672, 1},
        {"CesiumMan/glTF-Binary/CesiumMan.glb", 4672, 1},
        {"Avocado/glTF/Avocado.gltf", 682, 3},
        {"WaterBottle/glTF/WaterBottle.gltf", 4510, 4},
    };
    for (const Case& c : cases) {
        io::Model m;
        ASSERT_EQ(io::load_model(test::asset(c.path), &m), "") << c.path;
        EXPECT_EQ(triangles(m), c.triangles) << c.path;
        EXPECT_EQ(m.images.size(), c.images) << c.path;
        for (std::size_t i = 0; i < m.images.size(); ++i) {
            if (m.images[i].used) {
                EXPECT_GT(m.scene.image_sizes[i].width, 0) << c.path;
            }
        }
    }
}

TEST(gltf_loader, node_transforms_and_skins_put_models_in_scene_space) {
    io::Model m;
    // BoxTextured's node turns Z-up into Y-up: the unit cube stays centred, [-0.5, 0.5]^3.
    ASSERT_EQ(io::load_model(test::asset("BoxTextured/BoxTextured.gltf"), &m), "");
    {
        glm::vec3 lo(1e9f), hi(-1e9f);
        std::size_t n = 0;
        for (const Primitive& p : m.scene.primitives)
            for (const glm::vec3& q : p.positions) {
                lo = glm::min(lo, q);
                hi = glm::max(hi, q);
                ++n;
            }
        EXPECT_EQ(n, 24u);
        for (int a = 0; a < 3; ++a) {
            EXPECT_NEAR(lo[a], -0.5f, 1e-5f) << a;
            EXPECT_NEAR(hi[a], 0.5f, 1e-5f) << a;
        }
    }
    // CesiumMan stands on the ground along +Y, about 1.5 m tall, in its rest pose.
    ASSERT_EQ(io::load_model(test::asset("CesiumMan/glTF/CesiumMan.gltf"), &m), "");
    glm::vec3 lo(1e9f), hi(-1e9f);
    for (const glm::vec3& p : m.scene.primitives[0].positions) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    EXPECT_NEAR(lo.y, 0.0f, 0.01f);
    EXPECT_NEAR(hi.y, 1.5f, 0.05f);
    // The Avocado's node turns it 180 degrees about Y and it is about 6 cm tall.
    ASSERT_EQ(io::load_model(test::asset("Avocado/glTF/Avocado.gltf"), &m), "");
    hi = glm::vec3(-1e9f);
    for (const glm::vec3& p : m.scene.primitives[0].positions) hi = glm::max(hi, p);
    EXPECT_NEAR(hi.y, 0.063f, 0.002f);
}

TEST(gltf_loader, embedded_images_get_names_of_their_own) {
    io::Model m;
    ASSERT_EQ(io::load_model(test::asset("Duck/Duck.glb"), &m), "");
    ASSERT_EQ(m.images.size(), 1u);
    EXPECT_TRUE(m.images[0].path.empty());
    EXPECT_FALSE(m.images[0].embedded.empty());
    EXPECT_EQ(m.images[0].name, "Duck_image0.png");
}

// A one-quad glTF written by hand, with data-URI buffers, for the error paths.
struct TinyGltf {
    std::vector<float> positions = {-0.5f, -0.5f, 0, 0.5f, -0.5f, 0, -0.5f, 0.5f, 0, 0.5f, 0.5f, 0};
    std::vector<float> uvs = {0, 1, 1, 1, 0, 0, 1, 0};
    std::vector<std::uint16_t> indices = {0, 1, 2, 2, 1, 3};
    json doc;

    static std::string base64(const std::vector<std::uint8_t>& in) {
        static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
        std::string out;
        for (std::size_t i = 0; i < in.size(); i += 3) {
            const std::uint32_t v = (in[i] << 16) | ((i + 1 < in.size() ? in[i + 1] : 0) << 8) |
                                    (i + 2 < in.size() ? in[i + 2] : 0);
            out += t[(v >> 18) & 63];
            out += t[(v >> 12) & 63];
            out += i + 1 < in.size() ? t[(v >> 6) & 63] : '=';
            out += i + 2 < in.size() ? t[v & 63] : '=';
        }
        return out;
    }

    TinyGltf() {
        std::vector<std::uint8_t> bin(positions.size() * 4 + uvs.size() * 4 + indices.size() * 2);
        std::memcpy(bin.data(), positions.data(), positions.size() * 4);
        std::memcpy(bin.data() + 48, uvs.data(), uvs.size() * 4);
        std::memcpy(bin.data() + 80, indices.data(), indices.size() * 2);
        std::vector<std::uint8_t> png;
        io::read_file(test::asset("details/TinyGrid.png"), &png);
        doc = {
            {"asset", {{"version", "2.0"}}},
            {"scene", 0},
            {"scenes", {{{"nodes", {0}}}}},
            {"nodes", {{{"mesh", 0}}}},
            {"meshes",
             {{{"name", "quad"},
               {"primitives",
                {{{"attributes", {{"POSITION", 0}, {"TEXCOORD_0", 1}}},
                  {"indices", 2},
                  {"material", 0}}}}}}},
            {"materials",
             {{{"name", "mat"}, {"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}}},
            {"textures", {{{"source", 0}}}},
            {"images", {{{"uri", "data:image/png;base64," + base64(png)}}}},
            {"buffers",
             {{{"byteLength", bin.size()},
               {"uri", "data:application/octet-stream;base64," + base64(bin)}}}},
            {"bufferViews",
             {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 48}},
              {{"buffer", 0}, {"byteOffset", 48}, {"byteLength", 32}},
              {{"buffer", 0}, {"byteOffset", 80}, {"byteLength", 12}}}},
            {"accessors",
             {{{"bufferView", 0},
               {"componentType", 5126},
               {"count", 4},
               {"type", "VEC3"},
               {"min", {-0.5, -0.5, 0}},
               {"max", {0.5, 0.5, 0}}},
              {{"bufferView", 1}, {"componentType", 5126}, {"count", 4}, {"type", "VEC2"}},
              {{"bufferView", 2}, {"componentType", 5123}, {"count", 6}, {"type", "SCALAR"}}}},
        };
    }
    std::string write(const test::TempDir& dir, const std::string& name = "tiny.gltf") const {
        dir.write(name, doc.dump());
        return dir.file(name);
    }
};

TEST(gltf_loader, hand_written_gltf_with_embedded_buffers_loads) {
    test::TempDir dir;
    TinyGltf g;
    io::Model m;
    ASSERT_EQ(io::load_model(g.write(dir), &m), "");
    ASSERT_EQ(m.scene.primitives.size(), 1u);
    EXPECT_EQ(m.scene.primitives[0].indices.size(), 6u);
    EXPECT_EQ(m.scene.image_sizes[0].width, 64);
    EXPECT_EQ(m.images[0].name, "tiny_image0.png");
}

// tinygltf warns of an image file it cannot find when no material uses it, and the load goes on.
// The warning belongs to that load: a Model loaded again holds only the new load's warnings.
TEST(gltf_loader, warnings_belong_to_the_load_that_made_them) {
    test::TempDir dir;
    TinyGltf g;
    g.doc["images"].push_back({{"uri", "nowhere.png"}});
    io::Model m;
    ASSERT_EQ(io::load_model(g.write(dir, "warns.gltf"), &m), "");
    ASSERT_EQ(m.warnings.size(), 1u);
    EXPECT_NE(m.warnings[0].find("warns.gltf: "), std::string::npos) << m.warnings[0];
    EXPECT_NE(m.warnings[0].find("nowhere.png"), std::string::npos) << m.warnings[0];
    ASSERT_EQ(io::load_model(TinyGltf().write(dir), &m), "");
    EXPECT_TRUE(m.warnings.empty()) << m.warnings[0];
}

TEST(gltf_loader, khr_texture_transform_follows_the_specs_example) {
    // "This example utilizes only the lower left quadrant of the source image, rotated
    // clockwise 90."
    test::TempDir dir;
    TinyGltf g;
    g.doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["extensions"] = {
        {"KHR_texture_transform",
         {{"offset", {0, 1}}, {"rotation", 1.57079632679}, {"scale", {0.5, 0.5}}}}};
    io::Model m;
    ASSERT_EQ(io::load_model(g.write(dir), &m), "");
    const glm::mat3& t = m.scene.materials[0].channels[0].uv_transform;
    for (glm::vec2 uv : {glm::vec2(0, 0), glm::vec2(1, 0), glm::vec2(0, 1), glm::vec2(1, 1),
                         glm::vec2(0.3f, 0.7f)}) {
        const glm::vec3 r = t * glm::vec3(uv, 1.0f);
        EXPECT_GE(r.x, -1e-5f);
        EXPECT_LE(r.x, 0.5f + 1e-5f);
        EXPECT_GE(r.y, 0.5f - 1e-5f);
        EXPECT_LE(r.y, 1.0f + 1e-5f);
    }
}

TEST(gltf_loader, every_malformed_gltf_gets_a_one_line_error_naming_the_file) {
    struct Case {
        const char* what;
        std::function<void(json&)> corrupt;
        const char* needle;
    };
    const Case cases[] = {
        {"accessor past the end", [](json& d) { d["accessors"][0]["count"] = 400; },
         "past the end"},
        {"index out of range",
         [](json& d) {
             d["accessors"][0]["count"] = 2;
             d["accessors"][1]["count"] = 2;
         },
         "out of range"},
        {"missing buffer view", [](json& d) { d["accessors"][1]["bufferView"] = 9; },
         "does not exist"},
        {"node cycle",
         [](json& d) {
             d["nodes"] = {{{"mesh", 0}, {"children", {1}}}, {{"children", {0}}}};
         },
         "node"},
        {"draco",
         [](json& d) {
             d["extensionsRequired"] = {"KHR_draco_mesh_compression"};
             d["extensionsUsed"] = {"KHR_draco_mesh_compression"};
         },
         "Draco"},
        {"basisu",
         [](json& d) {
             d["extensionsRequired"] = {"KHR_texture_basisu"};
             d["extensionsUsed"] = {"KHR_texture_basisu"};
         },
         "KTX2"},
        {"points", [](json& d) { d["meshes"][0]["primitives"][0]["mode"] = 0; }, "points or lines"},
        {"no uvs",
         [](json& d) { d["meshes"][0]["primitives"][0]["attributes"].erase("TEXCOORD_0"); },
         "TEXCOORD_0"},
        {"missing image", [](json& d) { d["images"][0]["uri"] = "nowhere.png"; }, "nowhere.png"},
        {"corrupt image", [](json& d) { d["images"][0]["uri"] = "data:image/png;base64,AAAAAAAA"; },
         "texture"},
        {"bad texture",
         [](json& d) {
             d["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["index"] = 7;
         },
         "texture 7"},
        {"absurd count", [](json& d) { d["accessors"][0]["count"] = 4000000000u; }, "accessor"},
        {"missing buffer", [](json& d) { d["buffers"][0]["uri"] = "nowhere.bin"; }, "nowhere.bin"},
        {"meshopt",
         [](json& d) {
             d["extensionsRequired"] = {"EXT_meshopt_compression"};
             d["extensionsUsed"] = {"EXT_meshopt_compression"};
         },
         "meshopt"},
        // Found by fuzz_gltf: tinygltf passes an image's buffer view on unchecked.
        {"image view past its buffer",
         [](json& d) {
             d["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", 8}, {"byteLength", 100000}});
             d["images"][0] = {{"bufferView", d["bufferViews"].size() - 1},
                               {"mimeType", "image/png"}};
         },
         "runs past the end of its buffer"},
        {"bad tangent accessor",
         [](json& d) { d["meshes"][0]["primitives"][0]["attributes"]["TANGENT"] = 42; },
         "accessor"},
        {"not json", [](json& d) { d = "nope"; }, "tiny.gltf"},
    };
    for (const Case& c : cases) {
        test::TempDir dir;
        TinyGltf g;
        c.corrupt(g.doc);
        io::Model m;
        const std::string e = io::load_model(g.write(dir), &m);
        EXPECT_NE(e, "") << c.what;
        EXPECT_NE(e.find("tiny.gltf"), std::string::npos) << c.what << ": " << e;
        EXPECT_NE(e.find(c.needle), std::string::npos) << c.what << ": " << e;
        EXPECT_EQ(e.find('\n'), std::string::npos) << c.what << ": " << e;
    }
}

TEST(gltf_loader, truncated_glb_files_are_refused) {
    test::TempDir dir;
    std::vector<std::uint8_t> glb;
    ASSERT_EQ(io::read_file(test::asset("Duck/Duck.glb"), &glb), "");
    for (std::size_t keep :
         {std::size_t(0), std::size_t(11), std::size_t(100), glb.size() / 2, glb.size() - 1}) {
        std::vector<std::uint8_t> cut(glb.begin(), glb.begin() + static_cast<std::ptrdiff_t>(keep));
        dir.write("cut.glb", cut);
        io::Model m;
        const std::string e = io::load_model(dir.file("cut.glb"), &m);
        EXPECT_NE(e.find("cut.glb"), std::string::npos) << keep << ": " << e;
    }
}

TEST(gltf_loader, file_tangents_are_read_and_generated_ones_agree_with_them) {
    // Avocado and WaterBottle carry TANGENT (exported through MikkTSpace): the loader keeps them,
    // turned into scene space; generating ours from the same mesh must agree with them.
    for (const char* name : {"Avocado/glTF/Avocado.gltf", "WaterBottle/glTF/WaterBottle.gltf"}) {
        io::Model m;
        ASSERT_EQ(io::load_model(test::asset(name), &m), "");
        std::size_t corners = 0, same_sign = 0, within2 = 0, within10 = 0;
        for (const Primitive& p : m.scene.primitives) {
            ASSERT_EQ(p.corner_tangents.size(), p.indices.size()) << name;
            const std::vector<glm::vec4> made = generate_corner_tangents(p, 0);
            ASSERT_EQ(made.size(), p.indices.size());
            for (std::size_t c = 0; c < made.size(); ++c) {
                const glm::vec4 a = p.corner_tangents[c], b = made[c];
                ++corners;
                same_sign += a.w == b.w ? 1 : 0;
                const glm::vec3 n = glm::normalize(p.normals[p.indices[c]]);
                // Compare in the tangent plane (file tangents need not be exactly perpendicular).
                glm::vec3 ta = glm::vec3(a) - n * glm::dot(glm::vec3(a), n);
                const float cosine = glm::dot(glm::normalize(ta), glm::vec3(b));
                within2 += cosine > std::cos(glm::radians(2.0f)) ? 1 : 0;
                within10 += cosine > std::cos(glm::radians(10.0f)) ? 1 : 0;
            }
        }
        EXPECT_GT(static_cast<double>(same_sign) / corners, 0.99) << name;
        // Measured: Avocado 99.9 % / 96.9 % / 99.9 %, WaterBottle 99.1 % / 98.3 % / 98.4 %
        // (same handedness / within 2 degrees / within 10 degrees).
        EXPECT_GT(static_cast<double>(within2) / corners, 0.95) << name;
        EXPECT_GT(static_cast<double>(within10) / corners, 0.98) << name;
    }
}

}  // namespace
}  // namespace texstitch
