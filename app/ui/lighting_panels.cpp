// Material, Lights and Fog: the terms of the Phong illumination model.
#include <string>

#include "ui/panels.h"
#include "ui/schema_widgets.h"
#include "ui/widgets.h"

namespace sp {

// Widgets come from the preset schema (ranges, enum names, docs); the labels and the
// extra tooltip lines say where each value enters C = sum_i (ambient + diffuse + specular).
bool drawMaterialPanel(MaterialSettings& m) {
    const auto& S = schema::presetSchema().material;
    bool c = false;
    c |= ui::keyWidget(S, "color", &m, "colour C_o",
                       "C_o: the surface colour; it scales the ambient and diffuse terms,\nnot the specular one.");
    c |= ui::keyWidget(S, "ambient", &m, "ambient alpha_a", "alpha_a C_l C_o: light that arrives from everywhere.");
    c |= ui::keyWidget(S, "diffuse", &m, "diffuse alpha_d",
                       "alpha_d (n . u_l)+ C_l C_o: Lambert's cosine law,\nbrightest where the surface faces the light.");
    c |= ui::keyWidget(S, "specular", &m, "specular alpha_s",
                       "alpha_s (u_r . u_v)+^s_exp C_l: the highlight,\nu_r = reflect(-u_l, n), u_v towards the camera.");
    c |= ui::keyWidget(S, "shininess", &m, "shininess s_exp",
                       "s_exp in (u_r . u_v)+^s_exp: larger is a smaller, sharper highlight.");
    c |= ui::keyWidget(S, "use_vertex_color", &m, "use vertex colours", "C_o from the mesh's vertex colours instead.");
    return c;
}

bool drawLightsPanel(std::vector<Light>& lights, int& selected) {
    const auto& S = schema::presetSchema().light;
    bool c = false;
    for (size_t i = 0; i < lights.size(); ++i) {
        Light& l = lights[i];
        ImGui::PushID(int(i));
        // A click on the light's marker in the view selects it: its node opens, highlighted.
        const bool is_selected = selected == int(i);
        if (is_selected) ImGui::SetNextItemOpen(true);
        bool open = ImGui::TreeNodeEx("light", ImGuiTreeNodeFlags_DefaultOpen | (is_selected ? ImGuiTreeNodeFlags_Selected : 0),
                                      "light %zu%s", i, l.enabled ? "" : " (off)");
        if (ImGui::IsItemClicked()) selected = int(i);
        ImGui::SameLine(ImGui::GetContentRegionAvail().x - 40.0f);
        bool remove = ImGui::SmallButton("remove");
        if (open) {
            c |= ui::keyWidget(S, "enabled", &l, "enabled", "A disabled light leaves the sum over lights.");
            c |= ui::keyWidget(S, "position", &l, "position p_l", "u_l = normalize(p_l - p).");
            c |= ui::keyWidget(S, "color", &l, "colour C_l", "C_l: multiplies all three terms of this light.");
            c |= ui::keyWidget(S, "attenuation_distance", &l, "attenuation d_att", "Linear fall-off to black at d_att.");
            ImGui::TreePop();
        }
        ImGui::PopID();
        if (remove) {
            lights.erase(lights.begin() + std::ptrdiff_t(i));
            if (selected >= int(lights.size())) selected = -1;
            c = true;
            break;
        }
    }
    ImGui::BeginDisabled(lights.size() >= size_t(kMaxLights));
    if (ImGui::Button("add light")) {
        lights.push_back(Light{});
        c = true;
    }
    ImGui::EndDisabled();
    ui::tip("At most 8 lights: C = sum over lights of the three terms.");
    return c;
}

bool drawFogPanel(FogSettings& f) {
    const auto& S = schema::presetSchema().fog;
    bool c = false;
    c |= ui::keyWidget(S, "enabled", &f, "fog", "Key: F");
    c |= ui::keyWidget(S, "color", &f, "fog colour C_fog", "What distant surfaces fade to.");
    c |= ui::keyWidget(S, "distance", &f, "distance d_fog", "The distance at which g reaches 1.");
    return c;
}

}  // namespace sp
