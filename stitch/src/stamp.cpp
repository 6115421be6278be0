#include "stamp.h"

#include <algorithm>
#include <cmath>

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

// One texel as a pass hands it to the shader.
struct Texel {
    std::size_t index;  // stored texel, row-major
    glm::vec3 p;        // its point on the face, box space
    glm::vec2 dp;       // that point's detail pixel coordinates
    float x, y;         // the unwrapped texel_xy centre
    bool border;        // from the border pass: w holds the barycentrics of p (else unset)
    float w0, w1, w2;
};

// Decides single texels of one layer in one target image of storage type kType.
template <PixelType kType>
class TexelShader {
  public:
    using Stored = typename TexelCodec<kType>::Stored;

    TexelShader(const PreparedLayer& layer, const TargetImage& target, ImageState* st)
        : layer_(layer),
          route_(target.route),
          srgb_(target.srgb),
          texels_(reinterpret_cast<Stored*>(target.image->pixels.data())),
          channels_(target.image->channels),
          marks_(st->marks.data()),
          changed_(st->changed.data()) {}

    TexelMark* marks() const { return marks_; }

    // Stamps texel t of face s, whose footprint is bilinear_only or not: returns true after
    // writing it (marked Written or Border, its changed code raised), false leaving it and its
    // mark as they are (outside the box, faded out, hidden, or a sample that changes nothing).
    TEXSTITCH_INLINE bool shade(const FaceSetup& s, bool bilinear_only, Texel t) const {
        const StitchOptions& opt = layer_.options;
        const BoxFrame& frame = layer_.frame;
        if (!s.inside_box && !frame.contains(t.p)) return false;
        float cover = opt.opacity;
        if (layer_.fades) {
            if (opt.angle_fade_start < opt.angle_fade_end) {
                if (!t.border) barycentrics_at(s.uv, t.x, t.y, &t.w0, &t.w1, &t.w2);
                const glm::vec3 n = t.w0 * s.normal[0] + t.w1 * s.normal[1] + t.w2 * s.normal[2];
                const float nl = glm::length(n);
                cover *= angle_fade(opt, layer_.cos_start, layer_.cos_end,
                                    nl > 0.0f ? n.z / nl : s.geometric.z);
            }
            if (opt.depth_fade > 0.0f) {
                const float from_back = (t.p.z + frame.half.z) / frame.size.z;
                cover *= std::fmin(1.0f, from_back / opt.depth_fade);
            }
            if (!(cover > 0.0f)) return false;
        }
        if (s.depth_test && !layer_.depth.visible(t.p, s.bias)) return false;
        const DetailPyramid& pyr = layer_.detail;
        const glm::vec4 sample = bilinear_only ? bilinear_sample(pyr.levels[0], t.dp.x, t.dp.y)
                                               : sample_detail(pyr, s.footprint, t.dp.x, t.dp.y);
        Stored* texel = texels_ + t.index * static_cast<std::size_t>(channels_);
        if (layer_.write == TexelWrite::Colour) {
            if (!composite_texel<kType>(texel, channels_, srgb_, opt.blend, sample, cover))
                return false;
        } else if (layer_.write == TexelWrite::Data) {
            if (!composite_data<kType>(texel, route_, opt.blend, sample, cover)) return false;
        } else {
            if (!(sample.a > 0.0f)) return false;
            // The surface frame here: interpolated normal and tangent.
            glm::vec3 n, tg;
            if (t.border) {
                n = t.w0 * s.normal[0] + t.w1 * s.normal[1] + t.w2 * s.normal[2];
                tg = t.w0 * s.tangent[0] + t.w1 * s.tangent[1] + t.w2 * s.tangent[2];
            } else {
                n = s.n_origin + t.x * s.n_dx + t.y * s.n_dy;
                tg = s.t_origin + t.x * s.t_dx + t.y * s.t_dy;
            }
            const glm::vec3 d = detail_normal(sample);
            glm::vec3 dt;
            if (!detail_in_tangent_space(d, n, tg, s.handedness, &dt)) return false;
            if (!composite_normal<kType>(texel, dt, sample.a * cover)) return false;
        }
        marks_[t.index] = t.border ? TexelMark::Border : TexelMark::Written;
        changed_[t.index] = std::max(changed_[t.index], layer_.code);
        return true;
    }

  private:
    const PreparedLayer& layer_;
    const DataRoute& route_;
    bool srgb_;
    Stored* texels_;
    int channels_;
    TexelMark* marks_;
    std::uint8_t* changed_;
};

