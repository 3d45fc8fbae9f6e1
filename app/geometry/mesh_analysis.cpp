#include "geometry/mesh_analysis.h"

#include <algorithm>
#include <cstring>
#include <limits>
#include <unordered_map>
#include <vector>

namespace sp {

namespace {
// A position by its bits: exactly equal positions are one (-0 and +0 too).
struct PositionKey {
    uint32_t x, y, z;
    bool operator==(const PositionKey&) const = default;
};
struct PositionHash {
    size_t operator()(const PositionKey& k) const {
        uint64_t h = k.x * 0x9E3779B97F4A7C15ull;
        h ^= (h >> 29) + k.y * 0xBF58476D1CE4E5B9ull;
        h ^= (h >> 31) + k.z * 0x94D049BB133111EBull;
        return size_t(h ^ (h >> 32));
    }
};
uint32_t bits(float f) {
    if (f == 0.0f) f = 0.0f;
    uint32_t u;
    std::memcpy(&u, &f, sizeof u);
    return u;
}
}  // namespace

MeshReport analyzeMesh(const MeshData& mesh) {
    MeshReport r;
    r.vertices = mesh.vertices.size();
    r.triangles = mesh.triangleCount();
    r.lines = mesh.line_indices.size() / 2;
    r.points = mesh.point_indices.size();

    // Each vertex to its position's id.
    std::vector<uint32_t> position_id(mesh.vertices.size());
    {
        std::unordered_map<PositionKey, uint32_t, PositionHash> ids;
        ids.reserve(mesh.vertices.size());
        std::vector<uint32_t> first;  // by position id: the first vertex there
        for (size_t i = 0; i < mesh.vertices.size(); ++i) {
            const Vertex& v = mesh.vertices[i];
            auto [it, fresh] =
                ids.emplace(PositionKey{bits(v.position.x), bits(v.position.y), bits(v.position.z)}, uint32_t(ids.size()));
            position_id[i] = it->second;
            if (fresh) {
                first.push_back(uint32_t(i));
                continue;
            }
            const Vertex& f = mesh.vertices[first[it->second]];
            if (v.uv != f.uv) ++r.uv_seam_vertices;
            if (v.normal != f.normal) ++r.normal_seam_vertices;
        }
        r.duplicated_positions = mesh.vertices.size() - ids.size();
    }

    bool any = false;
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    for (const auto* list : {&mesh.indices, &mesh.line_indices, &mesh.point_indices})
        for (uint32_t i : *list) {
            if (i >= mesh.vertices.size()) continue;
            lo = glm::min(lo, mesh.vertices[i].position);
            hi = glm::max(hi, mesh.vertices[i].position);
            any = true;
        }
    if (any) r.bounds_min = lo, r.bounds_max = hi;

    // Edges by their two position ids (smaller first), one key per triangle side; sorted, a run of
    // equal keys is one edge and its length the number of triangles on it.
    std::vector<uint64_t> sides;
    sides.reserve(mesh.indices.size());
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const uint32_t a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
        if (a >= r.vertices || b >= r.vertices || c >= r.vertices) continue;
        const glm::vec3 &pa = mesh.vertices[a].position, &pb = mesh.vertices[b].position, &pc = mesh.vertices[c].position;
        if (!(glm::length(glm::cross(pb - pa, pc - pa)) > 0.0f)) ++r.degenerate_triangles;
        const uint32_t ids[3] = {position_id[a], position_id[b], position_id[c]};
        for (int k = 0; k < 3; ++k) {
            uint32_t u = ids[k], v = ids[(k + 1) % 3];
            if (u == v) continue;  // a collapsed side is no edge
            if (u > v) std::swap(u, v);
            sides.push_back(uint64_t(u) << 32 | v);
        }
    }
    std::sort(sides.begin(), sides.end());
    for (size_t i = 0; i < sides.size();) {
        size_t j = i + 1;
        while (j < sides.size() && sides[j] == sides[i]) ++j;
        ++r.edges;
        if (j - i == 1) ++r.boundary_edges;
        if (j - i > 2) ++r.non_manifold_edges;
        i = j;
    }
    return r;
}

}  // namespace sp
