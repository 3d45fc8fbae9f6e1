#include "window/renderer_views.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "io/image_loader.h"

namespace sp {

namespace fs = std::filesystem;

// The folders under assets/ (one level down from any folder) holding cube map faces.
std::vector<std::string> skyboxFolders(const std::string& assets) {
    std::vector<std::string> out;
    std::error_code ec;
    for (auto it = fs::recursive_directory_iterator(assets, ec); !ec && it != fs::recursive_directory_iterator();
         it.increment(ec)) {
        if (!it->is_directory(ec) || it.depth() > 2) continue;
        if (isCubeMapFolder(it->path().string())) out.push_back(fs::relative(it->path(), assets, ec).string());
    }
    std::sort(out.begin(), out.end());
    return out;
}

// Fills the Textures panel's view when the renderer's textures changed; returns whether they did.
bool fillTexturesView(WindowState& s, const Renderer& renderer) {
    const TextureSet* set = renderer.textures(size_t(std::max(s.selected, 0)));
    if (!set) return false;
    const TextureSet& ts = *set;
    if (ts.generation() == s.textures_generation && s.textures_of == size_t(s.selected)) return false;
    s.textures_generation = ts.generation();
    s.textures_of = size_t(s.selected);
    s.textures.max_anisotropy = renderer.maxAnisotropy();
    for (int i = 0; i < 4; ++i) {
        TextureSlotView& v = s.textures.slots[i];
        v = TextureSlotView{};
        if (const GpuTexture* t = ts.slot(TextureRole(i))) {
            v.texture = t->texture.id();
            v.width = t->width;
            v.height = t->height;
            v.levels = t->levels;
            v.error = t->error;
        }
    }
    s.mip_copies_of = 0;  // the slot may hold another texture under the same name: copy again
    return true;
}

// Copies the preview slot's mip levels when it shows another texture than last time.
// Returns whether it did (the UI layer must then re-render: new textures may reuse old names).
bool refreshMipChain(WindowState& s, const Renderer& renderer) {
    const int slot = std::clamp(s.textures.preview_slot, 0, 3);
    const TextureSet* set = renderer.textures(size_t(std::max(s.selected, 0)));
    const GpuTexture* t = set ? set->slot(TextureRole(slot)) : nullptr;
    const unsigned id = t ? t->texture.id() : 0;
    if (id == s.mip_copies_of && (id == 0 || !s.mip_copies.empty())) return false;
    s.mip_copies = t ? copyMipLevels(*t) : std::vector<MipLevelCopy>{};
    s.mip_copies_of = id;
    s.textures.mip_chain.clear();
    for (const MipLevelCopy& c : s.mip_copies) s.textures.mip_chain.push_back({c.texture.id(), c.width, c.height});
    return true;
}

// The Stats panel's mesh inspector rows, from what the renderer measured when it loaded the mesh.
std::vector<std::pair<std::string, std::string>> meshRows(const MeshInfo* m) {
    if (!m) return {};
    auto count = [](size_t n) { return std::to_string(n); };
    auto ms = [](double s) {
        char b[32];
        std::snprintf(b, sizeof b, "%.1f ms", s * 1000.0);
        return std::string(b);
    };
    auto yes = [](bool b) { return b ? std::string("file") : std::string("computed"); };
    const MeshReport& r = m->report;
    const glm::vec3 size = (r.bounds_max - r.bounds_min) / m->fit.scale;
    char box[96];
    std::snprintf(box, sizeof box, "%.4g x %.4g x %.4g", size.x, size.y, size.z);
    std::vector<std::pair<std::string, std::string>> rows = {
        {"vertices", count(r.vertices)},
        {"triangles", count(r.triangles)},
        {"bounding box", box},
        {"boundary edges", count(r.boundary_edges)},
        {"non-manifold edges", count(r.non_manifold_edges)},
        {"degenerate triangles", count(r.degenerate_triangles)},
        {"duplicated positions", count(r.duplicated_positions)},
        {"of them uv / normal seams", count(r.uv_seam_vertices) + " / " + count(r.normal_seam_vertices)},
    };
    if (!m->path.empty()) {
        rows.push_back({"normals", yes(m->origin.normals)});
        rows.push_back({"uvs", m->origin.uvs ? "file" : "none"});
        rows.push_back({"colours", m->origin.colors ? "file" : "none"});
        std::string materials;
        for (const std::string& name : m->materials) materials += (materials.empty() ? "" : ", ") + name;
        if (!materials.empty()) rows.push_back({"materials", materials});
    }
    rows.push_back({"import", ms(m->phases.import)});
    rows.push_back({"normals / fit", ms(m->phases.normals)});
    rows.push_back({"tangents", ms(m->phases.tangents)});
    rows.push_back({"upload", ms(m->phases.upload)});
    return rows;
}

}  // namespace sp
