// Seam padding (seam_padding.*) and the border pass it completes: no crack along island borders,
// no old colour in the gutter at any mip level, never into another island.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "seam_padding.h"
#include "support/scenes.h"
#include "texstitch/stitch.h"

namespace texstitch {
namespace {

using test::box_at;
using test::layer;

constexpr Coverage G = Coverage::Gutter;
constexpr Coverage C = Coverage::Centre;

// A one-channel w x h image whose texel i holds the value i + 1 (so a copy shows its source).
Image numbered(int w, int h) {
    Image img = test::solid_image(w, h, 0, 0, 0, 255, 1);
    for (std::size_t i = 0; i < img.pixels.size(); ++i)
        img.pixels[i] = static_cast<std::uint8_t>(i + 1);
    return img;
}

struct Padded {
    Image image;
    std::size_t written;
};

// Pads `img` with the given coverage and radius codes inside `region`, as Stitcher::apply does.
Padded pad(Image img, const std::vector<Coverage>& coverage,
           const std::vector<std::uint8_t>& changed, Rect region, int max_radius) {
    std::vector<std::uint8_t> state;
    const std::size_t n = internal::pad_seams(img, coverage, changed, region, max_radius, &state);
    return {std::move(img), n};
}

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

TEST(seam_padding, radius_codes_keep_the_radius_plus_one_and_fill_as_255) {
    EXPECT_EQ(internal::radius_code(0), 1);
    EXPECT_EQ(internal::radius_code(16), 17);
    EXPECT_EQ(internal::radius_code(253), 254);
    EXPECT_EQ(internal::radius_code(254), 255);
    EXPECT_EQ(internal::radius_code(kPaddingFill), 255);
}

//   texel   0 1 2 3 | 4 5 6 7 8 9
//   covered x x x x | . . . . . .     texel 3 changed with padding 2: the two gutter texels
//   after   1 2 3 4 | 4 4 7 8 9 10    next to it take its value, the rest keep theirs.
TEST(seam_padding, gutter_within_the_radius_takes_the_changed_texel_next_to_it) {
    const std::vector<Coverage> cov{C, C, C, C, G, G, G, G, G, G};
    std::vector<std::uint8_t> changed(10, 0);
    changed[3] = internal::radius_code(2);
    const Padded p = pad(numbered(10, 1), cov, changed, Rect{0, 0, 10, 1}, 2);
    EXPECT_EQ(p.written, 2u);
    const std::vector<std::uint8_t> expected{1, 2, 3, 4, 4, 4, 7, 8, 9, 10};
    EXPECT_EQ(p.image.pixels, expected);
}

//   texel   0 1 2 | 3 4 5 6 7 8 | 9 10 11    Two islands, only the left one changed (fill): the
//   covered x x x | . . . . . . | x  x  x    gutter between them splits in the middle; the left
//   after   1 2 3 | 3 3 3 7 8 9 | 10 11 12   half takes the left island's border, the right half
//                                            stays (it belongs to the unchanged island).
TEST(seam_padding, a_gutter_between_two_islands_belongs_half_to_each) {
    const std::vector<Coverage> cov{C, C, C, G, G, G, G, G, G, C, C, C};
    std::vector<std::uint8_t> changed(12, 0);
    for (int i = 0; i < 3; ++i) changed[static_cast<std::size_t>(i)] = 255;
    const Padded p = pad(numbered(12, 1), cov, changed, Rect{0, 0, 12, 1}, -1);
    EXPECT_EQ(p.written, 3u);
    const std::vector<std::uint8_t> expected{1, 2, 3, 3, 3, 3, 7, 8, 9, 10, 11, 12};
    EXPECT_EQ(p.image.pixels, expected);
}

//   texel   0 | 1 2 3 4 5 6 | 7 | 8 9 10 11 12 13    Texel 0 changed with padding 1, texel 7
//   covered x | . . . . . . | x | .  .  .  .  .  .    with padding 3: each grows by its own
//   after   1 | 1 3 4 8 8 8 | 8 | 8  8  8 12 13 14    radius into the gutter nearest to it.
TEST(seam_padding, each_changed_texel_grows_by_its_own_stitchs_radius) {
    std::vector<Coverage> cov(14, G);
    cov[0] = C;
    cov[7] = C;
    std::vector<std::uint8_t> changed(14, 0);
    changed[0] = internal::radius_code(1);
    changed[7] = internal::radius_code(3);
    const Padded p = pad(numbered(14, 1), cov, changed, Rect{0, 0, 14, 1}, 3);
    EXPECT_EQ(p.written, 7u);
    const std::vector<std::uint8_t> expected{1, 1, 3, 4, 8, 8, 8, 8, 8, 8, 8, 12, 13, 14};
    EXPECT_EQ(p.image.pixels, expected);
}

TEST(seam_padding, only_gutter_texels_inside_the_region_are_written) {
    // As above with padding 2, but the region starts at texel 5: texel 4 is passed through, not
    // written.
    const std::vector<Coverage> cov{C, C, C, C, G, G, G, G, G, G};
    std::vector<std::uint8_t> changed(10, 0);
    changed[3] = internal::radius_code(2);
    const Padded p = pad(numbered(10, 1), cov, changed, Rect{5, 0, 10, 1}, 2);
    EXPECT_EQ(p.written, 1u);
    const std::vector<std::uint8_t> expected{1, 2, 3, 4, 5, 4, 7, 8, 9, 10};
    EXPECT_EQ(p.image.pixels, expected);
}

TEST(seam_padding, distance_is_chessboard_distance_in_two_dimensions) {
    // One changed covered texel in the middle of a 5 x 5 gutter, padding 1: its 8 neighbours
    // (diagonals included) take its value, the outer ring keeps its own.
    std::vector<Coverage> cov(25, G);
    cov[12] = C;
    std::vector<std::uint8_t> changed(25, 0);
    changed[12] = internal::radius_code(1);
    const Padded p = pad(numbered(5, 5), cov, changed, Rect{0, 0, 5, 5}, 1);
    EXPECT_EQ(p.written, 8u);
    for (int y = 0; y < 5; ++y) {
        for (int x = 0; x < 5; ++x) {
            const bool ring = std::abs(x - 2) <= 1 && std::abs(y - 2) <= 1;
            const int own = y * 5 + x + 1;
            EXPECT_EQ(p.image.pixels[static_cast<std::size_t>(y * 5 + x)], ring ? 13 : own)
                << x << "," << y;
        }
    }
}

//   texel   0 1 | 2 3 | 4 | 5     Texel 1 changed (fill); texel 4 is partly covered, which
//   covered x x | . . | ~ | .     counts as covered: never written, and a source of its own.
//   after   1 2 | 2 4 | 5 | 6     Gutter 2 is nearest texel 1 and takes its value; 3 and 5 are
//                                 nearest the unchanged texel 4 and keep theirs.
TEST(seam_padding, covered_texels_are_never_written_and_hold_their_nearest_gutter) {
    const std::vector<Coverage> cov{C, C, G, G, Coverage::Partly, G};
    std::vector<std::uint8_t> changed(6, 0);
    changed[1] = 255;
    const Padded p = pad(numbered(6, 1), cov, changed, Rect{0, 0, 6, 1}, -1);
    EXPECT_EQ(p.written, 1u);
    const std::vector<std::uint8_t> expected{1, 2, 2, 4, 5, 6};
    EXPECT_EQ(p.image.pixels, expected);
}

}  // namespace
}  // namespace texstitch
