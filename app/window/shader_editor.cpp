#include "window/shader_editor.h"

#include <algorithm>
#include <cstring>
#include <filesystem>

#include <imgui.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "core/atomic_file.h"
#include "core/bounded_read.h"

namespace sp {

namespace {

std::string fileName(const std::string& path) { return std::filesystem::path(path).filename().string(); }

// ImGui's text box grows our string as one types (ImGuiInputTextFlags_CallbackResize); with a find
// pending it also moves the cursor and selects what was found (CallbackAlways).
struct BoxState {
    std::string* text;
    int* find_next;
    int find_length;
};

int boxCallback(ImGuiInputTextCallbackData* data) {
    auto* box = static_cast<BoxState*>(data->UserData);
    if (data->EventFlag == ImGuiInputTextFlags_CallbackResize) {
        box->text->resize(size_t(data->BufTextLen));
        data->Buf = box->text->data();
    } else if (data->EventFlag == ImGuiInputTextFlags_CallbackAlways && *box->find_next >= 0) {
        data->SelectionStart = std::min(*box->find_next, data->BufTextLen);
        data->CursorPos = data->SelectionEnd = std::min(*box->find_next + box->find_length, data->BufTextLen);
        *box->find_next = -1;
    }
    return 0;
}

// The byte offset where line `line` (from 1) starts.
int lineOffset(const std::string& text, int line) {
    size_t at = 0;
    for (int l = 1; l < line && at != std::string::npos; ++l) {
        at = text.find('\n', at);
        if (at != std::string::npos) ++at;
    }
    return at == std::string::npos ? int(text.size()) : int(at);
}

}  // namespace

void ShaderEditor::open(const std::vector<std::string>& files) {
    open_ = true;
    asking_close_ = false;
    for (const std::string& path : files) {
        if (std::any_of(tabs_.begin(), tabs_.end(), [&](const Tab& t) { return t.path == path; })) continue;
        Tab tab;
        tab.path = path;
        try {
            tab.saved = tab.text = readRegularFile(path, kMaxFileBytes);
        } catch (const std::exception& e) {
            tab.message = std::string("cannot open it: ") + e.what();
        }
        tabs_.push_back(std::move(tab));
    }
    // Tabs of files no longer in the program, without edits, go.
    tabs_.erase(std::remove_if(tabs_.begin(), tabs_.end(),
                               [&](const Tab& t) {
                                   return !t.dirty() && std::find(files.begin(), files.end(), t.path) == files.end();
                               }),
                tabs_.end());
}

bool ShaderEditor::unsaved() const {
    return std::any_of(tabs_.begin(), tabs_.end(), [](const Tab& t) { return t.dirty(); });
}

std::string ShaderEditor::unsavedFiles() const {
    std::string out;
    for (const Tab& t : tabs_)
        if (t.dirty()) out += (out.empty() ? "" : ", ") + fileName(t.path);
    return out;
}

void ShaderEditor::fileChanged(const std::string& path) {
    for (Tab& t : tabs_) {
        if (t.path != path) continue;
        std::string now;
        try {
            now = readRegularFile(path, kMaxFileBytes);
        } catch (const std::exception& e) {
            t.message = std::string("changed on disk and cannot be read: ") + e.what();
            continue;
        }
        if (now == t.saved) continue;  // our own save, seen by the watcher
        if (!t.dirty()) {
            t.text = t.saved = now;
            t.message = "reloaded: the file changed on disk";
        } else {
            t.conflict = true;
            t.disk = now;
        }
    }
}

bool ShaderEditor::save(Tab& tab) {
    try {
        writeFileAtomically(tab.path, tab.text);
        tab.saved = tab.text;
        tab.conflict = false;
        tab.message = "saved";
        return true;
    } catch (const std::exception& e) {
        tab.message = std::string("not saved: ") + e.what();
        return false;
    }
}

bool ShaderEditor::saveAll() {
    bool ok = true;
    for (Tab& t : tabs_)
        if (t.dirty()) ok &= save(t);
    return ok;
}

void ShaderEditor::drawFind(Tab& tab) {
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 12.0f);
    int no_find = -1;  // the find box itself moves no cursor
    BoxState box{&find_, &no_find, 0};
    const bool enter = ImGui::InputTextWithHint("##find", "find", &find_[0], find_.size() + 1,
                                                ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_CallbackResize,
                                                boxCallback, &box);
    ImGui::SameLine();
    if ((ImGui::Button("Next") || enter) && !find_.empty()) {
        // After the selection (or the cursor) of the last find, wrapping to the start.
        const size_t from = find_next_ >= 0 ? size_t(find_next_) : last_found_end_;
        size_t at = tab.text.find(find_, std::min(from, tab.text.size()));
        if (at == std::string::npos) at = tab.text.find(find_);
        if (at != std::string::npos) {
            find_next_ = int(at);
            find_length_ = int(find_.size());
            last_found_end_ = at + find_.size();
            focus_box_ = true;  // the text box takes the keyboard, so that the selection shows
        } else {
            tab.message = "\"" + find_ + "\" is not in " + fileName(tab.path);
        }
    }
}

