#include "io/model_loader.h"

#include <cmath>
#include <filesystem>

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

    void addMesh(const aiMesh* mesh, const glm::mat4& transform) {
        const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(transform)));
        MeshData part;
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
                part.indices.insert(part.indices.end(), {face.mIndices[0], face.mIndices[1], face.mIndices[2]});
            } else if (face.mNumIndices == 2) {
                part.line_indices.insert(part.line_indices.end(), {face.mIndices[0], face.mIndices[1]});
            } else if (face.mNumIndices == 1) {
                part.point_indices.push_back(face.mIndices[0]);
            }
        }
        // Files without normals get the normalized sum of adjacent face normals.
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
        if (!normals_ok) computeVertexNormals(part);
        const uint32_t base = static_cast<uint32_t>(out.mesh.vertices.size());
        out.mesh.vertices.insert(out.mesh.vertices.end(), part.vertices.begin(), part.vertices.end());
        for (uint32_t idx : part.indices) out.mesh.indices.push_back(base + idx);
        for (uint32_t idx : part.line_indices) out.mesh.line_indices.push_back(base + idx);
        for (uint32_t idx : part.point_indices) out.mesh.point_indices.push_back(base + idx);
    }

    void visit(const aiNode* node, const glm::mat4& parent) {
        glm::mat4 transform = parent * toGlm(node->mTransformation);
        for (unsigned i = 0; i < node->mNumMeshes; ++i) {
            if (node->mMeshes[i] < scene->mNumMeshes) addMesh(scene->mMeshes[node->mMeshes[i]], transform);
        }
        for (unsigned i = 0; i < node->mNumChildren; ++i) visit(node->mChildren[i], transform);
    }
};

}  // namespace

LoadedModel loadModelFile(const std::string& path) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) throw AssetError(path, "no such model file");
    Assimp::Importer importer;
    // Triangulate polygons; keep lines and points (they are drawn unlit when
    // a file has nothing else); merge identical vertices so that computed
    // normals are smooth across shared corners.
    const aiScene* scene = importer.ReadFile(
        path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_FindInvalidData);
    if (!scene) throw AssetError(path, std::string("cannot be loaded: ") + importer.GetErrorString());
    Collector c{scene, {}};
    if (scene->mRootNode) c.visit(scene->mRootNode, glm::mat4(1.0f));
    if (c.skipped_faces > 0)
        c.out.warnings.push_back(std::to_string(c.skipped_faces) +
                                 " faces skipped: they reference missing or non-finite vertices");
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

}  // namespace sp
