// What the mesh inspector reports of a mesh (the Stats panel, `--mesh-info`):
// counts, bounds and the defects a model file may have.
//
// Edges are counted between *positions*, not vertex indices: a UV seam or a
// sharp edge splits a vertex in the file (same position, two indices), and
// that is not a hole. So: an edge is a pair of distinct positions used by a
// triangle side; a boundary edge belongs to one triangle, a non-manifold edge
// to more than two. A degenerate triangle has zero area (|(b-a) x (c-a)| = 0);
// duplicated positions = vertices - distinct positions; of those, the seams: a vertex split on purpose,
// one whose texture coordinate (uv seam) or normal (normal seam: a sharp edge) differs from the first
// vertex at its position. The built-in sphere's seam at the back and its two poles are uv seams.
#pragma once

#include <cstddef>

#include <glm/glm.hpp>

#include "geometry/mesh_data.h"

namespace sp {

struct MeshReport {
    size_t vertices = 0, triangles = 0, lines = 0, points = 0;
    glm::vec3 bounds_min{0.0f}, bounds_max{0.0f};  // of the vertices the faces use
    size_t edges = 0, boundary_edges = 0, non_manifold_edges = 0;
    size_t degenerate_triangles = 0;
    size_t duplicated_positions = 0;
    size_t uv_seam_vertices = 0, normal_seam_vertices = 0;
};

// Linear in the mesh (hash maps), no recursion.
MeshReport analyzeMesh(const MeshData& mesh);

}  // namespace sp
