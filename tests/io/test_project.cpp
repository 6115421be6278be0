// The project file: the contract's example, defaults, round trips and every error path.
#include <gtest/gtest.h>

#include "support/temp_dir.h"
#include "support/write_faults.h"
#include "texstitch/io/project.h"

namespace texstitch {
namespace {

const char* kContractExample = R"({
  "version": 1,
  "model": "models/Duck.gltf",
  "stitches": [
    {
      "name": "tattoo",
      "detail": "details/tattoo.png",
      "target": "baseColor",
      "center": [0.0, 1.2, 0.3],
      "rotation": [0.0, 0.0, 0.0, 1.0],
      "size": [0.4, 0.4, 0.2],
      "opacity": 1.0
    }
  ]
})";

TEST(project, reads_the_contract_example_with_its_defaults) {
    io::Project p;
    std::vector<std::string> warnings;
    ASSERT_EQ(io::parse_project(kContractExample, "shot.json", "/proj", &p, &warnings), "");
    EXPECT_TRUE(warnings.empty());
    EXPECT_EQ(p.model, "models/Duck.gltf");
    ASSERT_EQ(p.stitches.size(), 1u);
    const io::ProjectStitch& s = p.stitches[0];
    EXPECT_EQ(s.name, "tattoo");
    EXPECT_EQ(s.options.target, Channel::BaseColor);
    EXPECT_FLOAT_EQ(s.box.center.y, 1.2f);
    EXPECT_FLOAT_EQ(s.box.rotation.w, 1.0f);
    EXPECT_TRUE(s.options.facing);
    EXPECT_TRUE(s.options.occlusion);
    EXPECT_EQ(s.options.blend, BlendMode::Over);
    EXPECT_EQ(s.options.padding, 16);
    EXPECT_EQ(s.options.projection, Projection::Box);
    EXPECT_EQ(io::resolve_path(p, s.detail), "/proj/details/tattoo.png");
}

TEST(project, saves_and_reloads_every_field) {
    io::Project p;
    ASSERT_EQ(io::parse_project(kContractExample, "a.json", "/x", &p, nullptr), "");
    io::ProjectStitch& s = p.stitches[0];
    s.options.blend = BlendMode::Multiply;
    s.options.facing = false;
    s.options.occlusion = false;
    s.options.angle_fade_start = 60;
    s.options.angle_fade_end = 80;
    s.options.depth_fade = 0.25f;
    s.options.padding = kPaddingFill;
    s.options.target = Channel::Emissive;
    s.options.projection = Projection::Wrap;
    s.visible = false;
    s.box.rotation = glm::normalize(glm::quat(0.9f, 0.1f, 0.2f, 0.3f));
    s.box.center = {0.1f, -2.5f, 1.0f / 3.0f};
    s.options.opacity = 0.7f;
    s.mask = "masks/m.png";
    io::ProjectMap extra;
    extra.kind = MapKind::Height;
    extra.image = "h.png";
    extra.opacity = 0.5f;
    extra.blend = BlendMode::Max;
    extra.strength = 2.5f;
    s.maps.push_back(extra);
    test::TempDir dir;
    ASSERT_EQ(io::save_project(dir.file("p.json"), p), "");
    io::Project back;
    ASSERT_EQ(io::load_project(dir.file("p.json"), &back, nullptr), "");
    // Field by field: a field the writer dropped would vanish from both JSON texts alike.
    EXPECT_EQ(back.directory, dir.path());
    back.directory = p.directory;
    EXPECT_TRUE(back == p) << io::project_to_json(back) << "\n" << io::project_to_json(p);
    EXPECT_EQ(back.stitches[0].options.padding, kPaddingFill);
    EXPECT_EQ(back.stitches[0].options.projection, Projection::Wrap);
    EXPECT_NE(io::project_to_json(back).find("\"projection\": \"wrap\""), std::string::npos);
    EXPECT_FALSE(back.stitches[0].visible);
}

