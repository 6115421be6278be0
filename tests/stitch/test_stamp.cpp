// Steps 5 and 6, the texel loop (stamp.*): what decides the coverage of each texel.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "support/scenes.h"
#include "texstitch/stitch.h"

namespace texstitch {
namespace {

using test::box_at;
using test::layer;

TEST(stamp, opacity_angle_fade_and_depth_fade_scale_coverage) {
    Scene scene = test::scene_of({test::unit_quad()}, 8, 8);
    Stitcher stitcher(scene);
    Image white = test::gradient_image(4, 4);
    for (std::size_t i = 0; i < 4 * 4 * 4; ++i)
        reinterpret_cast<float*>(white.pixels.data())[i] = 1.0f;
    DetailPyramid d;
    ASSERT_EQ(prepare_detail(white, true, &d), "");
    auto run = [&](StitchOptions o, Box b) {
        Image t = test::gradient_image(8, 8);
        std::fill(t.pixels.begin(), t.pixels.end(), 0);
        std::vector<Image> images{t};
        stitcher.apply(images, {layer(d, b, o)});
        return test::f32_at(images[0], 4, 4, 0);
    };
    StitchOptions o;
    o.opacity = 0.25f;
    EXPECT_NEAR(run(o, box_at({0, 0, 0}, {1, 1, 0.2f})), 0.25f, 1e-6f);
    // Surface tilted 60 degrees from the box axis: fade from 45 (full) to 75 (none) gives the
    // smoothstep of (cos60 - cos75) / (cos45 - cos75).
    StitchOptions fade;
    fade.angle_fade_start = 45.0f;
    fade.angle_fade_end = 75.0f;
    const glm::quat tilt = glm::angleAxis(glm::radians(60.0f), glm::vec3(0, 1, 0));
    const float t = (0.5f - std::cos(glm::radians(75.0f))) /
                    (std::cos(glm::radians(45.0f)) - std::cos(glm::radians(75.0f)));
    EXPECT_NEAR(run(fade, box_at({0, 0, 0}, {3, 3, 3}, tilt)), t * t * (3 - 2 * t), 1e-4f);
    // Depth fade over the back half: the quad at box z = -0.25 of depth 1 (a quarter from the
    // back face) gets half coverage.
    StitchOptions depth;
    depth.depth_fade = 0.5f;
    EXPECT_NEAR(run(depth, box_at({0, 0, 0.25f}, {1, 1, 1})), 0.5f, 1e-5f);
}

}  // namespace
}  // namespace texstitch
