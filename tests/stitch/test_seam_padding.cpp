// Seam padding (seam_padding.*) and the border pass it completes: no crack along island borders,
// no old colour in the gutter at any mip level, never into another island.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "support/scenes.h"
#include "texstitch/stitch.h"

namespace texstitch {
namespace {

using test::box_at;
using test::layer;

// A UV seam: the quad's two triangles are two islands with a gutter between them.
//   uv:  (0.1,0.1)+-----+          +       The upper-left triangle sits at uv x in [0.1, 0.45],
//                |   /          /  |       the lower-right one is shifted right by 0.45.
//                | /          /    |
//                +          +------+
TEST(seam_padding, uv_seam_has_no_crack_and_padding_hides_it_at_every_mip_level) {
    Primitive p;
    p.name = "seamed quad";
    p.uv_sets.resize(1);
    p.positions = {{-0.5f, -0.5f, 0}, {0.5f, -0.5f, 0}, {-0.5f, 0.5f, 0},
                   {0.5f, 0.5f, 0},   {0.5f, -0.5f, 0}, {-0.5f, 0.5f, 0}};
    p.uv_sets[0] = {{0.1f, 0.45f}, {0.45f, 0.45f}, {0.1f, 0.1f},
                    {0.9f, 0.1f},  {0.9f, 0.45f},  {0.55f, 0.1f}};
    p.indices = {0, 1, 2, 5, 4, 3};
    Scene scene = test::scene_of({p}, 128, 128);
    Stitcher stitcher(scene);
    std::vector<Image> images{test::solid_image(128, 128, 0, 255, 0)};
    DetailPyramid d;
    ASSERT_EQ(prepare_detail(test::solid_image(16, 16, 255, 0, 0), true, &d), "");
    StitchOptions o;
    o.padding = 16;
    const StackReport r =
        stitcher.apply(images, {layer(d, box_at({0, 0, 0}, {1.2f, 1.2f, 0.2f}), o)});
    ASSERT_GT(r.texels_padded, 0u);
    const std::vector<Coverage>& cov = stitcher.coverage(0);
    // Every texel any triangle touches is stamped: no crack along the island borders.
    for (int j = 0; j < 128; ++j) {
        for (int i = 0; i < 128; ++i) {
            if (cov[j * 128 + i] == Coverage::Gutter) continue;
            const std::uint8_t* px = test::u8_at(images[0], i, j);
            ASSERT_EQ(px[0], 255) << i << "," << j;
            ASSERT_EQ(px[1], 0) << i << "," << j;
        }
    }
    // Bilinear sampling of box-filtered mip levels 0..3 at every covered texel sees only red.
    std::vector<std::vector<float>> green{std::vector<float>(128 * 128)};
    for (int k = 0; k < 128 * 128; ++k) green[0][k] = images[0].pixels[k * 4 + 1] / 255.0f;
    for (int level = 1, size = 64; level <= 3; ++level, size /= 2) {
        std::vector<float> next(static_cast<std::size_t>(size) * size);
        const std::vector<float>& prev = green.back();
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x)
                next[y * size + x] = 0.25f * (prev[(2 * y) * size * 2 + 2 * x] +
                                              prev[(2 * y) * size * 2 + 2 * x + 1] +
                                              prev[(2 * y + 1) * size * 2 + 2 * x] +
                                              prev[(2 * y + 1) * size * 2 + 2 * x + 1]);
        green.push_back(next);
    }
    for (int level = 0; level <= 3; ++level) {
        const int size = 128 >> level;
        for (int j = 0; j < 128; ++j) {
            for (int i = 0; i < 128; ++i) {
                if (cov[j * 128 + i] == Coverage::Gutter) continue;
                const float x = (i + 0.5f) / 128.0f * size - 0.5f,
                            y = (j + 0.5f) / 128.0f * size - 0.5f;
                const int x0 = std::clamp(static_cast<int>(std::floor(x)), 0, size - 1);
                const int y0 = std::clamp(static_cast<int>(std::floor(y)), 0, size - 1);
                const int x1 = std::min(x0 + 1, size - 1), y1 = std::min(y0 + 1, size - 1);
                const float g =
                    std::max({green[level][y0 * size + x0], green[level][y0 * size + x1],
                              green[level][y1 * size + x0], green[level][y1 * size + x1]});
                ASSERT_EQ(g, 0.0f)
                    << "original colour shows at level " << level << " near " << i << "," << j;
            }
        }
    }
    // Far from the islands the gutter keeps its original colour.
    EXPECT_EQ(test::u8_at(images[0], 64, 120)[1], 255);
}

// Padding never grows into another island, even one the stitch did not touch.
TEST(seam_padding, padding_stops_at_other_islands) {
    Primitive p = test::unit_quad();
    // A second, unrelated island right next to the stamped one in UV, far away in space.
    test::add_quad(p, {5, 5, 0}, {6, 5, 0}, {5, 6, 0}, {6, 6, 0}, {0.0f, 1.0f}, {0.05f, 1.0f},
                   {0.0f, 0.95f}, {0.05f, 0.95f});
    // Shrink the unit quad's UVs to the right part of the texture.
    for (int k = 0; k < 4; ++k) p.uv_sets[0][k] = p.uv_sets[0][k] * 0.5f + glm::vec2(0.45f, 0.45f);
    Scene scene = test::scene_of({p}, 64, 64);
    Stitcher stitcher(scene);
    std::vector<Image> images{test::solid_image(64, 64, 0, 255, 0)};
    const Image before = images[0];
    DetailPyramid d;
    ASSERT_EQ(prepare_detail(test::solid_image(4, 4, 255, 0, 0), true, &d), "");
    StitchOptions o;
    o.padding = kPaddingFill;
    stitcher.apply(images, {layer(d, box_at({0, 0, 0}, {1, 1, 0.2f}), o)});
    const std::vector<Coverage>& cov = stitcher.coverage(0);
    int other_island = 0;
    for (int j = 0; j < 64; ++j) {
        for (int i = 0; i < 5; ++i) {
            if (j < 60 || cov[j * 64 + i] == Coverage::Gutter) continue;
            ++other_island;
            ASSERT_EQ(std::memcmp(test::u8_at(images[0], i, j), test::u8_at(before, i, j), 4), 0)
                << i << "," << j;
        }
    }
    EXPECT_GT(other_island, 0);
    // With fill, the gutter near the stamped island is red, far corners too.
    EXPECT_EQ(test::u8_at(images[0], 63, 0)[0], 255);
}

}  // namespace
}  // namespace texstitch
