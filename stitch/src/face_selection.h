// Internal: step 3 of the paper, the faces the texture cube collides with.
#pragma once

#include <vector>

#include "box_projection.h"
#include "geometry.h"

namespace texstitch::internal {

// Exact overlap of a triangle with the axis-aligned box [-half, half] (separating axis theorem
// over the 13 candidate axes). Touching counts as overlapping.
bool triangle_overlaps_box(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c,
                           const glm::vec3& half);

struct SelectedFace {
    std::uint32_t triangle;
    glm::vec3 box[3];  // corners in box space
    bool facing;       // geometric normal . box +Z > 0
};

// Triangles intersecting the box. With channel >= 0, only those whose material has a texture in
// that channel; with channel < 0, every triangle (the occluders).
std::vector<SelectedFace> select_faces(const Geometry& g, const BoxFrame& frame, int channel);

}  // namespace texstitch::internal
