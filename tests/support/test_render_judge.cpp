// Self-tests of the render-back judge (tests/support/render_judge.*): each one is a case where
// the answer is known by hand, so a judge that measures wrongly fails here before it can pass or
// fail the filter on real models (tests/e2e/test_quality.cpp).
#include <gtest/gtest.h>

#include <cmath>

#include "support/render_judge.h"
#include "support/scenes.h"

namespace texstitch {
namespace {

using namespace test::judge;

// A 256 x 256 black RGB texture on the unit quad (identity UVs), under a box that covers it.
struct QuadSetup {
    Scene scene = test::scene_of({test::unit_quad()}, 256, 256);
    std::vector<Image> sources{test::solid_image(256, 256, 0, 0, 0, 255, 3)};
    Model model = model_from_scene(scene);
    Box box = test::box_at({0, 0, 0}, {1, 1, 0.2f});
};

// An n x n detail, black left of column `edge` and white from it on, opaque.
Image edge_detail(int n, int edge) {
    Image d = test::solid_image(n, n, 0, 0, 0, 255, 4);
    for (int y = 0; y < n; ++y)
        for (int x = edge; x < n; ++x)
            for (int c = 0; c < 3; ++c)
                d.pixels[(static_cast<std::size_t>(y) * n + x) * 4 + static_cast<std::size_t>(c)] = 255;
    return d;
}

TEST(render_judge, psnr_of_identical_images_is_capped_and_of_a_known_error_is_exact) {
    QuadSetup q;
    Projector proj(q.model, q.box);
    const std::vector<View> views = judge_views(q.box, 64.0f);
    std::vector<LinearImage> lin{to_linear(q.sources[0], true)};
    const ViewGeometry g = prepare_view(q.model, lin, proj, views[0]);
    const Render r = render_textures(g, q.model, lin);
    const Score same = score(g, r, r);
    EXPECT_EQ(same.psnr, kPsnrCap);
    EXPECT_EQ(same.bad_share, 0.0);
    EXPECT_EQ(same.pixels, 64u * 64u);
    // Every pixel off by 0.09 in sRGB in every channel: mse 0.0081, 20.915 dB, and no pixel off
    // by more than 0.1; 0.11 makes every pixel bad.
    Render off = r, worse = r;
    for (auto& p : off.px) p = glm::vec3(srgb_to_linear(0.09f));
    for (auto& p : worse.px) p = glm::vec3(srgb_to_linear(0.11f));
    const Score s = score(g, r, off);
    EXPECT_NEAR(s.psnr, -10.0 * std::log10(0.0081), 1e-3);
    EXPECT_EQ(s.bad_share, 0.0);
    EXPECT_EQ(score(g, r, worse).bad_share, 1.0);
    EXPECT_EQ(psnr_from_mse(0.0), kPsnrCap);
    EXPECT_NEAR(psnr_from_mse(1e-4), 40.0, 1e-9);
}

TEST(render_judge, point_bake_places_a_detail_edge_where_computed_by_hand) {
    // Texel i's centre is at s = (i + .5) / 256, which reads the 640-pixel detail at
    // x = 640 s - .5 = 2.5 i + .75: texel 132 at 330.75 (pixels 330, 331), texel 133 at 333.25
    // (pixels 333, 334).
    QuadSetup q;
    Projector proj(q.model, q.box);
    {
        // Edge at 333: 132 reads two black pixels, 133 two white ones.
        const LinearImage d = to_linear(edge_detail(640, 333), true, true);
        const std::vector<Image> baked = point_bake(q.model, q.sources, proj, d);
        const int expected[] = {0, 0, 0, 255, 255, 255};
        for (int i = 130; i < 136; ++i)
            EXPECT_EQ(test::u8_at(baked[0], i, 128)[0], expected[i - 130]) << "texel " << i;
    }
    {
        // Edge at 334: texel 133 is a quarter of the way from black 333 to white 334, linear
        // 0.25, sRGB 1.055 * 0.25^(1/2.4) - 0.055 = 0.5371, byte 137.
        const LinearImage d = to_linear(edge_detail(640, 334), true, true);
        const std::vector<Image> baked = point_bake(q.model, q.sources, proj, d);
        const int expected[] = {0, 0, 0, 137, 255, 255};
        for (int i = 130; i < 136; ++i)
            EXPECT_EQ(test::u8_at(baked[0], i, 128)[0], expected[i - 130]) << "texel " << i;
    }
}

TEST(render_judge, supersampled_bake_of_a_constant_detail_is_the_constant) {
    QuadSetup q;
    q.sources[0] = test::random_image(256, 256, 7, 3);
    Projector proj(q.model, q.box);
    const LinearImage d = to_linear(test::solid_image(50, 50, 200, 100, 50, 255), true, true);
    const std::vector<Image> baked = supersampled_bake(q.model, q.sources, proj, d);
    for (int y = 0; y < 256; ++y)
        for (int x = 0; x < 256; ++x) {
            const std::uint8_t* p = test::u8_at(baked[0], x, y);
            ASSERT_EQ(p[0], 200) << x << "," << y;
            ASSERT_EQ(p[1], 100) << x << "," << y;
            ASSERT_EQ(p[2], 50) << x << "," << y;
        }
    // Half transparent: every texel is the mix of its own colour and the detail in linear light.
    const LinearImage half = to_linear(test::solid_image(50, 50, 200, 100, 50, 128), true, true);
    const std::vector<Image> mixed = supersampled_bake(q.model, q.sources, proj, half);
    const float a = 128.0f / 255.0f;
    for (int y = 0; y < 256; y += 17)
        for (int x = 0; x < 256; x += 13)
            for (int c = 0; c < 3; ++c) {
                const float under = test::decode_srgb8(test::u8_at(q.sources[0], x, y)[c]);
                const float over = test::decode_srgb8(test::u8_at(test::solid_image(1, 1, 200, 100, 50), 0, 0)[c]);
                const float want = linear_to_srgb(a * over + (1 - a) * under) * 255.0f;
                EXPECT_NEAR(test::u8_at(mixed[0], x, y)[c], want, 0.51f);
            }
}

TEST(render_judge, reference_of_a_transparent_detail_is_the_plain_render) {
    // A linear gradient texture (bilinear lookups of it are exact) on a quad whose UVs stay
    // inside the texture, so the 16-sample average of each pixel is its centre's value.
    Primitive quad;
    test::add_quad(quad, {-0.5f, -0.5f, 0}, {0.5f, -0.5f, 0}, {-0.5f, 0.5f, 0}, {0.5f, 0.5f, 0},
                   {0.25f, 0.75f}, {0.75f, 0.75f}, {0.25f, 0.25f}, {0.75f, 0.25f});
    const Scene scene = test::scene_of({quad}, 64, 64);
    const Model model = model_from_scene(scene);
    const std::vector<LinearImage> lin{to_linear(test::gradient_image(64, 64), true)};
    const Box box = test::box_at({0.1f, 0, 0}, {0.6f, 0.6f, 0.2f});
    Projector proj(model, box);
    const LinearImage clear = to_linear(test::solid_image(8, 8, 255, 0, 0, 0), true, true);
    for (const View& v : judge_views(box, 50.0f)) {
        const ViewGeometry g = prepare_view(model, lin, proj, v);
        const Render ref = render_reference(g, clear);
        const Render plain = render_textures(g, model, lin);
        std::size_t stamped = 0;
        for (std::uint8_t s : g.sample_stamped) stamped += s;
        EXPECT_GT(stamped, 1000u) << v.name;  // the box does stamp these pixels
        double worst = 0.0;
        for (std::size_t i = 0; i < ref.px.size(); ++i)
            if (g.object[i])
                worst = std::max(worst, static_cast<double>(glm::length(ref.px[i] - plain.px[i])));
        EXPECT_LT(worst, 1e-4) << v.name;
        EXPECT_GT(score(g, ref, plain).psnr, 70.0) << v.name;
    }
}

TEST(render_judge, an_unchanged_texture_scores_low_where_a_detail_is_placed) {
    QuadSetup q;
    q.sources[0] = test::solid_image(256, 256, 120, 120, 120, 255, 3);
    Projector proj(q.model, q.box);
    std::vector<LinearImage> lin{to_linear(q.sources[0], true)};
    const LinearImage d = to_linear(bold_detail(256), true, true);
    for (const View& v : judge_views(q.box, texel_density(q.model, proj))) {
        const ViewGeometry g = prepare_view(q.model, lin, proj, v);
        const Render ref = render_reference(g, d);
        const Score unchanged = score(g, ref, render_textures(g, q.model, lin));
        const std::vector<Image> baked = point_bake(q.model, q.sources, proj, d);
        const Score point = score(g, ref, render_textures(g, q.model, {to_linear(baked[0], true)}));
        EXPECT_LT(unchanged.psnr, 15.0) << v.name;
        EXPECT_GT(unchanged.bad_share, 0.5) << v.name;
        EXPECT_GT(point.psnr, 20.0) << v.name;
        EXPECT_GT(point.psnr, unchanged.psnr + 10.0) << v.name;
        EXPECT_LT(point.bad_share, 0.1) << v.name;
    }
}

TEST(render_judge, projector_stamps_the_first_facing_surface_inside_the_box_only) {
    // A back quad at z = 0 and a front quad at z = 0.05 over its left half (x < 0).
    Primitive back = test::unit_quad(0.0f), front;
    test::add_quad(front, {-0.5f, -0.5f, 0.05f}, {0, -0.5f, 0.05f}, {-0.5f, 0.5f, 0.05f},
                   {0, 0.5f, 0.05f}, {0, 1}, {0.5f, 1}, {0, 0}, {0.5f, 0});
    const Model model = model_from_scene(test::scene_of({back, front}, 64, 64));
    Projector proj(model, test::box_at({0, 0, 0}, {1, 1, 0.2f}));
    EXPECT_FALSE(proj.stamps({-0.25f, 0.1f, 0}, 0));  // hidden behind the front quad
    EXPECT_TRUE(proj.stamps({0.25f, 0.1f, 0}, 0));    // beside it
    EXPECT_TRUE(proj.stamps({-0.25f, 0.1f, 0.05f}, 2));
    // A box whose front face lies between the quads: the front quad is outside, hides nothing.
    Projector shallow(model, test::box_at({0, 0, 0}, {1, 1, 0.06f}));
    EXPECT_TRUE(shallow.stamps({-0.25f, 0.1f, 0}, 0));
    // A slanted occluder over the left half that leaves the box through its front face (box
    // depth 0.2, so z <= 0.1 is inside): z = 0.02 at x = -0.5 rising to 0.3 at x = 0. It hides
    // x = -0.4 (there at z = 0.076, inside the box) but not x = -0.1 (there at z = 0.244).
    Primitive slant;
    test::add_quad(slant, {-0.5f, -0.5f, 0.02f}, {0, -0.5f, 0.3f}, {-0.5f, 0.5f, 0.02f},
                   {0, 0.5f, 0.3f}, {0, 1}, {0.5f, 1}, {0, 0}, {0.5f, 0});
    const Model sm = model_from_scene(test::scene_of({test::unit_quad(0.0f), slant}, 64, 64));
    Projector sp(sm, test::box_at({0, 0, 0}, {1, 1, 0.2f}));
    EXPECT_FALSE(sp.stamps({-0.4f, 0.1f, 0}, 0));
    EXPECT_TRUE(sp.stamps({-0.1f, 0.1f, 0}, 0));
    // Facing away: the box turned half a turn about Y.
    Projector behind(model, test::box_at({0, 0, 0}, {1, 1, 0.2f}, glm::angleAxis(glm::pi<float>(), glm::vec3(0, 1, 0))));
    EXPECT_FALSE(behind.stamps({0.25f, 0.1f, 0}, 0));
    // Outside the box's side.
    EXPECT_FALSE(Projector(model, test::box_at({0.5f, 0, 0}, {0.4f, 1, 0.2f})).stamps({0.25f, 0.1f, 0}, 0));
}

TEST(render_judge, a_texel_stamped_for_one_place_is_foreign_to_another_that_shares_it) {
    // Two quads on one picture (identity UVs), the second 2 units to the right, outside the box.
    Primitive a = test::unit_quad(0.0f), b;
    test::add_quad(b, {1.5f, -0.5f, 0}, {2.5f, -0.5f, 0}, {1.5f, 0.5f, 0}, {2.5f, 0.5f, 0},
                   {0, 1}, {1, 1}, {0, 0}, {1, 0});
    const Model model = model_from_scene(test::scene_of({a, b}, 32, 32));
    Projector proj(model, test::box_at({0, 0, 0}, {1, 1, 0.2f}));
    const StampedTexels stamped(model, proj);
    EXPECT_EQ(stamped.stamped(), 32u * 32u);
    EXPECT_EQ(stamped.contested(), 0u);
    for (const glm::vec2 uv : {glm::vec2(0.3f, 0.6f), glm::vec2(0.02f, 0.98f)}) {
        const int ta = uv.x + (1 - uv.y) < 1 ? 0 : 1;  // (a, b, c) holds u + (1 - v) < 1
        EXPECT_FALSE(stamped.foreign(ta, uv));
        EXPECT_TRUE(stamped.foreign(ta + 2, uv));
    }
    // Both quads inside one box: every texel claimed by two places.
    Projector both(model, test::box_at({1, 0, 0}, {3.2f, 1, 0.2f}));
    EXPECT_EQ(StampedTexels(model, both).contested(), 32u * 32u);
}

TEST(render_judge, texel_density_and_views_follow_the_box) {
    QuadSetup q;
    Projector proj(q.model, q.box);
    EXPECT_NEAR(texel_density(q.model, proj), 256.0f, 1e-3f);
    // The same texture on a quad twice the size: half the texels per unit.
    Primitive big;
    test::add_quad(big, {-1, -1, 0}, {1, -1, 0}, {-1, 1, 0}, {1, 1, 0}, {0, 1}, {1, 1}, {0, 0},
                   {1, 0});
    const Model bm = model_from_scene(test::scene_of({big}, 256, 256));
    EXPECT_NEAR(texel_density(bm, Projector(bm, test::box_at({0, 0, 0}, {2, 2, 0.2f}))), 128.0f,
                1e-3f);
    const std::vector<View> v = judge_views(test::box_at({0, 0, 0}, {1, 0.5f, 0.2f}), 100.0f);
    ASSERT_EQ(v.size(), 3u);
    EXPECT_EQ(v[0].width, 100);
    EXPECT_EQ(v[0].height, 50);
    // Turned 35 degrees about X: the outline's height is h cos 35 + d sin 35 = 0.5243.
    EXPECT_EQ(v[1].width, 100);
    EXPECT_EQ(v[1].height, static_cast<int>(std::ceil(100.0 * (0.5 * std::cos(0.6108652) + 0.2 * std::sin(0.6108652)))));
    EXPECT_EQ(v[2].height, 50);
    EXPECT_EQ(v[2].width, static_cast<int>(std::ceil(100.0 * (1.0 * std::cos(0.6108652) + 0.2 * std::sin(0.6108652)))));
}

}  // namespace
}  // namespace texstitch
