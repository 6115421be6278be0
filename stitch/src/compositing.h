// Internal: step 6 of the paper, compositing the resampled detail over the existing texel.
//
// Everything happens in linear values: colour targets are decoded from sRGB first, data targets
// are taken as they are. The blend mode gives the fully-covered result B(dst, src); coverage
// (detail alpha x opacity x fades) then mixes dst towards it: out = dst + (B - dst) * coverage.
// The target's alpha channel (2 or 4 channels) is never changed: it is the material's opacity.
#pragma once

#include "pixel_codec.h"
#include "texstitch/tangents.h"
#include "texstitch/types.h"

#if defined(__GNUC__)
#define TEXSTITCH_INLINE inline __attribute__((always_inline))
#else
#define TEXSTITCH_INLINE inline
#endif

namespace texstitch::internal {

inline float blend_channel(BlendMode mode, float dst, float src) {
    switch (mode) {
        case BlendMode::Over:
            return src;
        case BlendMode::Multiply:
            return dst * src;
        case BlendMode::Screen:
            return dst + src - dst * src;
        case BlendMode::Overlay:
            return dst <= 0.5f ? 2.0f * dst * src : 1.0f - 2.0f * (1.0f - dst) * (1.0f - src);
        case BlendMode::Add:
            return dst + src;
        case BlendMode::Max:
            return dst > src ? dst : src;
        case BlendMode::Min:
            return dst < src ? dst : src;
    }
    return src;
}

// One channel of a stored texel as a linear float, and back. T is the storage type.
template <PixelType T>
struct TexelCodec;
template <>
struct TexelCodec<PixelType::U8> {
    using Stored = std::uint8_t;
    static float load(Stored v, bool srgb) {
        return srgb ? srgb8().decode[v] : static_cast<float>(v) * (1.0f / 255.0f);
    }
    static Stored store(float l, bool srgb) {
        if (srgb) return srgb8().encode(l);
        const float v = l <= 0.0f ? 0.0f : (l >= 1.0f ? 1.0f : l);
        return static_cast<Stored>(v * 255.0f + 0.5f);
    }
};
template <>
struct TexelCodec<PixelType::U16> {
    using Stored = std::uint16_t;
    static float load(Stored v, bool srgb) {
        const float f = static_cast<float>(v) * (1.0f / 65535.0f);
        return srgb ? srgb_to_linear(f) : f;
    }
    static Stored store(float l, bool srgb) {
        float v = srgb ? linear_to_srgb(std::fmax(l, 0.0f)) : l;
        v = v <= 0.0f ? 0.0f : (v >= 1.0f ? 1.0f : v);
        return static_cast<Stored>(v * 65535.0f + 0.5f);
    }
};
template <>
struct TexelCodec<PixelType::F32> {
    using Stored = float;
    static float load(Stored v, bool srgb) { return srgb ? srgb_to_linear(v) : v; }
    static Stored store(float l, bool srgb) {
        return srgb ? linear_to_srgb(std::fmax(l, 0.0f)) : l;
    }
};

// Composites premultiplied `src` (rgb * a, a) with extra `coverage` into the texel at `texel`
// (channels consecutive values of the storage type). Returns false, writing nothing, when the
// effective coverage is zero.

template <PixelType T>
TEXSTITCH_INLINE bool composite_texel(typename TexelCodec<T>::Stored* texel, int channels,
                                      bool srgb, BlendMode mode, const glm::vec4& src,
                                      float coverage) {
    using Codec = TexelCodec<T>;
    const float a = src.a * coverage;
    if (!(a > 0.0f)) return false;
    const float inv = 1.0f / src.a;
    const int colour = (channels == 2 || channels == 4) ? channels - 1 : channels;
    if (colour == 1) {
        const float grey = (0.2126f * src.r + 0.7152f * src.g + 0.0722f * src.b) * inv;
        const float dst = Codec::load(texel[0], srgb);
        texel[0] = Codec::store(dst + (blend_channel(mode, dst, grey) - dst) * a, srgb);
        return true;
    }
    if (mode == BlendMode::Over && a >= 1.0f) {
        // Fully covered: the old value does not matter.
        for (int c = 0; c < 3; ++c) texel[c] = Codec::store(src[c] * inv, srgb);
        return true;
    }
    for (int c = 0; c < 3; ++c) {
        const float dst = Codec::load(texel[c], srgb);
        texel[c] = Codec::store(dst + (blend_channel(mode, dst, src[c] * inv) - dst) * a, srgb);
    }
    return true;
}

// Data channels written one component at a time: routes[k] = {target component, detail
// component} (metallicRoughness: roughness into G, metallic into B; occlusion into R), the others
// left alone. Values are linear; `src` is premultiplied.
struct DataRoute {
    int count = 0;
    int dst[4] = {0, 0, 0, 0};
    int src[4] = {0, 0, 0, 0};
};

template <PixelType T>
TEXSTITCH_INLINE bool composite_data(typename TexelCodec<T>::Stored* texel, const DataRoute& route,
                                     BlendMode mode, const glm::vec4& src, float coverage) {
    using Codec = TexelCodec<T>;
    const float a = src.a * coverage;
    if (!(a > 0.0f)) return false;
    const float inv = 1.0f / src.a;
    for (int k = 0; k < route.count; ++k) {
        const float value = src[route.src[k]] * inv;
        const float dst = Codec::load(texel[route.dst[k]], false);
        texel[route.dst[k]] =
            Codec::store(dst + (blend_channel(mode, dst, value) - dst) * a, false);
    }
    return true;
}

// Reoriented normal mapping (Barre-Brisebois and Hill, 2012): `detail` (unit, in the mesh's
// tangent space, relative to the interpolated surface normal) rotated so that its +Z follows
// `base` (unit, the normal the target already holds). Exact for unit inputs.
inline glm::vec3 reorient_normal(const glm::vec3& base, const glm::vec3& detail) {
    const glm::vec3 t(base.x, base.y, base.z + 1.0f);
    if (!(t.z > 1e-6f)) return base;  // the base points straight into the surface
    const glm::vec3 u(-detail.x, -detail.y, detail.z);
    return t * (glm::dot(t, u) / t.z) - u;
}

// The unit normal a premultiplied normal-detail sample holds (detail tangent space: +X the image's
// right, +Y its up, +Z out of the surface). Components within 1e-4 of zero are zero: the 16-bit
// pyramid cannot hold 0.5 exactly, and a flat detail must stay exactly flat.
inline glm::vec3 detail_normal(const glm::vec4& sample) {
    glm::vec3 d = glm::vec3(sample) * (2.0f / sample.a) - 1.0f;
    for (int c = 0; c < 3; ++c)
        if (std::fabs(d[c]) < 1e-4f) d[c] = 0.0f;
    const float l = glm::length(d);
    return l > 1e-6f ? d / l : glm::vec3(0.0f, 0.0f, 1.0f);
}

// The detail's normal `d` expressed in the mesh's tangent frame at a surface point (all vectors
// in box space). The detail's frame is rebuilt on the surface: its Z is the surface normal N, its
// X the box's X axis projected into the tangent plane (the box's Y turned a quarter when X is
// edge-on), its Y completes a right-handed frame. The mesh frame is N, the tangent t made
// perpendicular to N, and B = w * cross(N, T). Both frames share N, so the detail's X sits at an
// angle phi from T in the tangent plane, with cos and sin in the ratio T.x : cross(N, T).x (the
// box X's components along T and along cross(N, T)); no other vector is needed. Returns false
// where the frame is degenerate.
TEXSTITCH_INLINE bool detail_in_tangent_space(const glm::vec3& d, const glm::vec3& n,
                                              const glm::vec3& t, float w, glm::vec3* out) {
    const float nn = glm::dot(n, n);
    if (!(nn > 1e-24f)) return false;
    const glm::vec3 N = n * (1.0f / std::sqrt(nn));
    const glm::vec3 T = t - N * glm::dot(N, t);  // unnormalised: only ratios are used
    const glm::vec3 R = glm::cross(N, T);        // right-handed bitangent, |R| = |T|
    float c = T.x, s = R.x;
    float len2 = c * c + s * s;
    if (!(len2 > 1e-12f * glm::dot(T, T))) {
        // Box X edge-on to the surface: the detail's Y follows the box's Y instead, so X is the
        // box Y's direction turned a quarter clockwise about N.
        c = R.y;
        s = -T.y;
        len2 = c * c + s * s;
        if (!(len2 > 1e-12f * glm::dot(T, T))) return false;
    }
    const float inv = 1.0f / std::sqrt(len2);
    c *= inv;
    s *= inv;
    const float hand = w < 0.0f ? -1.0f : 1.0f;
    *out = glm::vec3(d.x * c - d.y * s, hand * (d.x * s + d.y * c), d.z);
    return true;
}

// Stamps normal `detail` (unit, mesh tangent space) into the tangent-space normal texel (glTF
// encoding v * 2 - 1, at least 3 components; alpha untouched): the texel's normal combined with
// the detail by reoriented normal mapping, then `coverage` blends from the old normal to the
// combined one. Returns false, writing nothing, when the normal does not change (so a flat
// detail leaves every byte as it was).
template <PixelType T>
TEXSTITCH_INLINE bool composite_normal(typename TexelCodec<T>::Stored* texel,
                                       const glm::vec3& detail, float coverage) {
    using Codec = TexelCodec<T>;
    if (!(coverage > 0.0f)) return false;
    glm::vec3 old(Codec::load(texel[0], false), Codec::load(texel[1], false),
                  Codec::load(texel[2], false));
    old = old * 2.0f - 1.0f;
    const float ol = glm::length(old);
    const glm::vec3 base = ol > 1e-6f ? old / ol : glm::vec3(0.0f, 0.0f, 1.0f);
    glm::vec3 n = reorient_normal(base, detail);  // unit for unit inputs
    if (coverage < 1.0f) {
        n = base + (n - base) * coverage;
        const float nl = glm::length(n);
        if (!(nl > 1e-6f)) return false;
        n /= nl;
    }
    const glm::vec3 delta = glm::abs(n - base);
    if (delta.x < 1e-5f && delta.y < 1e-5f && delta.z < 1e-5f) return false;
    const typename Codec::Stored out[3] = {Codec::store(n.x * 0.5f + 0.5f, false),
                                           Codec::store(n.y * 0.5f + 0.5f, false),
                                           Codec::store(n.z * 0.5f + 0.5f, false)};
    if (out[0] == texel[0] && out[1] == texel[1] && out[2] == texel[2]) return false;
    texel[0] = out[0];
    texel[1] = out[1];
    texel[2] = out[2];
    return true;
}

}  // namespace texstitch::internal
