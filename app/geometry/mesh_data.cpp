#include "geometry/mesh_data.h"

#include <algorithm>
#include <limits>
#include <map>
#include <tuple>
#include <vector>

namespace sp {

void computeVertexNormals(MeshData& mesh) {
    auto key = [](const glm::vec3& p) { return std::make_tuple(p.x, p.y, p.z); };
    // The distinct unit face normals around each position: the triangles a
    // polygon face was split into count once, as the face they came from.
    std::map<std::tuple<float, float, float>, std::vector<glm::vec3>> around;
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const glm::vec3& a = mesh.vertices[mesh.indices[t]].position;
        const glm::vec3& b = mesh.vertices[mesh.indices[t + 1]].position;
        const glm::vec3& c = mesh.vertices[mesh.indices[t + 2]].position;
        glm::vec3 n = glm::cross(b - a, c - a);
        float len = glm::length(n);
        if (!(len > 0.0f)) continue;
        n /= len;
        for (int k = 0; k < 3; ++k) {
            auto& normals = around[key(mesh.vertices[mesh.indices[t + k]].position)];
            bool seen = std::any_of(normals.begin(), normals.end(),
                                    [&](const glm::vec3& m) { return glm::dot(m, n) > 0.99999f; });
            if (!seen) normals.push_back(n);
        }
    }
    for (Vertex& v : mesh.vertices) {
        auto it = around.find(key(v.position));
        glm::vec3 n(0.0f);
        if (it != around.end())
            for (const glm::vec3& f : it->second) n += f;
        float len = glm::length(n);
        // A vertex of degenerate faces only has no direction; +Z keeps it finite.
        v.normal = len > 0.0f ? n / len : glm::vec3(0.0f, 0.0f, 1.0f);
    }
}

void fitToUnitSphere(MeshData& mesh) {
    if (mesh.vertices.empty()) return;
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
}

}  // namespace sp
