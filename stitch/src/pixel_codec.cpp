#include "pixel_codec.h"

#include <cassert>

namespace texstitch::internal {

Srgb8::Srgb8() {
    for (int i = 0; i < 256; ++i) decode[i] = srgb_to_linear(static_cast<float>(i) / 255.0f);
    for (int k = 0; k < 255; ++k) {
        // The encoded value crosses k + 0.5 here; computed in double to land exactly on the
        // rounding boundary of round(255 * linear_to_srgb(l)).
        const double e = (k + 0.5) / 255.0;
        const double l = e <= 0.04045 ? e / 12.92 : std::pow((e + 0.055) / 1.055, 2.4);
        threshold[k] = static_cast<float>(l);
    }
    threshold[255] = 3.4e38f;  // nothing steps past 255
    int code = 0;
    for (int b = 0; b < kBuckets; ++b) {
        const float start = static_cast<float>(b) / static_cast<float>(kBuckets);
        while (start > threshold[code]) ++code;
        bucket_code[b] = static_cast<std::uint8_t>(code);
        bucket_step[b] = threshold[code];
    }
    // The encoder steps at most once inside a bucket; check that the curve allows it.
    for (int b = 0; b + 1 < kBuckets; ++b) assert(bucket_code[b + 1] - bucket_code[b] <= 1);
}

const Srgb8 kSrgb8;

}  // namespace texstitch::internal
