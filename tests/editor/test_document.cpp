// The editor's document, GL-free: its live preview after a long run of edits is byte-identical to
// a full stitch of the same project (the check that caught clip-dependent rounding and stale
// padding in the incremental re-stitch).
#include <gtest/gtest.h>

#include <memory>
#include <random>

#include <glm/gtc/quaternion.hpp>

#include "editor/document.h"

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

}  // namespace
}  // namespace texstitch
