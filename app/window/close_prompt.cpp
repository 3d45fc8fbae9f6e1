#include "window/close_prompt.h"
#include "ui/shown_text.h"

#include <set>
#include <sstream>
#include <vector>

#include <imgui.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace sp {

namespace {

// The scene as a preset, line by line, each line prefixed with the table it is in: "[fog] enabled = true".
std::vector<std::string> presetLines(const Scene& scene) {
    std::vector<std::string> out;
    std::istringstream in(savePresetToString(scene));
    std::string line, table;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        if (line[0] == '[') {
            table = line;
            continue;
        }
        out.push_back(table + " " + line);
    }
    return out;
}

// "shading.model" from "[shading] model = ..." ("[[objects]]" tables give "objects.model").
std::string keyOf(const std::string& tagged) {
    const size_t close = tagged.find(']');
    std::string table = tagged.substr(0, close);
    while (!table.empty() && table.front() == '[') table.erase(table.begin());
    std::string rest = tagged.substr(tagged.find(' ', close) + 1);
    const size_t eq = rest.find(" =");
    rest = rest.substr(0, eq == std::string::npos ? rest.size() : eq);
    return table.empty() ? rest : table + "." + rest;
}

Scene withCameraOf(Scene scene, const Scene& other) {
    scene.camera = other.camera;
    return scene;
}

}  // namespace

bool hasUnsavedPresetChanges(const WindowState& s) { return !(withCameraOf(s.scene, s.loaded) == s.loaded); }

bool hasUnsavedChanges(const WindowState& s) { return hasUnsavedPresetChanges(s) || s.editor.unsaved(); }

std::string unsavedKeys(const WindowState& s) {
    const std::vector<std::string> now = presetLines(withCameraOf(s.scene, s.loaded)), then = presetLines(s.loaded);
    const std::multiset<std::string> a(now.begin(), now.end()), b(then.begin(), then.end());
    std::set<std::string> keys;
    std::vector<std::string> order;
    auto note = [&](const std::string& line) {
        if (keys.insert(keyOf(line)).second) order.push_back(keyOf(line));
    };
    for (const std::string& l : now)
        if (!b.count(l)) note(l);
    for (const std::string& l : then)
        if (!a.count(l)) note(l);
    std::string out;
    for (size_t i = 0; i < order.size() && i < 6; ++i) out += (i ? ", " : "") + order[i];
    if (order.size() > 6) out += ", and " + std::to_string(order.size() - 6) + " more";
    if (out.empty() && hasUnsavedPresetChanges(s)) out = "the objects";
    if (s.editor.unsaved()) out += (out.empty() ? "" : "; ") + std::string("the shader editor's edits of ") + s.editor.unsavedFiles();
    return out;
}

void ClosePrompt::ask(const WindowState& s) {
    open_ = true;
    popup_opened_ = false;
    keys_ = unsavedKeys(s);
    file_ = s.preset_path;
}

ClosePrompt::Answer ClosePrompt::draw(const std::vector<KeyPress>& keys) {
    if (!open_) return Answer::None;
    const char* title = "Unsaved changes";
    if (!popup_opened_) {
        ImGui::OpenPopup(title);
        popup_opened_ = true;
    }
    Answer answer = Answer::None;
    for (const KeyPress& k : keys) {
        if (k.key == GLFW_KEY_S || k.key == GLFW_KEY_ENTER || k.key == GLFW_KEY_KP_ENTER) answer = Answer::Save;
        else if (k.key == GLFW_KEY_D) answer = Answer::Discard;
        else if (k.key == GLFW_KEY_ESCAPE) answer = Answer::Cancel;
    }
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(vp->GetCenter(), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    if (ImGui::BeginPopupModal(title, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::Text("The scene has changes not saved to %s:", file_.c_str());
        ImGui::TextWrapped("%s", shownText(keys_).c_str());
        ImGui::Spacing();
        if (ImGui::Button("Save (S)"))
            answer = Answer::Save;
        ImGui::SameLine();
        if (ImGui::Button("Discard (D)")) answer = Answer::Discard;
        ImGui::SameLine();
        if (ImGui::Button("Cancel (Esc)")) answer = Answer::Cancel;
        if (answer != Answer::None) ImGui::CloseCurrentPopup();
        ImGui::EndPopup();
    }
    if (answer != Answer::None) open_ = false;
    return answer;
}

}  // namespace sp
