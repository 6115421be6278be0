#include "image_state.h"

#include <algorithm>
#include <cstring>

#include "uv_raster.h"

namespace texstitch::internal {

void build_image_state(const Geometry& geo, int image, ImageState* st) {
    ImageState& s = *st;
    const ImageSize size = geo.image_sizes[static_cast<std::size_t>(image)];
    const std::size_t count = static_cast<std::size_t>(size.width) * size.height;
    s.coverage.assign(count, Coverage::Gutter);
    s.changed.assign(count, 0);
    s.marks.assign(count, TexelMark::Untouched);
    const Rect all{0, 0, size.width, size.height};
    for (int c = 0; c < kChannelCount; ++c) {
        const Geometry::ChannelUv& ch = geo.channels[c];
        if (ch.image.empty()) continue;
        for (std::size_t t = 0; t < geo.triangle_count; ++t) {
            if (ch.image[t] != image) continue;
            const UvTriangle uv =
                uv_triangle(geo, c, static_cast<std::uint32_t>(t), size.width, size.height);
            Coverage* cov = s.coverage.data();
            rasterize_uv(uv, size.width, size.height, wrap_s_of(ch.wrap[t]), wrap_t_of(ch.wrap[t]),
                         all, 0.5f,
                         [&](int i, int j, float, float, float, float, float, bool inside) {
                             Coverage& v = cov[static_cast<std::size_t>(j) * size.width + i];
                             v = std::max(v, inside ? Coverage::Centre : Coverage::Partly);
                         });
        }
    }
    s.tiles_x = (size.width + kGutterTile - 1) / kGutterTile;
    const int tiles_y = (size.height + kGutterTile - 1) / kGutterTile;
    s.gutter_tiles.assign(static_cast<std::size_t>(s.tiles_x) * tiles_y, 0);
    for (int y = 0; y < size.height; ++y) {
        const Coverage* row = s.coverage.data() + static_cast<std::size_t>(y) * size.width;
        for (int x = 0; x < size.width; ++x) {
            if (row[x] == Coverage::Gutter)
                s.gutter_tiles[static_cast<std::size_t>(y / kGutterTile) * s.tiles_x +
                               x / kGutterTile] = 1;
        }
    }
    s.coverage_built = true;
}

void TriangleQuery::next(std::size_t triangle_count) {
    if (seen.size() != triangle_count) seen.assign(triangle_count, 0);
    if (stamped_in.size() != triangle_count) stamped_in.assign(triangle_count, 0);
    if (++query == 0) {  // wrapped: forget every mark
        std::fill(seen.begin(), seen.end(), 0);
        std::fill(stamped_in.begin(), stamped_in.end(), 0);
        query = 1;
    }
}

const ImageState::Across& across_uv_edges(const Geometry& geo, int image, int channel,
                                          ImageState* st) {
    ImageState::Across& ac = st->across[static_cast<std::size_t>(channel)];
    if (ac.built) return ac;
    const Geometry::ChannelUv& ch = geo.channels[channel];
    const ImageSize size = geo.image_sizes[static_cast<std::size_t>(image)];
    struct Edge {
        std::uint64_t a, b;
        std::uint32_t slot;  // 3t + k
        bool left;           // the triangle's third corner lies left of a -> b
        bool operator<(const Edge& o) const {
            return a != o.a ? a < o.a : (b != o.b ? b < o.b : slot < o.slot);
        }
    };
    const auto key = [](const glm::vec2& v) {
        std::uint32_t x, y;
        std::memcpy(&x, &v.x, 4);
        std::memcpy(&y, &v.y, 4);
        return (static_cast<std::uint64_t>(x) << 32) | y;
    };
    std::vector<Edge> edges;
    for (std::size_t t = 0; t < geo.triangle_count && !ch.image.empty(); ++t) {
        if (ch.image[t] != image) continue;
        const UvTriangle uv =
            uv_triangle(geo, channel, static_cast<std::uint32_t>(t), size.width, size.height);
        for (int k = 0; k < 3; ++k) {
            glm::vec2 p = uv.xy[k], q = uv.xy[(k + 1) % 3];
            std::uint64_t a = key(p), b = key(q);
            if (b < a) {
                std::swap(a, b);
                std::swap(p, q);
            }
            const glm::vec2 c = uv.xy[(k + 2) % 3];
            const float side = (q.x - p.x) * (c.y - p.y) - (q.y - p.y) * (c.x - p.x);
            edges.push_back({a, b, static_cast<std::uint32_t>(t * 3 + static_cast<std::size_t>(k)),
                             side > 0.0f});
        }
    }
    std::sort(edges.begin(), edges.end());
    // Two passes over the groups of equal edges: count each slot's neighbours, then fill.
    ac.start.assign(geo.triangle_count * 3 + 1, 0);
    for (int fill = 0; fill < 2; ++fill) {
        std::vector<std::uint32_t> cursor;
        if (fill) {
            for (std::size_t r = 1; r < ac.start.size(); ++r) ac.start[r] += ac.start[r - 1];
            ac.triangles.assign(ac.start.back(), 0);
            cursor.assign(ac.start.begin(), ac.start.end() - 1);
        }
        for (std::size_t i = 0; i < edges.size();) {
            std::size_t j = i;
            while (j < edges.size() && edges[j].a == edges[i].a && edges[j].b == edges[i].b) ++j;
            for (std::size_t m = i; m < j; ++m) {
                for (std::size_t n = i; n < j; ++n) {
                    if (edges[m].left == edges[n].left) continue;
                    if (fill)
                        ac.triangles[cursor[edges[m].slot]++] = edges[n].slot / 3;
                    else
                        ++ac.start[edges[m].slot + 1];
                }
            }
            i = j;
        }
    }
    ac.built = true;
    return ac;
}

std::vector<std::uint32_t> triangles_near(const Geometry& geo, int image, int channel,
                                          const Rect& rect, ImageState* st, TriangleQuery* q) {
    ImageState::Bins& b = st->bins[static_cast<std::size_t>(channel)];
    const Geometry::ChannelUv& ch = geo.channels[channel];
    const ImageSize size = geo.image_sizes[static_cast<std::size_t>(image)];
    if (!b.built) {
        b.bins_x = (size.width + kBin - 1) / kBin;
        b.bins_y = (size.height + kBin - 1) / kBin;
        const std::size_t bins = static_cast<std::size_t>(b.bins_x) * b.bins_y;
        std::vector<Rect> bounds(geo.triangle_count);
        std::vector<std::uint32_t> count(bins + 1, 0);
        for (std::size_t t = 0; t < geo.triangle_count && !ch.image.empty(); ++t) {
            if (ch.image[t] != image) continue;
            const UvTriangle uv =
                uv_triangle(geo, channel, static_cast<std::uint32_t>(t), size.width, size.height);
            bounds[t] = uv.degenerate ? Rect{}
                                      : stored_bounds(uv, size.width, size.height,
                                                      wrap_s_of(ch.wrap[t]), wrap_t_of(ch.wrap[t]));
            const Rect& r = bounds[t];
            for (int by = r.y0 / kBin; !r.empty() && by <= (r.y1 - 1) / kBin; ++by)
                for (int bx = r.x0 / kBin; bx <= (r.x1 - 1) / kBin; ++bx)
                    ++count[static_cast<std::size_t>(by) * b.bins_x + bx + 1];
        }
        for (std::size_t i = 1; i <= bins; ++i) count[i] += count[i - 1];
        b.bin_start = count;
        b.triangles.assign(count[bins], 0);
        for (std::size_t t = 0; t < geo.triangle_count && !ch.image.empty(); ++t) {
            if (ch.image[t] != image) continue;
            const Rect& r = bounds[t];
            for (int by = r.y0 / kBin; !r.empty() && by <= (r.y1 - 1) / kBin; ++by)
                for (int bx = r.x0 / kBin; bx <= (r.x1 - 1) / kBin; ++bx)
                    b.triangles[count[static_cast<std::size_t>(by) * b.bins_x + bx]++] =
                        static_cast<std::uint32_t>(t);
        }
        b.built = true;
    }
    q->next(geo.triangle_count);
    std::vector<std::uint32_t> out;
    if (rect.empty()) return out;
    for (int by = rect.y0 / kBin; by <= (rect.y1 - 1) / kBin; ++by) {
        for (int bx = rect.x0 / kBin; bx <= (rect.x1 - 1) / kBin; ++bx) {
            const std::size_t bin = static_cast<std::size_t>(by) * b.bins_x + bx;
            for (std::uint32_t i = b.bin_start[bin]; i < b.bin_start[bin + 1]; ++i) {
                const std::uint32_t t = b.triangles[i];
                if (q->seen[t] == q->query) continue;
                q->seen[t] = q->query;
                out.push_back(t);
            }
        }
    }
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace texstitch::internal
