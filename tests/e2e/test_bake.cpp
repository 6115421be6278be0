// End-to-end bakes of the real models in ../shared/assets. Each bake is checked by rendering the
// stitched model from the projector with the CPU renderer in tests/support and comparing what a
// viewer sees with the detail:
//   - PSNR of the visible, projector-facing pixels against the detail, and
//   - no crack: with a flat detail, every visible surface inside the box shows the detail colour
//     under bilinear sampling, so no original texel shows through along a UV seam.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>

#include "bake.h"
#include "support/cpu_render.h"
#include "support/scenes.h"
#include "support/temp_dir.h"
#include "texstitch/io/files.h"

namespace texstitch {
namespace {

struct Baked {
    app::BakeResult result;
    std::vector<Image> sources;  // decoded source textures (used ones)
    std::vector<Image> baked;    // decoded outputs, or the source where nothing changed
    std::string error;
};

Baked bake_one(const test::TempDir& out, const std::string& model, const std::string& detail,
               const Box& box, StitchOptions options = {}) {
    io::Project project;
    project.directory = "/";
    project.model = test::asset(model);
    io::ProjectStitch s;
    s.name = "e2e";
    s.detail = detail.rfind('/', 0) == 0 ? detail : test::asset(detail);
    s.box = box;
    s.options = options;
    project.stitches.push_back(s);
    Baked b;
    app::BakeOptions bo;
    bo.out_dir = out.path();
    app::ExitCode code;
    b.error = app::bake(project, bo, &b.result, &code);
    if (!b.error.empty()) return b;
    const io::Model& m = b.result.model;
    b.sources.resize(m.images.size());
    b.baked.resize(m.images.size());
    for (std::size_t i = 0; i < m.images.size(); ++i) {
        if (!m.images[i].used) continue;
        io::ImageFileInfo info;
        const std::string e =
            m.images[i].path.empty()
                ? io::read_image(m.images[i].embedded, m.images[i].name, &b.sources[i], &info)
                : io::read_image(m.images[i].path, &b.sources[i], &info);
        EXPECT_EQ(e, "");
        b.baked[i] = b.sources[i];
        const std::string out_path = out.file(m.images[i].name);
        if (std::filesystem::exists(out_path)) {
            EXPECT_EQ(io::read_image(out_path, &b.baked[i], &info), "");
        }
    }
    return b;
}

// Pixels a viewer at the projector sees on stamped surface: hit, facing the projector by more
// than `min_facing`, inside the box's depth, and not on a silhouette (all 8 neighbours hit at a
// similar depth).
std::vector<bool> visible_mask(const test::Render& r, const Box& box, float min_facing) {
    const int W = r.colour.width, H = r.colour.height;
    std::vector<bool> mask(static_cast<std::size_t>(W) * H, false);
    const float half_d = box.size.z * 0.5f;
    const float step = 2.0f * box.size.x / static_cast<float>(W);
    for (int y = 1; y + 1 < H; ++y) {
        for (int x = 1; x + 1 < W; ++x) {
            const std::size_t i = static_cast<std::size_t>(y) * W + x;
            if (r.triangle[i] < 0 || r.facing[i] < min_facing ||
                std::fabs(r.depth[i]) > half_d * 0.98f)
                continue;
            bool edge = false;
            for (int dy = -1; dy <= 1 && !edge; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const std::size_t j = static_cast<std::size_t>(y + dy) * W + (x + dx);
                    if (r.triangle[j] < 0 || std::fabs(r.depth[j] - r.depth[i]) > step * 4.0f ||
                        std::fabs(r.depth[j]) > half_d)
                        edge = true;
                }
            mask[i] = !edge;
        }
    }
    return mask;
}

// The detail box-filtered to w x h, for comparing with a render at that size; `opaque` marks the
// pixels whose every source pixel is fully opaque.
Image shrink_detail(const Image& d, int w, int h, std::vector<bool>* opaque) {
    Image out = test::solid_image(w, h, 0, 0, 0);
    opaque->assign(static_cast<std::size_t>(w) * h, true);
    const int fx = d.width / w, fy = d.height / h;
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            double acc[3] = {0, 0, 0};
            for (int sy = 0; sy < fy; ++sy)
                for (int sx = 0; sx < fx; ++sx) {
                    const std::uint8_t* p =
                        d.pixels.data() +
                        (static_cast<std::size_t>(y * fy + sy) * d.width + (x * fx + sx)) *
                            d.channels;
                    for (int c = 0; c < 3; ++c)
                        acc[c] +=
                            static_cast<double>(test::decode_srgb8(p[std::min(c, d.channels - 1)]));
                    if (d.channels == 4 && p[3] != 255)
                        (*opaque)[static_cast<std::size_t>(y) * w + x] = false;
                }
            for (int c = 0; c < 3; ++c) {
                const double l = acc[c] / (fx * fy);
                const double e =
                    l <= 0.0031308 ? l * 12.92 : 1.055 * std::pow(l, 1.0 / 2.4) - 0.055;
                out.pixels[(static_cast<std::size_t>(y) * w + x) * 4 + c] =
                    static_cast<std::uint8_t>(std::lround(e * 255.0));
            }
        }
    }
    return out;
}

