// How far a model load has come, shared between the thread that loads and
// the one that shows it (the window's progress bar, headless's stderr line),
// and the request to abandon it (Esc, Cancel).
//
// The phases of a load: read (the file's bytes; OBJ parses as it reads),
// import (the importer's own work, in the sandbox child), normals (weld,
// normals, fit), tangents, inspect (the mesh inspector's counts), upload (to
// the GPU).
#pragma once

#include <atomic>
#include <functional>
#include <stdexcept>
#include <string>

namespace sp {

enum class LoadPhase : int { Read, Import, Normals, Tangents, Inspect, Upload, Done };

const char* toString(LoadPhase phase);

struct LoadProgress {
    std::atomic<int> phase{int(LoadPhase::Read)};
    std::atomic<float> fraction{-1.0f};  // of the phase, 0..1; -1 when unknown
    std::atomic<bool> cancel{false};
    // Called on the loading thread after each change (headless prints from it); may be empty.
    std::function<void(LoadPhase, float)> on_change;

    void set(LoadPhase p, float f = -1.0f) {
        phase = int(p);
        fraction = f;
        if (on_change) on_change(p, f);
    }
    LoadPhase currentPhase() const { return LoadPhase(phase.load()); }
};

// Thrown by a load whose LoadProgress::cancel was set: nothing of it is kept.
struct LoadCancelled : std::runtime_error {
    explicit LoadCancelled(const std::string& file) : std::runtime_error(file + ": loading cancelled") {}
};

}  // namespace sp
