// Detail materials on real models from ../shared/assets: a normal detail stamped into
// WaterBottle's normal map (the file's own TANGENT frame) and DamagedHelmet's (generated
// tangents, mirrored islands), checked through the world-space normal a renderer would compute;
// and a whole scar material (normal + roughness + occlusion) baked into WaterBottle, whose packed
// occlusion-roughness-metallic texture must keep its metallic channel byte for byte.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "bake.h"
#include "support/scenes.h"
#include "support/temp_dir.h"
#include "texstitch/io/files.h"
#include "texstitch/io/model.h"
#include "texstitch/tangents.h"

namespace texstitch {
namespace {

float degrees_between(glm::vec3 a, glm::vec3 b) {
    const float c = glm::dot(glm::normalize(a), glm::normalize(b));
    return glm::degrees(std::acos(std::clamp(c, -1.0f, 1.0f)));
}

glm::vec3 texel_normal(const Image& img, int x, int y) {
    const std::uint8_t* p = test::u8_at(img, x, y);
    return glm::normalize(glm::vec3(p[0], p[1], p[2]) * (2.0f / 255.0f) - 1.0f);
}

// The rotation taking unit a onto unit b, applied to v.
glm::vec3 rotate_onto(glm::vec3 a, glm::vec3 b, glm::vec3 v) {
    const glm::vec3 axis = glm::cross(a, b);
    const float s = glm::length(axis), c = glm::dot(a, b);
    if (s < 1e-6f) return c > 0.0f ? v : -v;
    const glm::vec3 k = axis / s;
    return v * c + glm::cross(k, v) * s + k * glm::dot(k, v) * (1.0f - c);
}

// An 8-bit RGB detail holding normal n everywhere (128 flat).
Image uniform_normal(glm::vec3 n) {
    n = glm::normalize(n);
    Image img = test::solid_image(16, 16, 0, 0, 0, 255, 3);
    img.encoding = Encoding::Linear;
    for (std::size_t i = 0; i < img.pixels.size(); i += 3)
        for (int c = 0; c < 3; ++c)
            img.pixels[i + c] = static_cast<std::uint8_t>(std::lround(n[c] * 127.0f + 128.0f));
    return img;
}

// Stamps a uniform tilted normal detail with `box` into the model's normal map, in memory, and
// checks triangle by triangle (at the texel under each stamped face's UV centroid) that the
// world normal after the stamp is the detail's normal, carried onto the surface through the
// box's projected X axis, turned onto the normal the map held before.
void check_real_normal_stamp(const char* asset, const Box& box, bool expect_mirrored) {
    SCOPED_TRACE(asset);
    SCOPED_TRACE(box.center.x);
    io::Model model;
    ASSERT_EQ(io::load_model(test::asset(asset), &model), "");
    const Material& mat = model.scene.materials[0];
    const int normal_image = mat.channels[static_cast<int>(Channel::Normal)].image;
    ASSERT_GE(normal_image, 0);
    std::vector<Image> images(model.images.size());
    io::ImageFileInfo info;
    ASSERT_EQ(io::read_model_image(model, static_cast<std::size_t>(normal_image),
                                   &images[static_cast<std::size_t>(normal_image)], &info),
              "");
    const Image before = images[static_cast<std::size_t>(normal_image)];

    const glm::vec3 d = glm::normalize(glm::vec3(0.4f, 0.25f, 0.88f));
    StitchOptions o;
    o.target = Channel::Normal;
    o.padding = 0;
    o.occlusion = false;  // every face in the box is stamped, hidden ones too
    DetailPyramid pyramid;
    ASSERT_EQ(prepare_detail(uniform_normal(d), detail_prepare_for(o), &pyramid), "");
    Stitcher stitcher(model.scene);
    const StackReport r = stitcher.apply(images, {{&pyramid, box, o}});
    ASSERT_EQ(r.stitches[0].error, "");
    ASSERT_GT(r.stitches[0].texels_written, 1000u);
    const Image& after = images[static_cast<std::size_t>(normal_image)];

    const glm::mat3 to_box = glm::mat3_cast(glm::inverse(box.rotation));
    const glm::vec3 box_x = box.rotation * glm::vec3(1, 0, 0);
    const glm::vec3 box_z = box.rotation * glm::vec3(0, 0, 1);
    const ImageSize size = model.scene.image_sizes[static_cast<std::size_t>(normal_image)];
    int checked = 0, mirrored = 0, bad = 0;
    for (const Primitive& p : model.scene.primitives) {
        ASSERT_EQ(p.corner_tangents.size(), p.indices.size());
        for (std::size_t t = 0; t + 2 < p.indices.size(); t += 3) {
            glm::vec3 pos(0.0f), n(0.0f), tan(0.0f);
            glm::vec2 uv(0.0f);
            float w = 0.0f;
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t v = p.indices[t + static_cast<std::size_t>(k)];
                pos += p.positions[v] / 3.0f;
                n += p.normals[v];
                tan += glm::vec3(p.corner_tangents[t + static_cast<std::size_t>(k)]);
                w += p.corner_tangents[t + static_cast<std::size_t>(k)].w;
                uv += p.uv_sets[0][v] / 3.0f;
            }
            // Well inside the box, facing it, on a face big enough to own its centroid texel.
            const glm::vec3 local = to_box * (pos - box.center);
            if (std::fabs(local.x) > 0.4f * box.size.x || std::fabs(local.y) > 0.4f * box.size.y ||
                std::fabs(local.z) > 0.45f * box.size.z)
                continue;
            const glm::vec3 e1 = p.positions[p.indices[t + 1]] - p.positions[p.indices[t]];
            const glm::vec3 e2 = p.positions[p.indices[t + 2]] - p.positions[p.indices[t]];
            if (glm::dot(glm::cross(e1, e2), box_z) <= 0.0f) continue;
            const glm::vec2 uv1 = p.uv_sets[0][p.indices[t + 1]] - p.uv_sets[0][p.indices[t]];
            const glm::vec2 uv2 = p.uv_sets[0][p.indices[t + 2]] - p.uv_sets[0][p.indices[t]];
            const float texels = std::fabs(uv1.x * uv2.y - uv1.y * uv2.x) * 0.5f *
                                 static_cast<float>(size.width) * static_cast<float>(size.height);
            if (texels < 30.0f) continue;
            uv -= glm::floor(uv);  // the helmet's v runs from 1 to 2, repeated
            const int x = static_cast<int>(std::floor(uv.x * static_cast<float>(size.width)));
            const int y = static_cast<int>(std::floor(uv.y * static_cast<float>(size.height)));
            if (x < 0 || y < 0 || x >= size.width || y >= size.height) continue;
            glm::vec3 N, T, B;
            ASSERT_TRUE(tangent_frame(n, tan, w, &N, &T, &B));
            if (glm::dot(N, box_z) < 0.3f) continue;
            mirrored += w < 0.0f ? 1 : 0;
            const auto world = [&](glm::vec3 ts) { return ts.x * T + ts.y * B + ts.z * N; };
            const glm::vec3 old_world = world(texel_normal(before, x, y));
            const glm::vec3 new_world = world(texel_normal(after, x, y));
            const glm::vec3 xd = glm::normalize(box_x - N * glm::dot(box_x, N));
            const glm::vec3 yd = glm::cross(N, xd);
            const glm::vec3 detail_world = d.x * xd + d.y * yd + d.z * N;
            const glm::vec3 expected = rotate_onto(N, glm::normalize(old_world), detail_world);
            // 8-bit source and result, and the centroid's interpolation: a few degrees.
            if (degrees_between(new_world, expected) > 4.0f) ++bad;
            ++checked;
        }
    }
    EXPECT_GT(checked, 20);
    EXPECT_LE(bad, checked / 50) << bad << " of " << checked << " faces off by more than 4 deg";
    if (expect_mirrored) {
        EXPECT_GT(mirrored, 0);
    }
}

TEST(material_bake, normal_detail_on_water_bottle_follows_its_tangents) {
    Box box;
    box.center = {0.0f, 0.0f, 0.06f};
    box.rotation = glm::angleAxis(glm::radians(25.0f), glm::vec3(0, 0, 1));
    box.size = {0.06f, 0.1f, 0.05f};
    check_real_normal_stamp("WaterBottle/glTF/WaterBottle.gltf", box, false);
}

TEST(material_bake, normal_detail_on_damaged_helmet_with_generated_tangents) {
    // The right half of the helmet's front, seen from the front. The helmet mirrors its halves in
    // UV, so a box across the middle would stamp each shared texel once for two faces; this one
    // keeps to one side, where islands of both handednesses remain.
    io::Model m;
    ASSERT_EQ(io::load_model(test::asset("DamagedHelmet/glTF/DamagedHelmet.gltf"), &m), "");
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (const Primitive& p : m.scene.primitives)
        for (const glm::vec3& v : p.positions) {
            lo = glm::min(lo, v);
            hi = glm::max(hi, v);
        }
    Box box;
    const glm::vec3 ext = hi - lo;
    box.size = {0.36f * ext.x, 0.5f * ext.y, 0.4f * ext.z};
    for (float side : {0.28f, 0.72f}) {
        box.center = {lo.x + side * ext.x, lo.y + 0.55f * ext.y, hi.z - 0.2f * ext.z};
        check_real_normal_stamp("DamagedHelmet/glTF/DamagedHelmet.gltf", box, side < 0.5f);
    }
}

TEST(material_bake, scar_material_lands_in_every_matching_channel_and_nowhere_else) {
    const std::string a = test::asset("details/");
    io::Project project;
    project.directory = "/";
    project.model = test::asset("WaterBottle/glTF/WaterBottle.gltf");
    io::ProjectStitch s;
    s.name = "scar";
    s.detail = a + "scar_normal.png";
    s.options.target = Channel::Normal;
    s.box.center = {0.0f, 0.0f, 0.06f};
    s.box.size = {0.03f, 0.12f, 0.05f};
    io::ProjectMap rough, occ;
    rough.kind = MapKind::Roughness;
    rough.image = a + "scar_height.png";
    occ.kind = MapKind::Occlusion;
    occ.image = a + "scar_height.png";
    occ.blend = BlendMode::Multiply;
    s.maps = {rough, occ};
    project.stitches.push_back(s);

    test::TempDir out;
    app::BakeOptions bo;
    bo.out_dir = out.path();
    app::BakeResult result;
    app::ExitCode code;
    ASSERT_EQ(app::bake(project, bo, &result, &code), "");
    // Three layers, one per map, each reported with its channel.
    ASSERT_EQ(result.layer_options.size(), 3u);
    EXPECT_EQ(result.layer_options[0].target, Channel::Normal);
    EXPECT_EQ(result.layer_options[1].target, Channel::MetallicRoughness);
    EXPECT_EQ(result.layer_options[2].target, Channel::Occlusion);
    for (const StitchReport& r : result.report.stitches) EXPECT_GT(r.texels_written, 1000u);
    // The normal map and the packed occlusion-roughness-metallic texture were written; the base
    // colour and emissive textures were not touched.
    std::vector<std::string> written;
    for (const app::BakeOutput& o : result.outputs) written.push_back(io::file_name(o.path));
    std::sort(written.begin(), written.end());
    EXPECT_EQ(written, (std::vector<std::string>{"WaterBottle_normal.png",
                                                 "WaterBottle_occlusionRoughnessMetallic.png"}));
    Image src, baked;
    io::ImageFileInfo info;
    ASSERT_EQ(
        io::read_image(test::asset("WaterBottle/glTF/WaterBottle_occlusionRoughnessMetallic.png"),
                       &src, &info),
        "");
    ASSERT_EQ(io::read_image(out.file("WaterBottle_occlusionRoughnessMetallic.png"), &baked, &info),
              "");
    ASSERT_EQ(src.pixels.size(), baked.pixels.size());
    const int n = src.channels;
    std::size_t r_changed = 0, g_changed = 0, b_changed = 0;
    for (std::size_t i = 0; i < src.pixels.size(); i += static_cast<std::size_t>(n)) {
        r_changed += src.pixels[i] != baked.pixels[i];
        g_changed += src.pixels[i + 1] != baked.pixels[i + 1];
        b_changed += src.pixels[i + 2] != baked.pixels[i + 2];
    }
    EXPECT_GT(r_changed, 500u);  // occlusion
    EXPECT_GT(g_changed, 500u);  // roughness
    EXPECT_EQ(b_changed, 0u);    // metallic untouched
}

TEST(material_bake, flat_detail_leaves_a_real_normal_map_byte_identical) {
    io::Model model;
    ASSERT_EQ(io::load_model(test::asset("WaterBottle/glTF/WaterBottle.gltf"), &model), "");
    const int ni = model.scene.materials[0].channels[static_cast<int>(Channel::Normal)].image;
    std::vector<Image> images(model.images.size());
    io::ImageFileInfo info;
    ASSERT_EQ(io::read_model_image(model, static_cast<std::size_t>(ni),
                                   &images[static_cast<std::size_t>(ni)], &info),
              "");
    const Image before = images[static_cast<std::size_t>(ni)];
    StitchOptions o;
    o.target = Channel::Normal;
    DetailPyramid pyramid;
    ASSERT_EQ(prepare_detail(uniform_normal({0, 0, 1}), detail_prepare_for(o), &pyramid), "");
    Box box;
    box.center = {0.0f, 0.0f, 0.05f};
    box.size = {0.1f, 0.2f, 0.1f};
    Stitcher stitcher(model.scene);
    const StackReport report = stitcher.apply(images, {{&pyramid, box, o}});
    // The box did reach the bottle's front: faces were stamped, and wrote nothing.
    ASSERT_EQ(report.stitches.size(), 1u);
    EXPECT_GT(report.stitches[0].faces_facing, 100u);
    EXPECT_EQ(report.stitches[0].texels_written, 0u);
    EXPECT_EQ(test::max_byte_difference(before, images[static_cast<std::size_t>(ni)]), 0);
}

}  // namespace
}  // namespace texstitch
