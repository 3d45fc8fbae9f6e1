#include "render/trial_worker.h"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <map>
#include <mutex>
#include <thread>

#include <epoxy/gl.h>

#include "geometry/builtin_meshes.h"
#include "render/gpu_mesh.h"
#include "render/object_uniforms.h"
#include "render/program_trial.h"

namespace sp {

struct TrialWorkerState {
    std::mutex mutex;
    std::condition_variable changed;
    std::deque<TrialRequest> queue;
    std::vector<TrialVerdict> verdicts;
    bool ready = false, failed = false, stop = false, exited = false;
    std::string failure;
};

MeshData trialStandIn(const MeshSettings& mesh) {
    if (std::optional<MeshData> builtin = makeBuiltinMesh(mesh.source, std::min(mesh.resolution, 32)))
        return std::move(*builtin);
    return makeSphere(32);
}

namespace {

// The worker's GL side: its programs are built from the request's text; stand-in meshes by [mesh] keys.
class TrialContext {
public:
    explicit TrialContext(double seconds) { trial_.enable(seconds); }

    std::optional<std::string> tryProgram(const TrialRequest& r) {
        gl::BuildResult built = gl::buildProgram(r.stages, r.name);
        // The window's context built this text: a failure here is this context's, not the program's.
        if (!built.program || r.object >= r.scene.objects.size()) return std::nullopt;
        CachedProgram program(std::move(*built.program));
        if (r.custom) program.custom_uniforms = customUniformsOf(program.id(), r.text);
        const SceneObject& object = r.scene.objects[r.object];
        const GpuMesh& mesh = standIn(object.mesh);
        trial_.setFramePixels(r.frame_pixels);
        return trial_.run([&] {
            glUseProgram(program.id());
            setObjectUniforms(program, r.scene, object, FrameInput{ProgramTrial::kSize, ProgramTrial::kSize, 0.0, 0});
            mesh.drawTriangles();
            glUseProgram(0);
            glBindVertexArray(0);
        });
    }

private:
    const GpuMesh& standIn(const MeshSettings& settings) {
        const std::string key = settings.source + "@" + std::to_string(settings.resolution);
        auto it = meshes_.find(key);
        if (it == meshes_.end()) it = meshes_.emplace(key, std::make_unique<GpuMesh>(trialStandIn(settings))).first;
        return *it->second;
    }

    ProgramTrial trial_;
    std::map<std::string, std::unique_ptr<GpuMesh>> meshes_;
};

// The next request to try, in the order they came; false when told to stop.
bool nextRequest(TrialWorkerState& shared, TrialRequest& out) {
    std::unique_lock<std::mutex> lock(shared.mutex);
    shared.changed.wait(lock, [&] { return shared.stop || !shared.queue.empty(); });
    if (shared.stop) return false;
    out = std::move(shared.queue.front());
    shared.queue.pop_front();
    return true;
}

void serve(const std::shared_ptr<TrialWorkerState>& shared, double seconds, const std::function<void()>& wake) {
    TrialContext context(seconds);
    TrialRequest request;
    while (nextRequest(*shared, request)) {
        TrialVerdict verdict{request.id, context.tryProgram(request)};
        {
            std::lock_guard<std::mutex> lock(shared->mutex);
            shared->verdicts.push_back(std::move(verdict));
            if (shared->stop) break;
        }
        shared->changed.notify_all();
        if (wake) wake();
        // A test frame that did not finish still runs on this context's rasterizer: wait for it here, off
        // the frame loop, so that the next program's trial is not charged with its time.
        glFinish();
    }
}

void run(std::shared_ptr<TrialWorkerState> shared, const TrialWorker::ContextFactory& make, double seconds,
         std::function<void()> wake) {
    std::unique_ptr<GlContext> context;
    try {
        context = make();
    } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lock(shared->mutex);
        shared->failed = true;
        shared->failure = e.what();
    }
    {
        std::lock_guard<std::mutex> lock(shared->mutex);
        shared->ready = true;
    }
    shared->changed.notify_all();
    if (context) serve(shared, seconds, wake);  // its GL objects go before the context
    context.reset();
    std::lock_guard<std::mutex> lock(shared->mutex);
    shared->exited = true;
    shared->changed.notify_all();
}

}  // namespace


TrialWorker::TrialWorker(ContextFactory make, double seconds, std::function<void()> wake)
    : shared_(std::make_shared<TrialWorkerState>()) {
    std::thread(run, shared_, std::move(make), seconds, std::move(wake)).detach();
}

TrialWorker::~TrialWorker() {
    std::unique_lock<std::mutex> lock(shared_->mutex);
    shared_->stop = true;
    shared_->changed.notify_all();
    // An idle worker ends at once; one waiting out a runaway test frame may take minutes on llvmpipe,
    // and then ends with the process (it holds its own share of this state).
    shared_->changed.wait_for(lock, std::chrono::seconds(3), [&] { return shared_->exited; });
}

bool TrialWorker::usable(std::string* why) {
    std::unique_lock<std::mutex> lock(shared_->mutex);
    shared_->changed.wait(lock, [&] { return shared_->ready; });
    if (why) *why = shared_->failure;
    return !shared_->failed;
}

void TrialWorker::submit(TrialRequest request) {
    {
        std::lock_guard<std::mutex> lock(shared_->mutex);
        std::deque<TrialRequest>& q = shared_->queue;
        q.erase(std::remove_if(q.begin(), q.end(), [&](const TrialRequest& r) { return r.key == request.key; }), q.end());
        q.push_back(std::move(request));
    }
    shared_->changed.notify_all();
}

std::optional<TrialVerdict> TrialWorker::wait(uint64_t id, double seconds) {
    std::unique_lock<std::mutex> lock(shared_->mutex);
    auto mine = [&] {
        return std::find_if(shared_->verdicts.begin(), shared_->verdicts.end(), [&](const TrialVerdict& v) { return v.id == id; });
    };
    if (!shared_->changed.wait_for(lock, std::chrono::duration<double>(seconds), [&] { return mine() != shared_->verdicts.end(); }))
        return std::nullopt;
    auto it = mine();
    TrialVerdict verdict = std::move(*it);
    shared_->verdicts.erase(it);
    return verdict;
}

std::vector<TrialVerdict> TrialWorker::waitUntil(std::chrono::steady_clock::time_point deadline) {
    std::unique_lock<std::mutex> lock(shared_->mutex);
    shared_->changed.wait_until(lock, deadline, [&] { return !shared_->verdicts.empty(); });
    return std::exchange(shared_->verdicts, {});
}

std::vector<TrialVerdict> TrialWorker::take() {
    std::lock_guard<std::mutex> lock(shared_->mutex);
    return std::exchange(shared_->verdicts, {});
}

}  // namespace sp