void ShaderEditor::drawTab(Tab& tab, const std::vector<gl::Diagnostic>& errors) {
    std::vector<const gl::Diagnostic*> mine;
    for (const gl::Diagnostic& d : errors)
        if (d.file == tab.path) mine.push_back(&d);
    if (tab.conflict) {
        ImGui::TextColored(ImVec4(1.0f, 0.75f, 0.3f, 1.0f), "%s changed on disk while you had edits here:",
                           fileName(tab.path).c_str());
        if (ImGui::Button("Keep mine")) tab.conflict = false;  // saving later writes them over the file's
        ImGui::SameLine();
        if (ImGui::Button("Take the file's")) {
            tab.text = tab.saved = tab.disk;
            tab.conflict = false;
        }
    }
    drawFind(tab);
    ImGui::SameLine();
    if (ImGui::Button("Save (Ctrl+S)")) save(tab);
    if (!tab.message.empty()) {
        ImGui::SameLine();
        ImGui::TextDisabled("%s", tab.message.c_str());
    }
    // The gutter and the box scroll together: the box is as tall as its text, in one scrolled child.
    const float line = ImGui::GetTextLineHeight();
    const int lines = int(std::count(tab.text.begin(), tab.text.end(), '\n')) + 1;
    const float footer = (ImGui::GetTextLineHeightWithSpacing()) * float(std::min<size_t>(mine.size(), 6) + 1);
    ImGui::BeginChild("##scroll", ImVec2(0.0f, -footer), true, ImGuiWindowFlags_HorizontalScrollbar);
    const float gutter = ImGui::CalcTextSize("00000").x;
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    const float pad = ImGui::GetStyle().FramePadding.y;
    // Only the visible line numbers are drawn; a line with an error is red, its message on hover.
    const int first = std::max(0, int(ImGui::GetScrollY() / line) - 1);
    const int last = std::min(lines, first + int(ImGui::GetWindowHeight() / line) + 3);
    ImDrawList* list = ImGui::GetWindowDrawList();
    for (int i = first; i < last; ++i) {
        const bool bad = std::any_of(mine.begin(), mine.end(), [&](const gl::Diagnostic* d) { return d->line == i + 1; });
        const std::string n = std::to_string(i + 1);
        const ImVec2 at(origin.x + gutter - ImGui::CalcTextSize(n.c_str()).x, origin.y + pad + float(i) * line);
        list->AddText(at, bad ? IM_COL32(255, 90, 80, 255) : ImGui::GetColorU32(ImGuiCol_TextDisabled), n.c_str());
        if (bad && ImGui::IsMouseHoveringRect(ImVec2(origin.x, at.y), ImVec2(origin.x + gutter, at.y + line))) {
            ImGui::BeginTooltip();
            for (const gl::Diagnostic* d : mine)
                if (d->line == i + 1) ImGui::TextUnformatted(d->message.c_str());
            ImGui::EndTooltip();
        }
    }
    ImGui::SetCursorScreenPos(ImVec2(origin.x + gutter + ImGui::GetStyle().ItemSpacing.x, origin.y));
    const std::string kept = tab.text;
    const bool escape = ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape));
    BoxState box{&tab.text, &find_next_, find_length_};
    if (focus_box_) {
        ImGui::SetKeyboardFocusHere();
        focus_box_ = false;
    }
    const float width = std::max(ImGui::GetContentRegionAvail().x, ImGui::GetFontSize() * 30.0f);
    // At least the panel's height, so that a click anywhere below a short file's text still types in it.
    const float height = std::max(float(lines + 1) * line + 2.0f * pad, ImGui::GetContentRegionAvail().y);
    ImGui::InputTextMultiline("##text", tab.text.data(), tab.text.size() + 1, ImVec2(width, height),
                              ImGuiInputTextFlags_AllowTabInput | ImGuiInputTextFlags_CallbackResize |
                                  ImGuiInputTextFlags_CallbackAlways,
                              boxCallback, &box);
    const bool active = ImGui::IsItemActive();
    // Esc leaves the box with the text as typed: ImGui 1.86 puts back the text the box started with.
    if (escape && typing_) tab.text = kept;
    typing_ = active && !escape;
    ImGui::EndChild();
    for (size_t i = 0; i < mine.size() && i < 6; ++i) {
        const std::string text = "line " + std::to_string(mine[i]->line) + ": " + mine[i]->message;
        ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.45f, 0.4f, 1.0f));
        if (ImGui::Selectable(text.c_str()) && mine[i]->line > 0) {
            find_next_ = lineOffset(tab.text, mine[i]->line);  // the cursor to the line
            find_length_ = 0;
            focus_box_ = true;
        }
        ImGui::PopStyleColor();
    }
    if (mine.size() > 6) ImGui::TextDisabled("and %zu more", mine.size() - 6);
}

