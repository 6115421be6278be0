// Step 5, resampling the detail (detail_sampling.*): the prepared pyramid and footprint-matched
// filtering, alone and through a stitch.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "detail_sampling.h"
#include "support/scenes.h"
#include "texstitch/stitch.h"

namespace texstitch {
namespace {

using test::box_at;
using test::layer;

TEST(detail_sampling, magnification_is_bilinear_and_minification_averages) {
    DetailPyramid pyramid;
    ASSERT_EQ(prepare_detail(test::solid_image(128, 128, 1, 2, 3), true, &pyramid),
              "");  // 8 levels
    const glm::vec2 id_x(1, 0), id_y(0, 1);
    internal::Footprint fp = internal::make_footprint(id_x, id_y, pyramid);
    EXPECT_EQ(fp.taps, 1);
    EXPECT_EQ(fp.level, 0.0f);
    // Four detail pixels per texel in both directions: mip level 2, one tap.
    fp = internal::make_footprint({4, 0}, {0, 4}, pyramid);
    EXPECT_EQ(fp.taps, 1);
    EXPECT_NEAR(fp.level, 2.0f, 1e-6f);
    EXPECT_EQ(fp.level0, 2);
    EXPECT_FLOAT_EQ(fp.scale0.x, 0.25f);
    // Anisotropic 8:1 footprint: level 0, 8 taps along x.
    fp = internal::make_footprint({8, 0}, {0, 1}, pyramid);
    EXPECT_EQ(fp.taps, 8);
    EXPECT_NEAR(fp.level, 0.0f, 1e-6f);
    EXPECT_NEAR(std::fabs(fp.step.x), 1.0f, 1e-5f);
}

TEST(detail_sampling, pyramid_is_premultiplied_linear) {
    Image d = test::solid_image(4, 4, 255, 0, 0, 128);
    DetailPyramid p;
    ASSERT_EQ(prepare_detail(d, true, &p), "");
    ASSERT_EQ(p.levels.size(), 3u);
    EXPECT_NEAR(p.levels[0].at(0).r, 128.0f / 255.0f, 1.0f / 65535.0f);
    EXPECT_NEAR(p.levels[2].at(0).a, 128.0f / 255.0f, 1.0f / 65535.0f);
    Image bad = d;
    bad.pixels.pop_back();
    EXPECT_NE(prepare_detail(bad, true, &p), "");
}

TEST(detail_sampling, float_details_with_nans_prepare_as_zeros) {
    // Found by fuzz_image: a NaN in an EXR reached a float-to-integer conversion.
    Image img;
    img.width = img.height = 2;
    img.channels = 4;
    img.type = PixelType::F32;
    img.encoding = Encoding::Linear;
    img.pixels.resize(2 * 2 * 4 * 4);
    auto* f = reinterpret_cast<float*>(img.pixels.data());
    for (int i = 0; i < 16; ++i) f[i] = (i % 3 == 0) ? std::nanf("") : 0.5f;
    for (DetailValues v : {DetailValues::Colour, DetailValues::Data, DetailValues::Normals}) {
        DetailPrepare how;
        how.values = v;
        DetailPyramid d;
        ASSERT_EQ(prepare_detail(img, how, &d), "");
        ASSERT_FALSE(d.levels.empty());
        if (v == DetailValues::Normals) continue;  // renormalised: only "no trouble" there
        // Level 0 holds the image itself, colour premultiplied by alpha: each NaN component
        // (alpha included) counts as 0, each other one as 0.5.
        ASSERT_EQ(d.levels[0].texels.size(), 4u);
        for (int px = 0; px < 4; ++px) {
            const auto value = [&](int c) { return (px * 4 + c) % 3 == 0 ? 0.0 : 0.5; };
            for (int c = 0; c < 4; ++c) {
                const double want = (c == 3 ? 1.0 : value(3)) * value(c) * 65535.0;
                EXPECT_NEAR(d.levels[0].texels[static_cast<std::size_t>(px)][c], want, 1.0)
                    << "pixel " << px << " component " << c;
            }
        }
    }
}

TEST(detail_sampling, large_detail_into_coarse_texture_is_area_averaged_and_warned) {
    Scene scene = test::scene_of({test::unit_quad()}, 16, 16);
    Stitcher stitcher(scene);
    // A 256 x 256 one-pixel checkerboard of black and white: each texel spans 16 x 16 detail
    // pixels, so the result must be the average (linear 0.5), not aliased black or white.
    Image checker = test::solid_image(256, 256, 0, 0, 0);
    for (int y = 0; y < 256; ++y)
        for (int x = 0; x < 256; ++x)
            if ((x + y) % 2) std::memset(checker.pixels.data() + (y * 256 + x) * 4, 255, 3);
    DetailPyramid d;
    ASSERT_EQ(prepare_detail(checker, true, &d), "");
    std::vector<Image> images{test::solid_image(16, 16, 0, 0, 0)};
    const StackReport r = stitcher.apply(images, {layer(d, box_at({0, 0, 0}, {1, 1, 0.2f}))});
    for (int j = 0; j < 16; ++j)
        for (int i = 0; i < 16; ++i)
            EXPECT_NEAR(test::decode_srgb8(test::u8_at(images[0], i, j)[0]), 0.5f, 0.01f);
    bool warned = false;
    for (const Warning& w : r.stitches[0].warnings) {
        if (w.kind != WarningKind::LowTexelDensity) continue;
        warned = true;
        EXPECT_NEAR(w.factor, 16.0f, 1e-3f);
        EXPECT_NE(w.message.find("16.0x"), std::string::npos) << w.message;
    }
    EXPECT_TRUE(warned);
}

}  // namespace
}  // namespace texstitch
