#include "stamp.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

#include "parallel.h"

namespace texstitch::internal {

namespace {

// The angle fade's coverage at cos_theta (the surface normal against box +Z): 1 up to the start
// angle, 0 from the end angle on, smoothstep between.
float angle_fade(const StitchOptions& o, float cos_start, float cos_end, float cos_theta) {
    if (!(o.angle_fade_start < o.angle_fade_end)) return 1.0f;
    if (cos_theta >= cos_start) return 1.0f;
    if (cos_theta <= cos_end) return 0.0f;
    const float t = (cos_theta - cos_end) / (cos_start - cos_end);
    return t * t * (3.0f - 2.0f * t);
}

constexpr int kTile = 128;  // side of a tile of written texels

// What the claim pass decided about one texel of a tile's sample rect, in face order.
//   None      no stamped face has decided it.
//   Declined  its centre lies in a stamped face that leaves it (outside the box, faded out,
//             hidden): the border pass keeps away, a later face's centre may still claim it.
//   Weak      claimed, but the claiming face's detail is transparent there: a later face whose
//             detail is not may take it over (mirrored UVs).
//   Strong    claimed, for good.
enum class Claim : std::uint8_t { None, Declined, Weak, Strong };

// A claimed texel: what compositing needs besides its value.
struct Pending {
    float x, y;        // the unwrapped texel_xy centre
    float w0, w1, w2;  // border claims: the barycentrics of the face's point nearest the centre
    float cover;       // opacity times the fades
    std::uint32_t face;
    bool border;  // claimed by the border pass
};

// One tile's working set: its written texels (`inner`, within target.limit) and the texels their
// values read (`sample`: inner grown by the layer's reach, within target.reach_limit).
struct TileScratch {
    Rect inner, sample;
    int sw = 0;
    std::vector<Claim> claim;
    std::vector<Pending> pend;
    std::vector<glm::vec4> node;  // the claimed texel's own filtered sample (premultiplied)
    std::vector<glm::vec4> rows;  // Sharp: node after the cross-texel pass along rows
    std::vector<std::uint32_t> island;

