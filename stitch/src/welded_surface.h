// Internal: the triangle soup welded back into one connected surface, for the wrap projection.
//
// The stitch holds its geometry as a soup: three scene-space positions per triangle, with
// vertices split wherever the file splits them (UV seams, hard edges, primitive boundaries).
// Geodesics must cross those splits, so corners are welded by position here. Built once per
// scene (like the flattened geometry it comes from) and read by every wrap map.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace texstitch::internal {

struct WeldOptions {
    // Corners closer than this fraction of the soup's bounding-box diagonal are one vertex.
    // 1e-5 joins split vertices that node transforms or exporters left a few ulps apart, and
    // keeps surfaces that are only modelled close (closed eyelids, lips) apart.
    double tolerance = 1e-5;
};

struct SurfaceStats {
    std::size_t vertices = 0;              // welded vertices
    std::size_t corners_welded = 0;        // corners that joined a vertex another corner made
    std::size_t degenerate_triangles = 0;  // zero area, or two corners on one welded vertex
    std::size_t boundary_edges = 0;        // edges of one triangle only (holes, open borders)
    std::size_t non_manifold_edges = 0;    // edges shared by three or more triangles
};

struct WeldedSurface {
    std::size_t triangle_count = 0;
    // 3 per triangle, in the soup's corner order: the welded vertex of each corner.
    std::vector<std::uint32_t> corner_vertex;
    // Per welded vertex, scene space: the position of the first corner that made it.
    std::vector<glm::vec3> positions;
    // Per welded vertex: the unit geometric normal of the surface there, the corner-angle
    // weighted mean of its triangles' normals by their winding. Where the windings cancel (a
    // sheet modelled twice, back to back), the same mean with each normal first turned to agree
    // with that of the vertex's largest triangle. (0, 0, 0) when every triangle at the vertex is
    // degenerate. The file's shading normals are not used: they are split at hard edges.
    std::vector<glm::vec3> normals;
    // Per welded vertex: Gaussian curvature, the angle defect over a third of the area of the
    // vertex's triangles (1 / length^2). 0 on boundary and non-manifold edges, where the defect
    // measures something else.
    std::vector<float> curvature;
    // Per triangle: scene-space bounds of its welded corners (lo > hi when a corner is not
    // finite), for the scans every wrap map makes over all triangles.
    std::vector<glm::vec3> face_min, face_max;
    // Per triangle: unit geometric normal by its winding, (0, 0, 0) when degenerate.
    std::vector<glm::vec3> face_normals;
    // Triangles around each vertex (CSR): vertex_faces[vertex_face_begin[v] ..
    // vertex_face_begin[v + 1]), ascending; a triangle appears once per vertex even when two of
    // its corners share it.
    std::vector<std::uint32_t> vertex_face_begin;
    std::vector<std::uint32_t> vertex_faces;
    // Triangles sharing a welded edge with each triangle (CSR, like vertex_faces): across a
    // non-manifold edge every other triangle on it; a triangle with a repeated corner has its one
    // edge. An edge with more than 16 triangles (only broken meshes have one) chains them instead.
    std::vector<std::uint32_t> face_neighbour_begin;
    std::vector<std::uint32_t> face_neighbours;
    double weld_distance = 0.0;  // scene units, from WeldOptions::tolerance
    double diagonal = 0.0;       // of the soup's bounding box, scene units
    SurfaceStats stats;

    std::size_t vertex_count() const { return positions.size(); }
    bool degenerate(std::size_t triangle) const {
        const glm::vec3& n = face_normals[triangle];
        return n.x == 0.0f && n.y == 0.0f && n.z == 0.0f;
    }
};

// Welds `triangle_count` triangles given as 3 scene-space corner positions each (the layout of
// Geometry::positions). Corners within the weld distance of an earlier vertex join it (greedy in
// corner order, so the result is deterministic). Non-finite positions are never welded and make
// their triangles degenerate. `corner_positions` must hold 3 * triangle_count entries; it is
// not kept.
WeldedSurface weld_surface(const glm::vec3* corner_positions, std::size_t triangle_count,
                           const WeldOptions& options = {});

}  // namespace texstitch::internal
