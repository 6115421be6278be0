#include "face_setup.h"

#include "parallel.h"

namespace texstitch::internal {

void setup_faces(const Geometry& geo, const PreparedLayer& layer,
                 const std::vector<const SelectedFace*>& candidates, const TargetImage& target,
                 int threads, std::vector<FaceSetup>* out) {
    std::vector<FaceSetup>& faces = *out;
    faces.clear();
    faces.resize(candidates.size());
    const int channel = static_cast<int>(layer.options.target);
    const Geometry::ChannelUv& ch = geo.channels[channel];
    const int W = target.size.width, H = target.size.height;
    const glm::mat3 rot = layer.frame.box_from_world_rotation;
    const auto in_limits = [&](const Rect& b) {
        for (const Rect& r : target.reach_limits)
            if (!rect_intersection(b, r).empty()) return true;
        return false;
    };
    std::vector<std::uint8_t> keep(candidates.size(), 0);
    parallel_for(threads, candidates.size(), 1024, [&](std::size_t begin, std::size_t end) {
        for (std::size_t c = begin; c < end; ++c) {
            const SelectedFace& f = *candidates[c];
            FaceSetup& s = faces[c];
            s.triangle = f.triangle;
            s.wrap = ch.wrap[f.triangle];
            s.uv = uv_triangle(geo, channel, f.triangle, W, H);
            if (s.uv.degenerate) continue;
            const Rect stored = stored_bounds(s.uv, W, H, wrap_s_of(s.wrap), wrap_t_of(s.wrap));
            s.reach_bounds = rect_intersection(stored, target.reach_limit);
            if (s.reach_bounds.empty() || !in_limits(s.reach_bounds)) continue;
            s.bounds = rect_intersection(stored, target.limit);
            for (int k = 0; k < 3; ++k) {
                s.box[k] = f.box[k];
                s.normal[k] = rot * geo.normals[static_cast<std::size_t>(f.triangle) * 3 + k];
            }
            const glm::vec3 gn = glm::cross(s.box[1] - s.box[0], s.box[2] - s.box[0]);
            const float gl = glm::length(gn);
            s.geometric = gl > 0.0f ? gn / gl : glm::vec3(0.0f, 0.0f, 1.0f);
            if (layer.write == TexelWrite::Normal) {
                float w = 0.0f;
                for (int k = 0; k < 3; ++k) {
                    const glm::vec4 tg =
                        layer.corner_tangents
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
            s.dx = s.uv.a[0] * s.box[0] + s.uv.a[1] * s.box[1] + s.uv.a[2] * s.box[2];
            s.dy = s.uv.b[0] * s.box[0] + s.uv.b[1] * s.box[1] + s.uv.b[2] * s.box[2];
            s.origin = s.uv.c[0] * s.box[0] + s.uv.c[1] * s.box[1] + s.uv.c[2] * s.box[2];
            s.detail = layer.projection.face_map(s);
            s.inside_box = layer.frame.contains(s.box[0]) && layer.frame.contains(s.box[1]) &&
                           layer.frame.contains(s.box[2]);
            s.bias = layer.depth.empty() ? 0.0f : layer.depth.bias(s.geometric);
            s.depth_test = layer.options.occlusion &&
                           !layer.depth.all_visible(s.box[0], s.box[1], s.box[2], s.bias);
            s.filter =
                make_texel_filter(layer.options.filter, s.detail.dx, s.detail.dy, layer.detail);
            keep[c] = 1;
        }
    });
    // Drop the degenerate and clipped-away faces, keeping candidate order.
    std::size_t kept = 0;
    for (std::size_t c = 0; c < faces.size(); ++c) {
        if (!keep[c]) continue;
        if (kept != c) faces[kept] = faces[c];
        ++kept;
    }
    faces.resize(kept);
}

void mark_open_edges(const Geometry& geo, int image, int channel, ImageState* st, TriangleQuery* q,
                     std::vector<FaceSetup>* faces) {
    const ImageState::Across& ac = across_uv_edges(geo, image, channel, st);
    q->next(geo.triangle_count);
    std::vector<FaceSetup>& fs = *faces;
    if (q->face_of.size() != geo.triangle_count) q->face_of.assign(geo.triangle_count, 0);
    for (std::size_t fi = 0; fi < fs.size(); ++fi) {
        q->stamped_in[fs[fi].triangle] = q->query;
        q->face_of[fs[fi].triangle] = static_cast<std::uint32_t>(fi);
    }
    // Union-find over the faces, joined across shared UV edges.
    std::vector<std::uint32_t> parent(fs.size());
    for (std::size_t fi = 0; fi < fs.size(); ++fi) parent[fi] = static_cast<std::uint32_t>(fi);
    const auto find = [&](std::uint32_t a) {
        while (parent[a] != a) a = parent[a] = parent[parent[a]];
        return a;
    };
    for (std::size_t fi = 0; fi < fs.size(); ++fi) {
        FaceSetup& f = fs[fi];
        f.open_edges = false;
        for (int k = 0; k < 3; ++k) {
            const std::size_t slot =
                static_cast<std::size_t>(f.triangle) * 3 + static_cast<std::size_t>(k);
            bool closed = false;
            for (std::uint32_t i = ac.start[slot]; i < ac.start[slot + 1]; ++i) {
                const std::uint32_t t = ac.triangles[i];
                if (q->stamped_in[t] != q->query) continue;
                closed = true;
                const std::uint32_t a = find(static_cast<std::uint32_t>(fi)), b = find(q->face_of[t]);
                if (a != b) parent[std::max(a, b)] = std::min(a, b);
            }
            if (!closed) f.open_edges = true;
        }
    }
    for (std::size_t fi = 0; fi < fs.size(); ++fi) fs[fi].island = find(static_cast<std::uint32_t>(fi));
}

}  // namespace texstitch::internal
