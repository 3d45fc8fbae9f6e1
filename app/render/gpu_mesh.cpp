#include "render/gpu_mesh.h"

#include <algorithm>
#include <cstddef>

namespace sp {

GpuMesh::GpuMesh(const MeshData& mesh) : GpuMesh(mesh, Deferred{}) { upload(mesh, 0, uploadBytes()); }

GpuMesh::GpuMesh(const MeshData& mesh, Deferred)
    : GpuMesh(mesh, Buffers{gl::makeBuffer("mesh vertices"), gl::makeBuffer("mesh indices")}) {
    // Sized, nothing written: upload() fills them. Triangles, then lines, then points, in one index buffer.
    glBindBuffer(GL_ARRAY_BUFFER, vertex_buffer_.id());
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(vertices_ * sizeof(Vertex)), nullptr, GL_STATIC_DRAW);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glBindBuffer(GL_COPY_WRITE_BUFFER, index_buffer_.id());
    glBufferData(GL_COPY_WRITE_BUFFER, GLsizeiptr((triangles_ + lines_ + points_) * sizeof(uint32_t)), nullptr,
                 GL_STATIC_DRAW);
    glBindBuffer(GL_COPY_WRITE_BUFFER, 0);
}

void GpuMesh::bindAttributes() {
    // With the vertex array, the vertex buffer (GL_ARRAY_BUFFER) and the index buffer bound.
    auto attrib = [](GLuint loc, GLint size, size_t offset) {
        glEnableVertexAttribArray(loc);
        glVertexAttribPointer(loc, size, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<void*>(offset));
    };
    attrib(0, 3, offsetof(Vertex, position));
    attrib(1, 3, offsetof(Vertex, normal));
    attrib(2, 2, offsetof(Vertex, uv));
    attrib(3, 4, offsetof(Vertex, tangent));
    attrib(4, 3, offsetof(Vertex, color));
    glBindVertexArray(0);
}

GpuMesh::Buffers GpuMesh::uploadBuffers(const MeshData& mesh) {
    Buffers b{gl::makeBuffer("mesh vertices"), gl::makeBuffer("mesh indices")};
    glBindBuffer(GL_ARRAY_BUFFER, b.vertices.id());
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(mesh.vertices.size() * sizeof(Vertex)), mesh.vertices.data(), GL_STATIC_DRAW);
    // No vertex array is bound in the upload context: the element buffer goes through GL_COPY_WRITE_BUFFER.
    glBindBuffer(GL_COPY_WRITE_BUFFER, b.indices.id());
    const size_t n = mesh.indices.size() + mesh.line_indices.size() + mesh.point_indices.size();
    glBufferData(GL_COPY_WRITE_BUFFER, GLsizeiptr(n * sizeof(uint32_t)), nullptr, GL_STATIC_DRAW);
    size_t offset = 0;
    for (const auto* list : {&mesh.indices, &mesh.line_indices, &mesh.point_indices}) {
        if (!list->empty())
            glBufferSubData(GL_COPY_WRITE_BUFFER, GLintptr(offset), GLsizeiptr(list->size() * sizeof(uint32_t)), list->data());
        offset += list->size() * sizeof(uint32_t);
    }
    glBindBuffer(GL_COPY_WRITE_BUFFER, 0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    return b;
}

GpuMesh::GpuMesh(const MeshData& mesh, Buffers buffers)
    : vao_(gl::makeVertexArray("mesh")),
      vertex_buffer_(std::move(buffers.vertices)),
      index_buffer_(std::move(buffers.indices)),
      vertices_(mesh.vertices.size()),
      triangles_(mesh.indices.size()),
      lines_(mesh.line_indices.size()),
      points_(mesh.point_indices.size()),
      parts_(mesh.parts) {
    glBindVertexArray(vao_.id());
    glBindBuffer(GL_ARRAY_BUFFER, vertex_buffer_.id());
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, index_buffer_.id());
    bindAttributes();
    glBindBuffer(GL_ARRAY_BUFFER, 0);
}

size_t GpuMesh::uploadBytes() const { return vertices_ * sizeof(Vertex) + (triangles_ + lines_ + points_) * sizeof(uint32_t); }

