#include "ui/inspector_panel.h"
#include "ui/formula_text.h"
#include "ui/shown_text.h"

#include <algorithm>
#include <cmath>

#include <imgui.h>

namespace sp {

namespace {

// Every width here is in units of the font's size, so that the panel reads the same at every UI scale.
float em(float n) { return ImGui::GetFontSize() * n; }

// After a label: the value's column at `column` ems, or right after the label where it is longer, so
// that a label is never drawn over its value.
float valueColumn(float column) {
    const float after = ImGui::GetItemRectMax().x - ImGui::GetWindowPos().x + ImGui::GetStyle().ItemSpacing.x;
    const float x = std::max(em(column), after);
    ImGui::SameLine(x);
    return x;
}

void row(const char* label, const std::string& value) {
    ImGui::TextDisabled("%s", label);
    wrappedFormula(shownText(value), valueColumn(7.5f));
}

void swatch(const char* id, const std::array<int, 3>& c) {
    ImGui::ColorButton(id, ImVec4(float(c[0]) / 255.0f, float(c[1]) / 255.0f, float(c[2]) / 255.0f, 1.0f),
                       ImGuiColorEditFlags_NoTooltip, ImVec2(ImGui::GetFrameHeight(), ImGui::GetFrameHeight()));
}

std::string rgbText(const std::array<int, 3>& c) {
    return std::to_string(c[0]) + ", " + std::to_string(c[1]) + ", " + std::to_string(c[2]);
}

void term(const char* name, const TermValue& t) {
    ImGui::TextDisabled("%s", name);
    wrappedFormula(shownText(t.formula), valueColumn(5.5f));
}

void matrix(const char* name, const glm::mat4& m, const std::string& formula) {
    ImGui::TextUnformatted(name);
    ImGui::SameLine();
    ImGui::TextDisabled("%s", shownText(formula).c_str());
    if (ImGui::BeginTable(name, 4, ImGuiTableFlags_Borders | ImGuiTableFlags_SizingFixedFit)) {
        for (int r = 0; r < 4; ++r) {
            ImGui::TableNextRow();
            for (int c = 0; c < 4; ++c) {
                ImGui::TableSetColumnIndex(c);
                // glm is column-major: m[column][row]. What rounds to 0 is shown as 0, never -0.0000.
                const double v = std::fabs(m[c][r]) < 5e-5f ? 0.0 : double(m[c][r]);
                ImGui::Text("%9.4f", v);
            }
        }
        ImGui::EndTable();
    }
}

}  // namespace

namespace {

void geometrySection(const Inspection& r) {
    if (!ImGui::CollapsingHeader("Geometry")) return;
    row("p (world)", formatVector(r.p));
    row("n interpolated", formatVector(r.n_interp));
    row("n", formatVector(r.n));
    row("u_v", formatVector(r.u_v));
    row("uv", formatVector(r.uv_in) + (r.uv != r.uv_in ? " -> " + formatVector(r.uv) + " (parallax)" : ""));
    row("texel", formatVector(r.texel) + (r.specular_scale != 1.0f ? ", specular map " + formatNumber(r.specular_scale) : ""));
    if (r.mip.sampled) {
        ImGui::TextDisabled("mip");
        wrappedFormula(shownText(r.mip.how), valueColumn(7.5f));
    }
    row("C_o", formatVector(r.c_o));
    if (r.normal_map) row("normal map", r.normal_map->formula);
    if (r.parallax) row(("parallax (" + r.parallax->mode + ")").c_str(), r.parallax->formula);
}

void lightSections(const Inspection& r) {
    for (const LightInspection& l : r.lights) {
        const std::string header =
            "Light " + std::to_string(l.index) + (l.enabled ? "" : " (off)") + "###light" + std::to_string(l.index);
        if (!ImGui::CollapsingHeader(header.c_str(), ImGuiTreeNodeFlags_DefaultOpen) || !l.enabled) continue;
        row("u_l", formatVector(l.u_l));
        row("u_r", formatVector(l.u_r));
        row("d, attenuation", "d = " + formatNumber(l.distance) + ", " + l.attenuation_formula);
        term("ambient", l.ambient);
        term("diffuse", l.diffuse);
        term("specular", l.specular);
    }
    if (ImGui::CollapsingHeader("Sum and after", ImGuiTreeNodeFlags_DefaultOpen)) {
        term("sum", r.lit);
        if (r.environment) term("environment", r.after_environment);
        if (r.toon_levels) term("toon", r.after_toon);
        if (r.fog) term("fog", r.after_fog);
    }
}

void depthAndChainSections(const Inspection& r) {
    if (ImGui::CollapsingHeader("Depth")) {
        row("z_eye", formatNumber(r.z_eye));
        row("z_ndc", formatNumber(r.z_ndc));
        row("depth buffer",
            "d = (z_ndc + 1) / 2 = " + formatNumber(r.depth) + " = " + std::to_string(r.depth_bits) + " / (2^24 - 1)");
    }
    if (ImGui::CollapsingHeader("Transformation chain")) {
        for (const VertexTrace& v : r.trace) {
            ImGui::Text("vertex %u", v.index);
            row("  local", formatVector(v.local));
            row("  world", formatVector(v.world));
            row("  eye", formatVector(glm::vec3(v.eye)));
            row("  clip", formatVector(glm::vec3(v.clip)) + ", w " + formatNumber(v.clip.w));
            row("  NDC", formatVector(v.ndc));
            row("  window", formatVector(v.window));
        }
    }
}

// What the probe found on an object: the triangle, then each stage's numbers in its section.
void objectInspection(const Inspection& r) {
    row("object", r.object_label + (r.material.empty() ? "" : ", material " + r.material) +
                      (r.instance ? ", instance " + std::to_string(r.instance) : ""));
    row("triangle", std::to_string(r.triangle) + ", vertices " + std::to_string(r.indices[0]) + ", " +
                        std::to_string(r.indices[1]) + ", " + std::to_string(r.indices[2]));
    row("barycentric", "(alpha, beta, gamma) = " + formatVector(r.barycentric));
    formulaTooltip(r.barycentric_formula);
    row("areas", "A_1, A_2, A_3 / A = " + formatNumber(r.areas.a1) + ", " + formatNumber(r.areas.a2) + ", " +
                     formatNumber(r.areas.a3) + " / " + formatNumber(r.areas.whole));
    row("shading", r.shading_model + ", lit at the " + r.evaluated_at);
    geometrySection(r);
    lightSections(r);
    depthAndChainSections(r);
}

// The final colour beside the framebuffer's, and the notes.
void finalColour(const Inspection& r) {
    ImGui::Separator();
    swatch("##final", r.final_255);
    ImGui::SameLine();
    ImGui::Text("final %s", rgbText(r.final_255).c_str());
    if (r.framebuffer) {
        ImGui::SameLine();
        swatch("##fb", *r.framebuffer);
        ImGui::SameLine();
        ImGui::Text("framebuffer %s", rgbText(*r.framebuffer).c_str());
    }
    for (const std::string& n : r.notes) wrappedFormula(shownText(n), ImGui::GetCursorPosX());
}

}  // namespace

InspectorAction drawInspectorPanel(const InspectorView& view) {
    InspectorAction action;
    if (view.armed) ImGui::TextColored(ImVec4(1.0f, 0.8f, 0.3f, 1.0f), "Click a pixel of the view to inspect it (I)");
    else if (ImGui::Button("Pick a pixel (I)")) action.arm = true;
    if (view.result) {
        ImGui::SameLine();
        if (ImGui::Button("Unpin")) action.unpin = true;
    }
    if (!view.result) {
        ImGui::TextWrapped("Pin a probe to see every number of the fragment there: its triangle, p, n, uv, each "
                           "light's terms with the formula filled in, toon, fog, depth, and the final colour.");
        return action;
    }
    const Inspection& r = *view.result;
    row("pixel", std::to_string(r.x) + ", " + std::to_string(r.y) + " (from the top-left)");
    if (r.hit != "object") {
        row("hit", r.sky_hit ? "the sky (the skybox)" : r.hit == "background" ? "the background"
                                                                                : "light marker " + std::to_string(r.object));
        if (const auto& k = r.sky_hit) {
            row("direction d", formatVector(k->direction));
            row("cube face", k->face + " of " + std::to_string(k->face_size) + " x " + std::to_string(k->face_size));
            row("texel", "(" + std::to_string(k->texel.x) + ", " + std::to_string(k->texel.y) + ") at (s, t) = " +
                             formatVector(k->st) + (k->texel_color ? ", colour " + formatVector(*k->texel_color) : ""));
            row("formula", k->formula);
        }
    }
    else objectInspection(r);
    finalColour(r);
    return action;
}

void drawProbeMarker(ImDrawList* list, float x, float y) {
    const ImU32 dark = IM_COL32(0, 0, 0, 220), light = IM_COL32(255, 220, 60, 255);
    for (const auto& [colour, width] : {std::pair{dark, 3.0f}, std::pair{light, 1.0f}}) {
        list->AddLine(ImVec2(x - 12, y), ImVec2(x - 3, y), colour, width);
        list->AddLine(ImVec2(x + 3, y), ImVec2(x + 12, y), colour, width);
        list->AddLine(ImVec2(x, y - 12), ImVec2(x, y - 3), colour, width);
        list->AddLine(ImVec2(x, y + 3), ImVec2(x, y + 12), colour, width);
    }
}

bool drawVertexPanel(bool armed, const VertexTrace* t, const std::string& object_label, int frame_width,
                     int frame_height) {
    if (armed) ImGui::TextColored(ImVec4(1.0f, 0.86f, 0.24f, 1.0f), "click a point of an object: its nearest vertex");
    if (!t) {
        if (!armed) ImGui::TextDisabled("V, then a click on the view, picks a vertex");
        return !armed && ImGui::Button("Pick a vertex (V)");
    }
    ImGui::Text("%s, vertex %u", object_label.c_str(), t->index);
    auto step = [](const char* name, const std::string& formula, const std::string& value) {
        ImGui::TextDisabled("%s", name);
        const float column = valueColumn(4.5f);
        wrappedFormula(value, column);
        ImGui::SameLine();
        wrappedFormula(shownText(formula), column, true);
    };
    auto v4 = [](const glm::vec4& v) {
        return "(" + formatNumber(v.x) + ", " + formatNumber(v.y) + ", " + formatNumber(v.z) + ", " + formatNumber(v.w) + ")";
    };
    step("local", "p", formatVector(t->local));
    step("world", "p_w = Model p", formatVector(t->world));
    step("eye", "p_e = View p_w", v4(t->eye));
    step("clip", "p_c = Projection p_e", v4(t->clip));
    step("NDC", "p_c.xyz / w, w = " + formatNumber(t->clip.w), formatVector(t->ndc));
    step("window", "((x+1) W/2, (y+1) H/2, (z+1)/2), W " + std::to_string(frame_width) + ", H " +
                       std::to_string(frame_height), formatVector(t->window));
    const bool inside = std::fabs(t->ndc.x) <= 1.0f && std::fabs(t->ndc.y) <= 1.0f && std::fabs(t->ndc.z) <= 1.0f &&
                        t->clip.w > 0.0f;
    if (!inside) ImGui::TextColored(ImVec4(1.0f, 0.6f, 0.2f, 1.0f), "outside the view volume (|NDC| > 1 or w <= 0): clipped");
    return ImGui::Button("Pick another (V)");
}

void drawVertexMarker(ImDrawList* list, float x, float y, uint32_t index) {
    const ImU32 dark = IM_COL32(0, 0, 0, 220), light = IM_COL32(80, 230, 255, 255);
    const ImVec2 a(x, y - 7), b(x + 7, y), c(x, y + 7), d(x - 7, y);
    list->AddQuad(a, b, c, d, dark, 3.0f);
    list->AddQuad(a, b, c, d, light, 1.5f);
    const std::string label = "v" + std::to_string(index);
    list->AddText(ImVec2(x + 10, y - 20), dark, label.c_str());
    list->AddText(ImVec2(x + 9, y - 21), light, label.c_str());
}

void drawMatricesPanel(const MatrixChain& chain, const std::string& object_label) {
    ImGui::TextDisabled("of %s; p_clip = Projection View Model p", object_label.c_str());
    matrix("Model", chain.model, chain.model_formula);
    matrix("View", chain.view, chain.view_formula);
    matrix("Projection", chain.projection, chain.projection_formula);
    matrix("Projection View Model", chain.mvp, "");
}

}  // namespace sp
