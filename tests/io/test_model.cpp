// What every loader shares (io/src/model.cpp): choosing the loader by extension, the image
// headers and their size limit, tangents for normal-mapped primitives that have none.
#include <gtest/gtest.h>

#include "support/temp_dir.h"
#include "texstitch/io/model.h"

namespace texstitch {
namespace {

TEST(model, textures_over_the_size_limit_are_refused_by_their_header) {
    io::LoadLimits limits;
    limits.max_image_dimension = 256;  // the Duck's texture is 512 x 512
    io::Model m;
    const std::string e = io::load_model(test::asset("Duck/Duck.glb"), &m, limits);
    EXPECT_NE(e.find("Duck.glb"), std::string::npos) << e;
    EXPECT_NE(e.find("pixel size limit"), std::string::npos) << e;
}

TEST(model, normal_mapped_models_without_tangents_get_generated_ones) {
    io::Model m;
    ASSERT_EQ(io::load_model(test::asset("DamagedHelmet/glTF/DamagedHelmet.gltf"), &m), "");
    std::size_t negative = 0;
    for (const Primitive& p : m.scene.primitives) {
        ASSERT_EQ(p.corner_tangents.size(), p.indices.size());
        for (const glm::vec4& t : p.corner_tangents) negative += t.w < 0.0f ? 1 : 0;
    }
    EXPECT_GT(negative, 0u);  // the helmet's UVs have mirrored islands
    // A model with no normal map gets none.
    ASSERT_EQ(io::load_model(test::asset("BoxTextured/BoxTextured.gltf"), &m), "");
    EXPECT_TRUE(m.scene.primitives[0].corner_tangents.empty());
}

TEST(model, only_gltf_glb_and_obj_files_that_exist_are_loaded) {
    test::TempDir dir;
    dir.write("x.obj2", std::string("hello"));
    io::Model m;
    EXPECT_NE(io::load_model(dir.file("x.obj2"), &m).find("not a model"), std::string::npos);
    EXPECT_NE(io::load_model(dir.file("absent.gltf"), &m).find("not found"), std::string::npos);
}

}  // namespace
}  // namespace texstitch
