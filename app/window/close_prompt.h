// Closing with unsaved changes asks first, as desktop tools do: Esc or the window's close button, while the
// scene differs from the preset as loaded or last saved, opens a prompt: Save (S or Enter), Discard (D) or
// Cancel (Esc). Camera moves are not changes: orbiting is looking, and R puts the camera back.
#pragma once

#include <string>
#include <vector>

#include "platform/glfw_window.h"
#include "window/window_state.h"

namespace sp {

// Whether the scene differs from the preset file it came from, the camera aside.
bool hasUnsavedPresetChanges(const WindowState& s);
// That, or the shader editor holds edits not saved.
bool hasUnsavedChanges(const WindowState& s);

// The keys of the preset that differ, for the prompt: "shading.model, fog.enabled" (at most a few).
std::string unsavedKeys(const WindowState& s);

class ClosePrompt {
public:
    enum class Answer { None, Save, Discard, Cancel };
    bool open() const { return open_; }
    void ask(const WindowState& s);
    // The modal, each frame while open, with this frame's keys; Save, Discard and Cancel close it.
    Answer draw(const std::vector<KeyPress>& keys);

private:
    bool open_ = false;
    bool popup_opened_ = false;
    std::string keys_;
    std::string file_;
};

}  // namespace sp
