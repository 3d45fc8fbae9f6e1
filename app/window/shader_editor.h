// The shader editor (E): the selected object's program, edited on screen for live coding in front of a
// class. A tab per file: the fragment shader first, then the vertex shader and each file they include.
// Line numbers beside the text, the compiler's errors marked on their lines (the message on hover) and
// listed beneath; undo and redo (Ctrl+Z, Ctrl+Y), find; Ctrl+S writes the file through the atomic
// writer, so the file watcher sees it as any editor's save and the live-reload path compiles and shows
// it. Esc leaves the text box with the text as typed (Dear ImGui 1.86 would put back the text the box
// started with). A file changed on disk while its tab holds unsaved edits asks which to keep; closing
// the panel or the window with unsaved edits asks too.
#pragma once

#include <string>
#include <vector>

#include "gl/shader_program.h"

namespace sp {

class ShaderEditor {
public:
    static constexpr size_t kMaxFileBytes = 1 << 20;  // a shader larger than that is not opened here

    bool isOpen() const { return open_; }
    // Opens the files (the first shown); a file that cannot be read is named in its tab.
    void open(const std::vector<std::string>& files);
    // The panel, each frame while open; `errors` are the current programs' diagnostics.
    void draw(const std::vector<gl::Diagnostic>& errors);
    // The text box has the keyboard: the view's shortcuts stay off while one types.
    bool typing() const { return typing_; }
    // Whether a tab holds edits not saved, and their files ("a.frag, b.glsl").
    bool unsaved() const;
    std::string unsavedFiles() const;
    // A watched file changed on disk: a tab without edits takes the new text; one with edits asks.
    void fileChanged(const std::string& path);
    // Saves every tab with edits; false (with the message in its tab) when one could not be written.
    bool saveAll();
    void close() { open_ = false; }

    struct Tab {
        std::string path;
        std::string text;        // what the box holds
        std::string saved;       // the file's text as last read or written
        std::string message;     // a read or write failure, or what was done
        bool conflict = false;   // the file changed on disk while `text` had edits
        std::string disk;        // with conflict: the file's new text
        bool dirty() const { return text != saved; }
    };
    const std::vector<Tab>& tabs() const { return tabs_; }

private:
    bool save(Tab& tab);
    void drawTab(Tab& tab, const std::vector<gl::Diagnostic>& errors);
    void drawFind(Tab& tab);

    std::vector<Tab> tabs_;
    bool open_ = false;
    bool typing_ = false;
    bool asking_close_ = false;
    std::string find_;
    int find_next_ = -1;  // a byte offset the box's cursor is moved to next frame (the found text selected)
    int find_length_ = 0;
    size_t last_found_end_ = 0;
    bool focus_box_ = false;  // the text box takes the keyboard next frame (after a find, an error's line)
};

}  // namespace sp
