// Textures, Parallax and Sky: the texturing chapter's panels.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "ui/panels.h"
#include "ui/schema_widgets.h"
#include "ui/widgets.h"
#include "ui/shown_text.h"

namespace sp {

namespace {

constexpr const char* kSlotNames[4] = {"diffuse", "normal", "height", "specular"};
constexpr const char* kSlotTips[4] = {
    "C_o = texture colour x material colour, in the ambient and diffuse terms.",
    "Tangent-space normal map: n = normalize(TBN (2 texel - 1)). Enable it under Normal mapping.",
    "Height map for parallax (1 = top). See the Parallax panel.",
    "The red channel scales alpha_s, the specular coefficient.",
};

// A slot: built-in names, image files from assets/, or any path typed in.
bool drawSlot(int i, std::string& source, const TextureSlotView& slot, const std::vector<std::string>& files) {
    bool c = false;
    ImGui::PushID(i);
    const std::string shown = source.empty() ? "(none)" : source;
    ImGui::SetNextItemWidth(120);
    if (ImGui::BeginCombo(kSlotNames[i], shown.c_str())) {
        if (ImGui::Selectable("(none)", source.empty())) source.clear(), c = true;
        for (const char* b : {"checker", "uv_grid", "bricks", "noise"})
            if (ImGui::Selectable(b, source == b)) source = b, c = true;
        if (!files.empty()) ImGui::Separator();
        for (const std::string& f : files)
            if (ImGui::Selectable(f.c_str(), source == f)) source = f, c = true;
        ImGui::EndCombo();
    }
    ui::tip(kSlotTips[i]);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(110);
    std::string path = source;
    if (ImGui::InputTextWithHint("##path", "file path", &path, ImGuiInputTextFlags_EnterReturnsTrue)) {
        source = path;
        c = true;
    }
    ui::tip("A file relative to the preset's folder, then to assets/ (PNG, JPEG, TGA, BMP, HDR). Enter applies.");
    if (slot.texture) {
        ImGui::SameLine();
        ImGui::TextDisabled("%dx%d", slot.width, slot.height);
        ui::tip((std::to_string(slot.levels) + (slot.levels == 1 ? " level" : " mip levels")).c_str());
    }
    if (!slot.error.empty()) ImGui::TextColored(ImVec4(1.0f, 0.4f, 0.4f, 1.0f), "%s", shownText(slot.error).c_str());
    ImGui::PopID();
    return c;
}


}  // namespace

void setupRecedingPlane(Scene& s, SceneObject& o) {
    o.mesh.source = "plane";
    o.mesh.resolution = 4;
    o.mesh.fit_given = false;
    o.transform = TransformSettings{{0.0f, 0.0f, -8.0f}, {0.0f, 0.0f, 0.0f}, {10.0f, 1.0f, 10.0f}};
    s.camera.projection = Projection::Perspective;
    s.camera.position = {0.0f, 0.6f, 2.0f};
    s.camera.target = {0.0f, 0.0f, -6.0f};
    s.camera.up = {0.0f, 1.0f, 0.0f};
    s.camera.far = std::max(s.camera.far, 50.0f);
}

void setupMagnifiedQuad(Scene& s, SceneObject& o) {
    o.mesh.source = "quad";
    o.mesh.fit_given = false;
    o.transform = TransformSettings{};
    s.camera.projection = Projection::Perspective;
    s.camera.position = {0.0f, 0.0f, 0.35f};
    s.camera.target = {0.0f, 0.0f, 0.0f};
    s.camera.up = {0.0f, 1.0f, 0.0f};
    s.camera.near = std::min(s.camera.near, 0.05f);
}

namespace {

// The sampler state of [texture]: filters, mipmaps, level of detail, anisotropy, wrap modes, uv transform.
bool samplerWidgets(TextureSettings& t, const TexturesView& v) {
    bool c = false;
    const auto& S = schema::presetSchema();
    c |= ui::keyWidget(S.texture, "mag_filter", &t, "mag filter",
                       "Magnification (a texel covers several pixels): nearest = the closest texel, blocky; "
                       "linear = bilinear blend of 4 texels.");
    c |= ui::keyWidget(S.texture, "min_filter", &t, "min filter",
                       "Minification (a pixel covers several texels). X_mipmap_Y: X filters within a level, Y picks "
                       "the nearest level or blends the two nearest (trilinear = linear_mipmap_linear).");
    c |= ui::keyWidget(S.texture, "mipmaps", &t, "mipmaps", "Each level halves the size, averaging 2x2 texels.");
    if (usesMipmaps(t.min_filter) && !t.mipmaps)
        ImGui::TextColored(ImVec4(1.0f, 0.7f, 0.2f, 1.0f), "%s reads mip levels, but there are none:\nonly level 0 is sampled.",
                           toString(t.min_filter));
    c |= ui::keyWidget(S.texture, "lod_bias", &t, "lod bias", "+ blurs, - sharpens.");
    c |= ui::keyWidget(S.texture, "min_lod", &t, "min lod", "min = max = k forces level k (see debug view mip_levels).");
    c |= ui::keyWidget(S.texture, "max_lod", &t, "max lod");
    ImGui::SameLine();
    if (ImGui::SmallButton("no clamp")) t.min_lod = -1000.0f, t.max_lod = 1000.0f, c = true;
    c |= ui::keyWidget(S.texture, "anisotropy", &t, "anisotropy", "Samples along the pixel footprint's long axis.");
    ImGui::SameLine();
    ImGui::TextDisabled("max %.0f", v.max_anisotropy);
    c |= ui::keyWidget(S.texture, "wrap_s", &t, "wrap s",
                       "What u outside [0,1] reads: repeat = fract(u), mirrored = every other tile flipped, "
                       "clamp_to_edge = the edge texel, clamp_to_border = border colour.");
    c |= ui::keyWidget(S.texture, "wrap_t", &t, "wrap t", "The same for v.");
    c |= ui::keyWidget(S.texture, "border_color", &t, "border colour");
    c |= ui::keyWidget(S.texture, "uv_scale", &t, "uv scale", "Scale 3 shows coordinates 0..3, so the wrap mode shows.");
    c |= ui::keyWidget(S.texture, "uv_offset", &t, "uv offset");

    return c;
}

bool normalMapWidgets(NormalMapSettings& n) {
    const auto& S = schema::presetSchema();
    bool c = false;
    c |= ui::keyWidget(S.normal_map, "enabled", &n, "enabled",
                       "Phong shading only: the map's normal, taken to world space by TBN = (T, B, N).");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(150);
    c |= ui::keyWidget(S.normal_map, "strength", &n, "strength");

    return c;
}

// Each slot's texture, small; a click shows its mip chain below.
void slotPreviews(TexturesView& v) {
    for (int i = 0; i < 4; ++i) {
        if (i) ImGui::SameLine();
        ImGui::BeginGroup();
        const TextureSlotView& t = v.slots[i];
        ImGui::PushID(100 + i);
        if (t.texture) {
            // Images are stored bottom row first: flip v so the preview stands upright.
            if (ImGui::ImageButton(ImTextureID(intptr_t(t.texture)), ImVec2(56, 56), ImVec2(0, 1), ImVec2(1, 0), 1,
                                   ImVec4(0, 0, 0, 1), ImVec4(1, 1, 1, 1)))
                v.preview_slot = i;
        } else {
            ImGui::Button("none", ImVec2(58, 58));
        }
        ImGui::PopID();
        ImGui::TextColored(v.preview_slot == i ? ImVec4(1, 1, 0.4f, 1) : ImVec4(0.6f, 0.6f, 0.6f, 1), "%s", kSlotNames[i]);
        ImGui::EndGroup();
    }
}

// The shown slot's mip levels, level 0 at 128 pixels and each next one half the size.
void mipChain(const TexturesView& v) {
    const TextureSlotView& shown = v.slots[std::clamp(v.preview_slot, 0, 3)];
    if (shown.texture) {
        ImGui::Text("%s: %d mip level%s", kSlotNames[std::clamp(v.preview_slot, 0, 3)], int(v.mip_chain.size()),
                    v.mip_chain.size() == 1 ? "" : "s");
        float x = 0.0f;
        for (size_t level = 0; level < v.mip_chain.size(); ++level) {
            const MipLevelView& m = v.mip_chain[level];
            // Level 0 at 128 pixels (times the UI scale), each next level half the one before, so the
            // halving shows; from 8 pixels down they stay 8 (their labels give the true size).
            const float u = std::max(1.0f, ImGui::GetFontSize() / 13.0f);
            const float size = std::max(8.0f * u, 128.0f * u / float(1u << std::min<size_t>(level, 16)));
            if (level && x + size < ImGui::GetContentRegionAvail().x) ImGui::SameLine();
            else x = 0.0f;
            ImGui::BeginGroup();
            const float aspect = float(std::max(m.height, 1)) / float(std::max(m.width, 1));  // non-square textures
            ImGui::Image(ImTextureID(intptr_t(m.texture)), ImVec2(size, std::max(2.0f, size * aspect)), ImVec2(0, 1),
                         ImVec2(1, 0));
            ImGui::TextDisabled("%zu: %dx%d", level, m.width, m.height);
            ImGui::EndGroup();
            x += std::max(size, ImGui::GetItemRectSize().x) + ImGui::GetStyle().ItemSpacing.x;
        }
    }
}

}  // namespace

bool drawTexturesPanel(Scene& scene, SceneObject& object, TexturesView& v) {
    TextureSettings& t = object.texture;
    bool c = false;
    std::string* sources[4] = {&t.diffuse, &t.normal, &t.height, &t.specular};
    for (int i = 0; i < 4; ++i) c |= drawSlot(i, *sources[i], v.slots[i], v.image_files);

    ImGui::Separator();
    ImGui::TextDisabled("sampler");
    c |= samplerWidgets(t, v);

    ImGui::Separator();
    ImGui::TextDisabled("normal mapping");
    c |= normalMapWidgets(object.normal_map);

    ImGui::Separator();
    ImGui::TextDisabled("camera shortcuts");
    if (ImGui::Button("receding plane")) setupRecedingPlane(scene, object), c = true;
    ui::tip("A plane to the horizon: far texels shrink below a pixel (minification, mipmaps, anisotropy).");
    ImGui::SameLine();
    if (ImGui::Button("magnified quad")) setupMagnifiedQuad(scene, object), c = true;
    ui::tip("A quad seen up close: each texel covers many pixels (magnification).");

    ImGui::Separator();
    ImGui::TextDisabled("previews (click one for its mip chain)");
    slotPreviews(v);
    mipChain(v);
    return c;
}

bool drawParallaxPanel(ParallaxSettings& p) {
    const auto& S = schema::presetSchema().parallax;
    bool c = false;
    c |= ui::keyWidget(S, "mode", &p, "mode",
                       "offset: uv' = uv + h s V.xy / V.z (V to the eye in tangent space).\n"
                       "steep: march `steps` layers from height 1 down until the ray is below the height field.\n"
                       "occlusion: steep, then interpolate between the last two layers.\n"
                       "Needs a height texture and Phong shading.");
    c |= ui::keyWidget(S, "steps", &p, "steps", "The march stops at the first layer below the surface.");
    c |= ui::keyWidget(S, "height_scale", &p, "height scale s");
    return c;
}

bool drawSkyPanel(SkyboxSettings& sky, EnvironmentSettings& env, const TexturesView& v) {
    bool c = false;
    const std::string shown = sky.source.empty() ? "(none)" : sky.source;
    if (ImGui::BeginCombo("skybox", shown.c_str())) {
        if (ImGui::Selectable("(none)", sky.source.empty())) sky.source.clear(), c = true;
        if (ImGui::Selectable("gradient", sky.source == "gradient")) sky.source = "gradient", c = true;
        for (const std::string& d : v.skybox_dirs)
            if (ImGui::Selectable(d.c_str(), sky.source == d)) sky.source = d, c = true;
        ImGui::EndCombo();
    }
    ui::tip("A cube map drawn first with depth writes off: \"gradient\", or a folder of px/nx/py/ny/pz/nz images.");
    c |= ui::keyWidget(schema::presetSchema().environment, "reflect", &env, "reflect k");
    return c;
}

}  // namespace sp
