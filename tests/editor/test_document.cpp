// The editor's document, GL-free: its live preview after a long run of edits is byte-identical to
// a full stitch of the same project (the check that caught clip-dependent rounding and stale
// padding in the incremental re-stitch).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <memory>
#include <random>

#include <glm/gtc/quaternion.hpp>

#include "editor/document.h"
#include "support/temp_dir.h"
#include "support/write_faults.h"
#include "texstitch/io/project.h"

namespace texstitch {
namespace {

const std::string kSample = std::string(TEXSTITCH_SOURCE_DIR) + "/resources/samples/cesium-man";

std::vector<Image> full_stitch(editor::Document& doc) {
    std::vector<Image> images = doc.source_images();
    std::vector<StitchLayer> layers;
    std::vector<std::unique_ptr<DetailPyramid>> pyramids;
    for (const io::ProjectStitch& s : doc.project().stitches) {
        if (!s.visible) continue;
        const editor::LoadedDetail& d = doc.detail_of(s);
        EXPECT_EQ(d.error, "");
        pyramids.push_back(std::make_unique<DetailPyramid>());
        EXPECT_EQ(
            prepare_detail(d.image, is_colour_channel(s.options.target), pyramids.back().get()),
            "");
        layers.push_back({pyramids.back().get(), s.box, s.options});
    }
    Stitcher fresh(doc.scene());
    fresh.apply(images, layers);
    return images;
}

TEST(document, live_preview_after_random_edits_equals_a_full_stitch) {
    editor::Document doc;
    std::vector<std::string> warnings;
    ASSERT_EQ(doc.open(kSample + "/tattoo.json", &warnings), "");
    ASSERT_TRUE(doc.update_preview(nullptr));
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    for (int step = 0; step < 40; ++step) {
        io::Project p = doc.project();
        Box& b = p.stitches[rng() % p.stitches.size()].box;
        b.center += glm::vec3(u(rng), u(rng), u(rng)) * 0.01f;
        const glm::vec3 axis =
            glm::normalize(glm::vec3(u(rng), u(rng), u(rng)) + glm::vec3(0, 0, 0.01f));
        b.rotation = glm::normalize(glm::angleAxis(0.1f * u(rng), axis) * b.rotation);
        b.size *= 1.0f + 0.05f * u(rng);
        if (step % 7 == 0) p.stitches[0].options.padding = step % 14 == 0 ? kPaddingFill : 8;
        if (step % 11 == 5) p.stitches[1].visible = !p.stitches[1].visible;
        doc.edit(std::move(p), true);
        ASSERT_TRUE(doc.update_preview(nullptr));
        const std::vector<Image> expected = full_stitch(doc);
        for (std::size_t i = 0; i < expected.size(); ++i)
            ASSERT_TRUE(doc.preview_images()[i].pixels == expected[i].pixels)
                << "image " << i << " differs after edit " << step;
    }
    // Undoing every edit brings back exactly the opened project's stitch.
    while (doc.undo()) {
    }
    ASSERT_TRUE(doc.update_preview(nullptr));
    const std::vector<Image> expected = full_stitch(doc);
    EXPECT_TRUE(doc.preview_images()[0].pixels == expected[0].pixels);
    EXPECT_FALSE(doc.modified());
}

// A detail material on a normal-mapped model: the preview of every edit (box, strength, kind,
// opacity, mask, adding and removing maps) equals a full stitch of the same layers, made from a
// fresh cache, and the document saves and reloads the maps.
TEST(document, detail_material_edits_preview_exactly_and_round_trip) {
    const std::string assets = TEXSTITCH_ASSETS_DIR;
    editor::Document doc;
    std::vector<std::string> warnings;
    ASSERT_EQ(doc.open(assets + "/WaterBottle/glTF/WaterBottle.gltf", &warnings), "");
    Box box;
    box.center = {0.0f, 0.0f, 0.06f};
    box.size = {0.03f, 0.12f, 0.05f};
    int index = -1;
    ASSERT_EQ(doc.add_stitch(assets + "/details/scar_normal.png", box, &index), "");
    {
        io::Project p = doc.project();
        p.stitches[0].options.target = Channel::Normal;
        doc.edit(std::move(p), false);
    }
    MapKind kind = MapKind::Auto;
    ASSERT_EQ(doc.add_map(index, assets + "/details/scar_height.png", &kind), "");
    EXPECT_EQ(kind, MapKind::Height);  // from the file name
    EXPECT_NE(doc.add_map(index, assets + "/details/missing.png", nullptr), "");
    ASSERT_EQ(doc.project().stitches[0].maps.size(), 1u);

    const auto check = [&](int step) {
        ASSERT_TRUE(doc.update_preview(nullptr));
        ASSERT_TRUE(doc.stitch_errors().empty()) << doc.stitch_errors().begin()->second;
        std::vector<Image> expected = doc.source_images();
        app::DetailCache fresh;
        const app::CollectedLayers c = app::collect_layers(doc.project(), doc.scene(), fresh);
        Stitcher stitcher(doc.scene());
        stitcher.apply(expected, c.layers);
        for (std::size_t i = 0; i < expected.size(); ++i)
            ASSERT_TRUE(doc.preview_images()[i].pixels == expected[i].pixels)
                << "image " << i << " differs after edit " << step;
    };
    check(-1);
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    for (int step = 0; step < 24; ++step) {
        io::Project p = doc.project();
        io::ProjectStitch& s = p.stitches[0];
        s.box.center += glm::vec3(u(rng), u(rng), 0.0f) * 0.004f;
        s.box.rotation =
            glm::normalize(glm::angleAxis(0.2f * u(rng), glm::vec3(0, 0, 1)) * s.box.rotation);
        switch (step % 6) {
            case 0:
                if (!s.maps.empty())
                    s.maps[0].kind = step % 12 == 0 ? MapKind::Roughness : MapKind::Height;
                break;
            case 1:
                s.options.opacity = 0.5f + 0.5f * std::fabs(u(rng));
                break;
            case 2:
                s.mask = s.mask.empty()
                             ? io::relative_path(p.directory, assets + "/details/scar_height.png")
                             : "";
                break;
            case 3:
                if (!s.maps.empty()) s.maps[0].strength = 1.0f + 4.0f * std::fabs(u(rng));
                s.options.normal_directx = !s.options.normal_directx;
                break;
            case 4: {
                io::ProjectMap m;
                m.kind = MapKind::Occlusion;
                m.image = io::relative_path(p.directory, assets + "/details/scar_height.png");
                m.blend = BlendMode::Multiply;
                if (s.maps.size() < 3) s.maps.push_back(m);
                break;
            }
            case 5:
                if (s.maps.size() > 1) s.maps.pop_back();
                break;
        }
        doc.edit(std::move(p), true);
        check(step);
    }
    // Save and reload: the maps and the mask come back as they were.
    test::TempDir dir;
    ASSERT_EQ(doc.save(dir.file("scar.json")), "");
    io::Project reloaded;
    ASSERT_EQ(io::load_project(dir.file("scar.json"), &reloaded, nullptr), "");
    const io::ProjectStitch& a = doc.project().stitches[0];
    const io::ProjectStitch& b = reloaded.stitches[0];
    ASSERT_EQ(a.maps.size(), b.maps.size());
    for (std::size_t m = 0; m < a.maps.size(); ++m) {
        EXPECT_EQ(io::resolve_path(doc.project(), a.maps[m].image),
                  io::resolve_path(reloaded, b.maps[m].image));
        EXPECT_EQ(a.maps[m].kind, b.maps[m].kind);
        EXPECT_EQ(a.maps[m].strength, b.maps[m].strength);
    }
    EXPECT_EQ(a.mask.empty(), b.mask.empty());
    EXPECT_TRUE(a.options == b.options);
}

// Crash recovery: unsaved work is autosaved to a recovery file with absolute paths; a document
// that goes away without a clean close (a crash) leaves it, and opening the same file again finds
// it, with paths relative to that file's folder; saving removes it.
TEST(document, autosave_survives_a_crash_and_saving_clears_it) {
    test::TempDir state;
    const std::string project_file = kSample + "/tattoo.json";
    io::Project edited;
    {
        editor::Document doc;
        doc.set_recovery_dir(state.path());
        std::vector<std::string> warnings;
        ASSERT_EQ(doc.open(project_file, &warnings), "");
        EXPECT_EQ(doc.autosave(), "");  // nothing unsaved: no file
        EXPECT_FALSE(std::filesystem::exists(doc.recovery_file()));
        io::Project p = doc.project();
        p.stitches[0].box.center.x += 0.05f;
        p.stitches[0].name = "moved rose";
        doc.edit(std::move(p), true);
        EXPECT_EQ(doc.autosave(), "");
        EXPECT_TRUE(std::filesystem::exists(doc.recovery_file()));
        edited = doc.project();
        // The document goes away without discarding: what a crash leaves behind.
    }
    io::Project found;
    std::string when;
    ASSERT_TRUE(editor::Document::find_recovery(state.path(), project_file, &found, &when));
    EXPECT_FALSE(when.empty());
    EXPECT_EQ(io::project_to_json(found), io::project_to_json(edited));
    // Another file has no recovery; a corrupt recovery file is ignored, not trusted.
    EXPECT_FALSE(
        editor::Document::find_recovery(state.path(), kSample + "/other.json", &found, nullptr));

    editor::Document doc;
    doc.set_recovery_dir(state.path());
    std::vector<std::string> warnings;
    ASSERT_EQ(doc.open(project_file, &warnings), "");
    ASSERT_TRUE(editor::Document::find_recovery(state.path(), project_file, &found, nullptr));
    doc.recover(found);
    EXPECT_TRUE(doc.modified());
    EXPECT_EQ(io::project_to_json(doc.project()), io::project_to_json(edited));
    EXPECT_TRUE(doc.undo());  // recovering is one undo step
    EXPECT_TRUE(doc.redo());
    // Saving (elsewhere, to leave the sample alone) removes the recovery file of the opened one.
    const std::string recovery = doc.recovery_file();
    ASSERT_TRUE(std::filesystem::exists(recovery));
    test::TempDir out;
    ASSERT_EQ(doc.save(out.file("tattoo.json")), "");
    EXPECT_FALSE(std::filesystem::exists(recovery));
    // A corrupt recovery file is not offered.
    test::TempDir other;
    std::filesystem::create_directories(other.path());
    editor::Document again;
    again.set_recovery_dir(other.path());
    ASSERT_EQ(again.open(project_file, &warnings), "");
    io::Project q = again.project();
    q.stitches[0].name = "x";
    again.edit(std::move(q), true);
    ASSERT_EQ(again.autosave(), "");
    other.write(std::filesystem::path(again.recovery_file()).filename().string(),
                std::string("{ not json"));
    EXPECT_FALSE(editor::Document::find_recovery(other.path(), project_file, &found, nullptr));
}

// The recovery file under every injected fault, dying ones included: it is the previous autosave
// or the complete new one (compared without its "written" minute), never a mix, and no
// temporary outlives the next autosave.
TEST(document, every_fault_leaves_the_previous_autosave_or_the_new_one) {
    test::TempDir state;
    editor::Document doc;
    doc.set_recovery_dir(state.path());
    std::vector<std::string> warnings;
    ASSERT_EQ(doc.open(kSample + "/tattoo.json", &warnings), "");
    io::Project p = doc.project();
    p.stitches[0].name = "before";
    doc.edit(io::Project(p), true);
    ASSERT_EQ(doc.autosave(), "");
    const std::string path = doc.recovery_file();
    std::vector<std::uint8_t> old_bytes;
    ASSERT_EQ(io::read_file(path, &old_bytes), "");
    p.stitches[0].name = "after";
    doc.edit(io::Project(p), true);
    const auto without_time = [](const std::vector<std::uint8_t>& b) {
        nlohmann::json j = nlohmann::json::parse(b.begin(), b.end(), nullptr, false);
        if (j.is_discarded() || !j.is_object()) return b;  // a torn file stays as it is
        j.erase("written");
        const std::string t = j.dump();
        return std::vector<std::uint8_t>(t.begin(), t.end());
    };
    const test::SweepResult r = test::sweep_write_faults(
        state.path(), {path},
        [&] {
            // The document forgets its last autosave (so the next one writes), and the previous
            // recovery file is put back.
            doc.discard_recovery();
            state.write(std::filesystem::path(path).filename().string(), old_bytes);
        },
        [&] { return doc.autosave(); }, true, without_time);
    EXPECT_EQ(r.writes, 1);
}

}  // namespace
}  // namespace texstitch