struct PsnrCase {
    const char* model;
    Box box;
    int resolution;      // render size across the box: at most the texture's density there
    double min_psnr_db;  // measured value minus a margin, see the comment at each case
};

// The rose (1024 x 1024, soft alpha edges) stamped on curved real surfaces and viewed from the
// projector. Only opaque detail pixels on surfaces facing the projector within 60 degrees count.
TEST(e2e, stamped_rose_reproduces_the_detail_seen_from_the_projector) {
    const PsnrCase cases[] = {
        // Measured (anti-aliased render, see below) with the filters sharp / box / mipmap (1.0) /
        // point: 42.6 / 46.7 / 42.0 / 44.3 dB. The bottle's 2048 texture is 2.8x coarser than the
        // rose.
        {"WaterBottle/glTF/WaterBottle.gltf", test::box_at({0, 0, 0.06f}, {0.08f, 0.08f, 0.06f}),
         128, 40.0},
        // 38.1 / 43.2 / 40.2 / 37.3 dB on the chest, neck and arms (1024 texture).
        {"CesiumMan/glTF/CesiumMan.gltf", test::box_at({0, 1.1f, 0.15f}, {0.3f, 0.3f, 0.3f}), 64,
         35.0},
        // 43.5 / 49.1 / 45.7 / 45.8 dB: the Avocado's skin, 2048 texture, organic curvature.
        {"Avocado/glTF/Avocado.gltf", test::box_at({0, 0.03f, 0.02f}, {0.02f, 0.02f, 0.03f}), 128,
         40.0},
    };
    Image rose;
    io::ImageFileInfo info;
    ASSERT_EQ(io::read_image(test::asset("details/tattoo_rose.png"), &rose, &info), "");
    for (const PsnrCase& c : cases) {
        test::TempDir out;
        Baked b = bake_one(out, c.model, "details/tattoo_rose.png", c.box);
        ASSERT_EQ(b.error, "") << c.model;
        ASSERT_FALSE(b.result.outputs.empty()) << c.model;
        // Rendered 4 x 4 times finer and averaged in linear light, as a renderer's anti-aliasing
        // would: a render coarser than the texture that samples each pixel once aliases, and then
        // measures the aliasing, not the stitch.
        constexpr int kSuper = 4;
        test::OrthoView view;
        view.frame = c.box;
        view.width = view.height = c.resolution * kSuper;
        const test::Render fine =
            test::render_ortho(b.result.model.scene, b.baked, Channel::BaseColor, view);
        const std::vector<bool> fine_mask = visible_mask(fine, c.box, 0.5f);
        Image colour = test::solid_image(c.resolution, c.resolution, 0, 0, 0);
        std::vector<bool> mask(static_cast<std::size_t>(c.resolution) * c.resolution, true);
        for (int y = 0; y < c.resolution; ++y) {
            for (int x = 0; x < c.resolution; ++x) {
                double acc[3] = {0, 0, 0};
                for (int sy = 0; sy < kSuper; ++sy)
                    for (int sx = 0; sx < kSuper; ++sx) {
                        const std::size_t fi =
                            static_cast<std::size_t>(y * kSuper + sy) * view.width + x * kSuper + sx;
                        if (!fine_mask[fi]) mask[static_cast<std::size_t>(y) * c.resolution + x] = false;
                        for (int ch = 0; ch < 3; ++ch)
                            acc[ch] += test::decode_srgb8(fine.colour.pixels[fi * 4 + ch]);
                    }
                for (int ch = 0; ch < 3; ++ch) {
                    const double l = acc[ch] / (kSuper * kSuper);
                    const double e =
                        l <= 0.0031308 ? l * 12.92 : 1.055 * std::pow(l, 1.0 / 2.4) - 0.055;
                    colour.pixels[(static_cast<std::size_t>(y) * c.resolution + x) * 4 + ch] =
                        static_cast<std::uint8_t>(std::lround(e * 255.0));
                }
            }
        }
        std::vector<bool> opaque;
        const Image expected = shrink_detail(rose, c.resolution, c.resolution, &opaque);
        std::size_t n = 0;
        for (std::size_t i = 0; i < mask.size(); ++i) {
            mask[i] = mask[i] && opaque[i];
            n += mask[i];
        }
        ASSERT_GT(n, static_cast<std::size_t>(c.resolution * c.resolution / 8)) << c.model;
        const double db = test::psnr(colour, expected, mask);
        EXPECT_GE(db, c.min_psnr_db) << c.model << " over " << n << " pixels";
        std::printf("[ psnr     ] %s: %.1f dB over %zu pixels\n", c.model, db, n);
    }
}

