#include "io/model_loader.h"

#include "core/bounded_read.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>

#include <assimp/DefaultIOSystem.h>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

namespace sp {

namespace {

bool finite(const aiVector3D& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

glm::mat4 toGlm(const aiMatrix4x4& m) {
    // assimp is row-major, glm column-major.
    return glm::mat4(m.a1, m.b1, m.c1, m.d1, m.a2, m.b2, m.c2, m.d2, m.a3, m.b3, m.c3, m.d3, m.a4, m.b4,
                     m.c4, m.d4);
}

struct Collector {
    const aiScene* scene;
    LoadedModel out;
    size_t skipped_faces = 0;
    size_t degenerate_faces = 0;

    void addMesh(const aiMesh* mesh, const glm::mat4& transform) {
        const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(transform)));
        MeshData part;
        if (!mesh->mVertices || (mesh->mNumFaces > 0 && !mesh->mFaces)) return;
        part.vertices.resize(mesh->mNumVertices);
        std::vector<bool> bad(mesh->mNumVertices, false);
        for (unsigned i = 0; i < mesh->mNumVertices; ++i) {
            Vertex& v = part.vertices[i];
            const aiVector3D& p = mesh->mVertices[i];
            bad[i] = !finite(p);
            v.position = glm::vec3(transform * glm::vec4(p.x, p.y, p.z, 1.0f));
            if (mesh->HasTextureCoords(0)) v.uv = {mesh->mTextureCoords[0][i].x, mesh->mTextureCoords[0][i].y};
            if (mesh->HasVertexColors(0))
                v.color = {mesh->mColors[0][i].r, mesh->mColors[0][i].g, mesh->mColors[0][i].b};
        }
        for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
            const aiFace& face = mesh->mFaces[f];
            bool ok = true;
            for (unsigned k = 0; k < face.mNumIndices; ++k)
                ok = ok && face.mIndices[k] < mesh->mNumVertices && !bad[face.mIndices[k]];
            if (!ok) {
                ++skipped_faces;
                continue;
            }
            if (face.mNumIndices == 3) {
                const glm::vec3 &a = part.vertices[face.mIndices[0]].position,
                                &b = part.vertices[face.mIndices[1]].position,
                                &c = part.vertices[face.mIndices[2]].position;
                if (!(glm::length(glm::cross(b - a, c - a)) > 0.0f)) ++degenerate_faces;
                part.indices.insert(part.indices.end(), {face.mIndices[0], face.mIndices[1], face.mIndices[2]});
            } else if (face.mNumIndices == 2) {
                part.line_indices.insert(part.line_indices.end(), {face.mIndices[0], face.mIndices[1]});
            } else if (face.mNumIndices == 1) {
                part.point_indices.push_back(face.mIndices[0]);
            }
        }
        // A point cloud (vertices, no faces) is drawn as its points.
        if (mesh->mNumFaces == 0)
            for (unsigned i = 0; i < mesh->mNumVertices; ++i)
                if (!bad[i]) part.point_indices.push_back(i);
        // Files without normals get smooth ones: n_i = sum n_t / |sum n_t| per vertex index.
        bool normals_ok = mesh->HasNormals();
        if (normals_ok) {
            for (unsigned i = 0; i < mesh->mNumVertices; ++i) {
                const aiVector3D& n = mesh->mNormals[i];
                glm::vec3 tn = normal_matrix * glm::vec3(n.x, n.y, n.z);
                float len = glm::length(tn);
                if (!finite(n) || !(len > 0.0f)) {
                    normals_ok = false;
                    break;
                }
                part.vertices[i].normal = tn / len;
            }
            if (!normals_ok)
                out.warnings.push_back(std::string("mesh '") + mesh->mName.C_Str() +
                                       "' has zero or invalid normals; computed them from its faces");
        }
        if (!normals_ok) computeSmoothNormals(part);
        const uint32_t base = static_cast<uint32_t>(out.mesh.vertices.size());
        out.mesh.vertices.insert(out.mesh.vertices.end(), part.vertices.begin(), part.vertices.end());
        for (uint32_t idx : part.indices) out.mesh.indices.push_back(base + idx);
        for (uint32_t idx : part.line_indices) out.mesh.line_indices.push_back(base + idx);
        for (uint32_t idx : part.point_indices) out.mesh.point_indices.push_back(base + idx);
    }

    // Depth-first over the node tree with an explicit stack (a file's nesting
    // never becomes C++ recursion); null children and out-of-range mesh indices,
    // which broken files have (RAW/WithColor.raw), are skipped.
    void visitAll(const aiNode* root) {
        constexpr size_t kMaxNodes = 1u << 22;
        std::vector<std::pair<const aiNode*, glm::mat4>> todo{{root, glm::mat4(1.0f)}};
        size_t seen = 0;
        while (!todo.empty()) {
            auto [node, parent] = todo.back();
            todo.pop_back();
            if (!node || ++seen > kMaxNodes) continue;
            const glm::mat4 transform = parent * toGlm(node->mTransformation);
            if (node->mMeshes)
                for (unsigned i = 0; i < node->mNumMeshes; ++i) {
                    const unsigned m = node->mMeshes[i];
                    if (m < scene->mNumMeshes && scene->mMeshes && scene->mMeshes[m]) addMesh(scene->mMeshes[m], transform);
                }
            if (node->mChildren)
                for (unsigned i = node->mNumChildren; i-- > 0;) todo.emplace_back(node->mChildren[i], transform);
        }
    }
};

