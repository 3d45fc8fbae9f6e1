// Scene (mesh, transform), Camera, Shading, Background and Info.
#include <string>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "geometry/orbit_camera.h"
#include "ui/panels.h"
#include "ui/schema_widgets.h"
#include "ui/widgets.h"
#include "ui/shown_text.h"

namespace sp {

bool drawScenePanel(MeshSettings& mesh, TransformSettings& t, const std::vector<std::string>& mesh_files) {
    const auto& S = schema::presetSchema();
    bool c = false;
    if (ImGui::BeginCombo("mesh", mesh.source.c_str())) {
        for (const char* b : {"sphere", "cube", "plane", "quad", "triangle", "torus", "cylinder"})
            if (ImGui::Selectable(b, mesh.source == b)) {
                mesh.source = b;
                c = true;
            }
        ImGui::Separator();
        for (const std::string& f : mesh_files)
            if (ImGui::Selectable(f.c_str(), mesh.source == f)) {
                mesh.source = f;
                c = true;
            }
        ImGui::EndCombo();
    }
    ui::tip("A built-in, or a model file from assets/ (loaded with assimp).");
    if (isBuiltinMesh(mesh.source)) c |= ui::keyWidget(S.mesh, "resolution", &mesh);
    bool fit = effectiveFit(mesh);
    if (ImGui::Checkbox("fit into the unit sphere", &fit)) {
        mesh.fit = fit;
        mesh.fit_given = true;
        c = true;
    }
    ui::tip(ui::keyTooltip(*S.mesh.find("fit")).c_str());
    c |= ui::keyWidget(S.mesh, "normals", &mesh, "normals", "The vertex-duplication lesson: cube_8_vertices vs cube_24_vertices.");
    c |= ui::keyWidget(S.mesh, "weld", &mesh, "weld vertices");
    if (!isBuiltinMesh(mesh.source))
        c |= ui::keyWidget(S.mesh, "materials", &mesh, "materials",
                           "file: the model's own materials, one part each; a material or texture key edited here "
                           "wins over the file's for every part.");
    ImGui::Separator();
    ImGui::TextDisabled("transform: Model = T R S");
    c |= ui::keyWidget(S.transform, "translate", &t, "translate T");
    c |= ui::keyWidget(S.transform, "rotate", &t, "rotate R (deg)");
    c |= ui::keyWidget(S.transform, "scale", &t, "scale S", "Normals follow the inverse transpose of Model.");
    return c;
}

namespace {
// The depth buffer's value at eye distance z for a perspective camera: z_ndc, then d = (z_ndc + 1) / 2.
float zNdc(float z, float n, float f) { return (f + n) / (f - n) - 2.0f * f * n / ((f - n) * z); }
}  // namespace

bool drawCameraPanel(CameraSettings& cam, float selected_distance) {
    const auto& S = schema::presetSchema().camera;
    bool c = false;
    c |= ui::keyWidget(S, "projection", &cam);
    c |= ui::keyWidget(S, "position", &cam, "position", "View = look-at(position, target, up).");
    c |= ui::keyWidget(S, "target", &cam, "target", "The point the camera looks at and orbits around.");
    if (cam.projection == Projection::Orthographic) c |= ui::keyWidget(S, "ortho_height", &cam, "ortho height");
    else c |= ui::keyWidget(S, "fov_y", &cam, "fov_y (deg)");
    c |= ui::keyWidget(S, "near", &cam, "near", "Depth precision is proportional to near.");
    c |= ui::keyWidget(S, "far", &cam, "far", "Nothing beyond it is drawn.");
    std::string warning = depthPrecisionWarning(cam);
    if (!warning.empty()) {
        // Wrapped: the warning is a sentence, longer than the panel is wide.
        ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.7f, 0.2f, 1.0f));
        ImGui::TextWrapped("%s", shownText(warning).c_str());
        ImGui::PopStyleColor();
    }

    if (cam.projection == Projection::Perspective) {
        // The course's plot: z_ndc = (f + n) / (f - n) - 2 f n / ((f - n) z) against the eye distance z.
        const float n = cam.near, f = cam.far;
        float curve[96];
        for (int i = 0; i < 96; ++i) curve[i] = zNdc(n + (f - n) * float(i) / 95.0f, n, f);
        ImGui::TextDisabled("z_ndc (-1..1) against eye distance z, near to far:");
        ImGui::PlotLines("z_ndc(z)", curve, 96, 0, nullptr, -1.0f, 1.0f, ImVec2(0, 70));
        ui::tip("z_ndc = (f + n) / (f - n) - 2 f n / ((f - n) z): most of [-1, 1] is used up close to near.\n"
                "The depth buffer stores d = (z_ndc + 1) / 2 (debug view depth_buffer shows 1 - d).");
        if (selected_distance > 0.0f) {
            const float z = selected_distance;
            // A 24-bit buffer has 2^24 steps over d in [0, 1]: dz = 1 / (2^24 dd/dz), dd/dz = f n / ((f - n) z^2).
            const double step = double(z) * z * (f - n) / (double(n) * f * 16777216.0);
            ImGui::Text("selected object at z = %.3g: d = %.6f", z, 0.5f * (zNdc(z, n, f) + 1.0f));
            ImGui::Text("depth step there: %.3g world units", step);
            ui::tip("dz ~ z^2 (far - near) / (near far 2^24) for a 24-bit depth buffer: two surfaces closer than this\n"
                    "get the same depth value and z-fight.");
        }
    }
    ImGui::TextDisabled("left drag: orbit, right/middle drag: pan, scroll: zoom, R: reset, click: select");
    return c;
}

