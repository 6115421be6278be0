// The stitch pipeline, in the paper's order (Fig. 6): define the texture cube, locate the affected
// faces, compute the texel-to-detail correspondence, resample the detail and composite it. Then,
// beyond the paper: seam padding and the report. Stitcher::Impl::stamp is the chain; each step is
// a call to the stage that owns it (stitch.h lists the files).
#include "texstitch/stitch.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <thread>

#include "report.h"
#include "seam_padding.h"
#include "stamp.h"
#include "stitcher_impl.h"

namespace texstitch {

using internal::BoxFrame;
using internal::FaceSetup;
using internal::ImageState;
using internal::kGutterTile;
using internal::SelectedFace;
using internal::stored_bounds;
using internal::uv_triangle;
using internal::UvTriangle;
using internal::wrap_s_of;
using internal::wrap_t_of;

namespace {

// Checks a layer before anything is stamped: its box and options (validate_layer) and its detail,
// present and prepared for the layer's channel. False, with report's error and status, if not.
bool check_layer(const StitchLayer& layer, StitchReport* report) {
    const StitchOptions& opt = layer.options;
    report->error = validate_layer(layer.box, opt);
    if (!report->error.empty()) {
        report->status = StitchStatus::InvalidLayer;
    } else if (!layer.detail || layer.detail->levels.empty()) {
        report->status = StitchStatus::NoDetail;
        report->error = "the stitch has no detail image";
    } else if (layer.detail->values != detail_prepare_for(opt).values) {
        report->status = StitchStatus::WrongDetail;
        report->error = "the detail was prepared for the wrong kind of channel";
    }
    return report->error.empty();
}

// The per-image steps' view of the layer: how its detail lands (colour, data or normals) and the
// constants each texel needs.
internal::PreparedLayer prepare_layer(const internal::Geometry& geo, const BoxFrame& frame,
                                      const StitchLayer& layer,
                                      const internal::DetailProjection& projection,
                                      const internal::DepthMap& depth) {
    const StitchOptions& opt = layer.options;
    const internal::TexelWrite write =
        is_colour_channel(opt.target)
            ? internal::TexelWrite::Colour
            : (opt.target == Channel::Normal ? internal::TexelWrite::Normal
                                             : internal::TexelWrite::Data);
    return internal::PreparedLayer{
        frame,
        opt,
        *layer.detail,
        projection,
        depth,
        write,
        write == internal::TexelWrite::Normal && geo.tangents.size() == geo.triangle_count * 3,
        std::cos(glm::radians(opt.angle_fade_start)),
        std::cos(glm::radians(opt.angle_fade_end)),
        opt.angle_fade_start < opt.angle_fade_end || opt.depth_fade > 0.0f,
        internal::radius_code(opt.padding)};
}

// Data layers: which components of an image with `colours` colour channels a detail of `kind`
// writes, and from which of its own.
internal::DataRoute data_route(MapKind kind, int colours) {
    internal::DataRoute route;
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
    return route;
}

}  // namespace

std::string Stitcher::Impl::image_label(int image) const {
    if (image >= 0 && image < static_cast<int>(image_names.size()) && !image_names[image].empty()) {
        return "'" + image_names[image] + "'";
    }
    return "image " + std::to_string(image);
}

internal::ImageState& Stitcher::Impl::state(int image) {
    internal::ImageState& s = states[static_cast<std::size_t>(image)];
    if (!s.coverage_built) internal::build_image_state(geo, image, &s);
    return s;
}

const internal::WeldedSurface& Stitcher::Impl::surface() {
    if (!welded) {
        welded = std::make_unique<internal::WeldedSurface>(
            internal::weld_surface(geo.positions.data(), geo.triangle_count));
    }
    return *welded;
}

const internal::WrapMap& Stitcher::Impl::wrap(const Box& box, const BoxFrame& frame) {
    if (!wrap_valid || box != wrap_box) {
        internal::compute_wrap_map(&wrap_map, surface(), frame);
        wrap_box = box;
        wrap_valid = true;
    }
    return wrap_map;
}

const std::vector<SelectedFace>& Stitcher::Impl::faces_in_box(const Box& box,
                                                              const BoxFrame& frame,
                                                              Projection projection) {
    const bool same =
        selection_valid && box == selection_box && projection == selection_projection;
    if (!same) {
        selection = projection == Projection::Wrap
                        ? internal::select_wrapped_faces(geo, frame, wrap(box, frame), surface())
                        : internal::select_faces(geo, frame, -1);
        selection_box = box;
        selection_projection = projection;
        selection_valid = true;
    }
    return selection;
}

std::vector<ImageRect> Stitcher::Impl::plan(const StitchLayer& layer) {
    std::vector<ImageRect> out;
    if (!validate_layer(layer.box, layer.options).empty()) return out;
    const BoxFrame frame = internal::make_box_frame(layer.box);
    const int channel = static_cast<int>(layer.options.target);
    const internal::Geometry::ChannelUv& ch = geo.channels[channel];
    if (ch.image.empty()) return out;
    for (const SelectedFace& f : faces_in_box(layer.box, frame, layer.options.projection)) {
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

std::vector<const SelectedFace*> Stitcher::Impl::StampingFaces::sampling(
    const internal::Geometry& geo, int channel, int image) const {
    const internal::Geometry::ChannelUv& ch = geo.channels[channel];
    std::vector<const SelectedFace*> out;
    for (const SelectedFace& f : selected) {
        if ((facing && !f.facing) || ch.image[f.triangle] != image) continue;
        out.push_back(&f);
    }
    return out;
}

Stitcher::Impl::StampingFaces Stitcher::Impl::stamping_faces(const BoxFrame& frame,
                                                             const StitchLayer& layer,
                                                             StitchReport* report) {
    const StitchOptions& opt = layer.options;
    const internal::Geometry::ChannelUv& ch = geo.channels[static_cast<int>(opt.target)];
    StampingFaces faces;
    faces.facing = opt.facing;
    // Every face in the box occludes; those with a texture in the target channel are stamped.
    // Wrap: the wrapped faces (no facing, no occlusion), and the map's warnings.
    faces.in_box = &faces_in_box(layer.box, frame, opt.projection);
    if (opt.projection == Projection::Wrap) {
        const internal::WrapMap& map = wrap(layer.box, frame);
        if (!map.report.error.empty()) {
            Warning w;
            w.kind = WarningKind::NothingHit;
            w.message = map.report.error;
            report->warnings.push_back(std::move(w));
            report->status = StitchStatus::NothingHit;
            return faces;
        }
        internal::wrap_warnings(geo, frame, map, surface(), &report->warnings);
    }
    if (!ch.image.empty()) {
        for (const SelectedFace& f : *faces.in_box) {
            if (ch.image[f.triangle] >= 0) faces.selected.push_back(f);
        }
    }
    report->faces_selected = faces.selected.size();
    for (const SelectedFace& f : faces.selected) report->faces_facing += f.facing ? 1 : 0;
    if (faces.selected.empty()) {
        report->warnings.push_back(internal::nothing_hit(opt.target));
        report->status = StitchStatus::NothingHit;
        return faces;
    }
    for (const SelectedFace& f : faces.selected) {
        if (opt.facing && !f.facing) continue;
        const int image = ch.image[f.triangle];
        if (std::find(faces.images.begin(), faces.images.end(), image) == faces.images.end())
            faces.images.push_back(image);
    }
    return faces;
}

void Stitcher::Impl::build_depth_map(const BoxFrame& frame, const StampingFaces& faces,
                                     const StitchLayer& layer) {
    const StitchOptions& opt = layer.options;
    depth_map.clear();
    if (!opt.occlusion) return;
    const internal::Geometry::ChannelUv& ch = geo.channels[static_cast<int>(opt.target)];
    // Resolve occlusion about as finely as the stamp lands in texels (no finer than the detail),
    // at most 1024 cells across: finer cells would only cost time.
    const DetailPyramid::Level& l0 = layer.detail->levels[0];
    int texels_across = 0;
    for (const SelectedFace& f : faces.selected) {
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
            texels_across = std::max(
                texels_across, static_cast<int>(per_unit * std::max(frame.size.x, frame.size.y)));
        }
    }
    const int resolution =
        std::clamp(std::min(texels_across, std::max(l0.width, l0.height)), 128, 1024);
    depth_map.build(frame, *faces.in_box, resolution, threads);
}

bool Stitcher::Impl::target_image(std::vector<Image>& images, int image,
                                  const StitchOptions& options, const std::vector<ImageRect>* clip,
                                  internal::TargetImage* target, StitchReport* report) const {
    Image& img = images[static_cast<std::size_t>(image)];
    const ImageSize size = geo.image_sizes[static_cast<std::size_t>(image)];
    if (img.width != size.width || img.height != size.height || !validate_image(img).empty()) {
        report->status = StitchStatus::ImageNotLoaded;
        report->error = image_label(image) + " is not loaded at the size the model declares";
        return false;
    }
    const int colours = (img.channels == 2 || img.channels == 4) ? img.channels - 1 : img.channels;
    if (options.target == Channel::Normal && colours < 3) {
        report->status = StitchStatus::TooFewChannels;
        report->error = image_label(image) + " has " + std::to_string(img.channels) +
                        " channels; a normal map needs three (X, Y, Z)";
        return false;
    }
    target->index = image;
    target->image = &img;
    target->size = size;
    target->route = is_colour_channel(options.target) || options.target == Channel::Normal
                        ? internal::DataRoute{}
                        : data_route(resolve_map_kind(options.source, options.target), colours);
    target->srgb = is_colour_channel(options.target) && img.encoding == Encoding::SRGB;
    const Rect all{0, 0, size.width, size.height};
    target->limits.clear();
    if (!clip) {
        target->limits.push_back(all);
    } else {
        for (const auto& [i, r] : *clip) {
            const Rect c = rect_intersection(r, all);
            if (i == image && !c.empty()) target->limits.push_back(c);
        }
    }
    target->limit = Rect{};
    for (const Rect& r : target->limits) target->limit = rect_union(target->limit, r);
    return true;
}

StitchReport Stitcher::Impl::stamp(std::vector<Image>& images, const StitchLayer& layer,
                                   const std::vector<ImageRect>* clip) {
    StitchReport report;
    if (!check_layer(layer, &report)) return report;
    // Wrap: a sticker goes round the arm, so nothing faces away and nothing occludes.
    const bool wrap = layer.options.projection == Projection::Wrap;
    StitchLayer wrapped;
    if (wrap) {
        wrapped = layer;
        wrapped.options.facing = false;
        wrapped.options.occlusion = false;
    }
    const StitchLayer& applied = wrap ? wrapped : layer;
    const StitchOptions& opt = applied.options;
    const int channel = static_cast<int>(opt.target);
    const BoxFrame frame = internal::make_box_frame(layer.box);
    const StampingFaces faces = stamping_faces(frame, applied, &report);
    if (faces.selected.empty()) return report;
    if (opt.opacity <= 0.0f) {  // stamps nothing: leave every texel as it is
        report.status = StitchStatus::NothingStamped;
        return report;
    }
    build_depth_map(frame, faces, applied);
    const DetailPyramid::Level& l0 = layer.detail->levels[0];
    const internal::BoxProjection box_projection(frame, l0.width, l0.height);
    std::unique_ptr<internal::WrapProjection> wrap_projection;
    if (wrap) {
        wrap_projection = std::make_unique<internal::WrapProjection>(
            wrap_map, surface(), frame, l0.width, l0.height);
    }
    const internal::DetailProjection& projection =
        wrap ? static_cast<const internal::DetailProjection&>(*wrap_projection) : box_projection;
    const internal::PreparedLayer prepared =
        prepare_layer(geo, frame, applied, projection, depth_map);
    internal::TargetImage target;
    for (int image : faces.images) {
        if (!target_image(images, image, opt, clip, &target, &report)) return report;
        internal::ImageState& st = state(image);
        std::vector<FaceSetup>& setups = face_setups;
        internal::setup_faces(geo, prepared, faces.sampling(geo, channel, image), target, threads,
                              &setups);
        if (setups.empty()) continue;
        internal::mark_open_edges(geo, image, channel, &st, &query, &setups);
        const std::vector<std::size_t> written =
            internal::stamp_texels(prepared, setups, target, &st, threads);
        const ImageReport ir =
            internal::report_image(geo, channel, image, image_label(image), setups, written, &st,
                                   &query, &report.warnings);
        if (ir.texels_written > 0) {
            st.changed_extent = rect_union(st.changed_extent, ir.changed);
            st.max_code = std::max(st.max_code, prepared.code);
        }
        report.texels_written += ir.texels_written;
        report.images.push_back(ir);
    }
    internal::finish_report(opt, &report);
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

std::vector<glm::vec3> Stitcher::wrap_outline(const Box& box) {
    std::vector<glm::vec3> out;
    StitchOptions o;
    o.projection = Projection::Wrap;
    if (!validate_layer(box, o).empty()) return out;
    const BoxFrame frame = internal::make_box_frame(box);
    const internal::WrapMap& map = impl_->wrap(box, frame);
    if (map.report.error.empty())
        internal::wrap_outline(impl_->geo, frame, map, impl_->surface(), &out);
    return out;
}

const std::vector<Coverage>& Stitcher::coverage(int image) {
    return impl_->state(image).coverage;
}

std::vector<ImageRect> Stitcher::plan(const StitchLayer& layer) {
    return impl_->plan(layer);
}

StackReport Stitcher::apply(std::vector<Image>& images, const std::vector<StitchLayer>& layers) {
    StackReport out;
    if (images.size() < impl_->geo.image_sizes.size()) images.resize(impl_->geo.image_sizes.size());
    std::vector<Rect> pad_region(impl_->geo.image_sizes.size());
    for (std::size_t i = 0; i < impl_->states.size(); ++i) {
        ImageState& s = impl_->states[i];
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
