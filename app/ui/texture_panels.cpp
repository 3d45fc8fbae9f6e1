// Textures, Parallax and Sky: the texturing chapter's panels.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "ui/panels.h"
#include "ui/widgets.h"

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
    if (!slot.error.empty()) ImGui::TextColored(ImVec4(1.0f, 0.4f, 0.4f, 1.0f), "%s", slot.error.c_str());
    ImGui::PopID();
    return c;
}

template <typename E, size_t N>
bool combo(const char* label, E& value, const E (&values)[N], const char* tip) {
    bool c = false;
    if (ImGui::BeginCombo(label, toString(value))) {
        for (E v : values)
            if (ImGui::Selectable(toString(v), v == value)) value = v, c = true;
        ImGui::EndCombo();
    }
    ui::tip(tip);
    return c;
}

}  // namespace

void setupRecedingPlane(Scene& s) {
    s.mesh.source = "plane";
    s.mesh.resolution = 4;
    s.mesh.fit_given = false;
    s.transform = TransformSettings{{0.0f, 0.0f, -8.0f}, {0.0f, 0.0f, 0.0f}, {10.0f, 1.0f, 10.0f}};
    s.camera.projection = Projection::Perspective;
    s.camera.position = {0.0f, 0.6f, 2.0f};
    s.camera.target = {0.0f, 0.0f, -6.0f};
    s.camera.up = {0.0f, 1.0f, 0.0f};
    s.camera.far = std::max(s.camera.far, 50.0f);
}

void setupMagnifiedQuad(Scene& s) {
    s.mesh.source = "quad";
    s.mesh.fit_given = false;
    s.transform = TransformSettings{};
    s.camera.projection = Projection::Perspective;
    s.camera.position = {0.0f, 0.0f, 0.35f};
    s.camera.target = {0.0f, 0.0f, 0.0f};
    s.camera.up = {0.0f, 1.0f, 0.0f};
    s.camera.near = std::min(s.camera.near, 0.05f);
}

