#include "geometry/mesh_data.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <tuple>
#include <vector>

namespace sp {

namespace {
// The unit normal of triangle t (counter-clockwise) into `n`; false when the triangle is degenerate.
bool triangleNormal(const MeshData& mesh, size_t t, glm::vec3& n) {
    const glm::vec3& a = mesh.vertices[mesh.indices[t]].position;
    const glm::vec3& b = mesh.vertices[mesh.indices[t + 1]].position;
    const glm::vec3& c = mesh.vertices[mesh.indices[t + 2]].position;
    n = glm::cross(b - a, c - a);
    const float len = glm::length(n);
    if (!(len > 0.0f) || !std::isfinite(len)) return false;
    n /= len;
    return true;
}
}  // namespace

void computeSmoothNormals(Vertex* vertices, uint32_t first, size_t count, const uint32_t* indices, size_t index_count) {
    std::vector<glm::vec3> sum(count, glm::vec3(0.0f));
    std::vector<bool> used(count, false);
    for (size_t t = 0; t + 2 < index_count; t += 3) {
        for (size_t k = 0; k < 3; ++k) used[indices[t + k] - first] = true;
        const glm::vec3 &a = vertices[indices[t]].position, &b = vertices[indices[t + 1]].position,
                        &c = vertices[indices[t + 2]].position;
        glm::vec3 n = glm::cross(b - a, c - a);
        const float len = glm::length(n);
        if (!(len > 0.0f) || !std::isfinite(len)) continue;
        for (size_t k = 0; k < 3; ++k) sum[indices[t + k] - first] += n / len;
    }
    for (size_t i = 0; i < count; ++i) {
        if (!used[i]) continue;
        const float len = glm::length(sum[i]);
        // Only degenerate triangles (or normals that cancel) around it: +Z keeps it finite.
        vertices[first + i].normal = len > 1e-12f ? sum[i] / len : glm::vec3(0.0f, 0.0f, 1.0f);
    }
}

size_t degenerateTriangleCount(const MeshData& mesh) {
    size_t degenerate = 0;
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const glm::vec3 &a = mesh.vertices[mesh.indices[t]].position, &b = mesh.vertices[mesh.indices[t + 1]].position,
                        &c = mesh.vertices[mesh.indices[t + 2]].position;
        if (!(glm::length(glm::cross(b - a, c - a)) > 0.0f)) ++degenerate;
    }
    return degenerate;
}

void computeSmoothNormals(MeshData& mesh) {
    computeSmoothNormals(mesh.vertices.data(), 0, mesh.vertices.size(), mesh.indices.data(), mesh.indices.size());
}

void weldVertices(MeshData& mesh) {
    std::map<std::tuple<float, float, float>, uint32_t> first;
    std::vector<uint32_t> remap(mesh.vertices.size());
    std::vector<Vertex> kept;
    for (size_t i = 0; i < mesh.vertices.size(); ++i) {
        const glm::vec3& p = mesh.vertices[i].position;
        auto [it, fresh] = first.emplace(std::make_tuple(p.x, p.y, p.z), uint32_t(kept.size()));
        if (fresh) kept.push_back(mesh.vertices[i]);
        remap[i] = it->second;
    }
    for (auto* list : {&mesh.indices, &mesh.line_indices, &mesh.point_indices})
        for (uint32_t& idx : *list) idx = remap[idx];
    mesh.vertices = std::move(kept);
}

void makeFlatNormals(MeshData& mesh) {
    std::vector<Vertex> out;
    out.reserve(mesh.indices.size() + mesh.vertices.size());
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        glm::vec3 n;
        const bool ok = triangleNormal(mesh, t, n);
        for (int k = 0; k < 3; ++k) {
            Vertex v = mesh.vertices[mesh.indices[t + size_t(k)]];
            if (ok) v.normal = n;
            out.push_back(v);
        }
    }
    const uint32_t base = uint32_t(out.size());
    const bool lines_or_points = !mesh.line_indices.empty() || !mesh.point_indices.empty();
    if (lines_or_points) {
        out.insert(out.end(), mesh.vertices.begin(), mesh.vertices.end());
        for (auto* list : {&mesh.line_indices, &mesh.point_indices})
            for (uint32_t& idx : *list) idx += base;
    }
    mesh.indices.resize(base);
    for (uint32_t i = 0; i < base; ++i) mesh.indices[i] = i;
    mesh.vertices = std::move(out);
}

MeshFit fitToUnitSphere(MeshData& mesh) {
    if (mesh.vertices.empty()) return {};
    // Only what is drawn counts: a file may list vertices no face uses.
    std::vector<bool> used(mesh.vertices.size(), false);
    bool any = false;
    for (const auto* list : {&mesh.indices, &mesh.line_indices, &mesh.point_indices})
        for (uint32_t i : *list) any = used[i] = true;
    if (!any) used.assign(mesh.vertices.size(), true);
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    for (size_t i = 0; i < mesh.vertices.size(); ++i) {
        if (!used[i]) continue;
        lo = glm::min(lo, mesh.vertices[i].position);
        hi = glm::max(hi, mesh.vertices[i].position);
    }
    glm::vec3 centre = 0.5f * (lo + hi);
    float radius = 0.0f;
    for (size_t i = 0; i < mesh.vertices.size(); ++i)
        if (used[i]) radius = std::max(radius, glm::length(mesh.vertices[i].position - centre));
    float s = radius > 0.0f ? 1.0f / radius : 1.0f;
    for (Vertex& v : mesh.vertices) v.position = (v.position - centre) * s;
    return MeshFit{centre, s};
}

}  // namespace sp