// The centre pass over the texels of `band`: each texel not yet written takes its point from the
// face's affine maps, evaluated from its own x (never by stepping from the span's start: the start
// moves with the clip, and a re-stitch clipped to a dirty rect must round exactly as the full
// stitch does). counts[f] grows by the texels face f wrote.
template <PixelType kType>
void centre_pass(const TexelShader<kType>& shader, const std::vector<FaceSetup>& faces,
                 const TargetImage& target, const Rect& band, std::uint32_t* counts) {
    const int W = target.size.width, H = target.size.height;
    TexelMark* marks = shader.marks();
    for (std::size_t fi = 0; fi < faces.size(); ++fi) {
        const FaceSetup& s = faces[fi];
        const Rect in_band = rect_intersection(s.bounds, band);
        if (in_band.empty()) continue;
        const bool bilinear_only = s.footprint.bilinear_only();
        std::uint32_t count = 0;
        for (const Rect& lim : target.limits) {
            const Rect r = rect_intersection(in_band, lim);
            if (r.empty()) continue;
            for_each_centre_span(
                s.uv, W, H, wrap_s_of(s.wrap), wrap_t_of(s.wrap), r,
                [&](int jj, int ii, int n, float x, float y) {
                    std::size_t idx =
                        static_cast<std::size_t>(jj) * W + static_cast<std::size_t>(ii);
                    const glm::vec3 row = s.origin + y * s.dy;
                    const glm::vec2 drow = s.detail.origin + y * s.detail.dy;
                    for (int k = 0; k < n; ++k, ++idx, x += 1.0f) {
                        if (is_written(marks[idx])) continue;
                        const glm::vec3 p = row + x * s.dx;
                        const glm::vec2 dp = drow + x * s.detail.dx;
                        marks[idx] = TexelMark::Decided;
                        count += shader.shade(s, bilinear_only,
                                              Texel{idx, p, dp, x, y, false, 0.0f, 0.0f, 0.0f})
                                     ? 1
                                     : 0;
                    }
                });
        }
        counts[fi] += count;
    }
}

// The border pass over the texels of `band`: each still Untouched texel within bilinear reach of
// a face with an open edge takes the face's nearest point and that point's detail pixel from the
// projection. counts[f] grows by the texels face f wrote.
template <PixelType kType>
void border_pass(const TexelShader<kType>& shader, const DetailProjection& projection,
                 const std::vector<FaceSetup>& faces, const TargetImage& target, const Rect& band,
                 std::uint32_t* counts) {
    const int W = target.size.width, H = target.size.height;
    TexelMark* marks = shader.marks();
    for (std::size_t fi = 0; fi < faces.size(); ++fi) {
        const FaceSetup& s = faces[fi];
        if (!s.open_edges) continue;
        const Rect in_band = rect_intersection(s.bounds, band);
        if (in_band.empty()) continue;
        const bool bilinear_only = s.footprint.bilinear_only();
        std::uint32_t count = 0;
        for (const Rect& lim : target.limits) {
            const Rect r = rect_intersection(in_band, lim);
            if (r.empty()) continue;
            rasterize_uv(
                s.uv, W, H, wrap_s_of(s.wrap), wrap_t_of(s.wrap), r, 1.0f,
                [&](int i, int j, float x, float y, float w0, float w1, float w2, bool inside) {
                    if (inside) return;
                    const std::size_t idx =
                        static_cast<std::size_t>(j) * W + static_cast<std::size_t>(i);
                    if (marks[idx] != TexelMark::Untouched) return;
                    nearest_barycentrics(s.uv, x, y, &w0, &w1, &w2);
                    const glm::vec3 p = w0 * s.box[0] + w1 * s.box[1] + w2 * s.box[2];
                    const glm::vec2 dp = projection.point(s, p, glm::vec3(w0, w1, w2));
                    count +=
                        shader.shade(s, bilinear_only, Texel{idx, p, dp, x, y, true, w0, w1, w2})
                            ? 1
                            : 0;
                });
        }
        counts[fi] += count;
    }
}

template <PixelType kType>
void stamp_band(const PreparedLayer& layer, const std::vector<FaceSetup>& faces,
                const TargetImage& target, ImageState* st, const Rect& band,
                std::uint32_t* counts) {
    const TexelShader<kType> shader(layer, target, st);
    centre_pass(shader, faces, target, band, counts);
    border_pass(shader, layer.projection, faces, target, band, counts);
}

}  // namespace

std::vector<std::size_t> stamp_texels(const PreparedLayer& layer,
                                      const std::vector<FaceSetup>& faces,
                                      const TargetImage& target, ImageState* st, int threads) {
    const int W = target.size.width;
    Rect touched;
    for (const FaceSetup& f : faces) touched = rect_union(touched, f.bounds);
    for (int y = touched.y0; y < touched.y1; ++y) {
        std::fill_n(st->marks.data() + static_cast<std::size_t>(y) * W + touched.x0,
                    touched.x1 - touched.x0, TexelMark::Untouched);
    }
    const std::size_t rows =
        touched.empty() ? 0 : static_cast<std::size_t>(touched.y1 - touched.y0);
    const std::size_t bands = chunk_count(threads, rows, 64);
    std::vector<std::vector<std::uint32_t>> written(bands,
                                                    std::vector<std::uint32_t>(faces.size(), 0));
    parallel_chunks(threads, rows, 64, [&](std::size_t band, std::size_t row0, std::size_t row1) {
        const Rect band_rect{touched.x0, touched.y0 + static_cast<int>(row0), touched.x1,
                             touched.y0 + static_cast<int>(row1)};
        std::uint32_t* counts = written[band].data();
        switch (target.image->type) {
            case PixelType::U8:
                stamp_band<PixelType::U8>(layer, faces, target, st, band_rect, counts);
                break;
            case PixelType::U16:
                stamp_band<PixelType::U16>(layer, faces, target, st, band_rect, counts);
                break;
            case PixelType::F32:
                stamp_band<PixelType::F32>(layer, faces, target, st, band_rect, counts);
                break;
        }
    });
    std::vector<std::size_t> total(faces.size(), 0);
    for (const std::vector<std::uint32_t>& band : written) {
        for (std::size_t fi = 0; fi < faces.size(); ++fi) total[fi] += band[fi];
    }
    return total;
}

}  // namespace texstitch::internal
