// The window's watchdog on a GL context of its own (Renderer::enableProgramTrials). A newly built
// program's 64x64 test frame (render/program_trial.h) is drawn on a worker thread, in a context the
// front end makes for it: EGL without a display, which on Mesa is another llvmpipe screen with
// rasterizer threads of its own. llvmpipe cannot cancel work it has started, and a context shares its
// screen's rasterizer queue, so a test frame drawn in the window's context (or one sharing it) held
// every later frame behind a looping shader; on its own screen it holds nothing: measured here, the
// window drew 1280x720 frames in at most 19 ms while such a test frame ran for 4 s. The frame loop keeps
// drawing with the last good program and takes the verdict when it comes (Renderer::settleProgramTrials).
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "geometry/mesh_data.h"
#include "gl/shader_program.h"
#include "platform/gl_context.h"
#include "render/program_cache.h"
#include "scene/scene.h"

namespace sp {

// One program to try, with everything the worker's context needs (it shares no object with the
// window's): the stages' text, the scene whose uniforms it draws with, and the object it stands for.
struct TrialRequest {
    uint64_t id = 0;
    std::string key;  // the variant's: a request not yet started is dropped for a newer one of the same key
    std::vector<gl::StageSource> stages;
    std::string name;  // the variant's name, for the driver's messages
    std::string text;  // every stage's text: a custom program's `// ui:` annotations
    bool custom = false;
    Scene scene;
    size_t object = 0;          // drawn with a stand-in of its mesh (trialStandIn)
    double frame_pixels = 0.0;  // the window's frame, for the projection of the test frame's time
};

// The mesh a test frame draws for an object: its built-in at a resolution of at most 32 (the test frame
// is 64x64), the sphere for a model file (its data lives in the window's context only).
MeshData trialStandIn(const MeshSettings& mesh);

class TrialWorker {
public:
    using ContextFactory = std::function<std::unique_ptr<GlContext>()>;
    // Starts the thread, which makes its context with `make` (on that thread) and tries each request
    // under a limit of `seconds`; `wake` is called on the worker's thread after each verdict.
    TrialWorker(ContextFactory make, double seconds, std::function<void()> wake);
    // Waits a moment for the thread; a thread still waiting for a runaway test frame is left to end
    // with the process.
    ~TrialWorker();
    TrialWorker(const TrialWorker&) = delete;
    TrialWorker& operator=(const TrialWorker&) = delete;

    // Waits for the worker's context; false (with the reason) when it could not be made.
    bool usable(std::string* why = nullptr);
    // Queues a request; one of the same key still waiting in the queue is dropped (its text is stale).
    void submit(TrialRequest request);
    // Waits up to `seconds` for the verdict on `id`, which then is not returned by take().
    std::optional<TrialVerdict> wait(uint64_t id, double seconds);
    // The verdicts that came since the last call.
    std::vector<TrialVerdict> take();
    // take(), waiting until at least one verdict is there or `deadline` passes.
    std::vector<TrialVerdict> waitUntil(std::chrono::steady_clock::time_point deadline);

private:
    std::shared_ptr<struct TrialWorkerState> shared_;  // the thread holds its own share
};

}  // namespace sp
