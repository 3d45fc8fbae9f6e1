#include "io/model_loader.h"

#include "core/bounded_read.h"
#include "core/file_names.h"
#include "io/obj_reader.h"
#include "io/ply_reader.h"
#include "io/stl_reader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>

#include <assimp/DefaultIOSystem.h>
#include <assimp/Importer.hpp>
#include <assimp/GltfMaterial.h>
#include <assimp/ProgressHandler.hpp>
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

// A texture of an assimp material: an image embedded in the file (a .glb's, an FBX's) is "*N".
std::string resolveTexture(const aiScene* scene, const std::string& written, const std::filesystem::path& dir) {
    if (written.empty()) return {};
    if (auto [tex, index] = scene->GetEmbeddedTextureAndIndex(written.c_str()); tex && index >= 0)
        return "*" + std::to_string(index);
    return resolveModelTexture(written, dir);
}

float meanOf(const aiColor3D& c) { return (c.r + c.g + c.b) / 3.0f; }

bool finiteColor(const aiColor3D& c) { return std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b); }

float clamp01(float v) { return std::min(std::max(v, 0.0f), 1.0f); }

// A file's material in the preset's terms (scene/file_material.h says which key each becomes).
FileMaterial readMaterial(const aiScene* scene, const aiMaterial* m, const std::filesystem::path& dir, bool gltf,
                          std::vector<std::string>& warnings) {
    FileMaterial out;
    aiString name;
    if (m->Get(AI_MATKEY_NAME, name) == AI_SUCCESS) out.name = name.C_Str();
    auto texture = [&](aiTextureType type) -> std::string {
        aiString path;
        if (m->GetTextureCount(type) == 0 || m->GetTexture(type, 0, &path) != AI_SUCCESS) return {};
        return resolveTexture(scene, path.C_Str(), dir);
    };
    out.diffuse_map = gltf ? texture(aiTextureType_BASE_COLOR) : "";
    if (out.diffuse_map.empty()) out.diffuse_map = texture(aiTextureType_DIFFUSE);
    out.normal_map = texture(aiTextureType_NORMALS);
    if (out.normal_map.empty() && !gltf) out.normal_map = texture(aiTextureType_HEIGHT);  // OBJ's map_Bump / bump
    out.specular_map = gltf ? "" : texture(aiTextureType_SPECULAR);
    aiColor4D base;
    aiColor3D c;
    if (gltf && m->Get(AI_MATKEY_BASE_COLOR, base) == AI_SUCCESS && std::isfinite(base.r + base.g + base.b)) {
        out.color = Vec3{clamp01(base.r), clamp01(base.g), clamp01(base.b)};
    } else if (m->Get(AI_MATKEY_COLOR_DIFFUSE, c) == AI_SUCCESS && finiteColor(c)) {
        // OBJ: with map_Kd the texture alone is the colour, as Blender draws it.
        out.color = out.diffuse_map.empty() || gltf ? Vec3{clamp01(c.r), clamp01(c.g), clamp01(c.b)} : Vec3{1, 1, 1};
    }
    if (!gltf) {
        if (m->Get(AI_MATKEY_COLOR_AMBIENT, c) == AI_SUCCESS && finiteColor(c)) out.ambient = clamp01(meanOf(c));
        if (m->Get(AI_MATKEY_COLOR_SPECULAR, c) == AI_SUCCESS && finiteColor(c)) out.specular = clamp01(meanOf(c));
        float ns = 0.0f;
        if (m->Get(AI_MATKEY_SHININESS, ns) == AI_SUCCESS && std::isfinite(ns))
            out.shininess = std::min(std::max(ns, 1.0f), 10000.0f);
    } else {
        float scale = 1.0f;
        if (!out.normal_map.empty() && m->Get(AI_MATKEY_GLTF_TEXTURE_SCALE(aiTextureType_NORMALS, 0), scale) == AI_SUCCESS &&
            std::isfinite(scale))
            out.normal_strength = std::min(std::max(scale, 0.0f), 4.0f);
        if (m->GetTextureCount(aiTextureType_UNKNOWN) > 0 || m->GetTextureCount(aiTextureType_METALNESS) > 0 ||
            m->GetTextureCount(aiTextureType_DIFFUSE_ROUGHNESS) > 0)
            warnings.push_back("material '" + out.name +
                               "': its metallic-roughness texture is ignored (the Phong model has no metalness)");
    }
    return out;
}

