// The Objects panel: the scene's objects in draw order, as an outliner.
#include <algorithm>
#include <string>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "ui/panels.h"
#include "ui/schema_widgets.h"
#include "ui/widgets.h"
#include "ui/shown_text.h"

namespace sp {

namespace {

// Whether `name` may be object `index`'s: empty, or unique, not a number, no '.' or '='.
std::string nameProblem(const std::vector<SceneObject>& objects, size_t index, const std::string& name) {
    if (name.empty()) return {};
    if (name.find_first_not_of("0123456789") == std::string::npos) return "a name must not be a number";
    if (name.find_first_of(".=") != std::string::npos) return "a name must not contain '.' or '='";
    for (size_t i = 0; i < objects.size(); ++i)
        if (i != index && objects[i].name == name) return "objects." + std::to_string(i) + " has that name";
    return {};
}

// A name not yet taken: "sphere", "sphere 2", ...
std::string freshName(const std::vector<SceneObject>& objects, const std::string& base) {
    std::string stem;
    for (char ch : base) stem += (ch == '.' || ch == '=' || ch == '/') ? '_' : ch;
    if (stem.empty() || stem.find_first_not_of("0123456789") == std::string::npos) stem = "object " + stem;
    for (int n = 1;; ++n) {
        std::string name = n == 1 ? stem : stem + " " + std::to_string(n);
        if (nameProblem(objects, objects.size(), name).empty()) return name;
    }
}

// One overridable key of a scene-wide section: a checkbox says whether the object sets it.
template <class Settings>
bool overrideRow(const schema::SectionSpec& spec, const std::string& key, ObjectOverride<Settings>& o,
                 const Settings& scene_value) {
    bool c = false;
    bool on = o.has(key);
    ImGui::PushID(key.c_str());
    if (ImGui::Checkbox("##override", &on)) {
        const schema::KeySpec* k = spec.find(key);
        if (on) {
            k->copy(&scene_value, &o.values);  // start from what the scene says
            o.keys.push_back(key);
            std::sort(o.keys.begin(), o.keys.end());
        } else {
            k->copy(spec.defaults.get(), &o.values);  // an unset key keeps its default (Scene ==)
            o.keys.erase(std::find(o.keys.begin(), o.keys.end(), key));
        }
        c = true;
    }
    ui::tip("Override the scene-wide value for this object");
    ImGui::SameLine();
    ImGui::BeginDisabled(!on);
    c |= ui::keyWidget(spec, key, &o.values);
    ImGui::EndDisabled();
    ImGui::PopID();
    return c;
}

}  // namespace

bool drawObjectsPanel(std::vector<SceneObject>& objects, int& selected, const std::vector<std::string>& mesh_files) {
    bool c = false;
    ImGui::TextDisabled("drawn in this order; click one in the view to select it");
    for (size_t i = 0; i < objects.size(); ++i) {
        SceneObject& o = objects[i];
        ImGui::PushID(int(i));
        c |= ImGui::Checkbox("##visible", &o.visible);
        ui::tip("visible: a hidden object is not drawn (objects.N.visible)");
        ImGui::SameLine();
        const std::string label = objectLabel(o, i) + (o.instances.total() > 1 ? "  x" + std::to_string(o.instances.total()) : "") +
                                  "  (" + o.mesh.source + ")";
        if (ImGui::Selectable(label.c_str(), selected == int(i))) selected = int(i);
        ImGui::PopID();
    }
    if (objects.empty()) ImGui::TextDisabled("(no objects)");

    if (ImGui::BeginCombo("##add", "add object", ImGuiComboFlags_NoArrowButton)) {
        auto add = [&](const std::string& source) {
            if (objects.size() >= size_t(kMaxObjects)) return;
            SceneObject o;
            o.mesh.source = source;
            o.name = freshName(objects, source.substr(source.find_last_of('/') + 1));
            objects.push_back(o);
            selected = int(objects.size()) - 1;
            c = true;
        };
        for (const char* b : {"sphere", "cube", "plane", "quad", "triangle", "torus", "cylinder"})
            if (ImGui::Selectable(b)) add(b);
        if (!mesh_files.empty()) ImGui::Separator();
        for (const std::string& f : mesh_files)
            if (ImGui::Selectable(f.c_str())) add(f);
        ImGui::EndCombo();
    }
    ui::tip("Add a built-in or a model file from assets/ (at most 256 objects)");
    const bool valid = selected >= 0 && size_t(selected) < objects.size();
    ImGui::SameLine();
    ImGui::BeginDisabled(!valid || objects.size() >= size_t(kMaxObjects));
    if (ImGui::Button("duplicate") && valid) {
        SceneObject copy = objects[size_t(selected)];
        copy.name = freshName(objects, copy.name.empty() ? copy.mesh.source : copy.name);
        objects.insert(objects.begin() + selected + 1, copy);
        ++selected;
        c = true;
    }
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::BeginDisabled(!valid);
    if (ImGui::Button("delete") && valid) {
        objects.erase(objects.begin() + selected);
        selected = std::min(selected, int(objects.size()) - 1);
        c = true;
    }
    ImGui::EndDisabled();
    return c;
}

bool drawObjectPanel(Scene& scene, SceneObject& o, size_t index) {
    const auto& S = schema::presetSchema();
    bool c = false;
    std::string name = o.name;
    if (ImGui::InputText("name", &name, ImGuiInputTextFlags_EnterReturnsTrue)) {
        if (std::string why = nameProblem(scene.objects, index, name); why.empty()) {
            o.name = name;
            c = true;
        }
    }
    ui::tip(("Enter renames. " + ui::keyTooltip(*S.object.find("name"))).c_str());
    if (std::string why = nameProblem(scene.objects, index, name); !why.empty())
        ImGui::TextColored(ImVec4(1.0f, 0.6f, 0.2f, 1.0f), "%s", shownText(why).c_str());
    ImGui::TextDisabled("instances: one instanced draw call");
    c |= ui::keyWidget(S.instances, "count", &o.instances, "count nx ny nz");
    c |= ui::keyWidget(S.instances, "spacing", &o.instances, "spacing");
    ImGui::TextDisabled("per-object overrides of [shading] and [depth]");
    for (const schema::KeySpec& k : S.shading.keys)
        if (k.object_override) c |= overrideRow(S.shading, k.name, o.shading, scene.shading);
    for (const schema::KeySpec& k : S.depth.keys)
        if (k.object_override) c |= overrideRow(S.depth, k.name, o.depth, scene.depth);
    return c;
}

}  // namespace sp
