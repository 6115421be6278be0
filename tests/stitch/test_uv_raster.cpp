// Step 4's raster (uv_raster.h): the texels a UV triangle covers, and the wrap modes.
#include <gtest/gtest.h>

#include <algorithm>

#include "uv_raster.h"

namespace texstitch {
namespace {

TEST(uv_raster, conservative_coverage_includes_partly_covered_texels) {
    // Triangle (0.2, 0.2) - (3.8, 0.2) - (0.2, 3.8) in texel_xy.
    const internal::UvTriangle t =
        internal::make_uv_triangle({0.2f, 0.2f}, {3.8f, 0.2f}, {0.2f, 3.8f});
    int inside = 0, touched = 0;
    internal::rasterize_uv(t, 8, 8, Wrap::ClampToEdge, Wrap::ClampToEdge, Rect{0, 0, 8, 8}, 0.5f,
                           [&](int, int, float, float, float, float, float, bool in) {
                               ++touched;
                               inside += in ? 1 : 0;
                           });
    // Centres (i + .5, j + .5) with i + j + 1 <= 4: 4 + 3 + 2 + 1.
    EXPECT_EQ(inside, 10);
    // Squares meeting the closed triangle: the 10 above plus the three whose corner touches the
    // hypotenuse x + y = 4 at (1, 3), (2, 2) and (3, 1).
    EXPECT_EQ(touched, 13);
}

TEST(uv_raster, repeat_wraps_a_triangle_shifted_by_one_tile) {
    const internal::UvTriangle t =
        internal::make_uv_triangle({8.0f, 8.0f}, {16.0f, 8.0f}, {8.0f, 16.0f});
    int min_i = 100, max_i = -1;
    internal::rasterize_uv(t, 8, 8, Wrap::Repeat, Wrap::Repeat, Rect{0, 0, 8, 8}, 0.0f,
                           [&](int i, int, float, float, float, float, float, bool) {
                               min_i = std::min(min_i, i);
                               max_i = std::max(max_i, i);
                           });
    EXPECT_EQ(min_i, 0);
    EXPECT_EQ(max_i, 7);
    EXPECT_EQ(internal::wrap_index(-1, 8, Wrap::MirroredRepeat), 0);
    EXPECT_EQ(internal::wrap_index(9, 8, Wrap::MirroredRepeat), 6);
    EXPECT_EQ(internal::wrap_index(8, 8, Wrap::ClampToEdge), -1);
}

}  // namespace
}  // namespace texstitch