struct Collector {
    const aiScene* scene;
    LoadedModel out;
    std::vector<std::vector<uint32_t>> triangles_by_material;  // by assimp material index (+1 for none)
    size_t skipped_faces = 0;
    size_t degenerate_faces = 0;
    size_t meshes = 0;

    void addMesh(const aiMesh* mesh, const glm::mat4& transform) {
        const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(transform)));
        if (!mesh->mVertices || (mesh->mNumFaces > 0 && !mesh->mFaces)) return;
        const uint32_t base = static_cast<uint32_t>(out.mesh.vertices.size());
        const unsigned material = mesh->mMaterialIndex < scene->mNumMaterials ? mesh->mMaterialIndex : scene->mNumMaterials;
        if (triangles_by_material.size() <= material) triangles_by_material.resize(material + 1);
        std::vector<uint32_t>& triangles = triangles_by_material[material];
        const size_t first_triangle = triangles.size();
        // Straight into the merged mesh: no per-part copy.
        out.mesh.vertices.resize(base + mesh->mNumVertices);
        Vertex* verts = out.mesh.vertices.data() + base;
        std::vector<bool> bad(mesh->mNumVertices, false);
        for (unsigned i = 0; i < mesh->mNumVertices; ++i) {
            Vertex& v = verts[i];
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
                const glm::vec3 &a = verts[face.mIndices[0]].position, &b = verts[face.mIndices[1]].position,
                                &c = verts[face.mIndices[2]].position;
                if (!(glm::length(glm::cross(b - a, c - a)) > 0.0f)) ++degenerate_faces;
                triangles.insert(triangles.end(), {base + face.mIndices[0], base + face.mIndices[1], base + face.mIndices[2]});
            } else if (face.mNumIndices == 2) {
                out.mesh.line_indices.insert(out.mesh.line_indices.end(), {base + face.mIndices[0], base + face.mIndices[1]});
            } else if (face.mNumIndices == 1) {
                out.mesh.point_indices.push_back(base + face.mIndices[0]);
            }
        }
        // A point cloud (vertices, no faces) is drawn as its points.
        if (mesh->mNumFaces == 0)
            for (unsigned i = 0; i < mesh->mNumVertices; ++i)
                if (!bad[i]) out.mesh.point_indices.push_back(base + i);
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
                verts[i].normal = tn / len;
            }
            if (!normals_ok)
                out.warnings.push_back(std::string("mesh '") + mesh->mName.C_Str() +
                                       "' has zero or invalid normals; computed them from its faces");
        }
        if (!normals_ok)
            computeSmoothNormals(out.mesh.vertices.data(), base, mesh->mNumVertices, triangles.data() + first_triangle,
                                 triangles.size() - first_triangle);
        // What the file gave: true only when every mesh of it gave it.
        out.origin.normals = (meshes == 0 || out.origin.normals) && normals_ok;
        out.origin.uvs = (meshes == 0 || out.origin.uvs) && mesh->HasTextureCoords(0);
        out.origin.colors = (meshes == 0 || out.origin.colors) && mesh->HasVertexColors(0);
        ++meshes;
    }

    // The triangles by material into the mesh, one part each, and the materials the parts use.
    void finish(const std::string& path) {
        const std::filesystem::path dir = std::filesystem::path(path).parent_path();
        const std::string ext = lowerExtension(path);
        const bool gltf = ext == ".gltf" || ext == ".glb";
        // PLY, STL and OFF hold no materials; what assimp makes up for them (a nameless grey) is none.
        const bool material_format = ext != ".ply" && ext != ".stl" && ext != ".off";
        size_t total = 0;
        for (const auto& t : triangles_by_material) total += t.size();
        out.mesh.indices.reserve(total);
        bool any_material = false;
        for (size_t m = 0; m < triangles_by_material.size(); ++m) {
            std::vector<uint32_t>& t = triangles_by_material[m];
            if (t.empty()) continue;
            FileMaterial fm;
            if (material_format && m < scene->mNumMaterials && scene->mMaterials && scene->mMaterials[m]) {
                fm = readMaterial(scene, scene->mMaterials[m], dir, gltf, out.warnings);
                // assimp's stand-in for files without materials (STL, PLY, an OBJ without MTL) is no material.
                if (fm.name == AI_DEFAULT_MATERIAL_NAME && fm.diffuse_map.empty() && fm.normal_map.empty()) fm = FileMaterial{};
            }
            any_material |= !fm.empty();
            out.mesh.parts.push_back({uint32_t(out.mesh.indices.size()), uint32_t(t.size()), uint32_t(out.materials.size())});
            out.materials.push_back(std::move(fm));
            out.mesh.indices.insert(out.mesh.indices.end(), t.begin(), t.end());
            std::vector<uint32_t>().swap(t);
        }
        if (!any_material) {
            out.mesh.parts.clear();
            out.materials.clear();
            return;
        }
        // The images inside the file, for "*N".
        for (unsigned i = 0; scene->mTextures && i < scene->mNumTextures; ++i) {
            const aiTexture* tex = scene->mTextures[i];
            EmbeddedImage img;
            if (tex && tex->pcData && tex->mHeight == 0 && tex->mWidth > 0 && tex->mWidth <= kMaxModelFileBytes) {
                img.bytes.assign(reinterpret_cast<const char*>(tex->pcData), tex->mWidth);
            } else if (tex && tex->pcData && tex->mHeight > 0 && uint64_t(tex->mWidth) * tex->mHeight <= (64u << 20)) {
                img.width = int(tex->mWidth);
                img.height = int(tex->mHeight);
                img.bytes.resize(size_t(tex->mWidth) * tex->mHeight * 4);
                for (size_t k = 0; k < size_t(tex->mWidth) * tex->mHeight; ++k) {
                    const aiTexel& x = tex->pcData[k];
                    img.bytes[4 * k] = char(x.r), img.bytes[4 * k + 1] = char(x.g), img.bytes[4 * k + 2] = char(x.b),
                    img.bytes[4 * k + 3] = char(x.a);
                }
            }
            out.images.push_back(std::move(img));
        }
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
// same rule as the model: regular files only, within the model cap, and inside
// the model's folder (after links: a buffer "../../../../etc/passwd" or a link
// out of the folder is not opened, as an #include outside its folders is not).
class CheckedIOSystem : public Assimp::DefaultIOSystem {
public:
    explicit CheckedIOSystem(const std::string& model) : folder_(identify(modelFolder(model))) {}
    bool Exists(const char* file) const override {
        if (!insideModelFolder(file, folder_)) {
            if (outside.size() < 16) outside.push_back(file);
            return false;
        }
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
        if (opened.size() < 256) opened.push_back(std::filesystem::path(file).lexically_normal().string());
        return Assimp::DefaultIOSystem::Open(file, mode);
    }
    std::vector<std::string> opened;  // every file the importer read
    mutable std::vector<std::string> outside;  // what it asked for outside the model's folder

private:
    FileIdentity folder_;
};

// Triangulate polygons; keep lines and points (they are drawn unlit when a file
// has nothing else); merge identical vertices so that computed normals are
// smooth across shared corners.
constexpr unsigned kImportFlags = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_FindInvalidData;

// glTF is indexed already: its vertices are shared where its exporter shared them, and joining them
// again took assimp 2.3 s and 900 MB for 3M triangles (of 2.7 s and 1.1 GB; bench/model_bench.sh).
// A glTF whose vertices are not shared is welded with mesh.weld, like an STL.
unsigned importFlags(const std::string& extension) {
    return extension == ".gltf" || extension == ".glb" ? kImportFlags & ~unsigned(aiProcess_JoinIdenticalVertices)
                                                       : kImportFlags;
}

LoadedModel collect(const aiScene* scene, const std::string& path) {
    Collector c{scene, {}, {}};
    if (scene->mRootNode) c.visitAll(scene->mRootNode);
    c.finish(path);
    if (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE)
        c.out.warnings.push_back("assimp marked the scene incomplete; drawing what it read");
    summarizeModel(c.out, c.skipped_faces, c.degenerate_faces, path);
    return std::move(c.out);
}

bool isObj(const std::string& path) { return lowerExtension(path) == ".obj"; }

}  // namespace