TEST(project, wrong_types_and_unknown_versions_are_refused_naming_the_field) {
    struct Case {
        const char* json;
        const char* needle;
    } cases[] = {
        // "n" could begin null; byte 1, "o", cannot continue it.
        {"not json", "the project JSON is not valid at byte 1 (a value is not a number, string, "
                     "true, false or null)"},
        {"[1, 2]", "JSON object"},
        {R"({"model": "m.gltf"})", "no 'version'"},
        {R"({"version": 2, "model": "m.gltf"})", "version 2"},
        {R"({"version": "1", "model": "m.gltf"})", "version must be an integer"},
        {R"({"version": 1})", "no 'model'"},
        {R"({"version": 1, "model": 5})", "model must be a string"},
        {R"({"version": 1, "model": "m", "stitches": {}})", "stitches must be an array"},
        {R"({"version": 1, "model": "m", "stitches": [{"center": [0,0,0], "size": [1,1,1]}]})",
         "no 'detail'"},
        {R"({"version": 1, "model": "m", "stitches": [{"detail": "d.png", "center": [0,0], "size": [1,1,1]}]})",
         "stitches[0].center must be an array of 3 numbers"},
        {R"({"version": 1, "model": "m", "stitches": [{"detail": "d.png", "center": [0,0,0], "size": [1,0,1]}]})",
         "'size' must be positive"},
        {R"({"version": 1, "model": "m", "stitches": [{"detail": "d.png", "center": [0,0,0], "size": [1,1,1], "rotation": [0,0,0,2]}]})",
         "unit quaternion"},
        {R"({"version": 1, "model": "m", "stitches": [{"detail": "d.png", "center": [0,0,0], "size": [1,1,1], "target": "albedo"}]})",
         "stitches[0].target is 'albedo'"},
        {R"({"version": 1, "model": "m", "stitches": [{"detail": "d.png", "center": [0,0,0], "size": [1,1,1], "blend": "burn"}]})",
         "blend is 'burn'"},
        {R"({"version": 1, "model": "m", "stitches": [{"detail": "d.png", "center": [0,0,0], "size": [1,1,1], "opacity": "full"}]})",
         "opacity must be a number"},
        {R"({"version": 1, "model": "m", "stitches": [{"detail": "d.png", "center": [0,0,0], "size": [1,1,1], "opacity": 3}]})",
         "'opacity' must lie in [0, 1]"},
        {R"({"version": 1, "model": "m", "stitches": [{"detail": "d.png", "center": [0,0,0], "size": [1,1,1], "facing": 1}]})",
         "facing must be true or false"},
        {R"({"version": 1, "model": "m", "stitches": [{"detail": "d.png", "center": [0,0,0], "size": [1,1,1], "padding": -3}]})",
         "padding must be"},
        {R"({"version": 1, "model": "m", "stitches": [{"detail": "d.png", "center": [0,0,0], "size": [1,1,1], "kind": "bumpy"}]})",
         "stitches[0].kind is 'bumpy'"},
        {R"({"version": 1, "model": "m", "stitches": [{"detail": "d.png", "center": [0,0,0], "size": [1,1,1], "kind": "normal"}]})",
         "a normal detail cannot be stamped into the baseColor channel"},
        {R"({"version": 1, "model": "m", "stitches": [{"detail": "d.png", "center": [0,0,0], "size": [1,1,1], "target": "normal", "kind": "height", "strength": -1}]})",
         "'strength' must lie in [0, 1000]"},
        {R"({"version": 1, "model": "m", "stitches": [{"detail": "d.png", "center": [0,0,0], "size": [1,1,1], "normalConvention": "up"}]})",
         "normalConvention is 'up'"},
        {R"({"version": 1, "model": "m", "stitches": [{"detail": "d.png", "center": [0,0,0], "size": [1,1,1], "projection": "sphere"}]})",
         "stitches[0].projection is 'sphere'; expected box (straight along -Z) or wrap"},
        {R"({"version": 1, "model": "m", "stitches": [{"detail": "d.png", "center": [0,0,0], "size": [1,1,1], "projection": 1}]})",
         "stitches[0].projection must be a string"},
        {R"({"version": 1, "model": "m", "stitches": [{"detail": "d.png", "center": [0,0,0], "size": [1,1,1], "maps": {}}]})",
         "stitches[0].maps must be an array"},
        {R"({"version": 1, "model": "m", "stitches": [{"detail": "d.png", "center": [0,0,0], "size": [1,1,1], "maps": [{"image": "n.png"}]}]})",
         "stitches[0].maps[0] has no 'kind'"},
        {R"({"version": 1, "model": "m", "stitches": [{"detail": "d.png", "center": [0,0,0], "size": [1,1,1], "maps": [{"kind": "auto", "image": "n.png"}]}]})",
         "stitches[0].maps[0].kind is 'auto'"},
        {R"({"version": 1, "model": "m", "stitches": [{"detail": "d.png", "center": [0,0,0], "size": [1,1,1], "maps": [{"kind": "normal"}]}]})",
         "stitches[0].maps[0] has no 'image'"},
        {R"({"version": 1, "model": "m", "stitches": [{"detail": "d.png", "center": [0,0,0], "size": [1,1,1], "maps": [{"kind": "normal", "image": "n.png", "opacity": 2}]}]})",
         "stitches[0].maps[0].opacity must lie in [0, 1]"},
        {R"({"version": 1, "model": "m", "stitches": [{"detail": "d.png", "center": [0,0,0], "size": [1,1,1], "maps": [{"kind": "height", "image": "h.png", "blend": "burn"}]}]})",
         "stitches[0].maps[0].blend is 'burn'"},
        {R"({"version": 1, "model": "m", "stitches": [{"detail": "d.png", "center": [0,0,0], "size": [1,1,1], "mask": ""}]})",
         "stitches[0].mask is empty"},
        // Found by fuzz_project: numbers beyond double, and beyond float.
        {R"({"version": 1e99999, "model": "m"})",
         "the project JSON is not valid at byte 12 (a number is too large)"},
        {R"({"version": 1, "model": "m", "stitches": [{"detail": "d.png", "center": [1e300,0,0], "size": [1,1,1]}]})",
         "stitches[0].center holds a value that is not a finite number"},
        {R"({"version": 1, "model": "m", "stitches": [{"detail": "d.png", "center": [0,0,0], "size": [1,1,1], "opacity": 1e100}]})",
         "opacity must be a finite number"},
    };
    for (const auto& c : cases) {
        io::Project p;
        const std::string e = io::parse_project(c.json, "bad.json", "/x", &p, nullptr);
        EXPECT_NE(e.find("bad.json"), std::string::npos) << c.json << " -> " << e;
        EXPECT_NE(e.find(c.needle), std::string::npos) << c.json << " -> " << e;
    }
    io::Project p;
    EXPECT_NE(io::load_project("/nonexistent/p.json", &p, nullptr).find("not found"),
              std::string::npos);
}

