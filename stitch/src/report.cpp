#include "report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "uv_raster.h"

namespace texstitch::internal {

namespace {
std::string format_point(const glm::vec3& p) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "(%.3g, %.3g, %.3g)", static_cast<double>(p.x),
                  static_cast<double>(p.y), static_cast<double>(p.z));
    return buf;
}
}  // namespace

void report_shared_texels(const Geometry& g, int channel, int image, const std::string& label,
                          std::vector<TexelMark>& marks, const Rect& changed,
                          const std::vector<std::uint32_t>& stamped,
                          const std::vector<std::uint32_t>& candidates, std::vector<Warning>* out) {
    const Geometry::ChannelUv& ch = g.channels[channel];
    const ImageSize size = g.image_sizes[static_cast<std::size_t>(image)];
    const int W = size.width, H = size.height;
    std::vector<std::uint32_t> sorted = stamped;
    std::sort(sorted.begin(), sorted.end());
    Warning w;
    w.kind = WarningKind::SharedTexels;
    w.image = image;
    glm::vec3 lo(1e30f), hi(-1e30f), centroid(0.0f);
    std::size_t texels = 0;
    for (const std::uint32_t t : candidates) {
        if (ch.image[t] != image) continue;
        if (std::binary_search(sorted.begin(), sorted.end(), static_cast<std::uint32_t>(t)))
            continue;
        const UvTriangle tri = uv_triangle(g, channel, t, W, H);
        if (tri.degenerate) continue;
        const Wrap ws = wrap_s_of(ch.wrap[t]), wt = wrap_t_of(ch.wrap[t]);
        if (rect_intersection(stored_bounds(tri, W, H, ws, wt), changed).empty()) continue;
        std::size_t hits = 0;
        rasterize_uv(
            tri, W, H, ws, wt, changed, 0.0f,
            [&](int i, int j, float, float, float, float, float, bool inside) {
                TexelMark& m = marks[static_cast<std::size_t>(j) * W + i];
                if (!inside || (m != TexelMark::Written && m != TexelMark::Counted)) return;
                ++hits;
                if (m == TexelMark::Written) {
                    m = TexelMark::Counted;  // each texel once, however many faces share it
                    ++texels;
                }
            });
        if (hits == 0) continue;
        if (w.faces.size() < kMaxWarningFaces) w.faces.push_back(g.faces[t]);
        ++w.face_count;
        for (int k = 0; k < 3; ++k) {
            lo = glm::min(lo, g.positions[t * 3 + k]);
            hi = glm::max(hi, g.positions[t * 3 + k]);
            centroid += g.positions[t * 3 + k];
        }
    }
    for (int y = changed.y0; y < changed.y1; ++y) {
        for (int x = changed.x0; x < changed.x1; ++x) {
            TexelMark& m = marks[static_cast<std::size_t>(y) * W + x];
            if (m == TexelMark::Counted) m = TexelMark::Written;
        }
    }
    if (w.face_count == 0) return;
    centroid /= static_cast<float>(3 * w.face_count);
    w.texel_count = texels;
    w.where = centroid;
    w.where_min = lo;
    w.where_max = hi;
    w.message = std::to_string(texels) + " stamped texels of " + label + " are also used by " +
                std::to_string(w.face_count) +
                " faces that were not stamped (mirrored or overlapping UVs), around " +
                format_point(centroid) + ", within " + format_point(lo) + " to " +
                format_point(hi) + ": the detail will appear there too";
    out->push_back(std::move(w));
}

void report_texel_density(const std::vector<FaceResult>& faces, const std::string& label, int image,
                          std::vector<Warning>* out) {
    std::vector<std::pair<float, std::size_t>> v;
    std::size_t total = 0;
    for (const FaceResult& f : faces) {
        v.emplace_back(f.detail_per_texel, f.texels);
        total += f.texels;
    }
    if (total == 0) return;
    std::sort(v.begin(), v.end());
    std::size_t acc = 0;
    float median = v.back().first;
    for (const auto& [value, n] : v) {
        acc += n;
        if (acc * 2 >= total) {
            median = value;
            break;
        }
    }
    if (!(median > 2.0f)) return;
    Warning w;
    w.kind = WarningKind::LowTexelDensity;
    w.image = image;
    w.factor = median;
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "the texel density of %s is %.1fx below the detail's: each texel averages about "
                  "%.1f x %.1f detail "
                  "pixels, so the detail will blur; a larger target texture (or a smaller detail) "
                  "would match",
                  label.c_str(), static_cast<double>(median), static_cast<double>(median),
                  static_cast<double>(median));
    w.message = buf;
    out->push_back(std::move(w));
}

Warning nothing_hit(Channel target) {
    Warning w;
    w.kind = WarningKind::NothingHit;
    w.message =
        std::string("the box touches no face that has a ") + channel_name(target) + " texture";
    return w;
}

ImageReport report_image(const Geometry& geo, int channel, int image, const std::string& label,
                         const std::vector<FaceSetup>& faces,
                         const std::vector<std::size_t>& written, ImageState* st, TriangleQuery* q,
                         std::vector<Warning>* out) {
    ImageReport ir;
    ir.image = image;
    std::vector<FaceResult> results;
    std::vector<std::uint8_t> wrote(faces.size(), 0);
    for (std::size_t fi = 0; fi < faces.size(); ++fi) {
        const std::size_t n = written[fi];
        if (n == 0) continue;
        wrote[fi] = 1;
        ir.faces_stamped += 1;
        ir.texels_written += n;
        results.push_back({faces[fi].triangle, n, faces[fi].filter.major});
    }
    if (ir.texels_written == 0) return ir;
    // The changed rect: the bounds of the faces that wrote (a texel or two generous).
    Rect changed;
    for (std::size_t fi = 0; fi < faces.size(); ++fi) {
        if (wrote[fi]) changed = rect_union(changed, faces[fi].bounds);
    }
    ir.changed = changed;
    for (std::size_t fi = 0; fi < faces.size(); ++fi) {
        if (wrote[fi]) merge_image_rect(ir.parts, image, faces[fi].bounds);
    }
    std::vector<std::uint32_t> stamped;
    for (std::size_t fi = 0; fi < faces.size(); ++fi) {
        if (wrote[fi]) stamped.push_back(faces[fi].triangle);
    }
    const std::vector<std::uint32_t> near = triangles_near(geo, image, channel, changed, st, q);
    report_shared_texels(geo, channel, image, label, st->marks, changed, stamped, near, out);
    report_texel_density(results, label, image, out);
    return ir;
}

void finish_report(const StitchOptions& options, StitchReport* report) {
    report->status =
        report->texels_written > 0 ? StitchStatus::Stamped : StitchStatus::NothingStamped;
    if (report->texels_written > 0 || report->faces_selected == 0) return;
    Warning w;
    w.kind = WarningKind::NothingStamped;
    w.message =
        std::to_string(report->faces_selected) + " faces are inside the box but none was stamped" +
        (report->faces_facing == 0 && options.facing ? ": they all face away from the projector"
                                                     : "");
    report->warnings.push_back(std::move(w));
}

}  // namespace texstitch::internal
