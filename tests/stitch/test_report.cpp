// Step 7, the report (report.*): what a stitch did and the warnings an artist needs.
#include <gtest/gtest.h>

#include <vector>

#include "geometry.h"
#include "report.h"
#include "support/scenes.h"
#include "texel_mark.h"
#include "texstitch/stitch.h"

namespace texstitch {
namespace {

using internal::TexelMark;
using test::box_at;
using test::layer;

// The mirrored pair of the test above: quad A (triangles 0, 1) at x in [0.5, 1.5] with identity
// UVs, quad B (triangles 2, 3) at x in [-1.5, -0.5] with u flipped, both on one 8 x 8 image.
//   B's triangles in texel_xy: (8,8) (0,8) (8,0), where x + y >= 8, and (8,0) (0,8) (0,0), where
//   x + y <= 8. Texel centres with i + j = 7 lie on the shared diagonal, in both.
Scene mirrored_pair(int size) {
    Primitive p;
    p.name = "mirrored pair";
    test::add_quad(p, {0.5f, -0.5f, 0}, {1.5f, -0.5f, 0}, {0.5f, 0.5f, 0}, {1.5f, 0.5f, 0}, {0, 1},
                   {1, 1}, {0, 0}, {1, 0});
    test::add_quad(p, {-1.5f, -0.5f, 0}, {-0.5f, -0.5f, 0}, {-1.5f, 0.5f, 0}, {-0.5f, 0.5f, 0},
                   {1, 1}, {0, 1}, {1, 0}, {0, 0});
    return test::scene_of({p}, size, size);
}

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

TEST(report, shared_texels_count_each_centre_written_texel_once_and_leave_the_marks) {
    const internal::Geometry g = internal::flatten_scene(mirrored_pair(8));
    // Quad A stamped. Written: row 0 (8 texels; (7, 0) is on B's diagonal, inside both its
    // triangles) and (7, 7). A border texel and a decided one are not the stamp's centres.
    std::vector<TexelMark> marks(64, TexelMark::Untouched);
    for (int i = 0; i < 8; ++i) marks[static_cast<std::size_t>(i)] = TexelMark::Written;
    marks[7 * 8 + 7] = TexelMark::Written;
    marks[6 * 8 + 6] = TexelMark::Border;
    marks[5 * 8 + 5] = TexelMark::Decided;
    const std::vector<TexelMark> before = marks;
    std::vector<Warning> warnings;
    internal::report_shared_texels(g, 0, 0, "'t.png'", marks, Rect{0, 0, 8, 8}, {0, 1},
                                   {0, 1, 2, 3}, &warnings);
    ASSERT_EQ(warnings.size(), 1u);
    const Warning& w = warnings[0];
    EXPECT_EQ(w.kind, WarningKind::SharedTexels);
    EXPECT_EQ(w.image, 0);
    EXPECT_EQ(w.texel_count, 9u);
    EXPECT_EQ(w.face_count, 2u);
    ASSERT_EQ(w.faces.size(), 2u);
    EXPECT_EQ(w.faces[0].triangle, 2u);
    EXPECT_EQ(w.faces[1].triangle, 3u);
    // B's six corners: centroid (-1, 0, 0), bounds (-1.5, -0.5, 0) to (-0.5, 0.5, 0).
    EXPECT_NEAR(w.where.x, -1.0f, 1e-6f);
    EXPECT_NEAR(w.where.y, 0.0f, 1e-6f);
    EXPECT_EQ(w.where_min, glm::vec3(-1.5f, -0.5f, 0.0f));
    EXPECT_EQ(w.where_max, glm::vec3(-0.5f, 0.5f, 0.0f));
    EXPECT_NE(w.message.find("'t.png'"), std::string::npos) << w.message;
    EXPECT_EQ(marks, before) << "the marks are as the stamp left them";
}

TEST(report, texels_shared_by_no_unstamped_face_give_no_warning) {
    const internal::Geometry g = internal::flatten_scene(mirrored_pair(8));
    std::vector<TexelMark> marks(64, TexelMark::Written);
    std::vector<Warning> warnings;
    internal::report_shared_texels(g, 0, 0, "t", marks, Rect{0, 0, 8, 8}, {0, 1, 2, 3},
                                   {0, 1, 2, 3}, &warnings);
    EXPECT_TRUE(warnings.empty());
}

TEST(report, texel_density_warns_when_the_texel_weighted_median_exceeds_two_pixels) {
    // 10 texels at 1 detail pixel per texel and 30 at 3: the median texel is at 3, a warning
    // with that factor. Weighted the other way round the median is 1; at exactly 2, none.
    std::vector<Warning> warnings;
    internal::report_texel_density({{0, 10, 1.0f}, {1, 30, 3.0f}}, "'t.png'", 4, &warnings);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_EQ(warnings[0].kind, WarningKind::LowTexelDensity);
    EXPECT_EQ(warnings[0].image, 4);
    EXPECT_EQ(warnings[0].factor, 3.0f);
    EXPECT_NE(warnings[0].message.find("3.0x"), std::string::npos) << warnings[0].message;
    warnings.clear();
    internal::report_texel_density({{0, 30, 1.0f}, {1, 10, 3.0f}}, "t", 0, &warnings);
    internal::report_texel_density({{0, 5, 2.0f}}, "t", 0, &warnings);
    internal::report_texel_density({}, "t", 0, &warnings);
    EXPECT_TRUE(warnings.empty());
}

//   uv   0.1   0.3         0.6       0.9    Two quads side by side under one box, each its own UV
//        +-----+           +---------+      island of a 64 x 64 image: the image's report has
//        |  A  |           |    B    |      one part per island (each island's texel bounds
//        +-----+           +---------+      plus the two texels a face may reach), and the
//                                           changed rect spans both.
TEST(report, an_image_report_has_one_part_per_island_and_their_union_as_the_changed_rect) {
    Primitive p;
    test::add_quad(p, {-0.4f, -0.1f, 0}, {-0.2f, -0.1f, 0}, {-0.4f, 0.1f, 0}, {-0.2f, 0.1f, 0},
                   {0.1f, 0.3f}, {0.3f, 0.3f}, {0.1f, 0.1f}, {0.3f, 0.1f});
    test::add_quad(p, {0.1f, -0.15f, 0}, {0.4f, -0.15f, 0}, {0.1f, 0.15f, 0}, {0.4f, 0.15f, 0},
                   {0.6f, 0.9f}, {0.9f, 0.9f}, {0.6f, 0.6f}, {0.9f, 0.6f});
    Scene scene = test::scene_of({p}, 64, 64);
    Stitcher stitcher(scene);
    DetailPyramid d;
    ASSERT_EQ(prepare_detail(test::solid_image(4, 4, 255, 0, 0), true, &d), "");
    std::vector<Image> images{test::solid_image(64, 64, 0, 0, 0)};
    const StackReport r = stitcher.apply(images, {layer(d, box_at({0, 0, 0}, {1, 1, 0.2f}))});
    ASSERT_EQ(r.stitches[0].images.size(), 1u);
    const ImageReport& ir = r.stitches[0].images[0];
    EXPECT_EQ(ir.faces_stamped, 4u);
    // A: texel_xy [6.4, 19.2]^2 grown by 2 -> [4, 22); B: [38.4, 57.6]^2 -> [36, 60).
    ASSERT_EQ(ir.parts.size(), 2u);
    EXPECT_EQ(ir.parts[0].image, 0);
    const Rect a = ir.parts[0].texels, b = ir.parts[1].texels;
    EXPECT_TRUE(a.x0 == 4 && a.y0 == 4 && a.x1 == 22 && a.y1 == 22) << a.x0 << " " << a.x1;
    EXPECT_TRUE(b.x0 == 36 && b.y0 == 36 && b.x1 == 60 && b.y1 == 60) << b.x0 << " " << b.x1;
    EXPECT_TRUE(ir.changed.x0 == 4 && ir.changed.y0 == 4 && ir.changed.x1 == 60 &&
                ir.changed.y1 == 60);
}

TEST(report, the_status_says_what_became_of_each_layer) {
    Scene scene = test::scene_of({test::unit_quad()}, 8, 8);
    Stitcher stitcher(scene);
    DetailPyramid d;
    ASSERT_EQ(prepare_detail(test::solid_image(2, 2, 255, 0, 0), true, &d), "");
    const Box over = box_at({0, 0, 0}, {1, 1, 0.2f});
    StitchOptions transparent;
    transparent.opacity = 0.0f;
    const glm::quat away = glm::angleAxis(glm::radians(180.0f), glm::vec3(0, 1, 0));
    struct Case {
        const char* what;
        StitchLayer layer;
        StitchStatus status;
        bool warned;  // with a warning of the same name
    } cases[] = {
        {"over the quad", layer(d, over), StitchStatus::Stamped, false},
        {"far away", layer(d, box_at({5, 5, 5}, {1, 1, 0.2f})), StitchStatus::NothingHit, true},
        {"facing away", layer(d, box_at({0, 0, 0}, {1, 1, 0.2f}, away)),
         StitchStatus::NothingStamped, true},
        {"opacity 0", layer(d, over, transparent), StitchStatus::NothingStamped, false},
    };
    for (const Case& c : cases) {
        std::vector<Image> images{test::solid_image(8, 8, 0, 0, 0)};
        const StitchReport r = stitcher.apply(images, {c.layer}).stitches[0];
        EXPECT_EQ(r.status, c.status) << c.what;
        EXPECT_EQ(r.error, "") << c.what << ": applied, not an error";
        EXPECT_EQ(r.texels_written > 0, c.status == StitchStatus::Stamped) << c.what;
        const WarningKind kind = c.status == StitchStatus::NothingHit ? WarningKind::NothingHit
                                                                      : WarningKind::NothingStamped;
        bool warned = false;
        for (const Warning& w : r.warnings) warned |= w.kind == kind;
        EXPECT_EQ(warned, c.warned) << c.what;
    }
}

TEST(report, a_normal_map_with_fewer_than_three_channels_is_refused_untouched) {
    Primitive quad = test::unit_quad();
    quad.corner_tangents.assign(quad.indices.size(), glm::vec4(1, 0, 0, 1));
    Scene scene = test::scene_of({quad}, 8, 8, Channel::Normal);
    Stitcher stitcher(scene);
    StitchOptions o;
    o.target = Channel::Normal;
    DetailPyramid d;
    ASSERT_EQ(
        prepare_detail(test::solid_image(2, 2, 200, 128, 255, 255, 3), detail_prepare_for(o), &d),
        "");
    std::vector<Image> images{test::solid_image(8, 8, 128, 128, 255, 255, 2)};
    const Image before = images[0];
    const StackReport r = stitcher.apply(images, {layer(d, box_at({0, 0, 0}, {1, 1, 0.2f}), o)});
    EXPECT_EQ(r.stitches[0].status, StitchStatus::TooFewChannels);
    EXPECT_NE(r.stitches[0].error, "");
    EXPECT_EQ(images[0].pixels, before.pixels);
}

}  // namespace
}  // namespace texstitch
