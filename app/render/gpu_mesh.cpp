#include "render/gpu_mesh.h"

#include <algorithm>
#include <cstddef>

namespace sp {

GpuMesh::GpuMesh(const MeshData& mesh)
    : vao_(gl::makeVertexArray("mesh")),
      vertex_buffer_(gl::makeBuffer("mesh vertices")),
      index_buffer_(gl::makeBuffer("mesh indices")),
      vertices_(mesh.vertices.size()),
      triangles_(mesh.indices.size()),
      lines_(mesh.line_indices.size()),
      points_(mesh.point_indices.size()),
      parts_(mesh.parts) {
    glBindVertexArray(vao_.id());
    glBindBuffer(GL_ARRAY_BUFFER, vertex_buffer_.id());
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(mesh.vertices.size() * sizeof(Vertex)), mesh.vertices.data(),
                 GL_STATIC_DRAW);
    // Triangles, then lines, then points, in one buffer: written list by list, no joined copy on the CPU.
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, index_buffer_.id());
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr((triangles_ + lines_ + points_) * sizeof(uint32_t)), nullptr,
                 GL_STATIC_DRAW);
    size_t offset = 0;
    for (const auto* list : {&mesh.indices, &mesh.line_indices, &mesh.point_indices}) {
        if (!list->empty())
            glBufferSubData(GL_ELEMENT_ARRAY_BUFFER, GLintptr(offset), GLsizeiptr(list->size() * sizeof(uint32_t)),
                            list->data());
        offset += list->size() * sizeof(uint32_t);
    }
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

void GpuMesh::drawTriangles(int instances) const {
    if (!triangles_ || instances < 1) return;
    glBindVertexArray(vao_.id());
    glDrawElementsInstanced(GL_TRIANGLES, GLsizei(triangles_), GL_UNSIGNED_INT, nullptr, instances);
}

void GpuMesh::drawTriangleRange(size_t first, size_t count, int instances) const {
    if (first >= triangles_ || instances < 1) return;
    count = std::min(count, triangles_ - first);
    glBindVertexArray(vao_.id());
    glDrawElementsInstanced(GL_TRIANGLES, GLsizei(count), GL_UNSIGNED_INT,
                            reinterpret_cast<void*>(first * sizeof(uint32_t)), instances);
}

void GpuMesh::drawVertices(int instances) const {
    if (!vertices_ || instances < 1) return;
    glBindVertexArray(vao_.id());
    glDrawArraysInstanced(GL_POINTS, 0, GLsizei(vertices_), instances);
}

void GpuMesh::drawLines(int instances) const {
    if (!lines_ || instances < 1) return;
    glBindVertexArray(vao_.id());
    glDrawElementsInstanced(GL_LINES, GLsizei(lines_), GL_UNSIGNED_INT,
                            reinterpret_cast<void*>(triangles_ * sizeof(uint32_t)), instances);
}

void GpuMesh::drawPoints(int instances) const {
    if (!points_ || instances < 1) return;
    glBindVertexArray(vao_.id());
    glDrawElementsInstanced(GL_POINTS, GLsizei(points_), GL_UNSIGNED_INT,
                            reinterpret_cast<void*>((triangles_ + lines_) * sizeof(uint32_t)), instances);
}

}  // namespace sp
