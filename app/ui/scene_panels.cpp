// Scene (mesh, transform), Camera, Shading, Background and Info.
#include <string>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "ui/orbit_camera.h"
#include "ui/panels.h"
#include "ui/widgets.h"

namespace sp {

bool drawScenePanel(MeshSettings& mesh, TransformSettings& t, const std::vector<std::string>& mesh_files) {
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
    if (isBuiltinMesh(mesh.source)) {
        c |= ImGui::SliderInt("resolution", &mesh.resolution, 3, 512, "%d", ImGuiSliderFlags_AlwaysClamp);
        ui::tip("Grid size of the parametric shapes: (res+1)^2 vertices, 2 res^2 triangles.");
    }
    bool fit = effectiveFit(mesh);
    if (ImGui::Checkbox("fit into the unit sphere", &fit)) {
        mesh.fit = fit;
        mesh.fit_given = true;
        c = true;
    }
    ImGui::Separator();
    ImGui::TextDisabled("transform: Model = T R S");
    c |= ui::drag3("translate T", t.translate, 0.02f, "T: moves the mesh.");
    c |= ui::drag3("rotate R (deg)", t.rotate, 0.5f, "R = Rz Ry Rx: degrees about X first, then Y, then Z.", -36000.0f,
                   36000.0f);
    Vec3 before = t.scale;
    if (ui::drag3("scale S", t.scale, 0.01f, "S: normals follow the inverse transpose of Model.")) {
        for (int i = 0; i < 3; ++i)
            if (std::abs(t.scale[i]) < 1e-3f) t.scale[i] = before[i];
        c = true;
    }
    return c;
}

bool drawCameraPanel(CameraSettings& cam) {
    bool c = false;
    int ortho = cam.projection == Projection::Orthographic ? 1 : 0;
    c |= ImGui::RadioButton("perspective", &ortho, 0);
    ui::tip("The OpenGL perspective matrix: fov_y, aspect = width / height, near, far.");
    ImGui::SameLine();
    c |= ImGui::RadioButton("orthographic", &ortho, 1);
    ui::tip("Parallel projection showing ortho_height world units vertically.");
    cam.projection = ortho ? Projection::Orthographic : Projection::Perspective;
    c |= ui::drag3("position", cam.position, 0.02f, "p_eye: View = look-at(position, target, up).");
    c |= ui::drag3("target", cam.target, 0.02f, "The point the camera looks at and orbits around.");
    if (ortho) c |= ui::slider("ortho height", cam.ortho_height, 0.01f, 100.0f, "World units visible vertically.", "%.2f", ImGuiSliderFlags_Logarithmic);
    else c |= ui::slider("fov_y (deg)", cam.fov_y, 1.0f, 170.0f, "Vertical field of view of the perspective matrix.", "%.1f");
    float near = cam.near, far = cam.far;
    if (ui::slider("near", near, 1e-5f, 10.0f, "Near plane: depth precision is proportional to near.", "%.5f",
                   ImGuiSliderFlags_Logarithmic) && near < cam.far) {
        cam.near = near;
        c = true;
    }
    if (ui::slider("far", far, 0.1f, 1e5f, "Far plane: nothing beyond it is drawn.", "%.1f", ImGuiSliderFlags_Logarithmic) &&
        far > cam.near) {
        cam.far = far;
        c = true;
    }
    std::string warning = depthPrecisionWarning(cam);
    if (!warning.empty()) ImGui::TextColored(ImVec4(1.0f, 0.7f, 0.2f, 1.0f), "%s", warning.c_str());
    ImGui::TextDisabled("left drag: orbit, right/middle drag: pan, scroll: zoom, R: reset");
    return c;
}

bool drawShadingPanel(ShadingSettings& s, DebugSettings& d) {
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
    c |= ImGui::SliderInt("toon levels N", &s.toon_levels, 0, 16, s.toon_levels == 1 ? "1 (use 0 or >= 2)" : "%d");
    if (s.toon_levels == 1) s.toon_levels = 2;
    ui::tip("C = floor(C N) / N, before fog; 0 = off.  Key: T");
    c |= ImGui::Checkbox("cull back faces", &s.cull_backfaces);
    ui::tip("Triangles wound clockwise on screen face away and are skipped.");
    ImGui::SameLine();
    c |= ImGui::Checkbox("wireframe", &s.wireframe);
    ui::tip("Draw only the triangle edges.  Key: W");
    int view = int(d.view);
    const char* views[] = {"shaded", "normals", "depth", "uv", "mip_levels", "tangents"};
    if (ImGui::Combo("debug view", &view, views, 6)) {
        d.view = DebugView(view);
        c = true;
    }
    ui::tip("normals: 0.5 n + 0.5;  depth: 1 - (z - near) / (far - near), near = white;\n"
            "uv: (u, v, 0) after uv scale/offset and the wrap mode;\n"
            "mip_levels: the mip level the sampler reads (0 red, 1 yellow, 2 green, 3 cyan, 4 blue, 5 magenta, ...);\n"
            "tangents: 0.5 T + 0.5.");
    return c;
}

bool drawBackgroundPanel(BackgroundSettings& b, OutputSettings& o) {
    bool c = ui::colour("background", b.color, "The clear colour; fog does not touch it.");
    int samples[] = {0, 2, 4, 8};
    int index = 0;
    for (int i = 0; i < 4; ++i)
        if (samples[i] == o.msaa) index = i;
    if (ImGui::Combo("MSAA", &index, "off\0" "2x\0" "4x\0" "8x\0")) {
        o.msaa = samples[index];
        c = true;
    }
    ui::tip("Samples per pixel: edges are averaged over coverage.");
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

void drawInfoPanel(const Scene& scene) {
    ImGui::TextWrapped("%s", scene.title.empty() ? "(untitled preset)" : scene.title.c_str());
    if (!scene.description.empty()) {
        ImGui::Separator();
        ImGui::TextWrapped("%s", reflow(scene.description).c_str());
    }
}

}  // namespace sp