std::string modelFolder(const std::string& model) {
    const std::filesystem::path parent = std::filesystem::path(model).parent_path();
    return parent.empty() ? std::string(".") : parent.string();
}

bool insideModelFolder(const std::string& file, const FileIdentity& folder) {
    return within(identify(file), folder);
}

std::string resolveModelTexture(const std::string& written, const std::filesystem::path& dir) {
    namespace fs = std::filesystem;
    if (written.empty()) return {};
    std::string w = written;
    std::replace(w.begin(), w.end(), '\\', '/');
    std::string decoded;
    for (size_t i = 0; i < w.size(); ++i) {
        if (w[i] == '%' && i + 2 < w.size() && std::isxdigit(uint8_t(w[i + 1])) && std::isxdigit(uint8_t(w[i + 2]))) {
            decoded += char(std::stoi(w.substr(i + 1, 2), nullptr, 16));
            i += 2;
        } else {
            decoded += w[i];
        }
    }
    // As written, then by its file name beside the model (an exporter's absolute path from another
    // machine): only inside the model's folder, after links, as an #include is confined to its folders.
    const FileIdentity folder = identify(dir.string());
    std::vector<fs::path> candidates;
    for (const std::string& name : {w, decoded}) {
        const fs::path p(name);
        for (const fs::path& c : {p.is_absolute() ? p : dir / p, dir / p.filename()})
            if (insideModelFolder(c.string(), folder)) candidates.push_back(c);
    }
    if (candidates.empty()) return (dir / fs::path(w).filename()).lexically_normal().string();
    std::error_code ec;
    for (const fs::path& c : candidates)
        if (fs::is_regular_file(c, ec)) return c.lexically_normal().string();
    return candidates.front().lexically_normal().string();
}

