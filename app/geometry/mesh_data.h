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

    bool operator==(const Vertex&) const = default;
};

// The triangles of one material of a model file: indices[first, first + count).
struct MeshPart {
    uint32_t first = 0, count = 0;  // in indices, a multiple of 3
    uint32_t material = 0;          // into the model's materials (io/model_loader.h)
    bool operator==(const MeshPart&) const = default;
};

struct MeshData {
    std::vector<Vertex> vertices;
    std::vector<uint32_t> indices;        // triangles, counter-clockwise seen from the front
    std::vector<uint32_t> line_indices;   // pairs: line faces of a model file
    std::vector<uint32_t> point_indices;  // point faces of a model file
    // A model file's triangles by material, in index order and covering them all; empty for one material (built-ins).
    std::vector<MeshPart> parts;

    size_t triangleCount() const { return indices.size() / 3; }
    // What its buffers take on the GPU: the vertices and every index list.
    size_t bytes() const {
        return vertices.size() * sizeof(Vertex) + (indices.size() + line_indices.size() + point_indices.size()) * sizeof(uint32_t);
    }
    bool operator==(const MeshData&) const = default;
};

// Triangles of zero area, |(b - a) x (c - a)| = 0 (or not a number): they draw nothing.
size_t degenerateTriangleCount(const MeshData& mesh);

// The course's smooth vertex normals: for each vertex index i,
// n_i = sum n_t / |sum n_t| over the triangles t that use index i, with n_t the
// triangle's unit normal. Vertices duplicated in the mesh (a 24-vertex cube)
// keep separate normals; degenerate triangles add nothing; a vertex no
// triangle uses keeps its normal.
void computeSmoothNormals(MeshData& mesh);
// The same for the vertices [first, first + count) of `vertices`, from the triangles of `indices` (which
// use only those): one mesh of a model file inside the merged one.
void computeSmoothNormals(Vertex* vertices, uint32_t first, size_t count, const uint32_t* indices, size_t index_count);

// Merges vertices of equal position into the first of them (its normal, UV
// and colour stay), renumbering every index list.
void weldVertices(MeshData& mesh);

// One vertex per triangle corner, with the triangle's unit normal: flat
// shading whatever the shading model. Lines and points keep their vertices.
void makeFlatNormals(MeshData& mesh);

// Centres the mesh on the bounding-box centre of the vertices its faces use and
// scales it uniformly so that the farthest of them lies on the unit sphere:
// p' = (p - centre) * scale. Returns what it applied.
struct MeshFit {
    glm::vec3 centre{0.0f};
    float scale = 1.0f;
};
MeshFit fitToUnitSphere(MeshData& mesh);

}  // namespace sp
