// Internal: the scene flattened into per-triangle arrays for the hot loops.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "texstitch/stitch.h"

namespace texstitch::internal {

struct Geometry {
    std::size_t triangle_count = 0;
    std::vector<glm::vec3> positions;  // 3 per triangle, scene space
    std::vector<glm::vec3> normals;  // 3 per triangle, scene space (geometric if the file has none)
    // 3 per triangle when some material has a normal map: the primitive's corner tangents, or
    // tangents generated for the normal map's uv set (tangents.h).
    std::vector<glm::vec4> tangents;
    std::vector<glm::vec3> tri_min, tri_max;  // scene-space bounds per triangle
    std::vector<FaceRef> faces;               // where each triangle came from
    struct ChannelUv {
        std::vector<std::int32_t> image;  // per triangle, -1 when the channel has no texture
        std::vector<std::uint8_t> wrap;   // per triangle: wrap_s | wrap_t << 4
        std::vector<glm::vec2> uv;        // 3 per triangle, uv_transform applied
    };
    std::array<ChannelUv, kChannelCount> channels;
    std::vector<ImageSize> image_sizes;
};

Geometry flatten_scene(const Scene& scene);

}  // namespace texstitch::internal
