#include "texstitch/live_preview.h"

#include <algorithm>
#include <cstring>

#include "stitcher_impl.h"

namespace texstitch {

namespace {

bool same_layer(const StitchLayer& a, const StitchLayer& b) {
    return a.detail == b.detail && a.box == b.box && a.options == b.options;
}

bool overlaps(const std::vector<ImageRect>& a, const std::vector<ImageRect>& b) {
    for (const auto& [ia, ra] : a) {
        for (const auto& [ib, rb] : b) {
            if (ia == ib && !rect_intersection(ra, rb).empty()) return true;
        }
    }
    return false;
}

}  // namespace

LivePreview::LivePreview(Stitcher& stitcher, std::vector<Image> sources)
    : stitcher_(stitcher), sources_(std::move(sources)), images_(sources_) {}

void LivePreview::reset() {
    images_ = sources_;
    previous_.clear();
    report_ = {};
    first_ = true;
    Stitcher::Impl& impl = *stitcher_.impl_;
    for (internal::ImageState& st : impl.states) {
        std::fill(st.changed.begin(), st.changed.end(), 0);
        st.changed_extent = {};
        st.max_code = 0;
    }
}

const StackReport& LivePreview::update(const std::vector<StitchLayer>& layers,
                                       std::vector<ImageRect>* dirty_out) {
    Stitcher::Impl& impl = *stitcher_.impl_;
    if (images_.size() < impl.geo.image_sizes.size()) images_.resize(impl.geo.image_sizes.size());
    // Which texels must be redone: the old footprint of every layer that changed, moved in the
    // stack or went away, and the planned footprint of its new state.
    std::vector<ImageRect> dirty;
    std::vector<std::vector<ImageRect>> planned(layers.size());
    std::vector<bool> changed(layers.size(), false);
    for (std::size_t i = 0; i < std::max(layers.size(), previous_.size()); ++i) {
        const bool had = i < previous_.size(), has = i < layers.size();
        if (!first_ && had && has && same_layer(previous_[i].layer, layers[i])) continue;
        if (had && !first_) {
            for (const auto& [image, r] : previous_[i].rects) merge_image_rect(dirty, image, r);
        }
        if (has) {
            changed[i] = true;
            planned[i] = impl.plan(layers[i]);
            for (const auto& [image, r] : planned[i]) merge_image_rect(dirty, image, r);
        }
    }
    if (!first_ && dirty.empty() && layers.size() == previous_.size()) {
        if (dirty_out) dirty_out->clear();
        return report_;
    }

    // Restore the sources there and forget what was changed there.
    for (const auto& [image, r] : dirty) {
        Image& img = images_[static_cast<std::size_t>(image)];
        const Image& src = sources_[static_cast<std::size_t>(image)];
        if (img.pixels.size() != src.pixels.size()) continue;
        internal::ImageState& st = impl.state(image);
        const std::size_t px = pixel_bytes(img);
        for (int y = r.y0; y < r.y1; ++y) {
            const std::size_t offset = (static_cast<std::size_t>(y) * img.width + r.x0);
            std::memcpy(img.pixels.data() + offset * px, src.pixels.data() + offset * px,
                        static_cast<std::size_t>(r.x1 - r.x0) * px);
            std::memset(st.changed.data() + offset, 0, static_cast<std::size_t>(r.x1 - r.x0));
        }
    }

    // Re-stitch, in stack order, every layer that touches the dirty texels, clipped to them.
    std::vector<Footprint> next(layers.size());
    StackReport report;
    report.stitches.resize(layers.size());
    for (std::size_t i = 0; i < layers.size(); ++i) {
        next[i].layer = layers[i];
        const bool reuse = !changed[i] && i < previous_.size();
        if (reuse) {
            next[i].rects = previous_[i].rects;
            report.stitches[i] = i < report_.stitches.size() ? report_.stitches[i] : StitchReport{};
            if (!overlaps(next[i].rects, dirty)) continue;
        }
        StitchReport r = impl.stamp(images_, layers[i], &dirty);
        if (reuse) continue;  // its clipped report is partial; keep the full one
        for (const ImageReport& ir : r.images) {
            if (ir.texels_written == 0) continue;
            const ImageSize size = impl.geo.image_sizes[static_cast<std::size_t>(ir.image)];
            for (const auto& [image, part] : ir.parts)
                merge_image_rect(next[i].rects, image,
                                 grow_by_padding(part, layers[i].options.padding, size));
        }
        report.stitches[i] = std::move(r);
    }
    // Pad the dirty texels and the gutter around them as far as any layer's padding reaches: a
    // gutter texel outside the dirty rects may take its value from a covered texel inside one,
    // whose colour just changed. Gutter texels hold either their source value or a padded copy,
    // so that ring is restored from the sources (gutter only) and padded again.
    int reach = 0;
    for (const StitchLayer& l : layers) {
        reach =
            l.options.padding < 0 ? -1 : (reach < 0 ? reach : std::max(reach, l.options.padding));
    }
    std::vector<ImageRect> padded;
    for (const auto& [image, r] : dirty) {
        const ImageSize size = impl.geo.image_sizes[static_cast<std::size_t>(image)];
        merge_image_rect(padded, image, grow_by_padding(r, reach, size));
    }
    std::vector<std::pair<int, int>> skip;  // per row: the dirty rects' spans (restored already)
    for (const auto& [image, g] : padded) {
        Image& img = images_[static_cast<std::size_t>(image)];
        const Image& src = sources_[static_cast<std::size_t>(image)];
        if (img.pixels.size() != src.pixels.size()) continue;
        const std::vector<Coverage>& coverage = stitcher_.coverage(image);
        const std::size_t px = pixel_bytes(img);
        for (int y = g.y0; y < g.y1; ++y) {
            skip.clear();
            for (const auto& [i, r] : dirty)
                if (i == image && y >= r.y0 && y < r.y1) skip.emplace_back(r.x0, r.x1);
            std::sort(skip.begin(), skip.end());
            std::size_t next_skip = 0;
            for (int x = g.x0; x < g.x1; ++x) {
                while (next_skip < skip.size() && skip[next_skip].second <= x) ++next_skip;
                if (next_skip < skip.size() && x >= skip[next_skip].first) {
                    x = skip[next_skip].second - 1;
                    continue;
                }
                const std::size_t i = static_cast<std::size_t>(y) * img.width + x;
                if (coverage[i] != Coverage::Gutter) continue;
                std::memcpy(img.pixels.data() + i * px, src.pixels.data() + i * px, px);
            }
        }
    }
    for (const auto& [image, g] : padded)
        report.texels_padded += impl.pad(images_[static_cast<std::size_t>(image)], image, g);
    dirty = std::move(padded);
    for (const Footprint& f : next) {
        for (const auto& [image, r] : f.rects) {
            if (std::find(report.changed_images.begin(), report.changed_images.end(), image) ==
                report.changed_images.end()) {
                report.changed_images.push_back(image);
            }
        }
    }
    previous_ = std::move(next);
    report_ = std::move(report);
    first_ = false;
    if (dirty_out) *dirty_out = dirty;
    return report_;
}

}  // namespace texstitch