// UTF-16 text with a byte-order mark, as UTF-8; nullopt if `bytes` has no such mark.
// assimp 5.2 reads such an OBJ as an empty scene, so we convert it first.
std::optional<std::string> utf16ToUtf8(const std::string& bytes) {
    if (bytes.size() < 2) return std::nullopt;
    const auto b0 = uint8_t(bytes[0]), b1 = uint8_t(bytes[1]);
    bool big = b0 == 0xFE && b1 == 0xFF, little = b0 == 0xFF && b1 == 0xFE;
    if (!big && !little) return std::nullopt;
    auto unit = [&](size_t i) {
        uint8_t hi = uint8_t(bytes[big ? i : i + 1]), lo = uint8_t(bytes[big ? i + 1 : i]);
        return uint32_t(hi) << 8 | lo;
    };
    std::string out;
    for (size_t i = 2; i + 1 < bytes.size(); i += 2) {
        uint32_t c = unit(i);
        if (c >= 0xD800 && c < 0xDC00 && i + 3 < bytes.size()) {
            uint32_t d = unit(i + 2);
            if (d >= 0xDC00 && d < 0xE000) {
                c = 0x10000 + ((c - 0xD800) << 10) + (d - 0xDC00);
                i += 2;
            }
        }
        if (c < 0x80) {
            out += char(c);
        } else if (c < 0x800) {
            out += char(0xC0 | (c >> 6));
            out += char(0x80 | (c & 0x3F));
        } else if (c < 0x10000) {
            out += char(0xE0 | (c >> 12));
            out += char(0x80 | ((c >> 6) & 0x3F));
            out += char(0x80 | (c & 0x3F));
        } else {
            out += char(0xF0 | (c >> 18));
            out += char(0x80 | ((c >> 12) & 0x3F));
            out += char(0x80 | ((c >> 6) & 0x3F));
            out += char(0x80 | (c & 0x3F));
        }
    }
    return out;
}

}  // namespace

namespace {

// Files assimp opens itself (an OBJ's .mtl, a glTF's .bin) are held to the
// same rule as the model: regular files only, within the model cap.
class CheckedIOSystem : public Assimp::DefaultIOSystem {
public:
    bool Exists(const char* file) const override {
        try {
            checkRegularFile(file, kMaxModelFileBytes);
            return true;
        } catch (const FileRefused&) {
            return false;
        }
    }
    Assimp::IOStream* Open(const char* file, const char* mode) override {
        if (std::string_view(mode).find_first_of("wa+") != std::string_view::npos) return nullptr;
        if (!Exists(file)) return nullptr;
        return Assimp::DefaultIOSystem::Open(file, mode);
    }
};

// Triangulate polygons; keep lines and points (they are drawn unlit when a file
// has nothing else); merge identical vertices so that computed normals are
// smooth across shared corners.
constexpr unsigned kImportFlags = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_FindInvalidData;

LoadedModel collect(const aiScene* scene, const std::string& path) {
    Collector c{scene, {}};
    if (scene->mRootNode) c.visitAll(scene->mRootNode);
    if (c.skipped_faces > 0)
        c.out.warnings.push_back(std::to_string(c.skipped_faces) +
                                 " faces skipped: they reference missing or non-finite vertices");
    if (c.degenerate_faces > 0)
        c.out.warnings.push_back(std::to_string(c.degenerate_faces) + " of " +
                                 std::to_string(c.out.mesh.triangleCount()) +
                                 " triangles have zero area and draw nothing");
    if (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE)
        c.out.warnings.push_back("assimp marked the scene incomplete; drawing what it read");
    const MeshData& m = c.out.mesh;
    if (m.indices.empty() && m.line_indices.empty() && m.point_indices.empty())
        throw AssetError(path, "contains no triangles, lines or points to draw");
    if (m.indices.empty())
        c.out.warnings.push_back("contains no triangles; drawing its " +
                                 std::to_string(m.line_indices.size() / 2) + " lines and " +
                                 std::to_string(m.point_indices.size()) + " points unlit");
    return std::move(c.out);
}

}  // namespace

LoadedModel importModelFromMemory(const std::string& bytes, const std::string& hint, const std::string& name) {
    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFileFromMemory(bytes.data(), bytes.size(), kImportFlags, hint.c_str());
    if (!scene) throw AssetError(name, std::string("cannot be loaded: ") + importer.GetErrorString());
    return collect(scene, name);
}

LoadedModel importModelInProcess(const std::string& path) {
    try {
        checkRegularFile(path, kMaxModelFileBytes);
    } catch (const FileRefused& e) {
        throw AssetError(path, e.reason == "no such file" ? "no such model file" : e.reason);
    }
    // assimp 5.2 reads a UTF-16 OBJ as an empty scene, so such a file is converted first.
    std::string head;
    {
        std::ifstream in(path, std::ios::binary);
        char bom[2] = {0, 0};
        in.read(bom, 2);
        head.assign(bom, size_t(in.gcount()));
    }
    if (head.size() == 2 && utf16ToUtf8(head)) {
        std::string hint = std::filesystem::path(path).extension().string();
        if (!hint.empty()) hint.erase(0, 1);
        std::string converted;
        try {
            converted = utf16ToUtf8(readRegularFile(path, kMaxModelFileBytes)).value_or(std::string());
        } catch (const FileRefused& e) {
            throw AssetError(path, e.reason);
        }
        return importModelFromMemory(converted, hint, path);
    }
    Assimp::Importer importer;
    importer.SetIOHandler(new CheckedIOSystem);  // the importer owns and deletes it
    const aiScene* scene = importer.ReadFile(path, kImportFlags);
    if (!scene) throw AssetError(path, std::string("cannot be loaded: ") + importer.GetErrorString());
    return collect(scene, path);
}

}  // namespace sp