void ShaderEditor::draw(const std::vector<gl::Diagnostic>& errors) {
    if (!open_) return;
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(ImVec2(vp->WorkPos.x + vp->WorkSize.x * 0.5f, vp->WorkPos.y + vp->WorkSize.y * 0.05f),
                            ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(vp->WorkSize.x * 0.48f, vp->WorkSize.y * 0.9f), ImGuiCond_FirstUseEver);
    bool keep = true;
    const bool typing_before = typing_;
    typing_ = false;
    if (ImGui::Begin("Shader editor (E)", &keep)) {
        const ImGuiIO& io = ImGui::GetIO();
        if (ImGui::BeginTabBar("files")) {
            for (Tab& tab : tabs_) {
                const std::string label = fileName(tab.path) + (tab.dirty() ? " *" : "") + "###" + tab.path;
                if (!ImGui::BeginTabItem(label.c_str())) continue;
                // Ctrl+S saves this tab while one types in it (the preset's Ctrl+S is off then).
                if (typing_before && io.KeyCtrl && ImGui::IsKeyPressed(GLFW_KEY_S, false)) save(tab);
                typing_ = typing_before;
                drawTab(tab, errors);
                ImGui::EndTabItem();
            }
            ImGui::EndTabBar();
        }
        if (asking_close_) {
            ImGui::TextColored(ImVec4(1.0f, 0.75f, 0.3f, 1.0f), "Unsaved edits in %s:", unsavedFiles().c_str());
            if (ImGui::Button("Save all")) {
                if (saveAll()) open_ = false;
            }
            ImGui::SameLine();
            if (ImGui::Button("Discard")) {
                for (Tab& t : tabs_) t.text = t.saved;
                open_ = false;
            }
            ImGui::SameLine();
            if (ImGui::Button("Cancel")) asking_close_ = false;
        }
    }
    ImGui::End();
    if (!keep) {
        // Closing with unsaved edits asks first.
        if (unsaved()) asking_close_ = true;
        else open_ = false;
    }
    if (!open_) typing_ = false;
}

}  // namespace sp
