// texstitch stitch module: tangent frames for tangent-space normal maps.
//
// A normal map's +X follows the tangent T and its +Y the bitangent B = w * cross(N, T), w = +/-1
// (glTF TANGENT). glTF's v runs down the image while a normal map's +Y is up, so T points along
// +u and B along -v. When a file has no TANGENT, glTF asks for MikkTSpace tangents; these follow
// MikkTSpace's rules (docs/detail-maps.md, "Tangents without a TANGENT attribute"): per face the
// direction of +u, projected into each corner's normal plane and weighted by the corner's angle,
// summed over the faces that share a vertex (same position, normal and uv) and the same
// handedness, then normalised. A vertex where mirrored and unmirrored faces meet gets one tangent
// per handedness, which is why the result is per corner.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "texstitch/types.h"

namespace texstitch {

// Tangents of `prim` for the texture coordinates `uv_set` (as stored, before any
// KHR_texture_transform): one per corner (3 per triangle, prim.indices order), xyz unit and
// perpendicular to the corner's normal, w = +1 or -1. Empty if the set does not exist. Faces
// with degenerate UVs get a tangent perpendicular to their normal and w = +1.
std::vector<glm::vec4> generate_corner_tangents(const Primitive& prim, int uv_set);

// The tangent frame at a point from interpolated normal n and tangent t (any lengths): N, the
// tangent made perpendicular to N, and B = w * cross(N, T). Returns false (frame unchanged) if n
// or t are degenerate.
bool tangent_frame(const glm::vec3& n, const glm::vec3& t, float w, glm::vec3* N, glm::vec3* T,
                   glm::vec3* B);

}  // namespace texstitch
