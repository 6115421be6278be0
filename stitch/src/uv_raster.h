// Internal: the texels a UV triangle covers in a W x H texture.
//
// Coordinates are texel_xy (uv * size): texel (i, j) covers [i, i+1] x [j, j+1] and has its centre
// at (i + 0.5, j + 0.5). A texel is reported when the triangle comes within `reach` of its centre
// (per axis), with `centre_inside` telling whether the texel centre itself lies in the triangle
// (edges included). The barycentrics are those of the texel centre; for border
// texels they extrapolate the triangle's affine map, which is what makes border texels continue
// the stamp instead of showing a crack. Wrap modes map the unwrapped texel to the stored one.
#pragma once

#include <algorithm>
#include <cmath>

#include "geometry.h"
#include "texstitch/stitch.h"

namespace texstitch::internal {

inline int wrap_index(int i, int n, Wrap wrap) {
    switch (wrap) {
        case Wrap::Repeat: {
            const int m = i % n;
            return m < 0 ? m + n : m;
        }
        case Wrap::ClampToEdge:
            return (i < 0 || i >= n) ? -1 : i;
        case Wrap::MirroredRepeat: {
            const int period = 2 * n;
            int m = i % period;
            if (m < 0) m += period;
            return m < n ? m : period - 1 - m;
        }
    }
    return -1;
}

struct UvTriangle {
    glm::vec2 xy[3];  // texel_xy
    // Edge functions w_k(p) = a_k * x + b_k * y + c_k for the edge opposite corner k, scaled so
    // that w_0 + w_1 + w_2 = 1 (they are the barycentrics). Valid only if !degenerate.
    float a[3], b[3], c[3];
    float slack[3];  // conservative offset: how far below 0 w_k may go for a touched square
    bool degenerate = true;
};

inline UvTriangle make_uv_triangle(const glm::vec2& p0, const glm::vec2& p1, const glm::vec2& p2) {
    UvTriangle t;
    t.xy[0] = p0;
    t.xy[1] = p1;
    t.xy[2] = p2;
    const glm::dvec2 d0(p0), d1(p1), d2(p2);
    const double area = (d1.x - d0.x) * (d2.y - d0.y) - (d2.x - d0.x) * (d1.y - d0.y);
    if (!(std::fabs(area) > 1e-12) || !std::isfinite(area)) return t;
    const glm::vec2* v = t.xy;
    for (int k = 0; k < 3; ++k) {
        const glm::dvec2 e0(v[(k + 1) % 3]);
        const glm::dvec2 e1(v[(k + 2) % 3]);
        // w_k(p) = cross(e1 - e0, p - e0) / area
        const double a = -(e1.y - e0.y) / area;
        const double b = (e1.x - e0.x) / area;
        const double c = -(a * e0.x + b * e0.y);
        t.a[k] = static_cast<float>(a);
        t.b[k] = static_cast<float>(b);
        t.c[k] = static_cast<float>(c);
        t.slack[k] = static_cast<float>(0.5 * (std::fabs(a) + std::fabs(b)));
    }
    t.degenerate = false;
    return t;
}

// Barycentrics at texel_xy point (x, y), extrapolated outside the triangle.
inline void barycentrics_at(const UvTriangle& t, float x, float y, float* w0, float* w1,
                            float* w2) {
    *w0 = t.a[0] * x + t.b[0] * y + t.c[0];
    *w1 = t.a[1] * x + t.b[1] * y + t.c[1];
    *w2 = t.a[2] * x + t.b[2] * y + t.c[2];
}

// Barycentrics of the point of the triangle nearest to texel_xy point (x, y).
inline void nearest_barycentrics(const UvTriangle& t, float x, float y, float* w0, float* w1,
                                 float* w2) {
    const glm::vec2 p(x, y);
    float best = 3.4e38f;
    float bw[3] = {1.0f, 0.0f, 0.0f};
    for (int k = 0; k < 3; ++k) {
        const int a = (k + 1) % 3, b = (k + 2) % 3;  // edge a-b, opposite corner k
        const glm::vec2 e = t.xy[b] - t.xy[a];
        const float len2 = glm::dot(e, e);
        const float u =
            len2 > 0.0f ? std::clamp(glm::dot(p - t.xy[a], e) / len2, 0.0f, 1.0f) : 0.0f;
        const glm::vec2 q = t.xy[a] + u * e;
        const float d = glm::dot(p - q, p - q);
        if (d < best) {
            best = d;
            bw[k] = 0.0f;
            bw[a] = 1.0f - u;
            bw[b] = u;
        }
    }
    *w0 = bw[0];
    *w1 = bw[1];
    *w2 = bw[2];
}

// Calls f(i, j, x, y, w0, w1, w2, centre_inside) for every texel the triangle touches, where
// (i, j) is the stored texel, (x, y) the unwrapped texel centre and w the barycentrics there.
// Only texels inside `clip` (stored coordinates) are visited. Triangles whose bounds span more
// than `max_tiles` texture tiles along an axis are skipped as broken UVs.
// On the row where the edge functions are w_k = a_k x + r_k, narrows [x_lo, x_hi] to the centres x
// with every w_k >= -slack_k. Returns false if no x qualifies because some a_k is zero.
inline bool row_span(const UvTriangle& t, const float r[3], const float slack[3], float* x_lo,
                     float* x_hi) {
    for (int k = 0; k < 3; ++k) {
        const float bound = -slack[k] - r[k];
        if (t.a[k] > 0.0f)
            *x_lo = std::max(*x_lo, bound / t.a[k]);
        else if (t.a[k] < 0.0f)
            *x_hi = std::min(*x_hi, bound / t.a[k]);
        else if (0.0f < bound)
            return false;
    }
    return true;
}

// reach: 0 visits texels whose centre is inside; 0.5 texels whose square the triangle touches
// (conservative coverage); 1 texels whose bilinear support [c - 1, c + 1] it touches.
template <class F>
void rasterize_uv(const UvTriangle& t, int width, int height, Wrap wrap_s, Wrap wrap_t,
                  const Rect& clip, float reach, F&& f, int max_tiles = 8) {
    if (t.degenerate) return;
    float lo_x = std::min({t.xy[0].x, t.xy[1].x, t.xy[2].x});
    float hi_x = std::max({t.xy[0].x, t.xy[1].x, t.xy[2].x});
    float lo_y = std::min({t.xy[0].y, t.xy[1].y, t.xy[2].y});
    float hi_y = std::max({t.xy[0].y, t.xy[1].y, t.xy[2].y});
    if (!(hi_x - lo_x <= float(max_tiles) * width) || !(hi_y - lo_y <= float(max_tiles) * height))
        return;
    const float grow = reach > 0.5f ? reach - 0.5f : 0.0f;
    const int i0 = static_cast<int>(std::floor(lo_x - grow)),
              i1 = static_cast<int>(std::ceil(hi_x + grow));
    const int j0 = static_cast<int>(std::floor(lo_y - grow)),
              j1 = static_cast<int>(std::ceil(hi_y + grow));
    const float scale = 2.0f * reach;  // slack is the offset for a half-texel square
    const float s0 = scale * t.slack[0], s1 = scale * t.slack[1], s2 = scale * t.slack[2];
    for (int j = j0; j < j1; ++j) {
        const int jj = wrap_index(j, height, wrap_t);
        if (jj < clip.y0 || jj >= clip.y1) continue;
        const float y = float(j) + 0.5f;
        const float r[3] = {t.b[0] * y + t.c[0], t.b[1] * y + t.c[1], t.b[2] * y + t.c[2]};
        const float sl[3] = {s0, s1, s2};
        float x_lo = float(i0) + 0.5f, x_hi = float(i1) - 0.5f;
        if (!row_span(t, r, sl, &x_lo, &x_hi) || !(x_lo <= x_hi)) continue;
        // One texel of margin each side against rounding; the exact test below decides.
        const int first = std::max(i0, static_cast<int>(std::floor(x_lo - 0.5f)) - 1);
        const int last = std::min(i1 - 1, static_cast<int>(std::ceil(x_hi - 0.5f)) + 1);
        if (first > last) continue;
        int ii = wrap_index(first, width, wrap_s);
        for (int i = first; i <= last; ++i) {
            if (i != first) {
                // Stepping the stored column without a division per texel.
                if (wrap_s == Wrap::Repeat)
                    ii = ii + 1 == width ? 0 : ii + 1;
                else if (wrap_s == Wrap::ClampToEdge)
                    ii = i < width ? i : -1;
                else
                    ii = wrap_index(i, width, wrap_s);
            }
            const float x = float(i) + 0.5f;
            const float w0 = t.a[0] * x + r[0];
            const float w1 = t.a[1] * x + r[1];
            const float w2 = t.a[2] * x + r[2];
            if (w0 < -s0 || w1 < -s1 || w2 < -s2) continue;
            if (ii < clip.x0 || ii >= clip.x1) continue;
            const bool inside = w0 >= 0.0f && w1 >= 0.0f && w2 >= 0.0f;
            f(ii, jj, x, y, w0, w1, w2, inside);
        }
    }
}

// Calls f(jj, ii, n, x, y) for every run of texels whose centres lie inside the triangle (edges
// included, decided exactly per texel like rasterize_uv with reach 0): n stored texels (ii, jj) to
// (ii + n - 1, jj), the first at unwrapped centre (x, y), inside `clip`. Along a run the texel
// centre steps by one in x, so callers can advance affine quantities by additions.
template <class F>
void for_each_centre_span(const UvTriangle& t, int width, int height, Wrap wrap_s, Wrap wrap_t,
                          const Rect& clip, F&& f, int max_tiles = 8) {
    if (t.degenerate) return;
    const float lo_x = std::min({t.xy[0].x, t.xy[1].x, t.xy[2].x});
    const float hi_x = std::max({t.xy[0].x, t.xy[1].x, t.xy[2].x});
    const float lo_y = std::min({t.xy[0].y, t.xy[1].y, t.xy[2].y});
    const float hi_y = std::max({t.xy[0].y, t.xy[1].y, t.xy[2].y});
    if (!(hi_x - lo_x <= float(max_tiles) * width) || !(hi_y - lo_y <= float(max_tiles) * height))
        return;
    const int i0 = static_cast<int>(std::floor(lo_x)), i1 = static_cast<int>(std::ceil(hi_x));
    const int j0 = static_cast<int>(std::floor(lo_y)), j1 = static_cast<int>(std::ceil(hi_y));
    for (int j = j0; j < j1; ++j) {
        const int jj = wrap_index(j, height, wrap_t);
        if (jj < clip.y0 || jj >= clip.y1) continue;
        const float y = float(j) + 0.5f;
        const float r[3] = {t.b[0] * y + t.c[0], t.b[1] * y + t.c[1], t.b[2] * y + t.c[2]};
        const auto inside = [&](int i) {
            const float x = float(i) + 0.5f;
            return t.a[0] * x + r[0] >= 0.0f && t.a[1] * x + r[1] >= 0.0f &&
                   t.a[2] * x + r[2] >= 0.0f;
        };
        const float no_slack[3] = {0.0f, 0.0f, 0.0f};
        float x_lo = float(i0) + 0.5f, x_hi = float(i1) - 0.5f;
        if (!row_span(t, r, no_slack, &x_lo, &x_hi) || !(x_lo <= x_hi + 1.0f)) continue;
        int first = std::max(i0, static_cast<int>(std::ceil(x_lo - 0.5f)));
        int last = std::min(i1 - 1, static_cast<int>(std::floor(x_hi - 0.5f)));
        // The division may round a texel either way at the ends: settle them with the exact test.
        while (first - 1 >= i0 && inside(first - 1)) --first;
        while (first <= last && !inside(first)) ++first;
        while (last + 1 < i1 && inside(last + 1)) ++last;
        while (last >= first && !inside(last)) --last;
        // Split the run where the stored column jumps (a wrap) and clip it.
        for (int i = first; i <= last;) {
            const int ii = wrap_index(i, width, wrap_s);
            if (ii < 0) {  // clamped away
                ++i;
                continue;
            }
            // Stored columns increase with i, except in the mirrored tiles of MirroredRepeat
            // (odd tiles), which are visited a texel at a time.
            const int tile = i >= 0 ? i / width : -((-i + width - 1) / width);
            const bool forward = wrap_s != Wrap::MirroredRepeat || (tile % 2) == 0;
            const int n = forward ? std::min(last - i + 1, width - ii) : 1;
            const int a = std::max(ii, clip.x0), b = std::min(ii + n, clip.x1);
            if (a < b) f(jj, a, b - a, float(i + (a - ii)) + 0.5f, y);
            i += n;
        }
    }
}

// Geometry's packed per-triangle wrap modes.
inline Wrap wrap_s_of(std::uint8_t packed) {
    return static_cast<Wrap>(packed & 0xF);
}
inline Wrap wrap_t_of(std::uint8_t packed) {
    return static_cast<Wrap>(packed >> 4);
}

// The stored texel range [lo, hi) that unwrapped texels [i0, i1) land on.
inline void stored_range(int i0, int i1, int n, Wrap wrap, int* lo, int* hi) {
    if (wrap == Wrap::ClampToEdge) {
        *lo = std::max(i0, 0);
        *hi = std::min(i1, n);
        return;
    }
    const auto tile = [n](int i) { return i >= 0 ? i / n : -((-i + n - 1) / n); };
    if (i1 - i0 >= n || tile(i0) != tile(i1 - 1)) {
        *lo = 0;
        *hi = n;
        return;
    }
    const int a = wrap_index(i0, n, wrap), b = wrap_index(i1 - 1, n, wrap);
    *lo = std::min(a, b);
    *hi = std::max(a, b) + 1;
}

// The stored texels a face may touch (its UV bounds plus two texels, wrapped), or an empty rect
// for broken UVs spanning more than 8 tiles.
inline Rect stored_bounds(const UvTriangle& t, int w, int h, Wrap ws, Wrap wt) {
    // Two texels beyond the UV bounds: the bilinear border pass reaches one texel further.
    const float lo_x = std::min({t.xy[0].x, t.xy[1].x, t.xy[2].x}) - 2.0f;
    const float hi_x = std::max({t.xy[0].x, t.xy[1].x, t.xy[2].x}) + 2.0f;
    const float lo_y = std::min({t.xy[0].y, t.xy[1].y, t.xy[2].y}) - 2.0f;
    const float hi_y = std::max({t.xy[0].y, t.xy[1].y, t.xy[2].y}) + 2.0f;
    if (!(hi_x - lo_x < 8.0f * w) || !(hi_y - lo_y < 8.0f * h)) return {};
    Rect r;
    stored_range(static_cast<int>(std::floor(lo_x)), static_cast<int>(std::ceil(hi_x)), w, ws,
                 &r.x0, &r.x1);
    stored_range(static_cast<int>(std::floor(lo_y)), static_cast<int>(std::ceil(hi_y)), h, wt,
                 &r.y0, &r.y1);
    return r.empty() ? Rect{} : r;
}

// Triangle t's UVs in `channel` scaled to a w x h texture's texel_xy.
inline UvTriangle uv_triangle(const Geometry& g, int channel, std::uint32_t t, int w, int h) {
    const glm::vec2* uv = &g.channels[channel].uv[static_cast<std::size_t>(t) * 3];
    const glm::vec2 scale(static_cast<float>(w), static_cast<float>(h));
    return make_uv_triangle(uv[0] * scale, uv[1] * scale, uv[2] * scale);
}

}  // namespace texstitch::internal
