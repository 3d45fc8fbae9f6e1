#include "window/live_reload.h"

#include <chrono>
#include <iostream>
#include <set>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "core/program_name.h"
#include "window/preset_session.h"

namespace sp {

LiveReload::LiveReload(bool log_timing) : log_timing_(log_timing) {
    try {
        watcher_ = std::make_unique<FileWatcher>();
        // The watcher's reader thread wakes the sleeping frame loop.
        watcher_->setWakeup([] { glfwPostEmptyEvent(); });
    } catch (const std::exception& e) {
        std::cerr << programPrefix() << "live reload is off: " << e.what() << "\n";
    }
}

void LiveReload::take(WindowState& s, Renderer& renderer, const std::vector<Override>& overrides) {
    if (!watcher_) return;
    std::set<std::string> changed;
    auto settled = watcher_->takeSettled(FileWatcher::Clock::now());
    if (!settled.empty()) {
        pending_ = true;
        built_known_ = false;
        event_ = settled.front().first_event;
        taken_ = FileWatcher::Clock::now();
    }
    for (const FileWatcher::Change& c : settled) {
        std::cerr << "reload: " << c.path << (c.exists ? "" : " (gone)") << "\n";
        if (c.exists) s.editor.fileChanged(c.path);
        if (c.path == s.preset_path) {
            if (c.exists) loadInto(s, s.preset_path, overrides);
            else s.presets.message = s.preset_path + ": the preset file is gone; the scene stays";
        } else {
            changed.insert(c.path);
        }
    }
    if (!changed.empty() && renderer.reloadChanged(changed)) s.dirty = true;
}

void LiveReload::prepared(const WindowState& s, const Renderer& renderer) {
    // Programs still on trial: the first frame's draw waits for their verdicts a moment (render/renderer.h),
    // so the reload counts as presented only once none is pending.
    if (pending_ && !built_known_) {
        built_ = FileWatcher::Clock::now();
        built_known_ = true;
    }
    if (!watcher_) return;
    std::set<std::string> files = renderer.watchedFiles();
    files.insert(s.preset_path);
    watcher_->setFiles(files);
}

void LiveReload::presented(const Renderer& renderer) {
    if (!pending_ || !built_known_ || renderer.programTrialsPending()) return;
    // glFinish would change what is measured; the swap has waited for the frame.
    auto ns = [](FileWatcher::Clock::time_point t) {
        return (long long)std::chrono::duration_cast<std::chrono::nanoseconds>(t.time_since_epoch()).count();
    };
    if (log_timing_)
        std::cerr << "reload-timing: event_ns=" << ns(event_) << " taken_ns=" << ns(taken_) << " built_ns=" << ns(built_)
                  << " presented_ns=" << ns(FileWatcher::Clock::now()) << std::endl;
    pending_ = false;
    built_known_ = false;
}

}  // namespace sp
