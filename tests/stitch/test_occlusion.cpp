// The occlusion rule (occlusion.*): only the first surface along each projection ray is stamped.
#include <gtest/gtest.h>

#include "support/scenes.h"
#include "texstitch/stitch.h"

namespace texstitch {
namespace {

using test::box_at;
using test::layer;

// An occluder: a smaller quad 0.05 in front of the left half of the receiving quad, on its own
// image. With occlusion on, the receiver is stamped only where the occluder does not hide it.
TEST(occlusion, occluder_hides_the_surface_behind_it) {
    Scene scene;
    scene.primitives = {test::unit_quad(0.0f), test::unit_quad(0.05f)};
    for (int k = 0; k < 4; ++k)
        scene.primitives[1].positions[k].x = scene.primitives[1].positions[k].x * 0.5f - 0.25f;
    scene.primitives[0].material = 0;
    scene.primitives[1].material = 1;
    scene.materials = {test::material_for(0), test::material_for(1)};
    scene.image_sizes = {{32, 32}, {32, 32}};
    DetailPyramid d;
    ASSERT_EQ(prepare_detail(test::solid_image(8, 8, 255, 255, 255), true, &d), "");
    for (bool occlusion : {true, false}) {
        Stitcher stitcher(scene);
        std::vector<Image> images{test::solid_image(32, 32, 0, 0, 0),
                                  test::solid_image(32, 32, 0, 0, 0)};
        StitchOptions o;
        o.occlusion = occlusion;
        stitcher.apply(images, {layer(d, box_at({0, 0, 0}, {1, 1, 0.4f}), o)});
        int hidden_stamped = 0, open_stamped = 0;
        for (int j = 0; j < 32; ++j) {
            for (int i = 0; i < 32; ++i) {
                const bool white = test::u8_at(images[0], i, j)[0] == 255;
                if (i < 15) hidden_stamped += white ? 1 : 0;
                if (i > 16) open_stamped += white ? 1 : 0;
            }
        }
        EXPECT_EQ(open_stamped, 15 * 32);
        EXPECT_EQ(hidden_stamped, occlusion ? 0 : 15 * 32) << "occlusion " << occlusion;
        // The occluder itself is the first surface and is stamped everywhere.
        EXPECT_EQ(test::u8_at(images[1], 16, 16)[0], 255);
    }
}

}  // namespace
}  // namespace texstitch