size_t GpuMesh::upload(const MeshData& mesh, size_t from, size_t max_bytes) {
    // The byte ranges of the four lists in the concatenation [vertices | triangles | lines | points].
    struct Range {
        GLenum target;
        GLuint buffer;
        const char* data;
        size_t bytes, offset_in_buffer;
    };
    const size_t vb = vertices_ * sizeof(Vertex), tb = triangles_ * 4, lb = lines_ * 4, pb = points_ * 4;
    const Range ranges[] = {
        {GL_ARRAY_BUFFER, vertex_buffer_.id(), reinterpret_cast<const char*>(mesh.vertices.data()), vb, 0},
        {GL_ELEMENT_ARRAY_BUFFER, index_buffer_.id(), reinterpret_cast<const char*>(mesh.indices.data()), tb, 0},
        {GL_ELEMENT_ARRAY_BUFFER, index_buffer_.id(), reinterpret_cast<const char*>(mesh.line_indices.data()), lb, tb},
        {GL_ELEMENT_ARRAY_BUFFER, index_buffer_.id(), reinterpret_cast<const char*>(mesh.point_indices.data()), pb, tb + lb},
    };
    // The element buffer binds to the vertex array: bind that first, so no other one is changed.
    glBindVertexArray(vao_.id());
    size_t start = 0, pos = from;
    const size_t stop = std::min(from + max_bytes, uploadBytes());
    for (const Range& r : ranges) {
        const size_t end = start + r.bytes;
        if (pos < end && pos < stop) {
            const size_t a = pos - start, b = std::min(end, stop) - start;
            glBindBuffer(r.target, r.buffer);
            glBufferSubData(r.target, GLintptr(r.offset_in_buffer + a), GLsizeiptr(b - a), r.data + a);
            pos = start + b;
        }
        start = end;
    }
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    return pos;
}

void GpuMesh::drawElements(GLenum mode, size_t first, size_t count, int instances) const {
    if (!count || instances < 1) return;
    glBindVertexArray(vao_.id());
    glDrawElementsInstanced(mode, GLsizei(count), GL_UNSIGNED_INT, reinterpret_cast<void*>(first * sizeof(uint32_t)),
                            instances);
}

// The one index buffer holds the triangles, then the lines, then the points.
void GpuMesh::drawTriangles(int instances) const { drawElements(GL_TRIANGLES, 0, triangles_, instances); }

void GpuMesh::drawTriangleRange(size_t first, size_t count, int instances) const {
    if (first >= triangles_) return;
    drawElements(GL_TRIANGLES, first, std::min(count, triangles_ - first), instances);
}

void GpuMesh::drawLines(int instances) const { drawElements(GL_LINES, triangles_, lines_, instances); }

void GpuMesh::drawPoints(int instances) const { drawElements(GL_POINTS, triangles_ + lines_, points_, instances); }

void GpuMesh::drawVertices(int instances) const {
    if (!vertices_ || instances < 1) return;
    glBindVertexArray(vao_.id());
    glDrawArraysInstanced(GL_POINTS, 0, GLsizei(vertices_), instances);
}

bool GpuMesh::readTriangle(size_t t, std::array<uint32_t, 3>& indices, std::array<Vertex, 3>& vertices) const {
    if (t >= triangles_ / 3) return false;
    // GL_COPY_READ_BUFFER: no vertex array's bindings are touched.
    glBindBuffer(GL_COPY_READ_BUFFER, index_buffer_.id());
    glGetBufferSubData(GL_COPY_READ_BUFFER, GLintptr(t * 3 * sizeof(uint32_t)), GLsizeiptr(3 * sizeof(uint32_t)),
                       indices.data());
    glBindBuffer(GL_COPY_READ_BUFFER, vertex_buffer_.id());
    for (int k = 0; k < 3; ++k) {
        if (indices[size_t(k)] >= vertices_) {
            glBindBuffer(GL_COPY_READ_BUFFER, 0);
            return false;
        }
        glGetBufferSubData(GL_COPY_READ_BUFFER, GLintptr(size_t(indices[size_t(k)]) * sizeof(Vertex)),
                           GLsizeiptr(sizeof(Vertex)), &vertices[size_t(k)]);
    }
    glBindBuffer(GL_COPY_READ_BUFFER, 0);
    return true;
}

}  // namespace sp
