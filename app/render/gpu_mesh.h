// A mesh on the GPU: one interleaved vertex buffer, one index buffer with the
// triangles, then the line and point indices, and the vertex array that
// binds them to attribute locations 0 position, 1 normal, 2 uv, 3 tangent,
// 4 colour.
#pragma once

#include <array>

#include "geometry/mesh_data.h"
#include "gl/gl_objects.h"

namespace sp {

class GpuMesh {
public:
    explicit GpuMesh(const MeshData& mesh);
    // The buffers made and sized, nothing written yet: upload() fills them in slices (a large mesh's
    // upload spread over frames, so that the window keeps drawing).
    struct Deferred {};
    GpuMesh(const MeshData& mesh, Deferred);
    // Writes bytes [from, from + max_bytes) of the mesh's vertices-then-indices; returns where it stopped.
    size_t upload(const MeshData& mesh, size_t from, size_t max_bytes);
    size_t uploadBytes() const;
    // The buffers written in one go, for a shared context on a worker thread (SharedUploadContext):
    // the vertices, then the triangles, lines and points. The vertex array, which contexts do not share,
    // is made on the GL thread by the constructor below.
    struct Buffers {
        gl::Buffer vertices, indices;
    };
    static Buffers uploadBuffers(const MeshData& mesh);
    GpuMesh(const MeshData& mesh, Buffers buffers);

    // `instances` copies with one instanced draw call (gl_InstanceID 0..n-1).
    void drawTriangles(int instances = 1) const;
    // Triangle indices [first, first + count): one part of a model (MeshPart).
    void drawTriangleRange(size_t first, size_t count, int instances = 1) const;
    void drawLines(int instances = 1) const;
    // Every vertex as a point ([debug] normal_lines draws a segment per vertex from it).
    void drawVertices(int instances = 1) const;
    void drawPoints(int instances = 1) const;

    // Triangle `t`'s vertex indices and vertices, read back from the buffers (the pixel inspector);
    // false when there is no such triangle.
    bool readTriangle(size_t t, std::array<uint32_t, 3>& indices, std::array<Vertex, 3>& vertices) const;

    size_t triangleCount() const { return triangles_ / 3; }
    size_t vertexCount() const { return vertices_; }
    const std::vector<MeshPart>& parts() const { return parts_; }
    bool hasLinesOrPoints() const { return lines_ + points_ > 0; }

private:
    void bindAttributes();
    void drawElements(GLenum mode, size_t first, size_t count, int instances) const;
    gl::VertexArray vao_;
    gl::Buffer vertex_buffer_;
    gl::Buffer index_buffer_;
    size_t vertices_ = 0, triangles_ = 0, lines_ = 0, points_ = 0;  // index counts
    std::vector<MeshPart> parts_;
};

}  // namespace sp
