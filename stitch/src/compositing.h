// Internal: step 6 of the paper, compositing the resampled detail over the existing texel.
//
// Everything happens in linear values: colour targets are decoded from sRGB first, data targets
// are taken as they are. The blend mode gives the fully-covered result B(dst, src); coverage
// (detail alpha x opacity x fades) then mixes dst towards it: out = dst + (B - dst) * coverage.
// The target's alpha channel (2 or 4 channels) is never changed: it is the material's opacity.
#pragma once

#include "pixel_codec.h"
#include "texstitch/types.h"

namespace texstitch::detail {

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
#if defined(__GNUC__)
#define TEXSTITCH_INLINE inline __attribute__((always_inline))
#else
#define TEXSTITCH_INLINE inline
#endif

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

}  // namespace texstitch::detail
