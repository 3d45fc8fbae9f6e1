// Live reload in the window: the files the scene reads are watched (inotify, io/file_watcher.h); a saved
// shader, texture, mesh or the preset itself is taken the frame after its writes settle. With
// --log-reload-timing each reload says when its event came, when it was taken, built and presented.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "io/file_watcher.h"
#include "render/renderer.h"
#include "window/window_state.h"

namespace sp {

class LiveReload {
public:
    // Without inotify live reload is off, and says so once.
    explicit LiveReload(bool log_timing);
    bool hasPending() const { return watcher_ && watcher_->hasPending(); }
    // Takes the changes settled since the last frame: the preset is read again, other files reloaded.
    void take(WindowState& s, Renderer& renderer, const std::vector<Override>& overrides);
    // After Renderer::prepare: watch what the scene reads now.
    void prepared(const WindowState& s, const Renderer& renderer);
    // After each swap: the one that shows a reload (no new program still on trial) is logged.
    void presented(const Renderer& renderer);

private:
    std::unique_ptr<FileWatcher> watcher_;
    bool log_timing_ = false;
    bool pending_ = false;
    bool built_known_ = false;  // built_ is set
    FileWatcher::Clock::time_point event_, taken_, built_;
};

}  // namespace sp
