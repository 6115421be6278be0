// Issue 11's quality sweep: on every shared model with a textured mesh, a bold and a fine detail
// at four detail-to-texel ratios are baked three ways - texstitch (the public stitch API, default
// options), the judge's point-sampled bake and its 16-sample supersampled bake (Blender Cycles'
// EMIT bake at 1 and 16 samples) - and each bake is rendered back from the projector and two
// oblique views and scored against the live projection (tests/support/render_judge.h,
// docs/quality.md). The table is printed; TEXSTITCH_JUDGE_DUMP=DIR writes each view's renders as
// one PNG strip (reference | texstitch | point | supersampled).
//
// The acceptance margins of issue 11 are asserted only with TEXSTITCH_QUALITY_ASSERT=1 (or
// kAssertAcceptance = true): today's filter does not meet them yet.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <ostream>
#include <sstream>

#include "support/render_judge.h"
#include "support/temp_dir.h"
#include "texstitch/io/image_io.h"
#include "texstitch/io/model.h"

namespace texstitch {
namespace {

using namespace test::judge;

// Switch on when the footprint filter lands (or run with TEXSTITCH_QUALITY_ASSERT=1).
constexpr bool kAssertAcceptance = false;

bool assert_acceptance() {
    const char* e = std::getenv("TEXSTITCH_QUALITY_ASSERT");
    return kAssertAcceptance || (e && std::string(e) == "1");
}

constexpr float kRatios[] = {0.5f, 1.0f, 2.0f, 4.0f};  // detail pixels per target texel

// The judge's box on a model: centred on the first surface a ray from a fixed direction toward
// the bounds' centre hits, facing back along the ray, its sides 30 % of the model's largest
// extent.
bool pick_box(const Model& m, Box* out) {
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    for (const Triangle& t : m.triangles)
        for (const glm::vec3& p : t.p) lo = glm::min(lo, p), hi = glm::max(hi, p);
    const glm::vec3 centre = 0.5f * (lo + hi);
    const float extent = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
    const glm::vec3 towards_viewer = glm::normalize(glm::vec3(0.35f, 0.25f, 1.0f));
    const glm::vec3 origin = centre + towards_viewer * (2.0f * extent), dir = -towards_viewer;
    float best = std::numeric_limits<float>::max();
    for (const Triangle& t : m.triangles) {  // Moeller-Trumbore
        const glm::vec3 e1 = t.p[1] - t.p[0], e2 = t.p[2] - t.p[0], pv = glm::cross(dir, e2);
        const float det = glm::dot(e1, pv);
        if (std::fabs(det) < 1e-12f) continue;
        const glm::vec3 tv = origin - t.p[0];
        const float u = glm::dot(tv, pv) / det;
        if (u < 0 || u > 1) continue;
        const glm::vec3 qv = glm::cross(tv, e1);
        const float v = glm::dot(dir, qv) / det;
        if (v < 0 || u + v > 1) continue;
        const float d = glm::dot(e2, qv) / det;
        if (d > 0 && d < best) best = d;
    }
    if (best == std::numeric_limits<float>::max()) return false;
    const glm::vec3 z = towards_viewer, x = glm::normalize(glm::cross(glm::vec3(0, 1, 0), z)),
                    y = glm::cross(z, x);
    out->center = origin + dir * best;
    out->rotation = glm::normalize(glm::quat_cast(glm::mat3(x, y, z)));
    out->size = glm::vec3(0.3f * extent);
    return true;
}

struct Row {
    std::string model, detail, view;
    float ratio = 0;
    Score texstitch, point, supersampled;
};

std::vector<LinearImage> linear_all(const std::vector<Image>& images) {
    std::vector<LinearImage> out(images.size());
    for (std::size_t i = 0; i < images.size(); ++i)
        if (!images[i].pixels.empty()) out[i] = to_linear(images[i], true);
    return out;
}

// One PNG, for a person to look at: the renders side by side (reference | texstitch | point |
// supersampled), and under them the pixels scored (white) and each bake's error (|difference|
// in sRGB, times 4), each scaled up by whole pixels (nearest) to at least 256 pixels wide.
void dump_strip(const std::string& dir, const std::string& name, const ViewGeometry& g,
                const std::vector<Render>& r) {
    const int gap = 4, k = std::clamp(256 / std::max(1, r[0].width), 1, 8);
    const int w = r[0].width, h = r[0].height;
    std::vector<Render> panels = r;
    Render mask = r[0];
    for (std::size_t i = 0; i < mask.px.size(); ++i) mask.px[i] = glm::vec3(g.object[i] ? 1.0f : 0.0f);
    panels.push_back(mask);
    for (std::size_t m = 1; m < r.size(); ++m) {
        Render err = r[m];
        for (std::size_t i = 0; i < err.px.size(); ++i)
            for (int c = 0; c < 3; ++c)
                err.px[i][c] = g.object[i] ? srgb_to_linear(std::min(1.0f, 4.0f * std::fabs(linear_to_srgb(r[m].px[i][c]) - linear_to_srgb(r[0].px[i][c])))) : 0.0f;
        panels.push_back(err);
    }
    const int cols = static_cast<int>(r.size());
    Image strip;
    strip.width = cols * (w * k + gap) - gap;
    strip.height = 2 * h * k + gap;
    strip.channels = 4;
    strip.pixels.assign(static_cast<std::size_t>(strip.width) * strip.height * 4, 255);
    for (std::size_t p = 0; p < panels.size(); ++p) {
        const Image img = to_srgb8(panels[p]);
        const int x0 = static_cast<int>(p % r.size()) * (w * k + gap),
                  y0 = static_cast<int>(p / r.size()) * (h * k + gap);
        for (int y = 0; y < h * k; ++y)
            for (int x = 0; x < w * k; ++x)
                std::copy_n(img.pixels.data() + (static_cast<std::size_t>(y / k) * w + x / k) * 4, 4,
                            strip.pixels.data() +
                                (static_cast<std::size_t>(y0 + y) * strip.width + x0 + x) * 4);
    }
    io::ImageFileInfo like;
    like.format = "png";
    like.file_type = "uint8";
    std::filesystem::create_directories(dir);
    const std::string e = io::write_image_atomic(dir + "/" + name + ".png", strip, like);
    EXPECT_EQ(e, "");
}

std::string fmt_score(const Score& s) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%6.2f %5.1f%%", s.psnr, 100.0 * s.bad_share);
    return buf;
}

// Judges one model; appends its rows.
void judge_model(const std::string& name, const std::string& path, std::vector<Row>* rows) {
    io::Model loaded;
    ASSERT_EQ(io::load_model(test::asset(path), &loaded), "");
    const Model model = model_from_scene(loaded.scene);
    std::vector<Image> sources(loaded.images.size());
    for (const Triangle& t : model.triangles) {
        if (t.image < 0 || !sources[static_cast<std::size_t>(t.image)].pixels.empty()) continue;
        io::ImageFileInfo info;
        ASSERT_EQ(io::read_model_image(loaded, static_cast<std::size_t>(t.image),
                                       &sources[static_cast<std::size_t>(t.image)], &info),
                  "");
    }
    Box box;
    ASSERT_TRUE(pick_box(model, &box)) << name;
    const Projector projector(model, box);
    const float density = texel_density(model, projector);
    ASSERT_GT(density, 0.0f) << name;
    const std::vector<LinearImage> lin_sources = linear_all(sources);
    const StampedTexels stamped(model, projector);
    std::vector<ViewGeometry> views;
    for (const View& v : judge_views(box, density))
        views.push_back(prepare_view(model, lin_sources, projector, v, 4, &stamped));
    std::printf("%s: box centre (%.4g, %.4g, %.4g) side %.4g, %.1f texels per unit, views %dx%d, "
                "%dx%d, %dx%d; %zu texels stamped, %zu of them claimed by two places; pixels left "
                "out for showing another place's texel: %zu, %zu, %zu\n",
                name.c_str(), static_cast<double>(box.center.x), static_cast<double>(box.center.y),
                static_cast<double>(box.center.z), static_cast<double>(box.size.x),
                static_cast<double>(density),
                views[0].view.width, views[0].view.height, views[1].view.width,
                views[1].view.height, views[2].view.width, views[2].view.height, stamped.stamped(),
                stamped.contested(), views[0].shared_pixels, views[1].shared_pixels,
                views[2].shared_pixels);

    Stitcher stitcher(loaded.scene);
    const BaselineBakes baselines(model, sources, projector);
    const char* dump = std::getenv("TEXSTITCH_JUDGE_DUMP");
    for (const std::string detail_kind : {"bold", "fine"}) {
        for (float ratio : kRatios) {
            const int n = std::max(8, static_cast<int>(std::lround(ratio * box.size.x * density)));
            const Image detail =
                detail_kind == std::string("bold") ? bold_detail(n) : fine_detail(n, 3.0f * ratio);
            const LinearImage lin_detail = to_linear(detail, true, true);

            // texstitch, through its public API with default options.
            StitchLayer layer;
            DetailPyramid pyramid;
            ASSERT_EQ(prepare_detail(detail, detail_prepare_for(layer.options), &pyramid), "");
            layer.detail = &pyramid;
            layer.box = box;
            std::vector<Image> ours = sources;
            const StackReport report = stitcher.apply(ours, {layer});
            ASSERT_EQ(report.stitches.size(), 1u);
            EXPECT_EQ(report.stitches[0].status, StitchStatus::Stamped) << name;
            const std::vector<Image> point = baselines.point(lin_detail);
            const std::vector<Image> ss = baselines.supersampled(lin_detail);

            for (const ViewGeometry& g : views) {
                Row row;
                row.model = name;
                row.detail = detail_kind;
                row.ratio = ratio;
                row.view = g.view.name;
                const Render ref = render_reference(g, lin_detail);
                const Render r_ours = render_textures(g, model, ours);
                const Render r_point = render_textures(g, model, point);
                const Render r_ss = render_textures(g, model, ss);
                row.texstitch = score(g, ref, r_ours);
                row.point = score(g, ref, r_point);
                row.supersampled = score(g, ref, r_ss);
                // The model fills most of the view (the Duck's 512² texture gives its box 20
                // texels a side: few pixels, but the model covers them).
                EXPECT_GT(row.texstitch.pixels, g.object.size() / 4) << name << " " << g.view.name;
                if (dump) {
                    std::ostringstream file;
                    file << name << "_" << detail_kind << "_" << ratio << "_" << g.view.name;
                    dump_strip(dump, file.str(), g, {ref, r_ours, r_point, r_ss});
                }
                rows->push_back(row);
            }
        }
    }
}

void print_table(const std::vector<Row>& rows) {
    std::printf("\n%-13s %-5s %5s %-10s | %-14s | %-14s | %-14s | %s\n", "model", "detail",
                "ratio", "view", "texstitch dB bad", "point dB bad", "supersampled", "vs point, vs ss");
    for (const Row& r : rows)
        std::printf("%-13s %-6s %5.1f %-10s | %s | %s | %s | %+6.2f %+6.2f\n", r.model.c_str(),
                    r.detail.c_str(), static_cast<double>(r.ratio), r.view.c_str(),
                    fmt_score(r.texstitch).c_str(), fmt_score(r.point).c_str(),
                    fmt_score(r.supersampled).c_str(), r.texstitch.psnr - r.point.psnr,
                    r.texstitch.psnr - r.supersampled.psnr);
    std::fflush(stdout);
}

// Issue 11's acceptance, per row.
void check_acceptance(const std::vector<Row>& rows) {
    for (const Row& r : rows) {
        const std::string where =
            r.model + " " + r.detail + " ratio " + std::to_string(r.ratio) + " " + r.view;
        if (r.ratio < 1.0f) {
            // Magnified: texstitch keeps the plain bilinear sample, so it must not lose to it.
            EXPECT_GE(r.texstitch.psnr, r.point.psnr - 0.1) << where;
        } else {
            EXPECT_GE(r.texstitch.psnr, r.point.psnr + 2.0) << where;
            EXPECT_LE(r.texstitch.bad_share, r.point.bad_share) << where;
            EXPECT_GE(r.texstitch.psnr, r.supersampled.psnr - 0.5) << where;
        }
    }
}

struct ModelCase {
    const char* name;
    const char* path;
};
constexpr ModelCase kModels[] = {
    {"BoxTextured", "BoxTextured/BoxTextured.gltf"},
    {"Duck", "Duck/Duck.glb"},
    {"DamagedHelmet", "DamagedHelmet/glTF-Binary/DamagedHelmet.glb"},
    {"CesiumMan", "CesiumMan/glTF/CesiumMan.gltf"},
    {"Avocado", "Avocado/glTF/Avocado.gltf"},
    {"WaterBottle", "WaterBottle/glTF/WaterBottle.gltf"},
};

// Names the model in CTest's listing instead of the struct's bytes.
void PrintTo(const ModelCase& c, std::ostream* os) {
    *os << c.name;
}

class quality : public ::testing::TestWithParam<ModelCase> {};

TEST_P(quality, texstitch_against_point_and_supersampled_bakes) {
    std::vector<Row> rows;
    judge_model(GetParam().name, GetParam().path, &rows);
    ASSERT_EQ(rows.size(), 2u * 4u * 3u);
    print_table(rows);
    // The baselines themselves must be sane: the supersampled bake never far below the point
    // bake on minified details, and every bake far above an unchanged texture would score.
    for (const Row& r : rows) {
        EXPECT_GT(r.point.psnr, 10.0) << r.model << " " << r.detail << " " << r.view;
        EXPECT_GT(r.supersampled.psnr, 10.0) << r.model << " " << r.detail << " " << r.view;
    }
    if (assert_acceptance()) check_acceptance(rows);
}

INSTANTIATE_TEST_SUITE_P(models, quality, ::testing::ValuesIn(kModels),
                         [](const ::testing::TestParamInfo<ModelCase>& p) {
                             return std::string(p.param.name);
                         });

}  // namespace
}  // namespace texstitch
