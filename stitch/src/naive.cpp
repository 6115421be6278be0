// The paper's loop (Fig. 7), kept only as the benchmark baseline: for each texel of the target,
// for each face inside the box, test whether the texel lies in the face's UV triangle.
#include <cmath>

#include "box_projection.h"
#include "face_selection.h"
#include "geometry.h"
#include "pixel_codec.h"
#include "texstitch/stitch.h"

namespace texstitch {

std::size_t naive_stitch(Image& target, int image, const Scene& scene, const Image& detail,
                         const Box& box, Channel channel) {
    const internal::Geometry g = internal::flatten_scene(scene);
    const internal::BoxFrame frame = internal::make_box_frame(box);
    const int c = static_cast<int>(channel);
    std::vector<internal::SelectedFace> faces = internal::select_faces(g, frame, c);
    std::size_t written = 0;
    const std::size_t px = pixel_bytes(target);
    const std::size_t dpx = pixel_bytes(detail);
    for (int j = 0; j < target.height; ++j) {
        for (int i = 0; i < target.width; ++i) {
            const glm::vec2 p((static_cast<float>(i) + 0.5f) / static_cast<float>(target.width),
                              (static_cast<float>(j) + 0.5f) / static_cast<float>(target.height));
            for (const internal::SelectedFace& f : faces) {
                if (g.channels[c].image[f.triangle] != image) continue;
                const glm::vec2* uv = &g.channels[c].uv[static_cast<std::size_t>(f.triangle) * 3];
                const float area = (uv[1].x - uv[0].x) * (uv[2].y - uv[0].y) -
                                   (uv[2].x - uv[0].x) * (uv[1].y - uv[0].y);
                if (area == 0.0f) continue;
                const float w0 =
                    ((uv[1].x - p.x) * (uv[2].y - p.y) - (uv[2].x - p.x) * (uv[1].y - p.y)) / area;
                const float w1 =
                    ((uv[2].x - p.x) * (uv[0].y - p.y) - (uv[0].x - p.x) * (uv[2].y - p.y)) / area;
                const float w2 = 1.0f - w0 - w1;
                if (w0 < 0.0f || w1 < 0.0f || w2 < 0.0f) continue;
                const glm::vec3 q = w0 * f.box[0] + w1 * f.box[1] + w2 * f.box[2];
                if (!frame.contains(q)) break;
                const glm::vec2 st = frame.detail_st(q);
                const int x =
                    std::min(detail.width - 1, std::max(0, static_cast<int>(st.x * detail.width)));
                const int y = std::min(detail.height - 1,
                                       std::max(0, static_cast<int>(st.y * detail.height)));
                const std::uint8_t* s =
                    detail.pixels.data() + (static_cast<std::size_t>(y) * detail.width + x) * dpx;
                std::uint8_t* d =
                    target.pixels.data() + (static_cast<std::size_t>(j) * target.width + i) * px;
                for (std::size_t k = 0; k < std::min(px, dpx); ++k) d[k] = s[k];
                ++written;
                break;
            }
        }
    }
    return written;
}

}  // namespace texstitch