// A flat red detail over regions crossing many UV seams. Rendered from the projector with
// bilinear sampling, every visible stamped surface must be exactly red: one original texel read
// across a seam would show. The helmet has 482 islands and 3501 seam edges. This checks the
// stitcher's own output; re-encoding a JPEG target is a separate, lossy step.
TEST(e2e, no_crack_along_seams_on_real_models) {
    struct Case {
        const char* model;
        Box box;
        int resolution;
    } cases[] = {
        {"DamagedHelmet/glTF/DamagedHelmet.gltf",
         test::box_at({0.3f, 0.2f, 0.6f}, {0.7f, 0.7f, 0.6f}), 256},
        {"CesiumMan/glTF/CesiumMan.gltf", test::box_at({0, 1.0f, 0.15f}, {0.6f, 0.6f, 0.4f}), 256},
        {"WaterBottle/glTF/WaterBottle.gltf", test::box_at({0, 0, 0.06f}, {0.12f, 0.28f, 0.06f}),
         256},
        {"Avocado/glTF/Avocado.gltf", test::box_at({0, 0.03f, 0.02f}, {0.05f, 0.07f, 0.03f}), 256},
        {"Duck/Duck.glb", test::box_at({0.1f, 0.9f, 0.5f}, {1.6f, 1.6f, 0.8f}), 256},
    };
    DetailPyramid red;
    ASSERT_EQ(prepare_detail(test::solid_image(32, 32, 255, 0, 0), true, &red), "");
    for (const Case& c : cases) {
        io::Model m;
        ASSERT_EQ(io::load_model(test::asset(c.model), &m), "");
        std::vector<Image> images(m.images.size());
        for (std::size_t i = 0; i < m.images.size(); ++i) {
            if (!m.images[i].used) continue;
            io::ImageFileInfo info;
            ASSERT_EQ(
                m.images[i].path.empty()
                    ? io::read_image(m.images[i].embedded, m.images[i].name, &images[i], &info)
                    : io::read_image(m.images[i].path, &images[i], &info),
                "");
        }
        Stitcher stitcher(m.scene);
        StitchOptions o;
        o.occlusion = std::getenv("TEXSTITCH_NO_OCC") == nullptr;
        const StackReport report = stitcher.apply(images, {test::layer(red, c.box, o)});
        ASSERT_GT(report.stitches[0].texels_written, 1000u) << c.model;
        test::OrthoView view;
        view.frame = c.box;
        view.width = view.height = c.resolution;
        const test::Render r = test::render_ortho(m.scene, images, Channel::BaseColor, view);
        // Surfaces within 70 degrees of the projector: nearer the silhouette the facing rule itself
        // ends the stamp, and bilinear sampling there meets unstamped back faces. Away from the
        // box's own faces (3% of its width, 10% of its depth), where the stamp ends by design.
        Box inner = c.box;
        inner.size.z *= 0.8f;
        std::vector<bool> mask = visible_mask(r, inner, 0.35f);
        const int border = c.resolution * 3 / 100;
        for (int y = 0; y < c.resolution; ++y)
            for (int x = 0; x < c.resolution; ++x)
                if (x < border || y < border || x >= c.resolution - border ||
                    y >= c.resolution - border)
                    mask[static_cast<std::size_t>(y) * c.resolution + x] = false;
        std::size_t n = 0, cracks = 0;
        for (std::size_t i = 0; i < mask.size(); ++i) {
            if (!mask[i]) continue;
            ++n;
            const std::uint8_t* p = r.colour.pixels.data() + i * 4;
            if (p[0] < 250 || p[1] > 5 || p[2] > 5) ++cracks;
        }
        ASSERT_GT(n, 1000u) << c.model;
        if (const char* dump = std::getenv("TEXSTITCH_DUMP_DIR")) {
            Image marked = r.colour;
            for (std::size_t i = 0; i < mask.size(); ++i) {
                const std::uint8_t* p = r.colour.pixels.data() + i * 4;
                if (mask[i] && (p[0] < 250 || p[1] > 5 || p[2] > 5)) {
                    marked.pixels[i * 4] = 0;
                    marked.pixels[i * 4 + 1] = 255;
                    marked.pixels[i * 4 + 2] = 255;
                }
            }
            io::ImageFileInfo png;
            png.file_type = "uint8";
            io::write_image_atomic(std::string(dump) + "/crack_" + io::file_name(c.model) + ".png",
                                   marked, png);
        }
        EXPECT_LE(cracks, n / 10000)
            << c.model << ": " << cracks << " of " << n << " visible pixels show the original";
    }
}

