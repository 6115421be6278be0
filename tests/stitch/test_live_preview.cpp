// Incremental re-stitching (live_preview.cpp): the editor's path gives exactly a full bake's bytes.
#include <gtest/gtest.h>

#include <utility>

#include "support/scenes.h"
#include "texstitch/live_preview.h"
#include "texstitch/stitch.h"

namespace texstitch {
namespace {

using test::box_at;
using test::layer;

// The editor's incremental path must give exactly what a full bake gives.
TEST(live_preview, moving_a_box_restitches_to_the_same_bytes_as_a_full_apply) {
    Primitive p = test::cylinder(0.5f, 1.0f, 64);
    Scene scene = test::scene_of({p}, 256, 128);
    Stitcher stitcher(scene);
    const Image source = test::random_image(256, 128, 21);
    DetailPyramid a, b;
    ASSERT_EQ(prepare_detail(test::random_image(64, 64, 22), true, &a), "");
    ASSERT_EQ(prepare_detail(test::random_image(32, 32, 23), true, &b), "");
    LivePreview preview(stitcher, {source});
    std::vector<StitchLayer> stack{layer(a, box_at({0, 0, 0.3f}, {0.5f, 0.5f, 0.6f})),
                                   layer(b, box_at({0.2f, 0.1f, 0.3f}, {0.4f, 0.3f, 0.6f}))};
    auto check = [&](const char* step) {
        preview.update(stack);
        std::vector<Image> full{source};
        stitcher.apply(full, stack);
        EXPECT_EQ(preview.images()[0].pixels, full[0].pixels) << step;
    };
    check("first update");
    stack[0].box.center.x += 0.1f;
    check("moved the lower layer");
    stack[1].box.rotation = glm::angleAxis(glm::radians(20.0f), glm::vec3(0, 0, 1));
    check("turned the upper layer");
    stack[0].options.opacity = 0.5f;
    check("changed opacity");
    std::swap(stack[0], stack[1]);
    check("reordered");
    stack.pop_back();
    check("deleted a layer");
    std::vector<ImageRect> dirty;
    preview.update(stack, &dirty);
    EXPECT_TRUE(dirty.empty()) << "nothing changed, nothing redone";
}

}  // namespace
}  // namespace texstitch
