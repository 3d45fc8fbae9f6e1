#include "io/stl_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <memory>

#include "core/bounded_read.h"
#include "core/file_names.h"
#include "io/chunked_input.h"

namespace sp {

namespace {

namespace fs = std::filesystem;

constexpr size_t kMaxLine = 4096;

// One triangle: three vertices with the facet's normal, or the triangle's own where the file's is none.
void addTriangle(MeshData& mesh, glm::vec3 normal, const glm::vec3 (&p)[3], size_t& skipped) {
    for (const glm::vec3& v : p)
        if (!(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z))) {
            ++skipped;
            return;
        }
    const glm::vec3 own = glm::cross(p[1] - p[0], p[2] - p[0]);
    const bool usable = std::isfinite(normal.x) && std::isfinite(normal.y) && std::isfinite(normal.z) && glm::length(normal) > 0.0f;
    normal = usable ? glm::normalize(normal) : glm::length(own) > 0.0f ? glm::normalize(own) : glm::vec3(0, 0, 1);
    const uint32_t first = uint32_t(mesh.vertices.size());
    for (const glm::vec3& v : p) {
        Vertex vertex;
        vertex.position = v;
        vertex.normal = normal;
        mesh.vertices.push_back(vertex);
    }
    mesh.indices.insert(mesh.indices.end(), {first, first + 1, first + 2});
}

void readBinary(ChunkedInput& in, size_t count, MeshData& mesh, size_t& skipped) {
    mesh.vertices.reserve(3 * count);
    mesh.indices.reserve(3 * count);
    in.need(84);
    in.skip(84);
    for (size_t t = 0; t < count && in.need(50); ++t) {
        float f[12];
        std::memcpy(f, in.data(), sizeof f);  // little-endian floats, as this machine's
        in.skip(50);
        const glm::vec3 p[3] = {{f[3], f[4], f[5]}, {f[6], f[7], f[8]}, {f[9], f[10], f[11]}};
        addTriangle(mesh, {f[0], f[1], f[2]}, p, skipped);
    }
}

bool numbers(ChunkedInput& in, float* out, int n) {
    for (int k = 0; k < n; ++k) {
        std::string_view tok;
        if (!in.token(tok)) return false;
        const auto r = std::from_chars(tok.data(), tok.data() + tok.size(), out[k]);
        if (r.ec == std::errc::result_out_of_range) out[k] = tok.front() == '-' ? -INFINITY : INFINITY;
        else if (r.ec != std::errc() || r.ptr != tok.data() + tok.size()) return false;
    }
    return true;
}

// ASCII: the keywords a line starts with; "facet normal" and its three "vertex" lines make a triangle,
// anything else (solid, outer loop, endloop, endsolid, a second solid) is passed over.
void readAscii(ChunkedInput& in, const std::string& path, MeshData& mesh, size_t& skipped) {
    glm::vec3 normal(0.0f), p[3];
    int corners = 0;
    for (;;) {
        std::string_view word;
        if (!in.token(word)) {
            if (!in.need(1)) break;
            in.nextLine();
            continue;
        }
        if (word == "facet") {
            std::string_view n;
            float f[3] = {0, 0, 0};
            if (in.token(n) && n == "normal" && !numbers(in, f, 3)) throw AssetError(path, "a facet normal that is not three numbers");
            normal = {f[0], f[1], f[2]};
            corners = 0;
        } else if (word == "vertex") {
            float f[3];
            if (!numbers(in, f, 3)) throw AssetError(path, "a vertex that is not three numbers");
            if (corners < 3) p[corners] = {f[0], f[1], f[2]};
            ++corners;
        } else if (word == "endfacet") {
            if (corners == 3) addTriangle(mesh, normal, p, skipped);
            else ++skipped;
            corners = 0;
        }
        in.nextLine();
    }
}

LoadedModel readStl(ChunkedInput& in, size_t size, const std::string& path) {
    LoadedModel out;
    size_t skipped = 0;
    if (!in.need(std::min<size_t>(size, 84))) throw AssetError(path, "too short for an STL file");
    uint32_t count = 0;
    if (size >= 84) std::memcpy(&count, in.data() + 80, 4);
    const bool binary = size >= 84 && size == 84 + 50 * uint64_t(count);
    if (binary) {
        readBinary(in, count, out.mesh, skipped);
    } else if (size >= 5 && std::string_view(in.data(), 5) == "solid") {
        readAscii(in, path, out.mesh, skipped);
    } else {
        throw AssetError(path, "not an STL file: neither 84 + 50 x its count of " + std::to_string(count) +
                                   " bytes (binary) nor text starting with \"solid\"");
    }
    out.origin = {true, false, false};
    summarizeModel(out, skipped, degenerateTriangleCount(out.mesh), path);
    return out;
}

}  // namespace

bool isStlFile(const std::string& path) { return lowerExtension(path) == ".stl"; }

LoadedModel readStlBytes(const std::string& bytes, const std::string& path) {
    ChunkedInput in(nullptr, &bytes, path);
    return readStl(in, bytes.size(), path);
}

LoadedModel readStlFile(const std::string& path, const ImportProgress& progress) {
    return readModelInChunks(path, progress, [&](ChunkedInput& in, size_t size) { return readStl(in, size, path); });
}

}  // namespace sp