TEST(e2e, texels_outside_the_stamp_and_its_padding_stay_byte_identical) {
    test::TempDir out;
    Baked b = bake_one(out, "CesiumMan/glTF/CesiumMan.gltf", "details/orientation_F.png",
                       test::box_at({0, 1.1f, 0.15f}, {0.3f, 0.3f, 0.3f}));
    ASSERT_EQ(b.error, "");
    // CesiumMan's texture is a JPEG: re-encoding changes every block, so compare a PNG target:
    // the Avocado's base colour.
    test::TempDir out2;
    Baked a = bake_one(out2, "Avocado/glTF/Avocado.gltf", "details/orientation_F.png",
                       test::box_at({0, 0.03f, 0.02f}, {0.02f, 0.02f, 0.03f}));
    ASSERT_EQ(a.error, "");
    ASSERT_EQ(a.result.outputs.size(), 1u);
    const int image = a.result.outputs[0].image;
    const Image& src = a.sources[static_cast<std::size_t>(image)];
    const Image& dst = a.baked[static_cast<std::size_t>(image)];
    ASSERT_EQ(src.pixels.size(), dst.pixels.size());
    std::size_t differing = 0;
    const std::size_t px = pixel_bytes(src);
    for (std::size_t i = 0; i < src.pixels.size(); i += px)
        differing += std::memcmp(&src.pixels[i], &dst.pixels[i], px) != 0;
    const std::size_t changed =
        a.result.report.stitches[0].texels_written + a.result.report.texels_padded;
    EXPECT_GT(differing, 1000u);
    EXPECT_LE(differing, changed);
}

