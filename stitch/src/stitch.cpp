// The stitch pipeline, in the paper's order (Fig. 6): define the texture cube, locate the affected
// faces, compute the texel-to-detail correspondence, resample the detail and composite it. Then,
// beyond the paper: seam padding and the report.
#include "texstitch/stitch.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <thread>
#include <type_traits>

#include "box_projection.h"
#include "compositing.h"
#include "detail_sampling.h"
#include "face_selection.h"
#include "occlusion.h"
#include "parallel.h"
#include "report.h"
#include "seam_padding.h"
#include "stitcher_impl.h"
#include "uv_raster.h"

namespace texstitch {

using internal::BoxFrame;
using internal::FaceSetup;
using internal::SelectedFace;
using internal::stored_bounds;
using internal::uv_triangle;
using internal::UvTriangle;
using internal::wrap_s_of;
using internal::wrap_t_of;

namespace {

// Per-stitch texel marks in ImageState::scratch.
constexpr std::uint8_t kWritten =
    1;  // stamped by the stitch being applied (a face owns its centre)
constexpr std::uint8_t kDecided = 3;  // centre owned by a stamped face that left it unchanged
constexpr std::uint8_t kBorder = 4;   // stamped as a border texel (bilinear reach of a face)
bool is_written(std::uint8_t mark) {
    return mark == kWritten || mark == kBorder;
}

float angle_fade(const StitchOptions& o, float cos_start, float cos_end, float cos_theta) {
    if (!(o.angle_fade_start < o.angle_fade_end)) return 1.0f;
    if (cos_theta >= cos_start) return 1.0f;
    if (cos_theta <= cos_end) return 0.0f;
    const float t = (cos_theta - cos_end) / (cos_start - cos_end);
    return t * t * (3.0f - 2.0f * t);
}

}  // namespace

std::string Stitcher::Impl::image_label(int image) const {
    if (image >= 0 && image < static_cast<int>(image_names.size()) && !image_names[image].empty()) {
        return "'" + image_names[image] + "'";
    }
    return "image " + std::to_string(image);
}

const std::vector<std::uint8_t>& Stitcher::Impl::coverage(int image) {
    return state(image).coverage;
}

Stitcher::Impl::ImageState& Stitcher::Impl::state(int image) {
    ImageState& s = states[static_cast<std::size_t>(image)];
    if (s.coverage_built) return s;
    const ImageSize size = geo.image_sizes[static_cast<std::size_t>(image)];
    const std::size_t count = static_cast<std::size_t>(size.width) * size.height;
    s.coverage.assign(count, 0);
    s.changed.assign(count, 0);
    s.scratch.assign(count, 0);
    const Rect all{0, 0, size.width, size.height};
    for (int c = 0; c < kChannelCount; ++c) {
        const internal::Geometry::ChannelUv& ch = geo.channels[c];
        if (ch.image.empty()) continue;
        for (std::size_t t = 0; t < geo.triangle_count; ++t) {
            if (ch.image[t] != image) continue;
            const UvTriangle uv =
                uv_triangle(geo, c, static_cast<std::uint32_t>(t), size.width, size.height);
            std::uint8_t* cov = s.coverage.data();
            internal::rasterize_uv(
                uv, size.width, size.height, wrap_s_of(ch.wrap[t]), wrap_t_of(ch.wrap[t]), all,
                0.5f, [&](int i, int j, float, float, float, float, float, bool inside) {
                    std::uint8_t& v = cov[static_cast<std::size_t>(j) * size.width + i];
                    v = std::max<std::uint8_t>(v, inside ? 2 : 1);
                });
        }
    }
    s.tiles_x = (size.width + kGutterTile - 1) / kGutterTile;
    const int tiles_y = (size.height + kGutterTile - 1) / kGutterTile;
    s.gutter_tiles.assign(static_cast<std::size_t>(s.tiles_x) * tiles_y, 0);
    for (int y = 0; y < size.height; ++y) {
        const std::uint8_t* row = s.coverage.data() + static_cast<std::size_t>(y) * size.width;
        for (int x = 0; x < size.width; ++x) {
            if (row[x] == 0)
                s.gutter_tiles[static_cast<std::size_t>(y / kGutterTile) * s.tiles_x +
                               x / kGutterTile] = 1;
        }
    }
    s.coverage_built = true;
    return s;
}

const std::vector<SelectedFace>& Stitcher::Impl::faces_in_box(const Box& box,
                                                              const BoxFrame& frame) {
    const bool same = selection_valid && box == selection_box;
    if (!same) {
        selection = internal::select_faces(geo, frame, -1);
        selection_box = box;
        selection_valid = true;
    }
    return selection;
}

void Stitcher::Impl::next_query() {
    if (seen.size() != geo.triangle_count) seen.assign(geo.triangle_count, 0);
    if (stamped_in.size() != geo.triangle_count) stamped_in.assign(geo.triangle_count, 0);
    if (++query == 0) {  // wrapped: forget every mark
        std::fill(seen.begin(), seen.end(), 0);
        std::fill(stamped_in.begin(), stamped_in.end(), 0);
        query = 1;
    }
}

// A face needs the border pass only if one of its UV edges is not interior to the stamped
// region: an edge is interior when a stamped face lies on its other side in UV (exact texel_xy
// endpoints). Mirrored twins have the very same UV triangle, on the same side, so they do not close
// each other's borders. The adjacency across each edge is built once per image and channel.
void Stitcher::Impl::mark_open_edges(int image, int channel, std::vector<FaceSetup>& faces) {
    ImageState& st = state(image);
    ImageState::Across& ac = st.across[static_cast<std::size_t>(channel)];
    const internal::Geometry::ChannelUv& ch = geo.channels[channel];
    const ImageSize size = geo.image_sizes[static_cast<std::size_t>(image)];
    if (!ac.built) {
        struct Edge {
            std::uint64_t a, b;
            std::uint32_t slot;  // 3t + k
            bool left;           // the triangle's third corner lies left of a -> b
            bool operator<(const Edge& o) const {
                return a != o.a ? a < o.a : (b != o.b ? b < o.b : slot < o.slot);
            }
        };
        const auto key = [](const glm::vec2& v) {
            std::uint32_t x, y;
            std::memcpy(&x, &v.x, 4);
            std::memcpy(&y, &v.y, 4);
            return (static_cast<std::uint64_t>(x) << 32) | y;
        };
        std::vector<Edge> edges;
        for (std::size_t t = 0; t < geo.triangle_count && !ch.image.empty(); ++t) {
            if (ch.image[t] != image) continue;
            const UvTriangle uv =
                uv_triangle(geo, channel, static_cast<std::uint32_t>(t), size.width, size.height);
            for (int k = 0; k < 3; ++k) {
                glm::vec2 p = uv.xy[k], q = uv.xy[(k + 1) % 3];
                std::uint64_t a = key(p), b = key(q);
                if (b < a) {
                    std::swap(a, b);
                    std::swap(p, q);
                }
                const glm::vec2 c = uv.xy[(k + 2) % 3];
                const float side = (q.x - p.x) * (c.y - p.y) - (q.y - p.y) * (c.x - p.x);
                edges.push_back({a, b,
                                 static_cast<std::uint32_t>(t * 3 + static_cast<std::size_t>(k)),
                                 side > 0.0f});
            }
        }
        std::sort(edges.begin(), edges.end());
        // Two passes over the groups of equal edges: count each slot's neighbours, then fill.
        ac.start.assign(geo.triangle_count * 3 + 1, 0);
        for (int fill = 0; fill < 2; ++fill) {
            std::vector<std::uint32_t> cursor;
            if (fill) {
                for (std::size_t r = 1; r < ac.start.size(); ++r) ac.start[r] += ac.start[r - 1];
                ac.triangles.assign(ac.start.back(), 0);
                cursor.assign(ac.start.begin(), ac.start.end() - 1);
            }
            for (std::size_t i = 0; i < edges.size();) {
                std::size_t j = i;
                while (j < edges.size() && edges[j].a == edges[i].a && edges[j].b == edges[i].b)
                    ++j;
                for (std::size_t m = i; m < j; ++m) {
                    for (std::size_t n = i; n < j; ++n) {
                        if (edges[m].left == edges[n].left) continue;
                        if (fill)
                            ac.triangles[cursor[edges[m].slot]++] = edges[n].slot / 3;
                        else
                            ++ac.start[edges[m].slot + 1];
                    }
                }
                i = j;
            }
        }
        ac.built = true;
    }
    next_query();
    for (const FaceSetup& f : faces) stamped_in[f.triangle] = query;
    for (FaceSetup& f : faces) {
        f.open_edges = false;
        for (int k = 0; k < 3 && !f.open_edges; ++k) {
            const std::size_t slot =
                static_cast<std::size_t>(f.triangle) * 3 + static_cast<std::size_t>(k);
            bool closed = false;
            for (std::uint32_t i = ac.start[slot]; i < ac.start[slot + 1] && !closed; ++i) {
                closed = stamped_in[ac.triangles[i]] == query;
            }
            f.open_edges = !closed;
        }
    }
}

std::vector<std::uint32_t> Stitcher::Impl::triangles_near(int image, int channel,
                                                          const Rect& rect) {
    ImageState& st = state(image);
    ImageState::Bins& b = st.bins[static_cast<std::size_t>(channel)];
    const internal::Geometry::ChannelUv& ch = geo.channels[channel];
    const ImageSize size = geo.image_sizes[static_cast<std::size_t>(image)];
    if (!b.built) {
        b.bins_x = (size.width + kBin - 1) / kBin;
        b.bins_y = (size.height + kBin - 1) / kBin;
        const std::size_t bins = static_cast<std::size_t>(b.bins_x) * b.bins_y;
        std::vector<Rect> bounds(geo.triangle_count);
        std::vector<std::uint32_t> count(bins + 1, 0);
        for (std::size_t t = 0; t < geo.triangle_count && !ch.image.empty(); ++t) {
            if (ch.image[t] != image) continue;
            const UvTriangle uv =
                uv_triangle(geo, channel, static_cast<std::uint32_t>(t), size.width, size.height);
            bounds[t] = uv.degenerate ? Rect{}
                                      : stored_bounds(uv, size.width, size.height,
                                                      wrap_s_of(ch.wrap[t]), wrap_t_of(ch.wrap[t]));
            const Rect& r = bounds[t];
            for (int by = r.y0 / kBin; !r.empty() && by <= (r.y1 - 1) / kBin; ++by)
                for (int bx = r.x0 / kBin; bx <= (r.x1 - 1) / kBin; ++bx)
                    ++count[static_cast<std::size_t>(by) * b.bins_x + bx + 1];
        }
        for (std::size_t i = 1; i <= bins; ++i) count[i] += count[i - 1];
        b.bin_start = count;
        b.triangles.assign(count[bins], 0);
        for (std::size_t t = 0; t < geo.triangle_count && !ch.image.empty(); ++t) {
            if (ch.image[t] != image) continue;
            const Rect& r = bounds[t];
            for (int by = r.y0 / kBin; !r.empty() && by <= (r.y1 - 1) / kBin; ++by)
                for (int bx = r.x0 / kBin; bx <= (r.x1 - 1) / kBin; ++bx)
                    b.triangles[count[static_cast<std::size_t>(by) * b.bins_x + bx]++] =
                        static_cast<std::uint32_t>(t);
        }
        b.built = true;
    }
    next_query();
    std::vector<std::uint32_t> out;
    if (rect.empty()) return out;
    for (int by = rect.y0 / kBin; by <= (rect.y1 - 1) / kBin; ++by) {
        for (int bx = rect.x0 / kBin; bx <= (rect.x1 - 1) / kBin; ++bx) {
            const std::size_t bin = static_cast<std::size_t>(by) * b.bins_x + bx;
            for (std::uint32_t i = b.bin_start[bin]; i < b.bin_start[bin + 1]; ++i) {
                const std::uint32_t t = b.triangles[i];
                if (seen[t] == query) continue;
                seen[t] = query;
                out.push_back(t);
            }
        }
    }
    std::sort(out.begin(), out.end());
    return out;
}

std::vector<ImageRect> Stitcher::Impl::plan(const StitchLayer& layer) {
    std::vector<ImageRect> out;
    if (!validate_layer(layer.box, layer.options).empty()) return out;
    const BoxFrame frame = internal::make_box_frame(layer.box);
    const int channel = static_cast<int>(layer.options.target);
    const internal::Geometry::ChannelUv& ch = geo.channels[channel];
    if (ch.image.empty()) return out;
    for (const SelectedFace& f : faces_in_box(layer.box, frame)) {
        if (ch.image[f.triangle] < 0 || (layer.options.facing && !f.facing)) continue;
        const int image = ch.image[f.triangle];
        const ImageSize size = geo.image_sizes[static_cast<std::size_t>(image)];
        const UvTriangle uv = uv_triangle(geo, channel, f.triangle, size.width, size.height);
        const Rect b = stored_bounds(uv, size.width, size.height, wrap_s_of(ch.wrap[f.triangle]),
                                     wrap_t_of(ch.wrap[f.triangle]));
        merge_image_rect(out, image, grow_by_padding(b, layer.options.padding, size));
    }
    return out;
}

StitchReport Stitcher::Impl::stamp(std::vector<Image>& images, const StitchLayer& layer,
                                   const std::vector<ImageRect>* clip) {
    StitchReport report;
    const StitchOptions& opt = layer.options;
    report.error = validate_layer(layer.box, opt);
    if (report.error.empty() && (!layer.detail || layer.detail->levels.empty()))
        report.error = "the stitch has no detail image";
    if (report.error.empty() && layer.detail->values != detail_prepare_for(opt).values) {
        report.error = "the detail was prepared for the wrong kind of channel";
    }
    if (!report.error.empty()) return report;

    // Step 1: the texture cube as a projector.
    const BoxFrame frame = internal::make_box_frame(layer.box);
    const int channel = static_cast<int>(opt.target);
    const internal::Geometry::ChannelUv& ch = geo.channels[channel];

    // Step 3: the faces inside the cube that use the target channel.
    // Every face in the box occludes; those with a texture in the target channel are stamped.
    const std::vector<SelectedFace>& in_box = faces_in_box(layer.box, frame);
    std::vector<SelectedFace> selected;
    if (!ch.image.empty()) {
        for (const SelectedFace& f : in_box) {
            if (ch.image[f.triangle] >= 0) selected.push_back(f);
        }
    }
    report.faces_selected = selected.size();
    for (const SelectedFace& f : selected) report.faces_facing += f.facing ? 1 : 0;
    if (selected.empty()) {
        Warning w;
        w.kind = WarningKind::NothingHit;
        w.message = std::string("the box touches no face that has a ") + channel_name(opt.target) +
                    " texture";
        report.warnings.push_back(std::move(w));
        return report;
    }
    if (opt.opacity <= 0.0f) return report;  // stamps nothing: leave every texel as it is

    // The occlusion rule needs the first surface along each ray: every face in the box occludes.
    internal::DepthMap& depth = depth_map;
    depth.clear();
    if (opt.occlusion) {
        // Resolve occlusion about as finely as the stamp lands in texels (no finer than the
        // detail), at most 1024 cells across: finer cells would only cost time.
        const DetailPyramid::Level& l0 = layer.detail->levels[0];
        int texels_across = 0;
        for (const SelectedFace& f : selected) {
            if (opt.facing && !f.facing) continue;
            const ImageSize size = geo.image_sizes[static_cast<std::size_t>(ch.image[f.triangle])];
            const glm::vec2* uv = &ch.uv[static_cast<std::size_t>(f.triangle) * 3];
            const glm::vec3 span =
                glm::max(glm::abs(f.box[1] - f.box[0]), glm::abs(f.box[2] - f.box[0]));
            const glm::vec2 uspan =
                glm::max(glm::abs(uv[1] - uv[0]), glm::abs(uv[2] - uv[0])) *
                glm::vec2(static_cast<float>(size.width), static_cast<float>(size.height));
            const float extent = std::max(span.x, span.y);
            if (extent > 0.0f) {
                const float per_unit = std::max(uspan.x, uspan.y) / extent;
                texels_across =
                    std::max(texels_across,
                             static_cast<int>(per_unit * std::max(frame.size.x, frame.size.y)));
            }
        }
        const int resolution =
            std::clamp(std::min(texels_across, std::max(l0.width, l0.height)), 128, 1024);
        depth.build(frame, in_box, resolution, threads);
    }

    // Group the stamping faces by target image.
    std::vector<int> image_order;
    for (const SelectedFace& f : selected) {
        if (opt.facing && !f.facing) continue;
        const int image = ch.image[f.triangle];
        if (std::find(image_order.begin(), image_order.end(), image) == image_order.end())
            image_order.push_back(image);
    }

    // How the detail lands: colour in linear light, data one component at a time, or normals.
    enum class Mode { Colour, Data, Normal };
    const MapKind kind = resolve_map_kind(opt.source, opt.target);
    const Mode mode = is_colour_channel(opt.target)
                          ? Mode::Colour
                          : (opt.target == Channel::Normal ? Mode::Normal : Mode::Data);
    const bool tangents = mode == Mode::Normal && geo.tangents.size() == geo.triangle_count * 3;

    const glm::mat3 rot = frame.box_from_world_rotation;
    const float cos_start = std::cos(glm::radians(opt.angle_fade_start));
    const float cos_end = std::cos(glm::radians(opt.angle_fade_end));
    const std::uint8_t code = internal::radius_code(opt.padding);
    const DetailPyramid& pyr = *layer.detail;
    const float dw = static_cast<float>(pyr.levels[0].width),
                dh = static_cast<float>(pyr.levels[0].height);

    for (int image : image_order) {
        Image& img = images[static_cast<std::size_t>(image)];
        const ImageSize size = geo.image_sizes[static_cast<std::size_t>(image)];
        if (img.width != size.width || img.height != size.height || !validate_image(img).empty()) {
            report.error = image_label(image) + " is not loaded at the size the model declares";
            return report;
        }
        // Data: which components of this image the detail writes, and from which of its own.
        internal::DataRoute route;
        const int colours =
            (img.channels == 2 || img.channels == 4) ? img.channels - 1 : img.channels;
        if (mode == Mode::Data) {
            const auto add = [&](int dst, int src) {
                dst = std::min(dst, colours - 1);  // a grey image holds every component in one
                for (int k = 0; k < route.count; ++k)
                    if (route.dst[k] == dst) return;
                route.dst[route.count] = dst;
                route.src[route.count] = src;
                ++route.count;
            };
            switch (kind) {
                case MapKind::MetallicRoughness:
                    add(1, 1);
                    add(2, 2);
                    break;
                case MapKind::Roughness:
                    add(1, 0);
                    break;
                case MapKind::Metallic:
                    add(2, 0);
                    break;
                case MapKind::Occlusion:
                    add(0, 0);
                    break;
                default:  // height: a grey value in every colour component
                    for (int c = 0; c < colours; ++c) add(c, 0);
                    break;
            }
        }
        if (mode == Mode::Normal && colours < 3) {
            report.error = image_label(image) + " has " + std::to_string(img.channels) +
                           " channels; a normal map needs three (X, Y, Z)";
            return report;
        }
        ImageState& st = state(image);
        const int W = size.width, H = size.height;
        // Where it may write: the whole image, or the clip's rects for this image (several
        // disjoint ones when a re-stitch redoes separate UV islands).
        std::vector<Rect> limits;
        if (!clip) {
            limits.push_back(Rect{0, 0, W, H});
        } else {
            for (const auto& [i, r] : *clip) {
                const Rect c = rect_intersection(r, Rect{0, 0, W, H});
                if (i == image && !c.empty()) limits.push_back(c);
            }
        }
        Rect limit;
        for (const Rect& r : limits) limit = rect_union(limit, r);
        const auto in_limits = [&](const Rect& b) {
            for (const Rect& r : limits)
                if (!rect_intersection(b, r).empty()) return true;
            return false;
        };

        // Step 4: per face, the affine maps texel_xy -> box space -> detail pixels.
        std::vector<FaceSetup>& faces = face_setups;
        faces.clear();
        std::vector<const SelectedFace*> candidates;
        for (const SelectedFace& f : selected) {
            if ((opt.facing && !f.facing) || ch.image[f.triangle] != image) continue;
            candidates.push_back(&f);
        }
        faces.resize(candidates.size());
        std::vector<std::uint8_t> keep(candidates.size(), 0);
        internal::parallel_for(
            threads, candidates.size(), 1024, [&](std::size_t begin, std::size_t end) {
                for (std::size_t c = begin; c < end; ++c) {
                    const SelectedFace& f = *candidates[c];
                    FaceSetup& s = faces[c];
                    s.triangle = f.triangle;
                    s.uv = uv_triangle(geo, channel, f.triangle, W, H);
                    if (s.uv.degenerate) continue;
                    s.bounds =
                        rect_intersection(stored_bounds(s.uv, W, H, wrap_s_of(ch.wrap[f.triangle]),
                                                        wrap_t_of(ch.wrap[f.triangle])),
                                          limit);
                    if (s.bounds.empty() || !in_limits(s.bounds)) continue;
                    for (int k = 0; k < 3; ++k) {
                        s.box[k] = f.box[k];
                        s.normal[k] =
                            rot * geo.normals[static_cast<std::size_t>(f.triangle) * 3 + k];
                    }
                    const glm::vec3 gn = glm::cross(s.box[1] - s.box[0], s.box[2] - s.box[0]);
                    const float gl = glm::length(gn);
                    s.geometric = gl > 0.0f ? gn / gl : glm::vec3(0.0f, 0.0f, 1.0f);
                    if (mode == Mode::Normal) {
                        float w = 0.0f;
                        for (int k = 0; k < 3; ++k) {
                            const glm::vec4 tg =
                                tangents
                                    ? geo.tangents[static_cast<std::size_t>(f.triangle) * 3 + k]
                                    : glm::vec4(1.0f, 0.0f, 0.0f, 1.0f);
                            s.tangent[k] = rot * glm::vec3(tg);
                            w += tg.w;
                        }
                        s.handedness = w < 0.0f ? -1.0f : 1.0f;
                        const auto affine = [&](const glm::vec3* v, glm::vec3* o, glm::vec3* ddx,
                                                glm::vec3* ddy) {
                            *o = s.uv.c[0] * v[0] + s.uv.c[1] * v[1] + s.uv.c[2] * v[2];
                            *ddx = s.uv.a[0] * v[0] + s.uv.a[1] * v[1] + s.uv.a[2] * v[2];
                            *ddy = s.uv.b[0] * v[0] + s.uv.b[1] * v[1] + s.uv.b[2] * v[2];
                        };
                        affine(s.normal, &s.n_origin, &s.n_dx, &s.n_dy);
                        affine(s.tangent, &s.t_origin, &s.t_dx, &s.t_dy);
                    }
                    const glm::vec3 dldx =
                        s.uv.a[0] * s.box[0] + s.uv.a[1] * s.box[1] + s.uv.a[2] * s.box[2];
                    const glm::vec3 dldy =
                        s.uv.b[0] * s.box[0] + s.uv.b[1] * s.box[1] + s.uv.b[2] * s.box[2];
                    s.origin = s.uv.c[0] * s.box[0] + s.uv.c[1] * s.box[1] + s.uv.c[2] * s.box[2];
                    s.dx = dldx;
                    s.dy = dldy;
                    const glm::vec2 to_px(dw / frame.size.x, -dh / frame.size.y);
                    s.detail_origin = glm::vec2(s.origin) * to_px + glm::vec2(0.5f * dw, 0.5f * dh);
                    s.detail_dx = glm::vec2(dldx) * to_px;
                    s.detail_dy = glm::vec2(dldy) * to_px;
                    s.inside_box = frame.contains(s.box[0]) && frame.contains(s.box[1]) &&
                                   frame.contains(s.box[2]);
                    s.bias = depth.empty() ? 0.0f : depth.bias(s.geometric);
                    s.depth_test =
                        opt.occlusion && !depth.all_visible(s.box[0], s.box[1], s.box[2], s.bias);
                    s.footprint = internal::make_footprint(s.detail_dx, s.detail_dy, pyr);
                    keep[c] = 1;
                }
            });
        // Drop the degenerate and clipped-away faces, keeping selection order.
        std::size_t kept = 0;
        Rect touched;
        for (std::size_t c = 0; c < faces.size(); ++c) {
            if (!keep[c]) continue;
            touched = rect_union(touched, faces[c].bounds);
            if (kept != c) faces[kept] = faces[c];
            ++kept;
        }
        faces.resize(kept);
        if (faces.empty()) continue;
        mark_open_edges(image, channel, faces);

        // Clear this stitch's written-mask where it may write.
        for (int y = touched.y0; y < touched.y1; ++y) {
            std::memset(st.scratch.data() + static_cast<std::size_t>(y) * W + touched.x0, 0,
                        static_cast<std::size_t>(touched.x1 - touched.x0));
        }

        // Step 5 and 6: resample the detail for every covered texel and composite it. Texels whose
        // centre lies in a stamped face come first; then the border texels that bilinear sampling
        // inside a stamped face reads (within one texel of it), so island borders show no crack.
        const bool srgb = is_colour_channel(opt.target) && img.encoding == Encoding::SRGB;
        const std::size_t rows = static_cast<std::size_t>(touched.y1 - touched.y0);
        const int bands = static_cast<int>(internal::chunk_count(threads, rows, 64));
        std::vector<std::vector<std::uint32_t>> written(
            static_cast<std::size_t>(bands), std::vector<std::uint32_t>(faces.size(), 0));
        const bool fades = opt.angle_fade_start < opt.angle_fade_end || opt.depth_fade > 0.0f;
        auto run_band_typed = [&](std::size_t band, std::size_t row0, std::size_t row1,
                                  auto type_tag) {
            constexpr PixelType kType = decltype(type_tag)::value;
            using Stored = typename internal::TexelCodec<kType>::Stored;
            Stored* texels = reinterpret_cast<Stored*>(img.pixels.data());
            const int channels = img.channels;
            const Rect band_rect{touched.x0, touched.y0 + static_cast<int>(row0), touched.x1,
                                 touched.y0 + static_cast<int>(row1)};
            std::uint32_t* counts = written[static_cast<std::size_t>(band)].data();
            std::uint8_t* scratch = st.scratch.data();
            std::uint8_t* changed = st.changed.data();
            // One texel: p is its box-space point, dp its detail pixel, (x, y) its unwrapped
            // texel_xy centre, w its barycentrics (only read for the angle fade).
            const auto shade = [&](const FaceSetup& s, bool bilinear_only, std::size_t idx,
                                   const glm::vec3& p, const glm::vec2& dp, float x, float y,
                                   bool border, float w0, float w1, float w2) -> bool {
                if (!s.inside_box && !frame.contains(p)) return false;
                float cover = opt.opacity;
                if (fades) {
                    if (opt.angle_fade_start < opt.angle_fade_end) {
                        if (!border) internal::barycentrics_at(s.uv, x, y, &w0, &w1, &w2);
                        const glm::vec3 n = w0 * s.normal[0] + w1 * s.normal[1] + w2 * s.normal[2];
                        const float nl = glm::length(n);
                        cover *= angle_fade(opt, cos_start, cos_end,
                                            nl > 0.0f ? n.z / nl : s.geometric.z);
                    }
                    if (opt.depth_fade > 0.0f) {
                        const float from_back = (p.z + frame.half.z) / frame.size.z;
                        cover *= std::fmin(1.0f, from_back / opt.depth_fade);
                    }
                    if (!(cover > 0.0f)) return false;
                }
                if (s.depth_test && !depth.visible(p, s.bias)) return false;
                const glm::vec4 sample =
                    bilinear_only ? internal::bilinear_sample(pyr.levels[0], dp.x, dp.y)
                                  : internal::sample_detail(pyr, s.footprint, dp.x, dp.y);
                Stored* texel = texels + idx * static_cast<std::size_t>(channels);
                if (mode == Mode::Colour) {
                    if (!internal::composite_texel<kType>(texel, channels, srgb, opt.blend, sample,
                                                          cover))
                        return false;
                } else if (mode == Mode::Data) {
                    if (!internal::composite_data<kType>(texel, route, opt.blend, sample, cover))
                        return false;
                } else {
                    if (!(sample.a > 0.0f)) return false;
                    // The surface frame here: interpolated normal and tangent.
                    glm::vec3 n, t;
                    if (border) {
                        n = w0 * s.normal[0] + w1 * s.normal[1] + w2 * s.normal[2];
                        t = w0 * s.tangent[0] + w1 * s.tangent[1] + w2 * s.tangent[2];
                    } else {
                        n = s.n_origin + x * s.n_dx + y * s.n_dy;
                        t = s.t_origin + x * s.t_dx + y * s.t_dy;
                    }
                    const glm::vec3 d = internal::detail_normal(sample);
                    glm::vec3 dt;
                    if (!internal::detail_in_tangent_space(d, n, t, s.handedness, &dt))
                        return false;
                    if (!internal::composite_normal<kType>(texel, dt, sample.a * cover))
                        return false;
                }
                scratch[idx] = border ? kBorder : kWritten;
                changed[idx] = std::max(changed[idx], code);
                return true;
            };
            // Pass 0: texels whose centre a stamped face owns. Overlapping (mirrored) UVs give a
            // centre several owners: the first that stamps it wins; one that declines (outside
            // the box, hidden) only keeps the border pass away from it.
            for (std::size_t fi = 0; fi < faces.size(); ++fi) {
                const FaceSetup& s = faces[fi];
                const Rect in_band = rect_intersection(s.bounds, band_rect);
                if (in_band.empty()) continue;
                const std::uint8_t wrap = ch.wrap[s.triangle];
                const bool bilinear_only = s.footprint.bilinear_only();
                std::uint32_t count = 0;
                for (const Rect& lim : limits) {
                    const Rect r = rect_intersection(in_band, lim);
                    if (r.empty()) continue;
                    internal::for_each_centre_span(
                        s.uv, W, H, wrap_s_of(wrap), wrap_t_of(wrap), r,
                        [&](int jj, int ii, int n, float x, float y) {
                            std::size_t idx =
                                static_cast<std::size_t>(jj) * W + static_cast<std::size_t>(ii);
                            // Each texel from its own x, never by stepping from the span's start:
                            // the start moves with the clip, and a re-stitch clipped to a dirty
                            // rect must round exactly as the full stitch does.
                            const glm::vec3 row = s.origin + y * s.dy;
                            const glm::vec2 drow = s.detail_origin + y * s.detail_dy;
                            for (int k = 0; k < n; ++k, ++idx, x += 1.0f) {
                                if (is_written(scratch[idx])) continue;
                                const glm::vec3 p = row + x * s.dx;
                                const glm::vec2 dp = drow + x * s.detail_dx;
                                scratch[idx] = kDecided;
                                count += shade(s, bilinear_only, idx, p, dp, x, y, false, 0.0f,
                                               0.0f, 0.0f)
                                             ? 1
                                             : 0;
                            }
                        });
                }
                counts[fi] += count;
            }
            // Pass 1: border texels, whose centre lies outside every stamped face but which
            // bilinear sampling inside a face reads. Each takes the face's nearest point, so the
            // stamp continues across the island border with no crack.
            for (std::size_t fi = 0; fi < faces.size(); ++fi) {
                const FaceSetup& s = faces[fi];
                if (!s.open_edges) continue;
                const Rect in_band = rect_intersection(s.bounds, band_rect);
                if (in_band.empty()) continue;
                const std::uint8_t wrap = ch.wrap[s.triangle];
                const bool bilinear_only = s.footprint.bilinear_only();
                std::uint32_t count = 0;
                for (const Rect& lim : limits) {
                    const Rect r = rect_intersection(in_band, lim);
                    if (r.empty()) continue;
                    internal::rasterize_uv(
                        s.uv, W, H, wrap_s_of(wrap), wrap_t_of(wrap), r, 1.0f,
                        [&](int i, int j, float x, float y, float w0, float w1, float w2,
                            bool inside) {
                            if (inside) return;
                            const std::size_t idx =
                                static_cast<std::size_t>(j) * W + static_cast<std::size_t>(i);
                            if (scratch[idx] != 0) return;
                            internal::nearest_barycentrics(s.uv, x, y, &w0, &w1, &w2);
                            const glm::vec3 p = w0 * s.box[0] + w1 * s.box[1] + w2 * s.box[2];
                            const glm::vec2 dp((p.x / frame.size.x + 0.5f) * dw,
                                               (0.5f - p.y / frame.size.y) * dh);
                            count +=
                                shade(s, bilinear_only, idx, p, dp, x, y, true, w0, w1, w2) ? 1 : 0;
                        });
                }
                counts[fi] += count;
            }
        };
        internal::parallel_chunks(
            threads, rows, 64, [&](std::size_t band, std::size_t row0, std::size_t row1) {
                switch (img.type) {
                    case PixelType::U8:
                        run_band_typed(band, row0, row1,
                                       std::integral_constant<PixelType, PixelType::U8>{});
                        break;
                    case PixelType::U16:
                        run_band_typed(band, row0, row1,
                                       std::integral_constant<PixelType, PixelType::U16>{});
                        break;
                    case PixelType::F32:
                        run_band_typed(band, row0, row1,
                                       std::integral_constant<PixelType, PixelType::F32>{});
                        break;
                }
            });

        // Step 7 (beyond the paper): what happened, and what will surprise the artist.
        ImageReport ir;
        ir.image = image;
        std::vector<internal::FaceResult> results;
        std::vector<std::uint8_t> wrote(faces.size(), 0);
        for (std::size_t fi = 0; fi < faces.size(); ++fi) {
            std::size_t n = 0;
            for (int b = 0; b < bands; ++b) n += written[static_cast<std::size_t>(b)][fi];
            if (n == 0) continue;
            wrote[fi] = 1;
            ir.faces_stamped += 1;
            ir.texels_written += n;
            results.push_back({faces[fi].triangle, n, faces[fi].footprint.major});
        }
        if (ir.texels_written > 0) {
            // The changed rect: the bounds of the faces that wrote (a texel or two generous).
            Rect changed;
            for (std::size_t fi = 0; fi < faces.size(); ++fi) {
                if (wrote[fi]) changed = rect_union(changed, faces[fi].bounds);
            }
            ir.changed = changed;
            for (std::size_t fi = 0; fi < faces.size(); ++fi) {
                if (wrote[fi]) merge_image_rect(ir.parts, image, faces[fi].bounds);
            }
            st.changed_extent = rect_union(st.changed_extent, changed);
            st.max_code = std::max(st.max_code, code);
            std::vector<std::uint32_t> stamped;
            for (std::size_t fi = 0; fi < faces.size(); ++fi) {
                if (wrote[fi]) stamped.push_back(faces[fi].triangle);
            }
            const std::vector<std::uint32_t> near = triangles_near(image, channel, changed);
            internal::report_shared_texels(geo, channel, image, image_label(image), st.scratch,
                                           changed, stamped, near, &report.warnings);
            internal::report_texel_density(results, image_label(image), image, &report.warnings);
        }
        report.texels_written += ir.texels_written;
        report.images.push_back(ir);
    }
    if (report.texels_written == 0 && report.faces_selected > 0) {
        Warning w;
        w.kind = WarningKind::NothingStamped;
        w.message =
            std::to_string(report.faces_selected) +
            " faces are inside the box but none was stamped" +
            (report.faces_facing == 0 && opt.facing ? ": they all face away from the projector"
                                                    : "");
        report.warnings.push_back(std::move(w));
    }
    return report;
}

std::size_t Stitcher::Impl::pad(Image& image, int index, const Rect& region) {
    ImageState& st = state(index);
    if (st.max_code <= 1) return 0;  // nothing changed, or only with padding 0
    // No gutter within reach of the region: nothing to grow into.
    const int max_radius = st.max_code == 255 ? -1 : st.max_code - 1;
    const Rect reach = grow_by_padding(region, max_radius, ImageSize{image.width, image.height});
    bool gutter = false;
    for (int ty = reach.y0 / kGutterTile; ty <= (reach.y1 - 1) / kGutterTile && !gutter; ++ty) {
        for (int tx = reach.x0 / kGutterTile; tx <= (reach.x1 - 1) / kGutterTile; ++tx) {
            if (st.gutter_tiles[static_cast<std::size_t>(ty) * st.tiles_x + tx]) {
                gutter = true;
                break;
            }
        }
    }
    if (!gutter) return 0;
    return internal::pad_seams(image, st.coverage, st.changed, region, max_radius, &pad_state);
}

Stitcher::Stitcher(const Scene& scene) : impl_(std::make_unique<Impl>()) {
    impl_->geo = internal::flatten_scene(scene);
    impl_->image_names = scene.image_names;
    impl_->states.resize(scene.image_sizes.size());
    set_threads(static_cast<int>(std::thread::hardware_concurrency()));
}

Stitcher::~Stitcher() = default;

void Stitcher::set_threads(int threads) {
    impl_->threads = std::clamp(threads, 1, 8);
}

std::size_t Stitcher::triangle_count() const {
    return impl_->geo.triangle_count;
}

FaceRef Stitcher::face(std::size_t triangle) const {
    return impl_->geo.faces[triangle];
}

const std::vector<std::uint8_t>& Stitcher::coverage(int image) {
    return impl_->coverage(image);
}

std::vector<ImageRect> Stitcher::plan(const StitchLayer& layer) {
    return impl_->plan(layer);
}

StackReport Stitcher::apply(std::vector<Image>& images, const std::vector<StitchLayer>& layers) {
    StackReport out;
    if (images.size() < impl_->geo.image_sizes.size()) images.resize(impl_->geo.image_sizes.size());
    std::vector<Rect> pad_region(impl_->geo.image_sizes.size());
    for (std::size_t i = 0; i < impl_->states.size(); ++i) {
        Impl::ImageState& s = impl_->states[i];
        if (!s.coverage_built) continue;
        const Rect& e = s.changed_extent;
        const int W = impl_->geo.image_sizes[i].width;
        for (int y = e.y0; y < e.y1; ++y) {
            std::memset(s.changed.data() + static_cast<std::size_t>(y) * W + e.x0, 0,
                        static_cast<std::size_t>(e.x1 - e.x0));
        }
        s.changed_extent = {};
        s.max_code = 0;
    }
    for (const StitchLayer& layer : layers) {
        StitchReport r = impl_->stamp(images, layer, nullptr);
        for (const ImageReport& ir : r.images) {
            if (ir.texels_written == 0) continue;
            const ImageSize size = impl_->geo.image_sizes[static_cast<std::size_t>(ir.image)];
            Rect& region = pad_region[static_cast<std::size_t>(ir.image)];
            region = rect_union(region, grow_by_padding(ir.changed, layer.options.padding, size));
        }
        out.stitches.push_back(std::move(r));
    }
    for (std::size_t i = 0; i < pad_region.size(); ++i) {
        if (pad_region[i].empty()) continue;
        out.texels_padded += impl_->pad(images[i], static_cast<int>(i), pad_region[i]);
        out.changed_images.push_back(static_cast<int>(i));
    }
    return out;
}

}  // namespace texstitch