bool drawShadingPanel(ShadingSettings& s, DebugSettings& d, DepthSettings& depth) {
    const auto& S = schema::presetSchema();
    bool c = false;
    int model = int(s.model);
    c |= ImGui::RadioButton("flat", &model, int(ShadingModel::Flat));
    ui::tip("One colour per triangle, lit at its centroid with the geometric normal.  Key: 1");
    ImGui::SameLine();
    c |= ImGui::RadioButton("Gouraud", &model, int(ShadingModel::Gouraud));
    ui::tip("Lighting per vertex, colour interpolated: highlights between vertices are lost.  Key: 2");
    ImGui::SameLine();
    c |= ImGui::RadioButton("Phong", &model, int(ShadingModel::Phong));
    ui::tip("Normal interpolated, lighting per fragment.  Key: 3");
    if (!s.vertex.empty() && !s.fragment.empty()) {
        ImGui::SameLine();
        c |= ImGui::RadioButton("custom", &model, int(ShadingModel::Custom));
        ui::tip("The preset's own shaders: shading.vertex and shading.fragment.");
    }
    s.model = ShadingModel(model);
    c |= ui::keyWidget(S.shading, "toon_levels", &s, "toon levels N", "Key: T");
    if (s.toon_levels > 0) c |= ui::keyWidget(S.shading, "toon_target", &s, "toon quantizes");
    c |= ui::keyWidget(S.shading, "cull_backfaces", &s, "cull back faces");
    ImGui::SameLine();
    c |= ui::keyWidget(S.shading, "wireframe", &s, "wireframe", "Key: W");
    c |= ui::keyWidget(S.debug, "view", &d, "debug view");
    c |= ui::keyWidget(S.debug, "show_lights", &d, "show lights", "Click a marker to select its light.");
    c |= ui::keyWidget(S.debug, "normal_lines", &d, "normal lines", "0 = off. The Stats panel's mesh inspector counts the mesh's defects.");
    ImGui::Separator();
    ImGui::TextDisabled("depth buffer (scene-wide)");
    c |= ui::keyWidget(S.depth, "test", &depth, "depth test");
    ImGui::SameLine();
    c |= ui::keyWidget(S.depth, "write", &depth, "depth write");
    c |= ui::keyWidget(S.depth, "func", &depth, "depth func");
    return c;
}

bool drawBackgroundPanel(BackgroundSettings& b, OutputSettings& o) {
    bool c = ui::keyWidget(schema::presetSchema().background, "color", &b, "background", "Fog does not touch it.");
    int samples[] = {0, 2, 4, 8};
    int index = 0;
    for (int i = 0; i < 4; ++i)
        if (samples[i] == o.msaa) index = i;
    if (ImGui::Combo("MSAA", &index, "off\0" "2x\0" "4x\0" "8x\0")) {
        o.msaa = samples[index];
        c = true;
    }
    ui::tip(ui::keyTooltip(*schema::presetSchema().output.find("msaa")).c_str());
    return c;
}

// Text as the panel wraps it: single line breaks of a TOML multi-line string
// are the author's wrapping, blank lines are paragraphs.
static std::string reflow(const std::string& text) {
    std::string out;
    for (size_t i = 0; i < text.size(); ++i) {
        if (text[i] != '\n') {
            out += text[i];
        } else if (i + 1 < text.size() && text[i + 1] == '\n') {
            out += "\n\n";
            while (i + 1 < text.size() && text[i + 1] == '\n') ++i;
        } else if (!out.empty() && out.back() != ' ') {
            out += ' ';
        }
    }
    return out;
}

void drawInfoPanel(const Scene& scene, const std::string& lesson) {
    if (!lesson.empty()) ImGui::TextDisabled("%s  (PgDn next, PgUp previous)", lesson.c_str());
    ImGui::TextWrapped("%s", shownText(scene.title.empty() ? "(untitled preset)" : scene.title, kMaxTitleGlyphs).c_str());
    if (!scene.description.empty()) {
        ImGui::Separator();
        ImGui::TextWrapped("%s", shownText(reflow(scene.description)).c_str());
    }
    if (!scene.look_at.empty()) {
        ImGui::Separator();
        ImGui::TextColored(ImVec4(1.0f, 0.85f, 0.4f, 1.0f), "Look at:");
        ImGui::SameLine();
        ImGui::TextWrapped("%s", shownText(scene.look_at, kMaxLookAtGlyphs).c_str());
    }
}

}  // namespace sp
