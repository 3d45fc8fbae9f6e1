// Material, Lights and Fog: the terms of the Phong illumination model.
#include <string>

#include "ui/panels.h"
#include "ui/widgets.h"

namespace sp {

bool drawMaterialPanel(MaterialSettings& m) {
    bool c = false;
    c |= ui::colour("colour C_o", m.color, "C_o: the surface colour; it scales the ambient and diffuse terms,\n"
                                           "not the specular one.");
    c |= ui::slider("ambient alpha_a", m.ambient, 0.0f, 1.0f, "alpha_a C_l C_o: light that arrives from everywhere.");
    c |= ui::slider("diffuse alpha_d", m.diffuse, 0.0f, 1.0f,
                    "alpha_d (n . u_l)+ C_l C_o: Lambert's cosine law,\nbrightest where the surface faces the light.");
    c |= ui::slider("specular alpha_s", m.specular, 0.0f, 1.0f,
                    "alpha_s (u_r . u_v)+^s_exp C_l: the highlight,\nu_r = reflect(-u_l, n), u_v towards the camera.");
    c |= ui::slider("shininess s_exp", m.shininess, 1.0f, 1024.0f,
                    "s_exp in (u_r . u_v)+^s_exp: larger is a smaller, sharper highlight.", "%.1f",
                    ImGuiSliderFlags_Logarithmic);
    c |= ImGui::Checkbox("use vertex colours", &m.use_vertex_color);
    ui::tip("C_o from the mesh's vertex colours instead of the colour above.");
    return c;
}

bool drawLightsPanel(std::vector<Light>& lights) {
    bool c = false;
    for (size_t i = 0; i < lights.size(); ++i) {
        Light& l = lights[i];
        ImGui::PushID(int(i));
        bool open = ImGui::TreeNodeEx("light", ImGuiTreeNodeFlags_DefaultOpen, "light %zu%s", i,
                                      l.enabled ? "" : " (off)");
        ImGui::SameLine(ImGui::GetContentRegionAvail().x - 40.0f);
        bool remove = ImGui::SmallButton("remove");
        if (open) {
            c |= ImGui::Checkbox("enabled", &l.enabled);
            ui::tip("A disabled light leaves the sum over lights.");
            c |= ui::drag3("position p_l", l.position, 0.05f, "p_l, world space: u_l = normalize(p_l - p).");
            c |= ImGui::ColorEdit3("colour C_l", l.color.data(), ImGuiColorEditFlags_HDR | ImGuiColorEditFlags_Float);
            ui::tip("C_l: multiplies all three terms of this light.");
            c |= ui::slider("attenuation d_att", l.attenuation_distance, 0.0f, 50.0f,
                            "C_l (1 - min(|p - p_l| / d_att, 1)): linear fall-off to black at d_att.\n0 = no attenuation.");
            ImGui::TreePop();
        }
        ImGui::PopID();
        if (remove) {
            lights.erase(lights.begin() + std::ptrdiff_t(i));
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
    bool c = false;
    c |= ImGui::Checkbox("fog", &f.enabled);
    ui::tip("C_final = (1 - g) C + g C_fog, g = min(|p - p_eye| / d_fog, 1).  Key: F");
    c |= ui::colour("fog colour C_fog", f.color, "C_fog: what distant surfaces fade to.");
    c |= ui::slider("distance d_fog", f.distance, 0.1f, 200.0f, "d_fog: the distance at which g reaches 1.", "%.2f",
                    ImGuiSliderFlags_Logarithmic);
    return c;
}

}  // namespace sp