TEST(project, detail_materials_read_and_save_every_map) {
    const char* text = R"({
      "version": 1, "model": "m.gltf",
      "stitches": [{
        "name": "scar", "detail": "scar_n.png", "target": "normal", "normalConvention": "directx",
        "center": [0, 1, 0], "size": [0.1, 0.3, 0.1], "mask": "scar_mask.png",
        "maps": [
          {"kind": "height", "image": "scar_h.png", "strength": 4, "blend": "max"},
          {"kind": "roughness", "image": "scar_r.png", "opacity": 0.5},
          {"kind": "baseColor", "image": "scar_c.png", "blend": "replace"}
        ]
      }]
    })";
    io::Project p;
    std::vector<std::string> warnings;
    ASSERT_EQ(io::parse_project(text, "scar.json", "/proj", &p, &warnings), "");
    EXPECT_TRUE(warnings.empty());
    const io::ProjectStitch& s = p.stitches[0];
    EXPECT_EQ(s.options.target, Channel::Normal);
    EXPECT_EQ(s.options.source, MapKind::Auto);
    EXPECT_TRUE(s.options.normal_directx);
    EXPECT_EQ(s.mask, "scar_mask.png");
    ASSERT_EQ(s.maps.size(), 3u);
    EXPECT_EQ(s.maps[0].kind, MapKind::Height);
    EXPECT_EQ(s.maps[0].strength, 4.0f);
    EXPECT_EQ(s.maps[0].blend, BlendMode::Max);
    EXPECT_EQ(s.maps[1].kind, MapKind::Roughness);
    EXPECT_EQ(s.maps[1].opacity, 0.5f);
    EXPECT_EQ(s.maps[2].blend, BlendMode::Over);  // "replace" is "over"
    // Saved and read back: the same maps.
    io::Project again;
    ASSERT_EQ(io::parse_project(io::project_to_json(p), "again.json", "/proj", &again, &warnings),
              "");
    ASSERT_EQ(again.stitches[0].maps.size(), 3u);
    for (std::size_t m = 0; m < 3; ++m) EXPECT_TRUE(again.stitches[0].maps[m] == s.maps[m]);
    EXPECT_EQ(again.stitches[0].mask, s.mask);
    EXPECT_TRUE(again.stitches[0].options == s.options);
    // The contract's minimum still reads as it always did: no maps, no mask, kind auto.
    ASSERT_EQ(io::parse_project(kContractExample, "shot.json", "/proj", &p, &warnings), "");
    EXPECT_TRUE(p.stitches[0].maps.empty());
    EXPECT_TRUE(p.stitches[0].mask.empty());
    EXPECT_EQ(p.stitches[0].options.source, MapKind::Auto);
}

TEST(project, unknown_fields_are_kept_out_but_warned_about) {
    io::Project p;
    std::vector<std::string> warnings;
    ASSERT_EQ(
        io::parse_project(
            R"({"version": 1, "model": "m", "colour": 1, "stitches": [{"detail": "d.png", "center": [0,0,0], "size": [1,1,1], "sparkle": true}]})",
            "w.json", "/x", &p, &warnings),
        "");
    ASSERT_EQ(warnings.size(), 2u);
    EXPECT_NE(warnings[0].find("stitches[0].sparkle"), std::string::npos) << warnings[0];
}

// Saving a project under every injected fault, dying ones included: the project file is the
// previous save or the complete new one, never a mix, and no temporary outlives the next save.
TEST(project, every_fault_leaves_the_previous_save_or_the_new_one) {
    io::Project p;
    ASSERT_EQ(io::parse_project(kContractExample, "a.json", "/x", &p, nullptr), "");
    io::Project older = p;
    older.stitches[0].name = "the previous save";
    for (int i = 0; i < 200; ++i) p.stitches.push_back(p.stitches[0]);  // past one 64 KiB chunk
    test::TempDir dir;
    const std::string path = dir.file("shot.json");
    const std::string old_text = io::project_to_json(older);
    const test::SweepResult r = test::sweep_write_faults(
        dir.path(), {path}, [&] { dir.write("shot.json", old_text); },
        [&] { return io::save_project(path, p); });
    EXPECT_EQ(r.writes, 1);
}

}  // namespace
}  // namespace texstitch
