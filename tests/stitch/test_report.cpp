// Step 7, the report (report.*): what a stitch did and the warnings an artist needs.
#include <gtest/gtest.h>

#include "support/scenes.h"
#include "texstitch/stitch.h"

namespace texstitch {
namespace {

using test::box_at;
using test::layer;

// Two quads share one UV island, the left one mirrored (u flipped). The box covers only the right
// quad: the detail lands in the texels, and the warning says the left quad uses them too.
TEST(report, mirrored_uv_pair_is_stamped_once_and_reported) {
    Primitive p;
    p.name = "mirrored pair";
    test::add_quad(p, {0.5f, -0.5f, 0}, {1.5f, -0.5f, 0}, {0.5f, 0.5f, 0}, {1.5f, 0.5f, 0}, {0, 1},
                   {1, 1}, {0, 0}, {1, 0});
    test::add_quad(p, {-1.5f, -0.5f, 0}, {-0.5f, -0.5f, 0}, {-1.5f, 0.5f, 0}, {-0.5f, 0.5f, 0},
                   {1, 1}, {0, 1}, {1, 0}, {0, 0});
    Scene scene = test::scene_of({p}, 32, 32);
    Stitcher stitcher(scene);
    std::vector<Image> images{test::solid_image(32, 32, 0, 0, 0)};
    const Image detail_image = test::random_image(32, 32, 11);
    DetailPyramid d;
    ASSERT_EQ(prepare_detail(detail_image, true, &d), "");
    const StackReport r = stitcher.apply(images, {layer(d, box_at({1, 0, 0}, {1, 1, 0.2f}))});
    EXPECT_EQ(r.stitches[0].faces_selected, 2u);
    EXPECT_EQ(test::max_byte_difference(images[0], detail_image), 0);
    ASSERT_EQ(r.stitches[0].warnings.size(), 1u);
    const Warning& w = r.stitches[0].warnings[0];
    EXPECT_EQ(w.kind, WarningKind::SharedTexels);
    EXPECT_EQ(w.face_count, 2u);
    EXPECT_EQ(w.texel_count, 32u * 32u);
    EXPECT_NEAR(w.where_min.x, -1.5f, 1e-6f);
    EXPECT_NEAR(w.where_max.x, -0.5f, 1e-6f);
    EXPECT_NE(w.message.find("(-1, 0, 0)"), std::string::npos) << w.message;
}

}  // namespace
}  // namespace texstitch