void summarizeModel(LoadedModel& model, size_t skipped_faces, size_t degenerate_faces, const std::string& path) {
    if (skipped_faces > 0)
        model.warnings.push_back(std::to_string(skipped_faces) + " faces skipped: they reference missing or non-finite vertices");
    if (degenerate_faces > 0)
        model.warnings.push_back(std::to_string(degenerate_faces) + " of " + std::to_string(model.mesh.triangleCount()) +
                                 " triangles have zero area and draw nothing");
    const MeshData& m = model.mesh;
    if (m.indices.empty() && m.line_indices.empty() && m.point_indices.empty())
        throw AssetError(path, "contains no triangles, lines or points to draw");
    if (m.indices.empty())
        model.warnings.push_back("contains no triangles; drawing its " + std::to_string(m.line_indices.size() / 2) +
                                 " lines and " + std::to_string(m.point_indices.size()) + " points unlit");
}

LoadedModel importModelFromMemory(const std::string& bytes, const std::string& hint, const std::string& name) {
    if (isObj("x." + hint)) return readObjText(bytes, name);
    if (isPlyFile("x." + hint)) return readPlyBytes(bytes, name);
    if (isStlFile("x." + hint)) return readStlBytes(bytes, name);
    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFileFromMemory(bytes.data(), bytes.size(), importFlags("." + hint), hint.c_str());
    if (!scene) throw AssetError(name, std::string("cannot be loaded: ") + importer.GetErrorString());
    return collect(scene, name);
}

namespace {
// assimp's progress: the file read, then its parse and post-processing.
class ProgressHandler : public Assimp::ProgressHandler {
public:
    explicit ProgressHandler(const ImportProgress& p) : progress_(p) {}
    bool Update(float percentage) override {
        progress_(LoadPhase::Import, percentage);
        return true;
    }
    void UpdateFileRead(int step, int steps) override {
        progress_(LoadPhase::Read, steps > 0 ? float(step) / float(steps) : -1.0f);
    }
    void UpdatePostProcess(int, int) override { progress_(LoadPhase::Import, -1.0f); }

private:
    const ImportProgress& progress_;
};
}  // namespace

LoadedModel importModelInProcess(const std::string& path, const ImportProgress& progress) {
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
    // OBJ, PLY and STL: the playground's own readers, the fastest (io/obj_reader.h, io/ply_reader.h,
    // io/stl_reader.h); every other format through assimp.
    if (isObj(path)) return readObjFile(path, progress);
    if (isPlyFile(path)) return readPlyFile(path, progress);
    if (isStlFile(path)) return readStlFile(path, progress);
    return importModelWithAssimp(path, progress);
}

LoadedModel importModelWithAssimp(const std::string& path, const ImportProgress& progress) {
    Assimp::Importer importer;
    auto* io = new CheckedIOSystem(path);
    importer.SetIOHandler(io);  // the importer owns and deletes it
    if (progress) importer.SetProgressHandler(new ProgressHandler(progress));  // owned by the importer too
    const aiScene* scene = importer.ReadFile(path, importFlags(lowerExtension(path)));
    if (!scene) {
        const std::string why = io->outside.empty() ? std::string()
                                                    : " (it names " + io->outside.front() +
                                                          ", outside the model's folder: files a model refers to must "
                                                          "be in its folder or below)";
        throw AssetError(path, std::string("cannot be loaded: ") + importer.GetErrorString() + why);
    }
    LoadedModel model = collect(scene, path);
    const std::string self = std::filesystem::path(path).lexically_normal().string();
    for (const std::string& f : io->opened)
        if (f != self && std::find(model.dependencies.begin(), model.dependencies.end(), f) == model.dependencies.end())
            model.dependencies.push_back(f);
    return model;
}

}  // namespace sp
