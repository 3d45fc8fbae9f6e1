#include "geometry/tangent_space.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace sp {

namespace {

// Any unit vector perpendicular to n: for vertices the UVs say nothing about.
glm::vec3 anyPerpendicular(const glm::vec3& n) {
    glm::vec3 axis = std::fabs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    return glm::normalize(axis - glm::dot(axis, n) * n);
}

}  // namespace

void computeTangents(MeshData& mesh) {
    std::vector<glm::vec3> tan(mesh.vertices.size(), glm::vec3(0.0f));
    std::vector<glm::vec3> bitan(mesh.vertices.size(), glm::vec3(0.0f));
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const uint32_t i0 = mesh.indices[t], i1 = mesh.indices[t + 1], i2 = mesh.indices[t + 2];
        const Vertex &a = mesh.vertices[i0], &b = mesh.vertices[i1], &c = mesh.vertices[i2];
        const glm::vec3 e1 = b.position - a.position, e2 = c.position - a.position;
        const glm::vec2 d1 = b.uv - a.uv, d2 = c.uv - a.uv;
        const float det = d1.x * d2.y - d2.x * d1.y;
        if (!(std::fabs(det) > 1e-12f) || !(glm::length(glm::cross(e1, e2)) > 0.0f)) continue;
        const float r = 1.0f / det;
        const glm::vec3 T = r * (d2.y * e1 - d1.y * e2);
        const glm::vec3 B = r * (-d2.x * e1 + d1.x * e2);
        if (!std::isfinite(T.x + T.y + T.z + B.x + B.y + B.z)) continue;
        // Summing the unnormalized directions weights each triangle by its area in UV space's inverse:
        // the usual choice (Lengyel), and what averaging "over adjacent triangles" means here.
        for (uint32_t i : {i0, i1, i2}) {
            tan[i] += T;
            bitan[i] += B;
        }
    }
    // Vertices split only by a UV seam (same position, same normal) share their sums, as the
    // surface there is one: otherwise a seam vertex sees the triangles of one side only and its
    // tangent tilts. Where the two sides' tangents oppose (a mirrored UV seam) each keeps its own.
    // Positions are compared to 1e-5: a seam's two columns come from sin(0) and sin(2 pi).
    // A hash map rather than std::map: 66k vertices of a resolution-256 sphere took 45 ms with std::map.
    using Key = std::array<long, 6>;
    struct KeyHash {
        size_t operator()(const Key& k) const {
            uint64_t h = 1469598103934665603ull;
            for (long v : k) h = (h ^ uint64_t(v)) * 1099511628211ull;
            return size_t(h);
        }
    };
    auto q = [](float f) { return std::lround(double(f) * 1e5); };
    std::unordered_map<Key, uint32_t, KeyHash> group_of;
    group_of.reserve(mesh.vertices.size());
    std::vector<uint32_t> group(mesh.vertices.size());
    std::vector<std::pair<glm::vec3, glm::vec3>> sums;
    for (size_t i = 0; i < mesh.vertices.size(); ++i) {
        const Vertex& v = mesh.vertices[i];
        Key k{q(v.position.x), q(v.position.y), q(v.position.z), q(v.normal.x), q(v.normal.y), q(v.normal.z)};
        auto [it, added] = group_of.try_emplace(k, uint32_t(sums.size()));
        if (added) sums.emplace_back(glm::vec3(0.0f), glm::vec3(0.0f));
        group[i] = it->second;
        sums[it->second].first += tan[i];
        sums[it->second].second += bitan[i];
    }
    for (size_t i = 0; i < mesh.vertices.size(); ++i) {
        const auto& sum = sums[group[i]];
        if (glm::dot(sum.first, tan[i]) > 0.0f && glm::dot(sum.second, bitan[i]) > 0.0f) {
            tan[i] = sum.first;
            bitan[i] = sum.second;
        }
    }
    for (size_t i = 0; i < mesh.vertices.size(); ++i) {
        Vertex& v = mesh.vertices[i];
        const glm::vec3 n = v.normal;
        glm::vec3 t = tan[i] - glm::dot(tan[i], n) * n;
        const float len = glm::length(t);
        if (!(len > 1e-8f * std::max(glm::length(tan[i]), 1e-30f)) || !(len > 0.0f)) {
            v.tangent = glm::vec4(anyPerpendicular(n), 1.0f);
            continue;
        }
        t /= len;
        const float w = glm::dot(glm::cross(n, t), bitan[i]) < 0.0f ? -1.0f : 1.0f;
        v.tangent = glm::vec4(t, w);
    }
}

}  // namespace sp
