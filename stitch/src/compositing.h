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
        case BlendMode::Over: return src;
        case BlendMode::Multiply: return dst * src;
        case BlendMode::Screen: return dst + src - dst * src;
        case BlendMode::Overlay:
            return dst <= 0.5f ? 2.0f * dst * src : 1.0f - 2.0f * (1.0f - dst) * (1.0f - src);
        case BlendMode::Add: return dst + src;
    }
    return src;
}

// Composites premultiplied `src` (rgb * a, a) with extra `coverage` into pixel `index`.
// Returns false (and writes nothing) when the effective coverage is zero.
inline bool composite_texel(Image& img, std::size_t index, bool srgb, BlendMode mode,
                            const glm::vec4& src, float coverage) {
    const float a = src.a * coverage;
    if (!(a > 0.0f)) return false;
    const glm::vec3 straight = glm::vec3(src) / src.a;
    float dst[4] = {0.0f, 0.0f, 0.0f, 1.0f};
    read_pixel(img, index, srgb, dst);
    const int n = img.channels;
    const int colour = (n == 2 || n == 4) ? n - 1 : n;
    float out[4] = {dst[0], dst[1], dst[2], dst[3]};
    if (colour == 1) {
        const float grey = 0.2126f * straight.r + 0.7152f * straight.g + 0.0722f * straight.b;
        out[0] = dst[0] + (blend_channel(mode, dst[0], grey) - dst[0]) * a;
    } else {
        for (int c = 0; c < 3; ++c) out[c] = dst[c] + (blend_channel(mode, dst[c], straight[c]) - dst[c]) * a;
    }
    write_pixel(img, index, srgb, out, colour);
    return true;
}

}  // namespace texstitch::detail
