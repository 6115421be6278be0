// End-to-end bakes of the real models in ../shared/assets. Each bake is checked by rendering the
// stitched model from the projector with the CPU renderer in tests/support and comparing what a
// viewer sees with the detail:
//   - PSNR of the visible, projector-facing pixels against the detail, and
//   - no crack: with a flat detail, every visible surface inside the box shows the detail colour
//     under bilinear sampling, so no original texel shows through along a UV seam.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <tuple>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>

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
        // Measured 33.9 dB: the bottle's 2048 texture is 2.8x coarser than the rose.
        {"WaterBottle/glTF/WaterBottle.gltf", test::box_at({0, 0, 0.06f}, {0.08f, 0.08f, 0.06f}),
         128, 30.0},
        // Measured 31.5 dB on the chest, neck and arms (1024 texture).
        {"CesiumMan/glTF/CesiumMan.gltf", test::box_at({0, 1.1f, 0.15f}, {0.3f, 0.3f, 0.3f}), 64,
         28.0},
        // Measured 35.0 dB: the Avocado's skin, 2048 texture, organic curvature.
        {"Avocado/glTF/Avocado.gltf", test::box_at({0, 0.03f, 0.02f}, {0.02f, 0.02f, 0.03f}), 128,
         30.0},
    };
    Image rose;
    io::ImageFileInfo info;
    ASSERT_EQ(io::read_image(test::asset("details/tattoo_rose.png"), &rose, &info), "");
    for (const PsnrCase& c : cases) {
        test::TempDir out;
        Baked b = bake_one(out, c.model, "details/tattoo_rose.png", c.box);
        ASSERT_EQ(b.error, "") << c.model;
        ASSERT_FALSE(b.result.outputs.empty()) << c.model;
        test::OrthoView view;
        view.frame = c.box;
        view.width = view.height = c.resolution;
        const test::Render r =
            test::render_ortho(b.result.model.scene, b.baked, Channel::BaseColor, view);
        std::vector<bool> opaque;
        const Image expected = shrink_detail(rose, c.resolution, c.resolution, &opaque);
        std::vector<bool> mask = visible_mask(r, c.box, 0.5f);
        std::size_t n = 0;
        for (std::size_t i = 0; i < mask.size(); ++i) {
            mask[i] = mask[i] && opaque[i];
            n += mask[i];
        }
        ASSERT_GT(n, static_cast<std::size_t>(c.resolution * c.resolution / 8)) << c.model;
        const double db = test::psnr(r.colour, expected, mask);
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

// ---------------------------------------------------------------------------------------------
// Which texels may a stamp change? An independent answer, written here from the contract
// (docs/stitch-contract.md) and never calling the stitch module: the faces that overlap the box
// (a triangle clipped against the box's six planes), that face the projector (geometric normal .
// box +Z > 0) and are the first surface along the projection ray, rasterised in UV at texel
// centres and grown by the seam padding into the gutter.
namespace ref {

struct BoxSpace {
    glm::dvec3 centre;
    glm::dquat to_local;  // scene -> box axes
    glm::dvec3 half;
    glm::dvec3 local(const glm::vec3& p) const {
        return to_local * (glm::dvec3(p) - centre);
    }
};

BoxSpace box_space(const Box& b) {
    BoxSpace s;
    s.centre = glm::dvec3(b.center);
    s.to_local = glm::inverse(glm::dquat(b.rotation));
    s.half = glm::dvec3(b.size) * 0.5;
    return s;
}

// Does the box-space triangle reach into the box [-half, half]? Sutherland-Hodgman clipping of
// the triangle against each of the six planes; something left over means it does.
bool overlaps_box(const glm::dvec3 tri[3], const glm::dvec3& half) {
    std::vector<glm::dvec3> poly(tri, tri + 3), next;
    for (int axis = 0; axis < 3; ++axis) {
        for (double side : {-1.0, 1.0}) {
            next.clear();
            // inside: side * p[axis] <= half[axis]
            for (std::size_t k = 0; k < poly.size(); ++k) {
                const glm::dvec3& a = poly[k];
                const glm::dvec3& b = poly[(k + 1) % poly.size()];
                const double da = side * a[axis] - half[axis];
                const double db = side * b[axis] - half[axis];
                if (da <= 0) next.push_back(a);
                if ((da < 0 && db > 0) || (da > 0 && db < 0))
                    next.push_back(a + (b - a) * (da / (da - db)));
            }
            poly.swap(next);
            if (poly.empty()) return false;
        }
    }
    return true;
}

bool inside_box(const glm::dvec3& p, const glm::dvec3& half) {
    return std::fabs(p.x) <= half.x && std::fabs(p.y) <= half.y && std::fabs(p.z) <= half.z;
}

int wrap_texel(int i, int n, Wrap w) {
    if (w == Wrap::ClampToEdge) return i >= 0 && i < n ? i : -1;
    if (w == Wrap::Repeat) return ((i % n) + n) % n;
    const int m = ((i % (2 * n)) + 2 * n) % (2 * n);  // mirrored repeat: period 2n
    return m < n ? m : 2 * n - 1 - m;
}

// Barycentrics of point q in 2D triangle t (w0 for t[0]); false for a degenerate triangle.
bool barycentric(const glm::dvec2 t[3], const glm::dvec2& q, double w[3]) {
    const double area = (t[1].x - t[0].x) * (t[2].y - t[0].y) - (t[2].x - t[0].x) * (t[1].y - t[0].y);
    if (!(std::fabs(area) > 1e-12)) return false;
    w[0] = ((t[1].x - q.x) * (t[2].y - q.y) - (t[2].x - q.x) * (t[1].y - q.y)) / area;
    w[1] = ((t[2].x - q.x) * (t[0].y - q.y) - (t[0].x - q.x) * (t[2].y - q.y)) / area;
    w[2] = 1.0 - w[0] - w[1];
    return true;
}

// Barycentrics of the point of triangle t nearest to q (Euclidean).
void nearest_point(const glm::dvec2 t[3], const glm::dvec2& q, double w[3]) {
    double best = 1e300;
    for (int k = 0; k < 3; ++k) {
        const int a = (k + 1) % 3, b = (k + 2) % 3;
        const glm::dvec2 e = t[b] - t[a];
        const double len2 = glm::dot(e, e);
        const double u = len2 > 0 ? std::clamp(glm::dot(q - t[a], e) / len2, 0.0, 1.0) : 0.0;
        const glm::dvec2 d = q - (t[a] + u * e);
        if (glm::dot(d, d) < best) {
            best = glm::dot(d, d);
            w[k] = 0;
            w[a] = 1 - u;
            w[b] = u;
        }
    }
}

// Does the axis-aligned square of half-width r around c meet triangle t? (Separating axes: the
// square's two and the triangle's three edge normals.)
bool square_meets_triangle(const glm::dvec2& c, double r, const glm::dvec2 t[3]) {
    for (int axis = 0; axis < 2; ++axis) {
        const double lo = std::min({t[0][axis], t[1][axis], t[2][axis]});
        const double hi = std::max({t[0][axis], t[1][axis], t[2][axis]});
        if (hi < c[axis] - r || lo > c[axis] + r) return false;
    }
    for (int k = 0; k < 3; ++k) {
        const glm::dvec2 e = t[(k + 1) % 3] - t[k];
        const glm::dvec2 n(-e.y, e.x);
        double lo = 1e300, hi = -1e300;
        for (int v = 0; v < 3; ++v) {
            lo = std::min(lo, glm::dot(n, t[v]));
            hi = std::max(hi, glm::dot(n, t[v]));
        }
        const double cn = glm::dot(n, c), ext = r * (std::fabs(n.x) + std::fabs(n.y));
        if (hi < cn - ext || lo > cn + ext) return false;
    }
    return true;
}

struct Face {
    glm::dvec3 box[3];  // corners in box space
    glm::dvec2 uv[3];   // corners in unwrapped texel units (uv * size)
    glm::dvec3 normal;  // geometric normal, box space (not normalised)
    int image = -1;     // base-colour image, or -1
    Wrap wrap_s = Wrap::Repeat, wrap_t = Wrap::Repeat;
};

// Every triangle of the scene in box space, with its base-colour UVs in texel units.
std::vector<Face> faces_of(const Scene& scene, const BoxSpace& space) {
    std::vector<Face> out;
    for (const Primitive& prim : scene.primitives) {
        const TextureBinding* bind = nullptr;
        if (prim.material >= 0) {
            const TextureBinding& b =
                scene.materials[static_cast<std::size_t>(prim.material)]
                    .channels[static_cast<int>(Channel::BaseColor)];
            if (b.image >= 0 && static_cast<std::size_t>(b.uv_set) < prim.uv_sets.size())
                bind = &b;
        }
        for (std::size_t t = 0; t + 2 < prim.indices.size(); t += 3) {
            Face f;
            for (int k = 0; k < 3; ++k) f.box[k] = space.local(prim.positions[prim.indices[t + k]]);
            f.normal = glm::cross(f.box[1] - f.box[0], f.box[2] - f.box[0]);
            if (bind) {
                const ImageSize size = scene.image_sizes[static_cast<std::size_t>(bind->image)];
                f.image = bind->image;
                f.wrap_s = bind->wrap_s;
                f.wrap_t = bind->wrap_t;
                for (int k = 0; k < 3; ++k) {
                    const glm::vec2 uv =
                        prim.uv_sets[static_cast<std::size_t>(bind->uv_set)][prim.indices[t + k]];
                    const glm::vec3 m = bind->uv_transform * glm::vec3(uv, 1.0f);
                    f.uv[k] = glm::dvec2(m.x * size.width, m.y * size.height);
                }
            }
            out.push_back(f);
        }
    }
    return out;
}

// The nearest surface along the projection ray through box point (x, y): the highest box z of
// any triangle that overlaps the box, where that triangle is inside the box; -inf if none.
class FrontSurface {
  public:
    FrontSurface(const std::vector<const Face*>& occluders, const glm::dvec3& half)
        : half_(half), faces_(occluders), bins_(kBins * kBins) {
        for (std::size_t i = 0; i < faces_.size(); ++i) {
            const Face& f = *faces_[i];
            int lo[2], hi[2];
            for (int a = 0; a < 2; ++a) {
                const double mn = std::min({f.box[0][a], f.box[1][a], f.box[2][a]});
                const double mx = std::max({f.box[0][a], f.box[1][a], f.box[2][a]});
                lo[a] = bin(mn, a);
                hi[a] = bin(mx, a);
            }
            for (int y = lo[1]; y <= hi[1]; ++y)
                for (int x = lo[0]; x <= hi[0]; ++x)
                    bins_[static_cast<std::size_t>(y) * kBins + x].push_back(i);
        }
        // Edges keyed by their corners (exact positions, in either order).
        struct Use {
            int count = 0, facing = 0;
            bool cut = false;
            glm::dvec3 a, b;
        };
        std::map<std::array<double, 6>, Use> uses;
        for (const Face* f : faces_) {
            const bool cut = std::max({std::fabs(f->box[0].z), std::fabs(f->box[1].z),
                                       std::fabs(f->box[2].z)}) > half_.z;
            for (int k = 0; k < 3; ++k) {
                glm::dvec3 a = f->box[k], b = f->box[(k + 1) % 3];
                if (std::tie(b.x, b.y, b.z) < std::tie(a.x, a.y, a.z)) std::swap(a, b);
                Use& u = uses[{a.x, a.y, a.z, b.x, b.y, b.z}];
                ++u.count;
                u.facing += f->normal.z > 0 ? 1 : 0;
                u.cut |= cut;
                u.a = a;
                u.b = b;
            }
        }
        edge_bins_.resize(kBins * kBins);
        for (const auto& [key, u] : uses) {
            if (u.count == 2 && (u.facing == 0 || u.facing == 2) && !u.cut) continue;
            edges_.push_back({u.a, u.b});
            for (int y = bin(std::min(u.a.y, u.b.y), 1); y <= bin(std::max(u.a.y, u.b.y), 1); ++y)
                for (int x = bin(std::min(u.a.x, u.b.x), 0); x <= bin(std::max(u.a.x, u.b.x), 0);
                     ++x)
                    edge_bins_[static_cast<std::size_t>(y) * kBins + x].push_back(edges_.size() - 1);
        }
    }
    // Is there an outline edge of the surfaces in front, higher than z, within r of (x, y)?
    // Outline edges are where rays can pass between occluders: open edges (used by one
    // triangle), edges between a triangle facing the projector and one facing away, and every
    // edge of a triangle the box's depth cuts. Anywhere else the occluders join without a gap.
    bool outline_near(double x, double y, double r, double z) const {
        for (int by = bin(y - r, 1); by <= bin(y + r, 1); ++by)
            for (int bx = bin(x - r, 0); bx <= bin(x + r, 0); ++bx)
                for (std::size_t e : edge_bins_[static_cast<std::size_t>(by) * kBins + bx]) {
                    const Edge& g = edges_[e];
                    if (!(std::max(g.a.z, g.b.z) > z)) continue;
                    const glm::dvec2 a(g.a), d = glm::dvec2(g.b) - a, q(x, y);
                    const double len2 = glm::dot(d, d);
                    const double u = len2 > 0 ? std::clamp(glm::dot(q - a, d) / len2, 0.0, 1.0) : 0.0;
                    const glm::dvec2 off = q - (a + u * d);
                    if (std::max(std::fabs(off.x), std::fabs(off.y)) <= r) return true;
                }
        return false;
    }
    double at(double x, double y) const {
        x = std::clamp(x, -half_.x, half_.x);
        y = std::clamp(y, -half_.y, half_.y);
        double best = -std::numeric_limits<double>::infinity();
        for (std::size_t i : bins_[static_cast<std::size_t>(bin(y, 1)) * kBins + bin(x, 0)]) {
            const Face& f = *faces_[i];
            const glm::dvec2 t[3] = {glm::dvec2(f.box[0]), glm::dvec2(f.box[1]),
                                     glm::dvec2(f.box[2])};
            double w[3];
            if (!barycentric(t, {x, y}, w) || w[0] < 0 || w[1] < 0 || w[2] < 0) continue;
            const double z = w[0] * f.box[0].z + w[1] * f.box[1].z + w[2] * f.box[2].z;
            if (std::fabs(z) <= half_.z) best = std::max(best, z);
        }
        return best;
    }

  private:
    static constexpr int kBins = 96;
    int bin(double v, int axis) const {
        const double u = (v + half_[axis]) / (2 * half_[axis]);
        return std::clamp(static_cast<int>(std::floor(u * kBins)), 0, kBins - 1);
    }
    glm::dvec3 half_;
    std::vector<const Face*> faces_;
    std::vector<std::vector<std::size_t>> bins_;
    struct Edge {
        glm::dvec3 a, b;
    };
    std::vector<Edge> edges_;
    std::vector<std::vector<std::size_t>> edge_bins_;
};

// Texel sets of one image, row-major masks.
struct ImageSets {
    int width = 0, height = 0;
    std::vector<bool> may_stamp;  // texels a stamped face may write (edge texels included)
    std::vector<bool> must;       // texels the stamp must change (clearly visible interior)
    std::vector<bool> covered;    // texel centres inside some UV triangle of the image
    std::vector<bool> allowed;    // may_stamp, or gutter within the padding of it
};

// The tolerances the implementation is given, each a statement about where the contract's
// exact rule has no single right answer at texel resolution:
//  - Edge texels: a face may write texels whose centre lies within one texel (per axis) of its
//    UV triangle, not only those whose centre is inside: bilinear filtering reads that far, so
//    stopping at centres would leave a crack of unstamped texels along a seam. Such a texel's
//    surface point is the face's point nearest to the texel centre.
//  - "Inside the box": within 1e-4 of the box's size of it (float against double).
//  - Occlusion: a point counts as hidden only when everything within R = 1/64 of the box's
//    longer side around its ray (a 5 x 5 sample grid) lies in front of it by more than the
//    point's own surface rises over that distance, plus R and 1/1000 of the box's depth, and no
//    outline edge of the surfaces in front (where a ray can slip between them: an open edge, a
//    fold from facing to facing away, a cut by the box) comes within R of the ray. A depth map
//    cannot resolve occlusion finer than its cells (at least 1/128 of the box), so nearer an
//    occluder's edge, or closer behind it, the product may stamp or not. (DamagedHelmet's shell
//    has open slits a fraction of a cell wide: the back of the helmet shows through them.)
std::map<int, ImageSets> stamp_sets(const Scene& scene, const Box& box, int padding) {
    const BoxSpace space = box_space(box);
    const std::vector<Face> faces = faces_of(scene, space);
    const glm::dvec3 grown = space.half * (1.0 + 1e-4);
    std::vector<const Face*> in_box;
    for (const Face& f : faces)
        if (overlaps_box(f.box, grown)) in_box.push_back(&f);
    const FrontSurface front(in_box, space.half);
    const double longer = 2.0 * std::max(space.half.x, space.half.y);
    const double R = longer / 64.0, eps_z = 2.0 * space.half.z * 1e-3;

    std::map<int, ImageSets> sets;
    const auto sets_of = [&](int image) -> ImageSets& {
        ImageSets& s = sets[image];
        if (s.width == 0) {
            const ImageSize size = scene.image_sizes[static_cast<std::size_t>(image)];
            s.width = size.width;
            s.height = size.height;
            const std::size_t n = static_cast<std::size_t>(s.width) * s.height;
            s.may_stamp.assign(n, false);
            s.must.assign(n, false);
            s.covered.assign(n, false);
        }
        return s;
    };
    // Calls f(stored index, texel centre) for texels of face `f` whose centre lies within `reach`
    // (per axis) of its UV triangle.
    const auto for_texels = [](const Face& f, const ImageSets& s, double reach, auto&& fn) {
        const double lo_x = std::min({f.uv[0].x, f.uv[1].x, f.uv[2].x}) - reach;
        const double hi_x = std::max({f.uv[0].x, f.uv[1].x, f.uv[2].x}) + reach;
        const double lo_y = std::min({f.uv[0].y, f.uv[1].y, f.uv[2].y}) - reach;
        const double hi_y = std::max({f.uv[0].y, f.uv[1].y, f.uv[2].y}) + reach;
        if (hi_x - lo_x > 8.0 * s.width || hi_y - lo_y > 8.0 * s.height) return;
        for (int j = static_cast<int>(std::floor(lo_y)) - 1; j <= static_cast<int>(hi_y) + 1; ++j) {
            const int jj = wrap_texel(j, s.height, f.wrap_t);
            if (jj < 0) continue;
            for (int i = static_cast<int>(std::floor(lo_x)) - 1; i <= static_cast<int>(hi_x) + 1;
                 ++i) {
                const int ii = wrap_texel(i, s.width, f.wrap_s);
                if (ii < 0) continue;
                const glm::dvec2 c(i + 0.5, j + 0.5);
                if (reach > 0 ? !square_meets_triangle(c, reach, f.uv) : false) continue;
                fn(static_cast<std::size_t>(jj) * s.width + ii, c);
            }
        }
    };
    // Every image a face in the box samples, and each such image's covered texels.
    for (const Face* f : in_box)
        if (f->image >= 0) sets_of(f->image);
    for (const Face& f : faces) {
        if (f.image < 0 || !sets.count(f.image)) continue;
        ImageSets& s = sets[f.image];
        for_texels(f, s, 0.0, [&](std::size_t idx, const glm::dvec2& c) {
            double w[3];
            if (barycentric(f.uv, c, w) && w[0] >= 0 && w[1] >= 0 && w[2] >= 0)
                s.covered[idx] = true;
        });
    }
    for (const Face* fp : in_box) {
        const Face& f = *fp;
        if (f.image < 0 || !(f.normal.z > 0.0)) continue;  // the facing rule
        ImageSets& s = sets[f.image];
        const glm::dvec3 n = f.normal / glm::length(f.normal);
        // How far the face's own depth changes per unit of box x and y.
        const double slope = (std::fabs(n.x) + std::fabs(n.y)) / std::fabs(n.z);
        const double margin = R * (1.0 + slope) + eps_z;
        const auto point = [&](const double w[3]) {
            return w[0] * f.box[0] + w[1] * f.box[1] + w[2] * f.box[2];
        };
        const auto hidden = [&](const glm::dvec3& p) {
            if (!(front.at(p.x, p.y) > p.z + margin)) return false;
            for (int dy = -2; dy <= 2; ++dy)
                for (int dx = -2; dx <= 2; ++dx)
                    if (!(front.at(p.x + dx * R / 2, p.y + dy * R / 2) > p.z + margin))
                        return false;
            return !front.outline_near(p.x, p.y, R, p.z);
        };
        // Nothing within R of the ray rises above this face's own plane by more than the margin.
        const auto clearly_visible = [&](const glm::dvec3& p) {
            if (front.at(p.x, p.y) > p.z + eps_z) return false;  // even a label just in front
            for (int dy = -2; dy <= 2; ++dy)
                for (int dx = -2; dx <= 2; ++dx) {
                    const double qx = p.x + dx * R / 2, qy = p.y + dy * R / 2;
                    const double plane = p.z - (n.x * (qx - p.x) + n.y * (qy - p.y)) / n.z;
                    if (front.at(qx, qy) > plane + margin) return false;
                }
            return true;
        };
        const bool steep_enough = n.z > 0.2;  // within 78 degrees of the projector
        for_texels(f, s, 1.0, [&](std::size_t idx, const glm::dvec2& c) {
            double w[3];
            const bool centre_inside =
                barycentric(f.uv, c, w) && w[0] >= 0 && w[1] >= 0 && w[2] >= 0;
            if (!centre_inside) nearest_point(f.uv, c, w);
            const glm::dvec3 p = point(w);
            if (!inside_box(p, grown)) return;
            if (!s.may_stamp[idx] && !hidden(p)) s.may_stamp[idx] = true;
            if (centre_inside && steep_enough && !s.must[idx] &&
                inside_box(p, space.half * glm::dvec3(0.97, 0.97, 0.9)) && clearly_visible(p))
                s.must[idx] = true;
        });
    }
    // The padding: a stamped texel's value grows up to `padding` texels (chessboard distance)
    // into the gutter, never onto a covered texel.
    for (auto& [image, s] : sets) {
        const int W = s.width, H = s.height;
        std::vector<bool> rows(s.may_stamp.size(), false);
        s.allowed = s.may_stamp;
        for (int y = 0; y < H; ++y) {
            int last = -1000000;  // last stamped x seen from the left
            for (int x = 0; x < W; ++x) {
                if (s.may_stamp[static_cast<std::size_t>(y) * W + x]) last = x;
                if (x - last <= padding) rows[static_cast<std::size_t>(y) * W + x] = true;
            }
            last = 1000000;
            for (int x = W - 1; x >= 0; --x) {
                if (s.may_stamp[static_cast<std::size_t>(y) * W + x]) last = x;
                if (last - x <= padding) rows[static_cast<std::size_t>(y) * W + x] = true;
            }
        }
        for (int x = 0; x < W; ++x) {
            int last = -1000000;
            std::vector<bool> col(static_cast<std::size_t>(H), false);
            for (int y = 0; y < H; ++y) {
                if (rows[static_cast<std::size_t>(y) * W + x]) last = y;
                if (y - last <= padding) col[static_cast<std::size_t>(y)] = true;
            }
            last = 1000000;
            for (int y = H - 1; y >= 0; --y) {
                if (rows[static_cast<std::size_t>(y) * W + x]) last = y;
                if (last - y <= padding) col[static_cast<std::size_t>(y)] = true;
            }
            for (int y = 0; y < H; ++y) {
                const std::size_t i = static_cast<std::size_t>(y) * W + x;
                if (col[static_cast<std::size_t>(y)] && !s.covered[i]) s.allowed[i] = true;
            }
        }
    }
    return sets;
}

}  // namespace ref

// A copy of a glTF model whose JPEG textures `names` are PNGs (the same decoded texels), the
// other files linked: a JPEG output is re-encoded, so its texels outside the stamp are not the
// source's (the coefficient-copying writer is issue 13's JPEG item); the set of texels a stamp
// changes is a property of the model's geometry and UVs, which the twin keeps.
std::string png_twin(const test::TempDir& dir, const std::string& gltf,
                     const std::vector<std::string>& names) {
    namespace fs = std::filesystem;
    const fs::path src = fs::path(test::asset(gltf)).parent_path();
    for (const auto& e : fs::directory_iterator(src))
        fs::create_symlink(e.path(), fs::path(dir.path()) / e.path().filename());
    std::ifstream in(test::asset(gltf), std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    std::string json = ss.str();
    for (const std::string& name : names) {
        Image img;
        io::ImageFileInfo info;
        EXPECT_EQ(io::read_image((src / name).string(), &img, &info), "");
        const std::string png = fs::path(name).replace_extension(".png").string();
        io::ImageFileInfo like;
        like.file_type = "uint8";
        EXPECT_EQ(io::write_image_atomic(dir.file(png), img, like), "");
        const std::string quoted = "\"" + name + "\"";
        const std::size_t at = json.find(quoted);
        EXPECT_NE(at, std::string::npos) << name;
        if (at != std::string::npos) json.replace(at, quoted.size(), "\"" + png + "\"");
    }
    const std::string out = dir.file(fs::path(gltf).filename().string() + ".twin.gltf");
    std::ofstream(out, std::ios::binary) << json;
    return out;
}

std::string vec_arg(std::initializer_list<float> v) {
    std::string s;
    char buf[32];
    for (float x : v) {
        std::snprintf(buf, sizeof buf, "%s%.9g", s.empty() ? "" : ",", static_cast<double>(x));
        s += buf;
    }
    return s;
}

struct StampCase {
    const char* label;
    const char* model;                // under the assets folder
    std::vector<std::string> to_png;  // JPEG textures replaced by PNG twins
    Box box;
};

void PrintTo(const StampCase& c, std::ostream* os) {
    *os << c.label;
}

class StampSet : public ::testing::TestWithParam<StampCase> {};

// On every shared model, through the `texstitch bake` command: every texel that differs between
// a texture and its baked copy lies in the reference set above; the stamp is not empty, and
// changes at least 97 % of the texels the reference says it must (clearly visible, well inside
// the box: an opaque detail of a colour no texture holds replaces them).
TEST_P(StampSet, texels_outside_the_stamp_and_its_padding_stay_byte_identical) {
    const StampCase& c = GetParam();
    test::TempDir scratch;
    const std::string detail = scratch.file("magenta.png");
    {
        io::ImageFileInfo like;
        like.file_type = "uint8";
        ASSERT_EQ(io::write_image_atomic(detail, test::solid_image(64, 64, 255, 0, 255), like), "");
    }
    {
        test::TempDir twin, out;
        const std::string model =
            c.to_png.empty() ? test::asset(c.model) : png_twin(twin, c.model, c.to_png);
        const glm::quat& q = c.box.rotation;
        const std::string cmd = std::string(TEXSTITCH_EXE) + " bake --model '" + model +
                                "' --detail '" + detail + "' --center " +
                                vec_arg({c.box.center.x, c.box.center.y, c.box.center.z}) +
                                " --size " + vec_arg({c.box.size.x, c.box.size.y, c.box.size.z}) +
                                " --rotation " + vec_arg({q.x, q.y, q.z, q.w}) + " -o '" +
                                out.path() + "' 2>" + scratch.file("stderr.txt");
        const int status = std::system(cmd.c_str());
        ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << cmd;

        io::Model m;
        ASSERT_EQ(io::load_model(model, &m), "");
        const std::map<int, ref::ImageSets> sets =
            ref::stamp_sets(m.scene, c.box, StitchOptions{}.padding);
        std::size_t changed_total = 0, must_total = 0, must_changed = 0;
        std::set<std::string> expected_files;
        for (const auto& [image, s] : sets) {
            const io::ModelImage& mi = m.images[static_cast<std::size_t>(image)];
            const std::string out_path = out.file(mi.name);
            if (!std::filesystem::exists(out_path)) continue;
            expected_files.insert(mi.name);
            Image src, dst;
            io::ImageFileInfo info;
            ASSERT_EQ(io::read_model_image(m, static_cast<std::size_t>(image), &src, &info), "");
            ASSERT_EQ(io::read_image(out_path, &dst, &info), "");
            ASSERT_EQ(src.width, s.width);
            ASSERT_EQ(src.height, s.height);
            ASSERT_EQ(src.pixels.size(), dst.pixels.size());
            const std::size_t px = pixel_bytes(src);
            std::size_t outside = 0;
            std::string where;
            for (std::size_t i = 0; i < s.allowed.size(); ++i) {
                const bool changed = std::memcmp(&src.pixels[i * px], &dst.pixels[i * px], px) != 0;
                changed_total += changed;
                must_total += s.must[i];
                must_changed += s.must[i] && changed;
                if (changed && !s.allowed[i]) {
                    if (++outside <= 5)
                        where += " (" + std::to_string(i % s.width) + ", " +
                                 std::to_string(i / s.width) + ")";
                }
            }
            if (const char* dump = std::getenv("TEXSTITCH_DUMP_DIR")) {
                // Red: changed outside the set; yellow: must change but did not; green: changed
                // inside it; dark blue: allowed, unchanged.
                Image marked = test::solid_image(s.width, s.height, 0, 0, 0);
                for (std::size_t i = 0; i < s.allowed.size(); ++i) {
                    const bool changed =
                        std::memcmp(&src.pixels[i * px], &dst.pixels[i * px], px) != 0;
                    std::uint8_t* o = marked.pixels.data() + i * 4;
                    if (changed && !s.allowed[i]) o[0] = 255;
                    else if (s.must[i] && !changed) o[0] = o[1] = 255;
                    else if (changed) o[1] = 160;
                    else if (s.allowed[i]) o[2] = 120;
                }
                io::ImageFileInfo png;
                png.file_type = "uint8";
                io::write_image_atomic(std::string(dump) + "/set_" + mi.name + ".png", marked, png);
            }
            EXPECT_EQ(outside, 0u) << mi.name << ": texels changed outside the stamp and its "
                                   << "padding, e.g." << where;
        }
        // Nothing else was written: no texture the box's faces do not sample.
        for (const std::string& f : out.files()) EXPECT_TRUE(expected_files.count(f)) << f;
        EXPECT_GT(must_total, 1000u);
        EXPECT_GT(changed_total, 1000u);
        EXPECT_GE(must_changed, must_total * 97 / 100)
            << must_changed << " of " << must_total << " texels that must change did";
    }
}


const glm::quat kFacingX = glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 1, 0));
const glm::quat kTilted = glm::angleAxis(glm::radians(25.0f), glm::normalize(glm::vec3(1, 1, 0)));

