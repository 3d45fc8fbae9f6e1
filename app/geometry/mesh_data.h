// A mesh on the CPU: what the built-ins generate and the model loader reads,
// before it is uploaded (render/gpu_mesh.h). Attribute locations on the GPU:
// 0 position, 1 normal, 2 uv, 3 tangent (xyz, w = handedness), 4 colour.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace sp {

struct Vertex {
    glm::vec3 position{0.0f};
    glm::vec3 normal{0.0f, 0.0f, 1.0f};
    glm::vec2 uv{0.0f};
    glm::vec3 color{1.0f};
    glm::vec4 tangent{1.0f, 0.0f, 0.0f, 1.0f};  // geometry/tangent_space.h
};

struct MeshData {
    std::vector<Vertex> vertices;
    std::vector<uint32_t> indices;        // triangles, counter-clockwise seen from the front
    std::vector<uint32_t> line_indices;   // pairs: line faces of a model file
    std::vector<uint32_t> point_indices;  // point faces of a model file

    size_t triangleCount() const { return indices.size() / 3; }
};

// Vertex normals as the normalized sum of the unit normals of the faces around
// each position (vertices at the same position share the sum, so a UV seam
// does not crease the surface). Coplanar triangles of one polygon count as one
// face; degenerate faces add nothing.
void computeVertexNormals(MeshData& mesh);

// Centres the mesh on the bounding-box centre of the vertices its faces use and
// scales it uniformly so that the farthest of them lies on the unit sphere.
void fitToUnitSphere(MeshData& mesh);

}  // namespace sp