bool drawTexturesPanel(Scene& scene, TexturesView& v) {
    TextureSettings& t = scene.texture;
    bool c = false;
    std::string* sources[4] = {&t.diffuse, &t.normal, &t.height, &t.specular};
    for (int i = 0; i < 4; ++i) c |= drawSlot(i, *sources[i], v.slots[i], v.image_files);

    ImGui::Separator();
    ImGui::TextDisabled("sampler");
    const TextureFilter mags[] = {TextureFilter::Nearest, TextureFilter::Linear};
    const TextureFilter mins[] = {TextureFilter::Nearest, TextureFilter::Linear, TextureFilter::NearestMipmapNearest,
                                  TextureFilter::LinearMipmapNearest, TextureFilter::NearestMipmapLinear,
                                  TextureFilter::LinearMipmapLinear};
    c |= combo("mag filter", t.mag_filter, mags,
               "Magnification (a texel covers several pixels): nearest = the closest texel, blocky; "
               "linear = bilinear blend of 4 texels.");
    c |= combo("min filter", t.min_filter, mins,
               "Minification (a pixel covers several texels). X_mipmap_Y: X filters within a level, Y picks "
               "the nearest level or blends the two nearest (trilinear = linear_mipmap_linear).");
    c |= ImGui::Checkbox("mipmaps", &t.mipmaps);
    ui::tip("Build the chain with glGenerateMipmap: each level halves the size, averaging 2x2 texels.");
    if (usesMipmaps(t.min_filter) && !t.mipmaps)
        ImGui::TextColored(ImVec4(1.0f, 0.7f, 0.2f, 1.0f), "%s reads mip levels, but there are none:\nonly level 0 is sampled.",
                           toString(t.min_filter));
    c |= ui::slider("lod bias", t.lod_bias, -4.0f, 4.0f, "Added to the computed level of detail: + blurs, - sharpens.", "%.2f");
    float lod[2] = {t.min_lod, t.max_lod};
    ImGui::SetNextItemWidth(200);
    if (ImGui::DragFloat2("min / max lod", lod, 0.05f, -1000.0f, 1000.0f, "%.2f")) {
        t.min_lod = std::min(lod[0], lod[1]);
        t.max_lod = std::max(lod[0], lod[1]);
        c = true;
    }
    ui::tip("Clamp the level of detail: min = max = k forces level k (see debug view mip_levels).");
    ImGui::SameLine();
    if (ImGui::SmallButton("no clamp")) t.min_lod = -1000.0f, t.max_lod = 1000.0f, c = true;
    c |= ui::slider("anisotropy", t.anisotropy, 1.0f, std::max(1.0f, v.max_anisotropy),
                    "Samples along the pixel footprint's long axis; 1 = off.", "%.0f");
    ImGui::SameLine();
    ImGui::TextDisabled("max %.0f", v.max_anisotropy);
    const WrapMode wraps[] = {WrapMode::Repeat, WrapMode::MirroredRepeat, WrapMode::ClampToEdge, WrapMode::ClampToBorder};
    c |= combo("wrap s", t.wrap_s, wraps, "What u outside [0,1] reads: repeat = fract(u), mirrored = every other tile flipped, "
                                          "clamp_to_edge = the edge texel, clamp_to_border = border colour.");
    c |= combo("wrap t", t.wrap_t, wraps, "The same for v.");
    c |= ImGui::ColorEdit4("border colour", t.border_color.data());
    ui::tip("What clamp_to_border returns outside [0,1].");
    c |= ImGui::DragFloat2("uv scale", t.uv_scale.data(), 0.01f, -1e4f, 1e4f, "%.3f");
    ui::tip("uv' = uv * scale + offset: scale 3 shows coordinates 0..3, so the wrap mode shows.");
    c |= ImGui::DragFloat2("uv offset", t.uv_offset.data(), 0.01f, -1e4f, 1e4f, "%.3f");

    ImGui::Separator();
    ImGui::TextDisabled("normal mapping");
    c |= ImGui::Checkbox("enabled", &scene.normal_map.enabled);
    ui::tip("Phong shading only: the fragment's normal is the map's, taken to world space by TBN = (T, B, N).");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(150);
    c |= ui::slider("strength", scene.normal_map.strength, 0.0f, 4.0f, "Scales the map normal's tangent-space x and y.", "%.2f");

    ImGui::Separator();
    ImGui::TextDisabled("camera shortcuts");
    if (ImGui::Button("receding plane")) setupRecedingPlane(scene), c = true;
    ui::tip("A plane to the horizon: far texels shrink below a pixel (minification, mipmaps, anisotropy).");
    ImGui::SameLine();
    if (ImGui::Button("magnified quad")) setupMagnifiedQuad(scene), c = true;
    ui::tip("A quad seen up close: each texel covers many pixels (magnification).");

    ImGui::Separator();
    ImGui::TextDisabled("previews (click one for its mip chain)");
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
    const TextureSlotView& shown = v.slots[std::clamp(v.preview_slot, 0, 3)];
    if (shown.texture) {
        ImGui::Text("%s: %d mip level%s", kSlotNames[std::clamp(v.preview_slot, 0, 3)], int(v.mip_chain.size()),
                    v.mip_chain.size() == 1 ? "" : "s");
        float x = 0.0f;
        for (size_t level = 0; level < v.mip_chain.size(); ++level) {
            const MipLevelView& m = v.mip_chain[level];
            // Each level at its own size (up to 64 px), so the halving is visible.
            float size = std::clamp(float(std::max(m.width, m.height)), 4.0f, 64.0f);
            if (level && x + size < ImGui::GetContentRegionAvail().x) ImGui::SameLine();
            else x = 0.0f;
            ImGui::BeginGroup();
            ImGui::Image(ImTextureID(intptr_t(m.texture)), ImVec2(size, size), ImVec2(0, 1), ImVec2(1, 0));
            ImGui::TextDisabled("%zu: %dx%d", level, m.width, m.height);
            ImGui::EndGroup();
            x += std::max(size, ImGui::GetItemRectSize().x) + ImGui::GetStyle().ItemSpacing.x;
        }
    }
    return c;
}

bool drawParallaxPanel(ParallaxSettings& p) {
    bool c = false;
    int mode = int(p.mode);
    const char* modes[] = {"off", "offset", "steep", "occlusion"};
    for (int i = 0; i < 4; ++i) {
        if (i) ImGui::SameLine();
        c |= ImGui::RadioButton(modes[i], &mode, i);
    }
    p.mode = ParallaxMode(mode);
    ui::tip("offset: uv' = uv + h s V.xy / V.z (V to the eye in tangent space).\n"
            "steep: march `steps` layers from height 1 down until the ray is below the height field.\n"
            "occlusion: steep, then interpolate between the last two layers.\n"
            "Needs a height texture and Phong shading.");
    c |= ImGui::SliderInt("steps", &p.steps, 1, 256, "%d", ImGuiSliderFlags_AlwaysClamp | ImGuiSliderFlags_Logarithmic);
    ui::tip("Layers of steep and occlusion parallax: the march stops at the first layer below the surface.");
    c |= ui::slider("height scale s", p.height_scale, 0.0f, 0.2f, "Depth of the relief in texture coordinates.", "%.3f");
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
    c |= ui::slider("reflect k", env.reflect, 0.0f, 1.0f,
                    "C = (1 - k) C + k sky(R), R = reflect(-V, N). Without a skybox the sky is the background colour.",
                    "%.2f");
    return c;
}

}  // namespace sp
