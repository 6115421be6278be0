// The wrap projection through the whole pipeline (Stitcher::apply with projection = Wrap), on
// hand-built meshes whose texels can be traced back analytically: each texel centre's uv is
// inverted by the mesh's own formula to its surface point, and where the detail must land there
// (arc length, great-circle distance, in-plane coordinates) is computed here, never by the code
// under test.
#include "wrap_projection.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "support/scenes.h"
#include "texstitch/stitch.h"

namespace texstitch {
namespace {

using test::box_at;
using test::layer;

constexpr double kPi = 3.14159265358979323846;

StitchOptions wrap_options() {
    StitchOptions o;
    o.projection = Projection::Wrap;
    return o;
}

void add_triangle(Primitive& p, glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec2 ua, glm::vec2 ub,
                  glm::vec2 uc) {
    if (p.uv_sets.empty()) p.uv_sets.resize(1);
    const auto base = static_cast<std::uint32_t>(p.positions.size());
    p.positions.insert(p.positions.end(), {a, b, c});
    p.uv_sets[0].insert(p.uv_sets[0].end(), {ua, ub, uc});
    p.indices.insert(p.indices.end(), {base, base + 1, base + 2});
}

// ---------------------------------------------------------------------------------------------
// The cylinder of radius r around +Y, y in [-height/2, height/2], as two UV islands split at the
// seam phi = seam (phi = atan2(x, z), 0 faces +Z) and at seam + pi behind. Island k holds
// phi in [phi0, phi0 + pi] and lands in the texture at uv = origin + a * arc + b * up, where
// a = (phi - phi0) / pi and b = 0.5 - y / height are its parameters in [0, 1]. The islands'
// vertices are split along both seams, as a glTF exporter splits them.
struct Island {
    double phi0;
    glm::dvec2 origin, arc, up;
    // The island parameters (a, b) of texture point uv (the 2x2 system inverted).
    glm::dvec2 params(glm::dvec2 uv) const {
        const glm::dvec2 d = uv - origin;
        const double det = arc.x * up.y - arc.y * up.x;
        return {(d.x * up.y - d.y * up.x) / det, (arc.x * d.y - arc.y * d.x) / det};
    }
};

Primitive split_cylinder(double r, double height, const Island (&islands)[2], int segments,
                         int rows) {
    Primitive p;
    p.name = "cylinder";
    p.uv_sets.resize(1);
    for (const Island& is : islands) {
        const auto base = static_cast<std::uint32_t>(p.positions.size());
        for (int k = 0; k <= segments; ++k) {
            const double a = static_cast<double>(k) / segments;
            const double phi = is.phi0 + a * kPi;
            for (int j = 0; j <= rows; ++j) {
                const double b = static_cast<double>(j) / rows;
                const double y = (0.5 - b) * height;
                p.positions.push_back(
                    glm::vec3(glm::dvec3(r * std::sin(phi), y, r * std::cos(phi))));
                p.normals.push_back(glm::vec3(glm::dvec3(std::sin(phi), 0.0, std::cos(phi))));
                p.uv_sets[0].push_back(glm::vec2(is.origin + a * is.arc + b * is.up));
            }
        }
        for (int k = 0; k < segments; ++k) {
            for (int j = 0; j < rows; ++j) {
                // lo/hi in phi, bottom (larger j) / top: outward is (lo_bottom, hi_bottom, lo_top).
                const auto v = [&](int kk, int jj) {
                    return base + static_cast<std::uint32_t>(kk * (rows + 1) + jj);
                };
                const std::uint32_t a = v(k, j + 1), b = v(k + 1, j + 1), c = v(k, j),
                                    d = v(k + 1, j);
                p.indices.insert(p.indices.end(), {a, b, c, c, b, d});
            }
        }
    }
    return p;
}

// A detail of `lines` evenly spaced vertical lines (line i centred at s = (i + 0.5) / lines,
// `line_px` wide) in red on black, opaque; line i's green is line_green(i), so a mirrored stamp
// shows the lines in the wrong order.
int line_green(int i) {
    return 20 + 25 * i;
}
Image line_detail(int width, int height, int lines, int line_px) {
    Image img = test::solid_image(width, height, 0, 0, 0, 255);
    for (int i = 0; i < lines; ++i) {
        const double centre = (i + 0.5) / lines * width;
        for (int x = 0; x < width; ++x) {
            if (std::fabs(x + 0.5 - centre) > 0.5 * line_px) continue;
            for (int y = 0; y < height; ++y) {
                std::uint8_t* px = img.pixels.data() + (static_cast<std::size_t>(y) * width + x) * 4;
                px[0] = 255;
                px[1] = static_cast<std::uint8_t>(line_green(i));
            }
        }
    }
    return img;
}

struct LineSample {
    double x;          // arc length from the anchor's meridian, signed (+ towards +X)
    double y;          // height
    double weight;     // arc length the texel spans
    int island;
    const std::uint8_t* texel;
};

// Every texel whose centre lies inside an island, with its arc length and height.
std::vector<LineSample> cylinder_samples(const Image& img, const Island (&islands)[2], double r,
                                         double height, const glm::dvec2& anchor_arc_per_texel) {
    std::vector<LineSample> out;
    for (int j = 0; j < img.height; ++j) {
        for (int i = 0; i < img.width; ++i) {
            const glm::dvec2 uv((i + 0.5) / img.width, (j + 0.5) / img.height);
            for (int k = 0; k < 2; ++k) {
                const glm::dvec2 ab = islands[k].params(uv);
                if (ab.x < 0.0 || ab.x > 1.0 || ab.y < 0.0 || ab.y > 1.0) continue;
                double phi = islands[k].phi0 + ab.x * kPi;
                phi = std::remainder(phi, 2.0 * kPi);
                out.push_back({r * phi, (0.5 - ab.y) * height, anchor_arc_per_texel[k], k,
                               test::u8_at(img, i, j)});
            }
        }
    }
    return out;
}

// Line i's position: the centroid of red (linear light) over the samples within half a spacing
// of `expected`, per island (weight 0: none there).
struct Centroid {
    double x[2] = {0, 0};
    double weight[2] = {0, 0};
    int peak_green[2] = {-1, -1};
};
Centroid line_centroid(const std::vector<LineSample>& samples, double expected, double half_window,
                       double half_height) {
    Centroid c;
    double sum[2] = {0, 0}, peak[2] = {0, 0};
    for (const LineSample& s : samples) {
        if (std::fabs(s.x - expected) > half_window || std::fabs(s.y) > half_height) continue;
        const double red = test::decode_srgb8(s.texel[0]);
        sum[s.island] += red * s.weight * s.x;
        c.weight[s.island] += red * s.weight;
        if (red > peak[s.island]) {
            peak[s.island] = red;
            c.peak_green[s.island] = s.texel[1];
        }
    }
    for (int k = 0; k < 2; ++k)
        if (c.weight[k] > 0) c.x[k] = sum[k] / c.weight[k];
    return c;
}

// A cylinder of radius 1 with a UV seam at 22.5 degrees, inside the wrapped region: island 0
// (phi from -157.5 to 22.5 degrees) upright, island 1 (22.5 to 202.5) turned 90 degrees and at 0.7
// of island 0's texel density. Nine evenly spaced lines wrapped over 0.9 x half the circumference
// from the anchor at phi = 0: line i must sit at arc length (s_i - 0.5) w on the surface.
TEST(wrap_projection, cylinder_puts_every_line_at_its_arc_length_on_both_islands_of_a_seam) {
    const double r = 1.0, height = 2.0, seam = kPi / 8.0;
    const Island islands[2] = {
        {seam - kPi, {0.02, 0.05}, {0.5, 0.0}, {0.0, 0.3}},
        {seam, {0.85, 0.05}, {0.0, 0.35}, {-0.21, 0.0}},  // +90 degrees: not mirrored
    };
    const int W = 1024, H = 1024, segments = 128, rows = 8;
    Scene scene = test::scene_of({split_cylinder(r, height, islands, segments, rows)}, W, H);
    Stitcher stitcher(scene);
    const double w = 0.9 * kPi * r;  // the detail's width on the surface
    const int lines = 9, detail_w = 720, line_px = 8;
    const Image detail_image = line_detail(detail_w, 32, lines, line_px);
    DetailPyramid d;
    ASSERT_EQ(prepare_detail(detail_image, true, &d), "");
    // Box: w wide, 1 high, its depth from z = 0.05 to 1.05 (the surface up to 87 degrees round).
    const Box box = box_at({0.0f, 0.0f, 0.55f}, {static_cast<float>(w), 1.0f, 1.0f});
    const Image blue = test::solid_image(W, H, 0, 0, 255);
    // Arc length per texel step along each island's arc direction.
    const glm::dvec2 arc_per_texel(kPi / (0.5 * W), kPi / (0.35 * H));
    const double texel = std::max(arc_per_texel.x, arc_per_texel.y);
    const double spacing = w / lines;

    for (Projection mode : {Projection::Wrap, Projection::Box}) {
        std::vector<Image> images{blue};
        StitchOptions o;
        o.projection = mode;
        o.padding = 0;
        const StackReport rep = stitcher.apply(images, {layer(d, box, o)});
        ASSERT_EQ(rep.stitches[0].status, StitchStatus::Stamped) << rep.stitches[0].error;
        const std::vector<LineSample> samples =
            cylinder_samples(images[0], islands, r, height, arc_per_texel);
        if (mode == Projection::Box) {
            // The contrast, printed: box mode puts line i at the arc of box x_i, asin(x_i / r),
            // and loses the lines beyond the silhouette.
            for (int i = 0; i < lines; ++i) {
                const double x_i = ((i + 0.5) / lines - 0.5) * w;
                if (std::fabs(x_i) >= r) {
                    std::printf("box mode: line %d beyond the silhouette, missing (wrap: arc %+.3f)\n",
                                i, x_i);
                    continue;
                }
                const Centroid c =
                    line_centroid(samples, r * std::asin(x_i / r), 0.25 * spacing, 0.4);
                const int k = c.weight[0] >= c.weight[1] ? 0 : 1;
                std::printf("box mode: line %d at arc %+.3f (wrap: %+.3f, %.2fx)\n", i, c.x[k], x_i,
                            x_i != 0.0 ? c.x[k] / x_i : 1.0);
            }
            continue;
        }
        int per_island[2] = {0, 0};
        for (int i = 0; i < lines; ++i) {
            const double x_i = ((i + 0.5) / lines - 0.5) * w;
            const Centroid c = line_centroid(samples, x_i, 0.5 * spacing, 0.4);
            ASSERT_GT(c.weight[0] + c.weight[1], 0.0) << "line " << i << " is missing";
            for (int k = 0; k < 2; ++k) {
                if (c.weight[k] < 0.5 * (c.weight[0] + c.weight[1])) continue;
                ++per_island[k];
                EXPECT_LT(std::fabs(c.x[k] - x_i), 0.005 * w)
                    << "line " << i << " on island " << k << " at arc " << c.x[k] << ", not "
                    << x_i;
                // Unmirrored: the line found there is line i.
                EXPECT_NEAR(c.peak_green[k], line_green(i), 6) << "line " << i << " island " << k;
            }
        }
        EXPECT_GE(per_island[0], 2);
        EXPECT_GE(per_island[1], 2);
        // Nothing beyond the width; everything within it (inside the box's height) stamped.
        for (const LineSample& s : samples) {
            if (std::fabs(s.x) > 0.5 * w + 2.0 * texel) {
                ASSERT_TRUE(s.texel[0] == 0 && s.texel[1] == 0 && s.texel[2] == 255)
                    << "stamped at arc " << s.x << ", beyond the detail's half width " << 0.5 * w;
            } else if (std::fabs(s.x) < 0.5 * w - 2.0 * texel && std::fabs(s.y) < 0.45) {
                ASSERT_LT(s.texel[2], 8) << "not stamped at arc " << s.x << ", height " << s.y;
            }
        }
    }
}

// ---------------------------------------------------------------------------------------------
// A sphere of radius R, latitude-longitude: phi = atan2(x, z) in [-pi, pi) (seam at the back),
// theta the latitude, u = (phi + pi) / (2 pi), v = 0.5 - theta / pi. Poles left open (no
// degenerate fans; they lie outside the box).
Primitive lat_long_sphere(double R, int segments, int rings) {
    Primitive p;
    p.name = "sphere";
    p.uv_sets.resize(1);
    const auto vertex = [&](int k, int j) {
        return static_cast<std::uint32_t>(j * (segments + 1) + k);
    };
    for (int j = 0; j <= rings; ++j) {
        const double theta = kPi / 2 - kPi * j / rings;
        for (int k = 0; k <= segments; ++k) {
            const double phi = -kPi + 2.0 * kPi * k / segments;
            const glm::dvec3 n(std::cos(theta) * std::sin(phi), std::sin(theta),
                               std::cos(theta) * std::cos(phi));
            p.positions.push_back(glm::vec3(R * n));
            p.normals.push_back(glm::vec3(n));
            p.uv_sets[0].push_back(glm::vec2(static_cast<float>(k) / segments,
                                             static_cast<float>(j) / rings));
        }
    }
    for (int j = 1; j + 1 < rings; ++j) {  // skip the rings touching the poles
        for (int k = 0; k < segments; ++k) {
            const std::uint32_t a = vertex(k, j + 1), b = vertex(k + 1, j + 1), c = vertex(k, j),
                                d = vertex(k + 1, j);
            p.indices.insert(p.indices.end(), {a, b, c, c, b, d});
        }
    }
    return p;
}

Image float_image(int w, int h) {
    Image img;
    img.width = w;
    img.height = h;
    img.channels = 4;
    img.type = PixelType::F32;
    img.encoding = Encoding::Linear;
    img.pixels.assign(static_cast<std::size_t>(w) * h * 4 * sizeof(float), 0);
    return img;
}

// The detail is a gradient (red = s, green = t), so each stamped texel says where in the detail
// it read: (x, y) = ((s - 0.5) w, (0.5 - t) h). On the sphere that must be the geodesic polar
// coordinates of the texel's point around the anchor (0, 0, R): distance R * angle, direction
// that of the point's projection onto the tangent plane, whose X is box X.
TEST(wrap_projection, sphere_puts_each_texel_at_its_geodesic_distance_within_1_percent_to_60_deg) {
    const double R = 2.0;
    const int W = 1024, H = 512;
    Scene scene = test::scene_of({lat_long_sphere(R, 256, 128)}, W, H);
    Stitcher stitcher(scene);
    const double w = 2.6 * R;
    const Image detail_image = test::gradient_image(256, 256);
    DetailPyramid d;
    ASSERT_EQ(prepare_detail(detail_image, true, &d), "");
    const Box box = box_at({0.0f, 0.0f, static_cast<float>(0.7 * R)},
                           {static_cast<float>(w), static_cast<float>(w),
                            static_cast<float>(0.8 * R)});
    std::vector<Image> images{float_image(W, H)};
    const StackReport rep = stitcher.apply(images, {layer(d, box, wrap_options())});
    ASSERT_EQ(rep.stitches[0].status, StitchStatus::Stamped) << rep.stitches[0].error;
    std::size_t checked = 0;
    double worst = 0.0;
    for (int j = 0; j < H; ++j) {
        for (int i = 0; i < W; ++i) {
            const double u = (i + 0.5) / W, v = (j + 0.5) / H;
            const double phi = 2.0 * kPi * u - kPi, theta = kPi / 2 - kPi * v;
            const glm::dvec3 p = R * glm::dvec3(std::cos(theta) * std::sin(phi), std::sin(theta),
                                                std::cos(theta) * std::cos(phi));
            const double angle = std::acos(std::clamp(p.z / R, -1.0, 1.0));
            if (angle > kPi / 3) continue;
            const float s = test::f32_at(images[0], i, j, 0), t = test::f32_at(images[0], i, j, 1);
            ASSERT_TRUE(s != 0.0f || t != 0.0f) << "texel " << i << ", " << j << " not stamped";
            const glm::dvec2 xy((s - 0.5) * w, (0.5 - t) * w);
            const double dist = R * angle;
            const double plane = std::hypot(p.x, p.y);
            const glm::dvec2 expected =
                plane > 0 ? glm::dvec2(p.x, p.y) / plane * dist : glm::dvec2(0.0);
            // 1 % of the distance; within 10 degrees of the anchor 1 % of 10 degrees' arc.
            const double tolerance = 0.01 * std::max(dist, R * kPi / 18);
            const double err = glm::length(xy - expected);
            worst = std::max(worst, err / std::max(dist, R * kPi / 18));
            ASSERT_LT(err, tolerance) << "texel " << i << ", " << j << " at " << angle * 180 / kPi
                                      << " degrees: (" << xy.x << ", " << xy.y << "), not ("
                                      << expected.x << ", " << expected.y << ")";
            ++checked;
        }
    }
    EXPECT_GT(checked, 20000u);
    std::printf("sphere: %zu texels to 60 degrees, worst error %.3f %% of the distance\n", checked,
                100.0 * worst);
}

// ---------------------------------------------------------------------------------------------
// A plane, faced squarely by a box turned 25 degrees about its Z: lengths along the surface are
// the box's own, so wrap and box mode must agree texel for texel (the coordinates differ only by
// float rounding, which may flip a byte's rounding).
Primitive grid_plane(int n) {
    Primitive p;
    p.name = "plane";
    const auto at = [&](int i, int j) {
        return glm::vec3(-1.0f + 2.0f * i / n, -1.0f + 2.0f * j / n, 0.0f);
    };
    const auto uv = [](glm::vec3 q) { return glm::vec2((q.x + 1.0f) / 2.0f, (1.0f - q.y) / 2.0f); };
    for (int j = 0; j < n; ++j) {
        for (int i = 0; i < n; ++i) {
            test::add_quad(p, at(i, j), at(i + 1, j), at(i, j + 1), at(i + 1, j + 1), uv(at(i, j)),
                           uv(at(i + 1, j)), uv(at(i, j + 1)), uv(at(i + 1, j + 1)));
        }
    }
    return p;
}

TEST(wrap_projection, plane_equals_box_mode_texel_for_texel) {
    Scene scene = test::scene_of({grid_plane(16)}, 256, 256);
    Stitcher stitcher(scene);
    const Image detail_image = test::random_image(64, 48, 11);
    DetailPyramid d;
    ASSERT_EQ(prepare_detail(detail_image, true, &d), "");
    const Box box = box_at({0.1f, -0.05f, 0.0f}, {1.2f, 0.8f, 0.2f},
                           glm::angleAxis(glm::radians(25.0f), glm::vec3(0, 0, 1)));
    const Image source = test::solid_image(256, 256, 40, 80, 120);
    std::vector<Image> boxed{source}, wrapped{source};
    const StackReport rb = stitcher.apply(boxed, {layer(d, box)});
    const StackReport rw = stitcher.apply(wrapped, {layer(d, box, wrap_options())});
    ASSERT_EQ(rw.stitches[0].status, StitchStatus::Stamped) << rw.stitches[0].error;
    EXPECT_GT(rw.stitches[0].texels_written, 10000u);
    EXPECT_NEAR(static_cast<double>(rw.stitches[0].texels_written),
                static_cast<double>(rb.stitches[0].texels_written), 4.0);
    EXPECT_LE(test::max_byte_difference(boxed[0], wrapped[0]), 1);
    EXPECT_GT(test::max_byte_difference(source, wrapped[0]), 50);  // it did stamp
    // No folds and no disconnected parts on a plane. (Other warnings may differ: a face that
    // only touches the box's edge writes its one texel or not by the same float rounding.)
    for (const Warning& wn : rw.stitches[0].warnings) {
        EXPECT_NE(wn.kind, WarningKind::WrapFolded) << wn.message;
        EXPECT_NE(wn.kind, WarningKind::WrapDisconnected) << wn.message;
    }
}

// ---------------------------------------------------------------------------------------------
// A damaged plane: a hole, a fin on an interior edge (a non-manifold edge of three triangles),
// degenerate triangles (collinear, a repeated corner, a non-finite corner), and a loose quad
// floating inside the box, each with texels of its own. The stitch must not crash, must stamp the
// plane round the hole, leave the loose quad alone, and say so.
TEST(wrap_projection, holes_fins_degenerate_and_loose_parts_stamp_the_plane_and_warn) {
    const int n = 12;
    Primitive plane;
    plane.name = "plane";
    const auto at = [&](int i, int j) {
        return glm::vec3(-1.0f + 2.0f * i / n, -1.0f + 2.0f * j / n, 0.0f);
    };
    // The plane uses the left 0.8 of the texture: u = (x + 1) / 2.5, v = (1 - y) / 2.
    const auto uv = [](glm::vec3 q) { return glm::vec2((q.x + 1.0f) / 2.5f, (1.0f - q.y) / 2.0f); };
    for (int j = 0; j < n; ++j) {
        for (int i = 0; i < n; ++i) {
            if (i == 8 && j == 7) continue;  // the hole, right of and above the anchor
            test::add_quad(plane, at(i, j), at(i + 1, j), at(i, j + 1), at(i + 1, j + 1),
                           uv(at(i, j)), uv(at(i + 1, j)), uv(at(i, j + 1)), uv(at(i + 1, j + 1)));
        }
    }
    const glm::vec3 fa = at(3, 4), fb = at(4, 4);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    Primitive damage;  // fin, degenerate triangles: in the right strip of the texture
    damage.name = "damage";
    add_triangle(damage, fa, fb, 0.5f * (fa + fb) + glm::vec3(0, 0.02f, 0.15f), {0.82f, 0.05f},
                 {0.98f, 0.05f}, {0.9f, 0.2f});
    add_triangle(damage, fa, fb, 0.5f * (fa + fb), {0.82f, 0.25f}, {0.98f, 0.25f}, {0.9f, 0.4f});
    add_triangle(damage, fa, fa, fb, {0.82f, 0.45f}, {0.98f, 0.45f}, {0.9f, 0.6f});
    add_triangle(damage, {nan, 0, 0}, at(1, 1), at(2, 1), {0.82f, 0.65f}, {0.98f, 0.65f},
                 {0.9f, 0.7f});
    Primitive loose;  // floating at z = 0.1 inside the box, up right
    loose.name = "loose";
    test::add_quad(loose, {0.5f, 0.5f, 0.1f}, {0.7f, 0.5f, 0.1f}, {0.5f, 0.7f, 0.1f},
                   {0.7f, 0.7f, 0.1f}, {0.82f, 0.75f}, {0.98f, 0.75f}, {0.82f, 0.95f},
                   {0.98f, 0.95f});
    Scene scene = test::scene_of({plane, damage, loose}, 200, 160);
    Stitcher stitcher(scene);
    DetailPyramid d;
    ASSERT_EQ(prepare_detail(test::solid_image(32, 32, 250, 250, 250), true, &d), "");
    const Image source = test::solid_image(200, 160, 10, 10, 10);
    std::vector<Image> images{source};
    StitchOptions o = wrap_options();
    o.padding = 0;  // so the hole's texels stay as they were
    const StackReport rep =
        stitcher.apply(images, {layer(d, box_at({0.0f, 0.0f, 0.0f}, {1.8f, 1.8f, 0.4f}), o)});
    const StitchReport& r = rep.stitches[0];
    ASSERT_EQ(r.status, StitchStatus::Stamped) << r.error;
    const Warning* apart = nullptr;
    for (const Warning& wn : r.warnings)
        if (wn.kind == WarningKind::WrapDisconnected) apart = &wn;
    ASSERT_NE(apart, nullptr) << "no warning for the loose quad";
    EXPECT_EQ(apart->message,
              "2 faces inside the box are not connected to the surface under the anchor and "
              "cannot be wrapped");
    ASSERT_EQ(apart->face_count, 2u);
    EXPECT_EQ(apart->faces[0].primitive, 2u);
    EXPECT_NEAR(apart->where.x, 0.6f, 1e-4f);
    EXPECT_NEAR(apart->where.z, 0.1f, 1e-4f);
    // The loose quad's texels are untouched; the plane's inside the box (away from the hole and
    // the fin's edge) are stamped, the hole's stay as they were.
    const auto texel_at = [&](glm::vec2 uv) {
        return test::u8_at(images[0], static_cast<int>(uv.x * 200), static_cast<int>(uv.y * 160));
    };
    EXPECT_EQ(texel_at({0.9f, 0.85f})[0], 10);
    EXPECT_GT(texel_at(uv({-0.6f, -0.6f, 0.0f}))[0], 240);
    EXPECT_GT(texel_at(uv({0.2f, 0.7f, 0.0f}))[0], 240);
    const glm::vec3 hole_centre = 0.5f * (at(8, 7) + at(9, 8));
    EXPECT_EQ(texel_at(uv(hole_centre))[0], 10);  // no face there
    for (const Warning& wn : r.warnings) std::printf("warning: %s\n", wn.message.c_str());
}

// A box whose anchor ray meets nothing: nothing to wrap round, said as such, nothing written.
TEST(wrap_projection, a_box_whose_anchor_ray_misses_the_surface_stamps_nothing_and_says_why) {
    Scene scene = test::scene_of({grid_plane(4)}, 64, 64);
    Stitcher stitcher(scene);
    DetailPyramid d;
    ASSERT_EQ(prepare_detail(test::solid_image(8, 8, 255, 0, 0), true, &d), "");
    const Image source = test::solid_image(64, 64, 10, 10, 10);
    std::vector<Image> images{source};
    // Over the plane's corner, its front-face centre beyond the plane's edge.
    const StackReport rep = stitcher.apply(
        images, {layer(d, box_at({1.2f, 1.2f, 0.0f}, {1.0f, 1.0f, 0.2f}), wrap_options())});
    const StitchReport& r = rep.stitches[0];
    EXPECT_EQ(r.status, StitchStatus::NothingHit);
    ASSERT_EQ(r.warnings.size(), 1u);
    EXPECT_NE(r.warnings[0].message.find("nothing to wrap round"), std::string::npos);
    EXPECT_EQ(test::max_byte_difference(source, images[0]), 0);
}

}  // namespace
}  // namespace texstitch