    void reset(const Rect& in, const Rect& smp) {
        inner = in;
        sample = smp;
        sw = smp.x1 - smp.x0;
        const std::size_t n = static_cast<std::size_t>(sw) * (smp.y1 - smp.y0);
        claim.assign(n, Claim::None);
        pend.resize(n);
        node.resize(n);
        rows.resize(n);
        island.assign(n, std::numeric_limits<std::uint32_t>::max());
    }
    std::size_t at(int i, int j) const {
        return static_cast<std::size_t>(j - sample.y0) * sw + static_cast<std::size_t>(i - sample.x0);
    }
};

// The geometric rules of one texel of face s at box-space point p: inside the box, the fades,
// the first surface. Returns the coverage it stamps with, 0 when it stamps nothing.
float texel_cover(const PreparedLayer& layer, const FaceSetup& s, const glm::vec3& p, float x,
                  float y, bool border, float w0, float w1, float w2) {
    const StitchOptions& opt = layer.options;
    const BoxFrame& frame = layer.frame;
    if (!s.inside_box && !frame.contains(p)) return 0.0f;
    float cover = opt.opacity;
    if (layer.fades) {
        if (opt.angle_fade_start < opt.angle_fade_end) {
            if (!border) barycentrics_at(s.uv, x, y, &w0, &w1, &w2);
            const glm::vec3 n = w0 * s.normal[0] + w1 * s.normal[1] + w2 * s.normal[2];
            const float nl = glm::length(n);
            cover *= angle_fade(opt, layer.cos_start, layer.cos_end,
                                nl > 0.0f ? n.z / nl : s.geometric.z);
        }
        if (opt.depth_fade > 0.0f) {
            const float from_back = (p.z + frame.half.z) / frame.size.z;
            cover *= std::fmin(1.0f, from_back / opt.depth_fade);
        }
        if (!(cover > 0.0f)) return 0.0f;
    }
    if (s.depth_test && !layer.depth.visible(p, s.bias)) return 0.0f;
    return cover;
}

// The claim pass over one tile's sample rect: the centre pass, then the border pass, each over the
// tile's faces in selection order (see stamp.h).
void claim_texels(const PreparedLayer& layer, const std::vector<FaceSetup>& faces,
                  const std::uint32_t* tile_faces, std::size_t tile_face_count,
                  const TargetImage& target, TileScratch* t) {
    const int W = target.size.width, H = target.size.height;
    const DetailPyramid& pyr = layer.detail;
    const auto claim = [&](std::size_t li, const FaceSetup& s, std::uint32_t fi, float cover,
                           const glm::vec2& dp, const Pending& p) {
        const glm::vec4 v = sample_texel(pyr, s.filter, dp.x, dp.y);
        if (v.a > 0.0f) {
            t->claim[li] = Claim::Strong;
        } else if (t->claim[li] == Claim::Weak) {
            return;  // the first transparent claim stands
        } else {
            t->claim[li] = Claim::Weak;
        }
        t->node[li] = v;
        t->pend[li] = p;
        t->pend[li].cover = cover;
        t->pend[li].face = fi;
        t->island[li] = s.island;
    };
    for (std::size_t k = 0; k < tile_face_count; ++k) {
        const std::uint32_t fi = tile_faces[k];
        const FaceSetup& s = faces[fi];
        const Rect r = rect_intersection(s.reach_bounds, t->sample);
        if (r.empty()) continue;
        for_each_centre_span(
            s.uv, W, H, wrap_s_of(s.wrap), wrap_t_of(s.wrap), r,
            [&](int jj, int ii, int n, float x, float y) {
                std::size_t li = t->at(ii, jj);
                const glm::vec3 row = s.origin + y * s.dy;
                const glm::vec2 drow = s.detail.origin + y * s.detail.dy;
                for (int c = 0; c < n; ++c, ++li, x += 1.0f) {
                    if (t->claim[li] == Claim::Strong) continue;
                    const glm::vec3 p = row + x * s.dx;
                    const float cover = texel_cover(layer, s, p, x, y, false, 0, 0, 0);
                    if (!(cover > 0.0f)) {
                        if (t->claim[li] == Claim::None) t->claim[li] = Claim::Declined;
                        continue;
                    }
                    claim(li, s, fi, cover, drow + x * s.detail.dx,
                          Pending{x, y, 0.0f, 0.0f, 0.0f, 0.0f, 0, false});
                }
            });
    }
    for (std::size_t k = 0; k < tile_face_count; ++k) {
        const std::uint32_t fi = tile_faces[k];
        const FaceSetup& s = faces[fi];
        if (!s.open_edges) continue;
        const Rect r = rect_intersection(s.reach_bounds, t->sample);
        if (r.empty()) continue;
        rasterize_uv(s.uv, W, H, wrap_s_of(s.wrap), wrap_t_of(s.wrap), r, 1.0f,
                     [&](int i, int j, float x, float y, float w0, float w1, float w2, bool inside) {
                         if (inside) return;
                         const std::size_t li = t->at(i, j);
                         const Claim c = t->claim[li];
                         if (c != Claim::None && !(c == Claim::Weak && t->pend[li].border)) return;
                         nearest_barycentrics(s.uv, x, y, &w0, &w1, &w2);
                         const glm::vec3 p = w0 * s.box[0] + w1 * s.box[1] + w2 * s.box[2];
                         const float cover = texel_cover(layer, s, p, x, y, true, w0, w1, w2);
                         if (!(cover > 0.0f)) return;
                         const glm::vec2 dp =
                             layer.projection.point(s, p, glm::vec3(w0, w1, w2));
                         claim(li, s, fi, cover, dp, Pending{x, y, w0, w1, w2, 0.0f, 0, true});
                     });
    }
}

// The Sharp filter's cross-texel pass (detail_sampling.h kCrossWeights): along each row of the
// sample rect into `rows` (for the inner columns), then along each inner column into `node`,
// over runs of claimed texels of one island, continued past a run's ends by point reflection. A texel
// of a face whose filter has no cross pass (magnified) keeps its value. Then clamps to a valid
// premultiplied value: the sharpening overshoots at hard edges.
void cross_filter(const std::vector<FaceSetup>& faces, TileScratch* t) {
    const Rect& S = t->sample;
    const Rect& I = t->inner;
    const auto claimed = [&](std::size_t li) { return t->claim[li] >= Claim::Weak; };
    const auto filter_run = [&](int a, int b, int lo, int hi, auto index, const glm::vec4* in,
                                glm::vec4* out) {
        // Texels a..b (inclusive) form a run; write positions lo..hi within it.
        for (int i = std::max(a, lo); i <= std::min(b, hi); ++i) {
            const std::size_t li = index(i);
            if (!faces[t->pend[li].face].filter.cross) {
                out[li] = in[li];
                continue;
            }
            // Past the run's ends its values are continued by point reflection through the end
            // texel (2 v[a] - v[2a - m]), so a detail that is linear across the run stays exact.
            const auto value = [&](int m) {
                if (m < a) return 2.0f * in[index(a)] - in[index(std::min(2 * a - m, b))];
                if (m > b) return 2.0f * in[index(b)] - in[index(std::max(2 * b - m, a))];
                return in[index(m)];
            };
            glm::vec4 v = kCrossWeights[0] * in[li];
            for (int k = 1; k <= kCrossReach; ++k) v += kCrossWeights[k] * (value(i - k) + value(i + k));
            out[li] = v;
        }
    };
    const auto runs = [&](int from, int to, auto index, auto&& fn) {
        int i = from;
        while (i < to) {
            const std::size_t li = index(i);
            if (!claimed(li)) {
                ++i;
                continue;
            }
            const std::uint32_t isl = t->island[li];
            int b = i;
            while (b + 1 < to && claimed(index(b + 1)) && t->island[index(b + 1)] == isl) ++b;
            fn(i, b);
            i = b + 1;
        }
    };
    for (int j = S.y0; j < S.y1; ++j) {
        const auto index = [&](int i) { return t->at(i, j); };
        runs(S.x0, S.x1, index, [&](int a, int b) {
            filter_run(a, b, I.x0, I.x1 - 1, index, t->node.data(), t->rows.data());
        });
    }
    for (int i = I.x0; i < I.x1; ++i) {
        const auto index = [&](int j) { return t->at(i, j); };
        runs(S.y0, S.y1, index, [&](int a, int b) {
            filter_run(a, b, I.y0, I.y1 - 1, index, t->rows.data(), t->node.data());
        });
    }
    for (int j = I.y0; j < I.y1; ++j) {
        for (std::size_t li = t->at(I.x0, j), e = li + (I.x1 - I.x0); li < e; ++li) {
            if (!claimed(li)) continue;
            glm::vec4& v = t->node[li];
            v.a = std::clamp(v.a, 0.0f, 1.0f);
            v.r = std::clamp(v.r, 0.0f, v.a);
            v.g = std::clamp(v.g, 0.0f, v.a);
            v.b = std::clamp(v.b, 0.0f, v.a);
        }
    }
}

// Composites the claimed texels of the tile's inner rect within the limits into the target, in
// its own encoding, and marks every texel there (texel_mark.h). counts[f] grows by the texels
// face f wrote.
template <PixelType kType>
void write_tile(const PreparedLayer& layer, const std::vector<FaceSetup>& faces,
                const TargetImage& target, ImageState* st, const TileScratch& t,
                std::uint32_t* counts) {
    using Stored = typename TexelCodec<kType>::Stored;
    const StitchOptions& opt = layer.options;
    const int W = target.size.width;
    const int channels = target.image->channels;
    Stored* texels = reinterpret_cast<Stored*>(target.image->pixels.data());
    const Rect clear = rect_intersection(t.inner, target.limit);
    for (int j = clear.y0; j < clear.y1; ++j) {
        std::fill_n(st->marks.data() + static_cast<std::size_t>(j) * W + clear.x0,
                    clear.x1 - clear.x0, TexelMark::Untouched);
    }
    for (const Rect& lim : target.limits) {
        const Rect r = rect_intersection(t.inner, lim);
        for (int j = r.y0; j < r.y1; ++j) {
            for (int i = r.x0; i < r.x1; ++i) {
                const std::size_t li = t.at(i, j);
                const Claim c = t.claim[li];
                const std::size_t idx = static_cast<std::size_t>(j) * W + static_cast<std::size_t>(i);
                if (c == Claim::None) continue;
                if (c == Claim::Declined) {
                    st->marks[idx] = TexelMark::Decided;
                    continue;
                }
                const Pending& p = t.pend[li];
                const FaceSetup& s = faces[p.face];
                const glm::vec4& sample = t.node[li];
                Stored* texel = texels + idx * static_cast<std::size_t>(channels);
                bool wrote = false;
                if (layer.write == TexelWrite::Colour) {
                    wrote = composite_texel<kType>(texel, channels, target.srgb, opt.blend, sample,
                                                   p.cover);
                } else if (layer.write == TexelWrite::Data) {
                    wrote = composite_data<kType>(texel, target.route, opt.blend, sample, p.cover);
                } else if (sample.a > 0.0f) {
                    // The surface frame here: interpolated normal and tangent.
                    glm::vec3 n, tg;
                    if (p.border) {
                        n = p.w0 * s.normal[0] + p.w1 * s.normal[1] + p.w2 * s.normal[2];
                        tg = p.w0 * s.tangent[0] + p.w1 * s.tangent[1] + p.w2 * s.tangent[2];
                    } else {
                        n = s.n_origin + p.x * s.n_dx + p.y * s.n_dy;
                        tg = s.t_origin + p.x * s.t_dx + p.y * s.t_dy;
                    }
                    glm::vec3 dt;
                    wrote = detail_in_tangent_space(detail_normal(sample), n, tg, s.handedness,
                                                    &dt) &&
                            composite_normal<kType>(texel, dt, sample.a * p.cover);
                }
                if (wrote) {
                    st->marks[idx] = p.border ? TexelMark::Border : TexelMark::Written;
                    st->changed[idx] = std::max(st->changed[idx], layer.code);
                    ++counts[p.face];
                } else if (!p.border) {
                    st->marks[idx] = TexelMark::Decided;
                }
            }
        }
    }
}

}  // namespace

std::vector<std::size_t> stamp_texels(const PreparedLayer& layer,
                                      const std::vector<FaceSetup>& faces,
                                      const TargetImage& target, ImageState* st, int threads) {
    std::vector<std::size_t> total(faces.size(), 0);
    Rect touched;
    for (const FaceSetup& f : faces) touched = rect_union(touched, f.bounds);
    if (touched.empty()) return total;
    const int reach = layer.reach;
    const int tiles_x = (touched.x1 - touched.x0 + kTile - 1) / kTile;
    const int tiles_y = (touched.y1 - touched.y0 + kTile - 1) / kTile;
    const std::size_t tile_count = static_cast<std::size_t>(tiles_x) * tiles_y;
    // The faces each tile's sample rect meets, in face order, as compressed rows.
    const auto tile_range = [&](const Rect& b, int* tx0, int* tx1, int* ty0, int* ty1) {
        *tx0 = std::max(0, (b.x0 - reach - touched.x0) / kTile);
        *ty0 = std::max(0, (b.y0 - reach - touched.y0) / kTile);
        *tx1 = std::min(tiles_x - 1, (b.x1 - 1 + reach - touched.x0) / kTile);
        *ty1 = std::min(tiles_y - 1, (b.y1 - 1 + reach - touched.y0) / kTile);
    };
    std::vector<std::uint32_t> start(tile_count + 1, 0);
    for (const FaceSetup& f : faces) {
        int tx0, tx1, ty0, ty1;
        tile_range(f.reach_bounds, &tx0, &tx1, &ty0, &ty1);
        for (int ty = ty0; ty <= ty1; ++ty)
            for (int tx = tx0; tx <= tx1; ++tx) ++start[static_cast<std::size_t>(ty) * tiles_x + tx + 1];
    }
    for (std::size_t i = 0; i < tile_count; ++i) start[i + 1] += start[i];
    std::vector<std::uint32_t> tile_faces(start[tile_count]);
    {
        std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
        for (std::size_t fi = 0; fi < faces.size(); ++fi) {
            int tx0, tx1, ty0, ty1;
            tile_range(faces[fi].reach_bounds, &tx0, &tx1, &ty0, &ty1);
            for (int ty = ty0; ty <= ty1; ++ty)
                for (int tx = tx0; tx <= tx1; ++tx)
                    tile_faces[fill[static_cast<std::size_t>(ty) * tiles_x + tx]++] =
                        static_cast<std::uint32_t>(fi);
        }
    }
    // Tiles differ widely in cost: each thread takes the next tile until none is left.
    const std::size_t workers = chunk_count(threads, tile_count, 1);
    std::vector<std::vector<std::uint32_t>> written(workers,
                                                    std::vector<std::uint32_t>(faces.size(), 0));
    std::atomic<std::size_t> next{0};
    parallel_chunks(threads, workers, 1, [&](std::size_t worker, std::size_t, std::size_t) {
        TileScratch scratch;
        std::uint32_t* counts = written[worker].data();
        for (std::size_t tile = next++; tile < tile_count; tile = next++) {
            if (start[tile] == start[tile + 1]) continue;
            const int tx = static_cast<int>(tile % tiles_x), ty = static_cast<int>(tile / tiles_x);
            const Rect inner{touched.x0 + tx * kTile, touched.y0 + ty * kTile,
                             std::min(touched.x1, touched.x0 + (tx + 1) * kTile),
                             std::min(touched.y1, touched.y0 + (ty + 1) * kTile)};
            const Rect sample = rect_intersection(
                Rect{inner.x0 - reach, inner.y0 - reach, inner.x1 + reach, inner.y1 + reach},
                target.reach_limit);
            scratch.reset(inner, sample);
            claim_texels(layer, faces, tile_faces.data() + start[tile], start[tile + 1] - start[tile],
                         target, &scratch);
            if (reach > 0) cross_filter(faces, &scratch);
            switch (target.image->type) {
                case PixelType::U8:
                    write_tile<PixelType::U8>(layer, faces, target, st, scratch, counts);
                    break;
                case PixelType::U16:
                    write_tile<PixelType::U16>(layer, faces, target, st, scratch, counts);
                    break;
                case PixelType::F32:
                    write_tile<PixelType::F32>(layer, faces, target, st, scratch, counts);
                    break;
            }
        }
    });
    for (const std::vector<std::uint32_t>& w : written) {
        for (std::size_t fi = 0; fi < faces.size(); ++fi) total[fi] += w[fi];
    }
    return total;
}

}  // namespace texstitch::internal
