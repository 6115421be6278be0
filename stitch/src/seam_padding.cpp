#include "seam_padding.h"

#include <cstring>

#include "texstitch/types.h"

namespace texstitch::internal {

namespace {
// What each texel of the search window is to the breadth-first search.
enum Search : std::uint8_t {
    kUnclaimed = 0,  // gutter no front has reached
    kClaimed = 1,    // gutter taken by the front that reached it first
    kCovered = 2,    // covered: a source, never written
    kSeed = 3,       // covered, next to the gutter: where the search starts
};
}  // namespace

std::size_t pad_seams(Image& img, const std::vector<Coverage>& coverage,
                      const std::vector<std::uint8_t>& changed, const Rect& region, int max_radius,
                      std::vector<std::uint8_t>* state_buffer) {
    const int W = img.width, H = img.height;
    if (region.empty()) return 0;
    // Sources farther than max_radius from the region cannot reach it; competitors for the same
    // gutter texels lie within 2 * max_radius.
    const Rect window =
        max_radius < 0 ? Rect{0, 0, W, H} : rect_grow(region, 2 * max_radius + 1, W, H);
    const int ww = window.x1 - window.x0, wh = window.y1 - window.y0;
    // Per window texel: a Search value.
    std::vector<std::uint8_t>& state = *state_buffer;
    state.resize(static_cast<std::size_t>(ww) * wh);
    bool any_gutter = false;
    for (int y = 0; y < wh; ++y) {
        const Coverage* cov =
            coverage.data() + static_cast<std::size_t>(y + window.y0) * W + window.x0;
        std::uint8_t* row = state.data() + static_cast<std::size_t>(y) * ww;
        for (int x = 0; x < ww; ++x) {
            row[x] = cov[x] != Coverage::Gutter ? kCovered : kUnclaimed;
            any_gutter |= cov[x] == Coverage::Gutter;
        }
    }
    if (!any_gutter) return 0;
    // Seeds: the covered neighbours of every gutter texel (the gutter is usually the smaller set).
    for (int y = 0; y < wh; ++y) {
        for (int x = 0; x < ww; ++x) {
            if (state[static_cast<std::size_t>(y) * ww + x] != kUnclaimed) continue;
            for (int dy = -1; dy <= 1; ++dy) {
                for (int dx = -1; dx <= 1; ++dx) {
                    const int nx = x + dx, ny = y + dy;
                    if (nx < 0 || ny < 0 || nx >= ww || ny >= wh) continue;
                    std::uint8_t& n = state[static_cast<std::size_t>(ny) * ww + nx];
                    if (n == kCovered) n = kSeed;
                }
            }
        }
    }
    struct Front {
        std::int32_t index;  // window index
        std::int32_t from;   // image index of the texel whose value it carries
        std::int32_t reach;  // remaining radius, or -1 unlimited, or -2 unchanged (claims only)
    };
    std::vector<Front> front, next;
    for (int y = 0; y < wh; ++y) {
        for (int x = 0; x < ww; ++x) {
            std::uint8_t& st = state[static_cast<std::size_t>(y) * ww + x];
            if (st != kSeed) continue;
            st = kCovered;
            const std::int32_t gi = (y + window.y0) * W + (x + window.x0);
            const std::uint8_t code = changed[static_cast<std::size_t>(gi)];
            const std::int32_t reach = code == 0 ? -2 : (code == 255 ? -1 : code - 1);
            front.push_back({y * ww + x, gi, reach});
        }
    }
    const std::size_t px = pixel_bytes(img);
    std::uint8_t* pixels = img.pixels.data();
    std::size_t written = 0;
    int distance = 0;
    while (!front.empty() && (max_radius < 0 || distance < max_radius)) {
        ++distance;
        next.clear();
        for (const Front& f : front) {
            const int x = f.index % ww, y = f.index / ww;
            for (int dy = -1; dy <= 1; ++dy) {
                for (int dx = -1; dx <= 1; ++dx) {
                    const int nx = x + dx, ny = y + dy;
                    if (nx < 0 || ny < 0 || nx >= ww || ny >= wh) continue;
                    const std::int32_t wi = ny * ww + nx;
                    if (state[static_cast<std::size_t>(wi)] != kUnclaimed) continue;
                    state[static_cast<std::size_t>(wi)] = kClaimed;
                    std::int32_t reach = f.reach;
                    if (reach >= 0) reach = reach >= 1 ? reach - 1 : -3;  // -3: out of reach
                    const int gx = nx + window.x0, gy = ny + window.y0;
                    const bool in_region =
                        gx >= region.x0 && gx < region.x1 && gy >= region.y0 && gy < region.y1;
                    if ((f.reach >= 1 || f.reach == -1) && in_region) {
                        std::memcpy(pixels + (static_cast<std::size_t>(gy) * W + gx) * px,
                                    pixels + static_cast<std::size_t>(f.from) * px, px);
                        ++written;
                    }
                    next.push_back({wi, f.from, reach < -1 ? -2 : reach});
                }
            }
        }
        front.swap(next);
    }
    return written;
}

}  // namespace texstitch::internal