TEST(e2e, mirrored_models_warn_where_the_detail_will_appear_too) {
    // The helmet mirrors exactly across x = -0.0025: a stamp on its right side (+X) also shows on
    // the left; the warning must point there.
    test::TempDir out;
    const glm::quat facing_x = glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 1, 0));
    Baked b =
        bake_one(out, "DamagedHelmet/glTF-Binary/DamagedHelmet.glb", "details/orientation_F.png",
                 test::box_at({0.8f, 0.1f, 0.0f}, {0.5f, 0.5f, 0.6f}, facing_x));
    ASSERT_EQ(b.error, "");
    const StitchReport& r = b.result.report.stitches[0];
    ASSERT_GT(r.texels_written, 1000u);
    const Warning* shared = nullptr;
    for (const Warning& w : r.warnings)
        if (w.kind == WarningKind::SharedTexels) shared = &w;
    ASSERT_NE(shared, nullptr);
    EXPECT_LT(shared->where.x, -0.3f) << shared->message;
    EXPECT_GT(shared->face_count, 50u);
    // The embedded JPEG stays a JPEG, under a name of its own.
    ASSERT_EQ(b.result.outputs.size(), 1u);
    EXPECT_EQ(io::file_name(b.result.outputs[0].path), "DamagedHelmet_image0.jpg");
    io::ImageFileInfo info;
    ASSERT_EQ(io::read_image_info(b.result.outputs[0].path, &info), "");
    EXPECT_EQ(info.format, "jpeg");
    EXPECT_EQ(info.channels, 3);

    // CesiumMan's UVs are unique: no such warning.
    test::TempDir out2;
    Baked c = bake_one(out2, "CesiumMan/glTF/CesiumMan.gltf", "details/orientation_F.png",
                       test::box_at({0, 1.1f, 0.15f}, {0.3f, 0.3f, 0.3f}));
    ASSERT_EQ(c.error, "");
    for (const Warning& w : c.result.report.stitches[0].warnings)
        EXPECT_NE(w.kind, WarningKind::SharedTexels) << w.message;

    // BoxTextured: every face samples the whole texture, so a stamp on one face shows on all six.
    test::TempDir out3;
    Baked box = bake_one(out3, "BoxTextured/BoxTextured.gltf", "details/orientation_F.png",
                         test::box_at({0, 0, 0.5f}, {1.0f, 1.0f, 0.2f}));
    ASSERT_EQ(box.error, "");
    shared = nullptr;
    for (const Warning& w : box.result.report.stitches[0].warnings)
        if (w.kind == WarningKind::SharedTexels) shared = &w;
    ASSERT_NE(shared, nullptr);
    EXPECT_EQ(shared->face_count, 10u) << shared->message;
}

TEST(e2e, opacity_zero_and_a_missed_box_write_nothing) {
    test::TempDir out;
    StitchOptions zero;
    zero.opacity = 0.0f;
    Baked b = bake_one(out, "Duck/Duck.glb", "details/orientation_F.png",
                       test::box_at({0.1f, 0.9f, 0.5f}, {0.5f, 0.5f, 0.8f}), zero);
    ASSERT_EQ(b.error, "");
    EXPECT_TRUE(b.result.outputs.empty());
    b = bake_one(out, "Duck/Duck.glb", "details/orientation_F.png",
                 test::box_at({10, 10, 10}, {0.5f, 0.5f, 0.8f}));
    ASSERT_EQ(b.error, "");
    EXPECT_TRUE(b.result.outputs.empty());
    EXPECT_TRUE(out.files().empty());
}

}  // namespace
}  // namespace texstitch
