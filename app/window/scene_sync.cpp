#include "window/scene_sync.h"

#include <algorithm>
#include <iostream>

#include <epoxy/gl.h>

#include "window/renderer_views.h"

namespace sp {

bool SceneSync::prepare(WindowState& s, Renderer& renderer) {
    PrepareReport report = renderer.prepare(s.scene, presetDir(s));
    s.shader_errors = report.shader_errors;
    s.problems.clear();
    for (const auto& e : report.asset_errors)
        s.problems.push_back({describeKeyProblem(s.preset_locations, s.preset_path, e.key, e.message), {}});
    for (size_t i = 0; i < report.shader_errors.size(); ++i) {
        const gl::Diagnostic& d = report.shader_errors[i];
        // The offending line once per line, not under each of its messages.
        bool same_line = i > 0 && report.shader_errors[i - 1].file == d.file &&
                         report.shader_errors[i - 1].line == d.line;
        s.problems.push_back({d.format(), same_line ? std::string() : d.source_line});
    }
    for (const auto& w : report.warnings) std::cerr << attributedWarning(w, s.preset_path) << "\n";
    // Say each new error once on the terminal too, for the editor beside the window.
    for (const auto& p : s.problems)
        if (!reported_.count(p.text)) std::cerr << p.text << "\n";
    reported_.clear();
    for (const auto& p : s.problems) reported_.insert(p.text);
    s.uniform_widgets.clear();
    for (const CustomUniform& u : renderer.customUniforms()) {
        UniformWidget w;
        w.name = u.name;
        w.kind = u.type == GL_BOOL ? UniformWidget::Bool : u.type == GL_INT ? UniformWidget::Int : UniformWidget::Float;
        w.components = u.components;
        w.min = u.min;
        w.max = u.max;
        w.defaults = u.defaults;
        w.color = u.color;
        s.uniform_widgets.push_back(w);
    }
    // Only when a texture was (re)loaded: a camera drag re-prepares every frame.
    const bool textures_changed = fillTexturesView(s, renderer);  // a new texture may reuse a GL name
    const SceneObject* selected = selectedObject(s);
    RenderStats rs = renderer.stats(size_t(std::max(s.selected, 0)));
    s.live.object = selected ? objectLabel(*selected, size_t(s.selected)) : "no object";
    s.live.instances = selected ? selected->instances.total() : 0;
    s.live.objects = s.scene.objects.size();
    s.live.triangles = rs.triangles;
    s.live.vertices = rs.vertices;
    s.live.program = rs.program;
    s.live.mesh_rows = meshRows(renderer.meshInfo(size_t(std::max(s.selected, 0))).get());
    s.dirty = false;
    return textures_changed;
}

}  // namespace sp