// Deep boxes (the helmet's and the duck's run through the whole model), so hidden faces and
// faces facing away lie inside them too; tilted boxes on the box and the bottle.
INSTANTIATE_TEST_SUITE_P(
    e2e, StampSet,
    ::testing::Values(
        StampCase{"Avocado", "Avocado/glTF/Avocado.gltf", {},
                  test::box_at({0.005f, 0.035f, 0.02f}, {0.03f, 0.035f, 0.05f})},
        StampCase{"BoxTextured", "BoxTextured/BoxTextured.gltf", {},
                  test::box_at({0.2f, 0.1f, 0.5f}, {0.6f, 0.7f, 0.3f}, kTilted)},
        StampCase{"CesiumMan", "CesiumMan/glTF/CesiumMan.gltf", {"CesiumMan_img0.jpg"},
                  test::box_at({0, 1.0f, 0.15f}, {0.6f, 0.6f, 0.4f})},
        StampCase{"DamagedHelmet", "DamagedHelmet/glTF/DamagedHelmet.gltf", {"Default_albedo.jpg"},
                  test::box_at({0.3f, 0.2f, 0.0f}, {0.5f, 0.5f, 2.2f}, kFacingX)},
        StampCase{"Duck", "Duck/Duck.glb", {}, test::box_at({0.1f, 0.9f, 0.0f}, {1.6f, 1.6f, 2.0f})},
        StampCase{"WaterBottle", "WaterBottle/glTF/WaterBottle.gltf", {},
                  test::box_at({0, 0.02f, 0.06f}, {0.08f, 0.16f, 0.06f}, kTilted)}),
    [](const ::testing::TestParamInfo<StampCase>& i) { return std::string(i.param.label); });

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
