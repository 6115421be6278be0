#include "wrap_projection.h"

#include <algorithm>
#include <cmath>

#include "face_setup.h"

namespace texstitch::internal {

WrapProjection::WrapProjection(const WrapMap& map, const WeldedSurface& surface,
                               const BoxFrame& frame, int width, int height)
    : map_(map),
      surface_(surface),
      to_px_(static_cast<float>(width) / frame.size.x, -static_cast<float>(height) / frame.size.y),
      centre_(0.5f * static_cast<float>(width), 0.5f * static_cast<float>(height)) {}

glm::vec2 WrapProjection::corner_pixel(std::uint32_t triangle, int k) const {
    return centre_ + map_.corner_xy(surface_, triangle, k) * to_px_;
}

DetailAffine WrapProjection::face_map(const FaceSetup& face) const {
    // Barycentric k of texel_xy (x, y) is a[k] x + b[k] y + c[k] (uv_raster.h), so the detail
    // pixel, the corners' pixels weighted by it, is affine in (x, y).
    DetailAffine m;
    for (int k = 0; k < 3; ++k) {
        const glm::vec2 p = corner_pixel(face.triangle, k);
        m.origin += face.uv.c[k] * p;
        m.dx += face.uv.a[k] * p;
        m.dy += face.uv.b[k] * p;
    }
    return m;
}

glm::vec2 WrapProjection::point(const FaceSetup& face, const glm::vec3&,
                                const glm::vec3& w) const {
    return w.x * corner_pixel(face.triangle, 0) + w.y * corner_pixel(face.triangle, 1) +
           w.z * corner_pixel(face.triangle, 2);
}

std::vector<SelectedFace> select_wrapped_faces(const Geometry& g, const BoxFrame& frame,
                                               const WrapMap& map, const WeldedSurface& surface) {
    std::vector<SelectedFace> out;
    for (const std::uint32_t t : map.region) {
        if (map.faces[t] != WrapFace::Mapped) continue;
        SelectedFace f;
        f.triangle = t;
        for (int k = 0; k < 3; ++k) {
            const glm::vec2 xy = map.corner_xy(surface, t, k);
            const float z = frame.box_from_world(g.positions[static_cast<std::size_t>(t) * 3 + k]).z;
            f.box[k] = glm::vec3(xy, z);
        }
        if (!triangle_overlaps_box(f.box[0], f.box[1], f.box[2], frame.half)) continue;
        f.facing = true;
        out.push_back(f);
    }
    return out;
}

void wrap_outline(const Geometry& g, const BoxFrame& frame, const WrapMap& map,
                  const WeldedSurface& surface, std::vector<glm::vec3>* out) {
    out->clear();
    const glm::vec2 half(frame.half);
    for (const SelectedFace& f : select_wrapped_faces(g, frame, map, surface)) {
        const glm::vec3* p = &g.positions[static_cast<std::size_t>(f.triangle) * 3];
        // The four border lines: coordinate `axis` equal to `at`, the other within its half.
        for (int line = 0; line < 4; ++line) {
            const int axis = line / 2, other = 1 - axis;
            const float at = (line % 2 ? 1.0f : -1.0f) * half[axis];
            // Where the face's edges cross the line: parameter along edge k -> k + 1.
            glm::vec2 xy[2];
            glm::vec3 pos[2];
            int n = 0;
            for (int k = 0; k < 3 && n < 2; ++k) {
                const int k1 = (k + 1) % 3;
                const float a = f.box[k][axis] - at, b = f.box[k1][axis] - at;
                if ((a < 0.0f) == (b < 0.0f) || a == b) continue;
                const float t = a / (a - b);
                xy[n] = glm::vec2(f.box[k]) + t * (glm::vec2(f.box[k1]) - glm::vec2(f.box[k]));
                pos[n] = p[k] + t * (p[k1] - p[k]);
                ++n;
            }
            if (n < 2) continue;
            // Clip the crossing to the rectangle's side (the other coordinate within its half).
            float t0 = 0.0f, t1 = 1.0f;
            const float u0 = xy[0][other], du = xy[1][other] - xy[0][other];
            const float lim = half[other];
            if (du != 0.0f) {
                float ta = (-lim - u0) / du, tb = (lim - u0) / du;
                if (ta > tb) std::swap(ta, tb);
                t0 = std::max(t0, ta);
                t1 = std::min(t1, tb);
            } else if (std::fabs(u0) > lim) {
                continue;
            }
            if (!(t0 < t1)) continue;
            out->push_back(pos[0] + t0 * (pos[1] - pos[0]));
            out->push_back(pos[0] + t1 * (pos[1] - pos[0]));
        }
    }
}

namespace {

// A warning naming `faces` (triangle indices) and where they are in the scene.
Warning faces_warning(const Geometry& g, WarningKind kind, std::string message,
                      const std::vector<std::uint32_t>& faces) {
    Warning w;
    w.kind = kind;
    w.message = std::move(message);
    w.face_count = faces.size();
    glm::vec3 sum(0.0f), lo(0.0f), hi(0.0f);
    bool first = true;
    for (const std::uint32_t t : faces) {
        if (w.faces.size() < kMaxWarningFaces) w.faces.push_back(g.faces[t]);
        for (int k = 0; k < 3; ++k) {
            const glm::vec3& p = g.positions[static_cast<std::size_t>(t) * 3 + k];
            lo = first ? p : glm::min(lo, p);
            hi = first ? p : glm::max(hi, p);
            first = false;
            sum += p;
        }
    }
    if (!faces.empty()) w.where = sum / static_cast<float>(faces.size() * 3);
    w.where_min = lo;
    w.where_max = hi;
    return w;
}

}  // namespace

void wrap_warnings(const Geometry& g, const BoxFrame& frame, const WrapMap& map,
                   const WeldedSurface& surface, std::vector<Warning>* out) {
    // The map's own sentences, in its order: folds first, then disconnected parts.
    std::size_t sentence = 0;
    if (map.report.faces_folded > 0 && sentence < map.report.warnings.size()) {
        // The folded faces whose (x, y) bounds meet the detail, as the map counts them.
        const glm::vec2 half(frame.half);
        std::vector<std::uint32_t> folded;
        for (const std::uint32_t t : map.region) {
            if (map.faces[t] != WrapFace::Folded) continue;
            glm::vec2 lo = map.corner_xy(surface, t, 0), hi = lo;
            for (int k = 1; k < 3; ++k) {
                lo = glm::min(lo, map.corner_xy(surface, t, k));
                hi = glm::max(hi, map.corner_xy(surface, t, k));
            }
            if (lo.x <= half.x && hi.x >= -half.x && lo.y <= half.y && hi.y >= -half.y)
                folded.push_back(t);
        }
        out->push_back(faces_warning(g, WarningKind::WrapFolded,
                                     map.report.warnings[sentence++] + "; they are not stamped",
                                     folded));
    }
    if (map.report.faces_disconnected > 0 && sentence < map.report.warnings.size()) {
        std::vector<std::uint32_t> apart;
        for (std::size_t t = 0; t < map.faces.size(); ++t)
            if (map.faces[t] == WrapFace::Disconnected) apart.push_back(static_cast<std::uint32_t>(t));
        out->push_back(faces_warning(g, WarningKind::WrapDisconnected,
                                     map.report.warnings[sentence++], apart));
    }
}

}  // namespace texstitch::internal
