// The occlusion rule (occlusion.*): only the first surface along each projection ray is stamped.
#include <gtest/gtest.h>

#include <vector>

#include "box_projection.h"
#include "face_selection.h"
#include "occlusion.h"
#include "support/scenes.h"
#include "texstitch/stitch.h"

namespace texstitch {
namespace {

using test::box_at;
using test::layer;

// The depth map's tests use the unit box at the origin (box space = scene space, depth 1), whose
// front face is split into 16 x 16 cells of 1/16.
internal::BoxFrame unit_frame() {
    return internal::make_box_frame(box_at({0, 0, 0}, {1, 1, 1}));
}

// The two triangles of the axis-aligned rectangle [x0, x1] x [y0, y1] at box depth z.
std::vector<internal::SelectedFace> rect_at(float x0, float x1, float y0, float y1, float z) {
    internal::SelectedFace a{0, {{x0, y0, z}, {x1, y0, z}, {x0, y1, z}}, true};
    internal::SelectedFace b{1, {{x0, y1, z}, {x1, y0, z}, {x1, y1, z}}, true};
    return {a, b};
}

const glm::vec3 kUp(0, 0, 1);  // a surface facing the projector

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

//   +----+----+   An occluder over the left half of the box at z = 0.2 (seen from the front).
//   |####|    |   Below it (z = -0.1) a point is hidden; beside it, and in front of it, visible.
//   |####|    |
//   +----+----+
TEST(occlusion, a_point_behind_an_occluder_is_hidden_and_one_beside_or_before_it_is_not) {
    internal::DepthMap depth;
    depth.build(unit_frame(), rect_at(-0.5f, 0.0f, -0.5f, 0.5f, 0.2f), 16);
    EXPECT_FALSE(depth.visible({-0.25f, 0.0f, -0.1f}, kUp));
    EXPECT_TRUE(depth.visible({0.25f, 0.0f, -0.1f}, kUp));
    EXPECT_TRUE(depth.visible({-0.25f, 0.0f, 0.3f}, kUp));
    // The occluder's own surface is its first hit.
    EXPECT_TRUE(depth.visible({-0.25f, 0.1f, 0.2f}, kUp));
}

TEST(occlusion, a_surface_within_a_cell_of_the_first_hit_still_counts_as_first) {
    // A flat surface may lie off the cell-centre depth by its slope across a cell: 1/16 here.
    internal::DepthMap depth;
    depth.build(unit_frame(), rect_at(-0.5f, 0.5f, -0.5f, 0.5f, 0.2f), 16);
    EXPECT_TRUE(depth.visible({0.1f, 0.1f, 0.2f - 0.05f}, kUp));
    EXPECT_FALSE(depth.visible({0.1f, 0.1f, 0.2f - 0.1f}, kUp));
}

TEST(occlusion, next_to_an_occluders_edge_a_point_is_hidden_only_if_every_cell_around_it_is) {
    // The occluder ends at x = 0, a cell border. x = -0.01 lies in the last covered column, but
    // the nearest cell centres on its right are open: visible. Two cells in, hidden.
    internal::DepthMap depth;
    depth.build(unit_frame(), rect_at(-0.5f, 0.0f, -0.5f, 0.5f, 0.2f), 16);
    EXPECT_TRUE(depth.visible({-0.01f, 0.0f, -0.1f}, kUp));
    EXPECT_FALSE(depth.visible({-0.1f, 0.0f, -0.1f}, kUp));
}

TEST(occlusion, the_surface_nearest_the_front_face_hides_whatever_the_order) {
    // Two occluders over the same area at z = 0.1 and z = 0.3: a point at z = 0.2 lies behind the
    // nearer one, listed first or last.
    std::vector<internal::SelectedFace> low = rect_at(-0.5f, 0.5f, -0.5f, 0.5f, 0.1f);
    std::vector<internal::SelectedFace> high = rect_at(-0.5f, 0.5f, -0.5f, 0.5f, 0.3f);
    for (bool high_first : {false, true}) {
        std::vector<internal::SelectedFace> both = high_first ? high : low;
        const std::vector<internal::SelectedFace>& rest = high_first ? low : high;
        both.insert(both.end(), rest.begin(), rest.end());
        internal::DepthMap depth;
        depth.build(unit_frame(), both, 16);
        EXPECT_FALSE(depth.visible({0.0f, 0.0f, 0.2f}, kUp)) << "high first " << high_first;
        EXPECT_TRUE(depth.visible({0.0f, 0.0f, 0.3f}, kUp)) << "high first " << high_first;
    }
}

TEST(occlusion, only_the_part_of_an_occluder_inside_the_box_hides) {
    // A surface in front of the box (z = 0.7 > 0.5) is not in it: it hides nothing. At z = 0.4 it
    // is, and hides the point at z = 0.
    internal::DepthMap outside, inside;
    outside.build(unit_frame(), rect_at(-0.5f, 0.5f, -0.5f, 0.5f, 0.7f), 16);
    inside.build(unit_frame(), rect_at(-0.5f, 0.5f, -0.5f, 0.5f, 0.4f), 16);
    EXPECT_TRUE(outside.visible({0.0f, 0.0f, 0.0f}, kUp));
    EXPECT_FALSE(inside.visible({0.0f, 0.0f, 0.0f}, kUp));
}

TEST(occlusion, a_whole_face_is_visible_only_when_no_occluder_covers_any_of_it) {
    internal::DepthMap depth;
    depth.build(unit_frame(), rect_at(-0.5f, 0.0f, -0.5f, 0.5f, 0.2f), 16);
    const float bias = depth.bias(kUp);
    // In the open half, under the occluder, straddling its edge, and the occluder itself.
    EXPECT_TRUE(
        depth.all_visible({0.2f, -0.2f, -0.1f}, {0.4f, -0.2f, -0.1f}, {0.2f, 0.2f, -0.1f}, bias));
    EXPECT_FALSE(depth.all_visible({-0.4f, -0.2f, -0.1f}, {-0.2f, -0.2f, -0.1f},
                                   {-0.4f, 0.2f, -0.1f}, bias));
    EXPECT_FALSE(
        depth.all_visible({-0.3f, -0.2f, -0.1f}, {0.3f, -0.2f, -0.1f}, {-0.3f, 0.2f, -0.1f}, bias));
    EXPECT_TRUE(
        depth.all_visible({-0.4f, -0.2f, 0.2f}, {-0.2f, -0.2f, 0.2f}, {-0.4f, 0.2f, 0.2f}, bias));
}

TEST(occlusion, an_empty_depth_map_hides_nothing) {
    internal::DepthMap depth;
    EXPECT_TRUE(depth.empty());
    EXPECT_TRUE(depth.visible({0.0f, 0.0f, -0.5f}, kUp));
    depth.build(unit_frame(), rect_at(-0.5f, 0.5f, -0.5f, 0.5f, 0.2f), 16);
    depth.clear();
    EXPECT_TRUE(depth.visible({0.0f, 0.0f, -0.5f}, kUp));
}

}  // namespace
}  // namespace texstitch
