// Internal: reading and writing one pixel of an Image as linear floats.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>

#include "texstitch/types.h"

namespace texstitch::internal {

// sRGB transfer functions (IEC 61966-2-1).
inline float srgb_to_linear(float c) {
    return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}
inline float linear_to_srgb(float l) {
    return l <= 0.0031308f ? l * 12.92f : 1.055f * std::pow(l, 1.0f / 2.4f) - 0.055f;
}

// Exact 8-bit sRGB codec: decode by table; encode by searching the 255 decision thresholds, so
// encode(decode(x)) == x for every byte and encode(l) == round(255 * linear_to_srgb(l)).
struct Srgb8 {
    // The curve is at most 255 * 12.92 = 3295 codes per unit steep, so a 1/4096-wide bucket of
    // linear values holds at most one code step: the bucket's first code, plus one past the
    // bucket's step threshold. Both tables are indexed by the bucket, so the two loads are
    // independent and the encode is branchless.
    static constexpr int kBuckets = 4096;
    float decode[256];
    float threshold[256];                // linear value at which the code steps from k to k + 1
    std::uint8_t bucket_code[kBuckets];  // code at the start of each bucket
    float bucket_step[kBuckets];         // threshold[bucket_code[b]]
    Srgb8();
    std::uint8_t encode(float linear) const {
        float l = linear > 0.0f ? linear : 0.0f;  // NaN becomes 0
        l = l < 0.99999994f ? l : 0.99999994f;
        const int b = static_cast<int>(l * static_cast<float>(kBuckets));
        return static_cast<std::uint8_t>(bucket_code[b] + (l > bucket_step[b] ? 1 : 0));
    }
};

// The codec's tables, built during static initialisation (no guard on the hot path).
extern const Srgb8 kSrgb8;
inline const Srgb8& srgb8() {
    return kSrgb8;
}

// Reads channel values of pixel `index` as floats, 0..1 for integer types; decodes sRGB to
// linear for the colour channels (not alpha) when `decode_srgb`.
inline void read_pixel(const Image& img, std::size_t index, bool decode_srgb, float out[4]) {
    const int n = img.channels;
    const int colour = (n == 2 || n == 4) ? n - 1 : n;
    switch (img.type) {
        case PixelType::U8: {
            const std::uint8_t* p = img.pixels.data() + index * static_cast<std::size_t>(n);
            const Srgb8& s = srgb8();
            for (int c = 0; c < n; ++c)
                out[c] = (decode_srgb && c < colour) ? s.decode[p[c]] : p[c] * (1.0f / 255.0f);
            break;
        }
        case PixelType::U16: {
            const std::uint16_t* p = reinterpret_cast<const std::uint16_t*>(img.pixels.data()) +
                                     index * static_cast<std::size_t>(n);
            for (int c = 0; c < n; ++c) {
                const float v = p[c] * (1.0f / 65535.0f);
                out[c] = (decode_srgb && c < colour) ? srgb_to_linear(v) : v;
            }
            break;
        }
        case PixelType::F32: {
            const float* p = reinterpret_cast<const float*>(img.pixels.data()) +
                             index * static_cast<std::size_t>(n);
            for (int c = 0; c < n; ++c)
                out[c] = (decode_srgb && c < colour) ? srgb_to_linear(p[c]) : p[c];
            break;
        }
    }
}

}  // namespace texstitch::internal
