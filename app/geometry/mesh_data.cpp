#include "geometry/mesh_data.h"

#include <algorithm>
#include <map>
#include <tuple>

namespace sp {

void computeVertexNormals(MeshData& mesh) {
    auto key = [](const glm::vec3& p) { return std::make_tuple(p.x, p.y, p.z); };
    std::map<std::tuple<float, float, float>, glm::vec3> sums;
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const glm::vec3& a = mesh.vertices[mesh.indices[t]].position;
        const glm::vec3& b = mesh.vertices[mesh.indices[t + 1]].position;
        const glm::vec3& c = mesh.vertices[mesh.indices[t + 2]].position;
        glm::vec3 n = glm::cross(b - a, c - a);
        float len = glm::length(n);
        if (!(len > 0.0f)) continue;
        n /= len;
        for (int k = 0; k < 3; ++k) sums[key(mesh.vertices[mesh.indices[t + k]].position)] += n;
    }
    for (Vertex& v : mesh.vertices) {
        auto it = sums.find(key(v.position));
        glm::vec3 n = it == sums.end() ? glm::vec3(0.0f) : it->second;
        float len = glm::length(n);
        // A vertex of degenerate faces only has no direction; +Z keeps it finite.
        v.normal = len > 0.0f ? n / len : glm::vec3(0.0f, 0.0f, 1.0f);
    }
}

void fitToUnitSphere(MeshData& mesh) {
    if (mesh.vertices.empty()) return;
    glm::vec3 lo(mesh.vertices[0].position), hi(lo);
    for (const Vertex& v : mesh.vertices) {
        lo = glm::min(lo, v.position);
        hi = glm::max(hi, v.position);
    }
    glm::vec3 centre = 0.5f * (lo + hi);
    float radius = 0.0f;
    for (const Vertex& v : mesh.vertices) radius = std::max(radius, glm::length(v.position - centre));
    float s = radius > 0.0f ? 1.0f / radius : 1.0f;
    for (Vertex& v : mesh.vertices) v.position = (v.position - centre) * s;
}

}  // namespace sp
