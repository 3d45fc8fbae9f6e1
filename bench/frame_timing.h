// Shared by the per-frame benchmarks: prepare a scene, draw it once untimed
// (a program's first draw includes Mesa's code generation), then time one
// frame per iteration, each waited for with glFinish (on llvmpipe the work is
// the rasterizer threads' CPU time; benchmarks use real time).
#pragma once

#include <benchmark/benchmark.h>

#include <epoxy/gl.h>

#include "io/resource_paths.h"
#include "platform/egl_context.h"
#include "render/offscreen_target.h"
#include "render/renderer.h"

namespace sp {

// What every per-frame benchmark holds: an EGL context, the project's folders, a renderer reading them
// and a single-sampled target of the benchmark's size.
struct RenderFixture {
    EglContext context;
    ResourceDirs dirs = findResourceDirs();
    Renderer renderer{{dirs.shaders, dirs.assets}};
    OffscreenTarget target;
    RenderFixture(int width, int height) : target(width, height, 0) {}
};

// Returns false (and marks the benchmark skipped) when the scene does not prepare.
inline bool timeFrames(benchmark::State& state, Renderer& renderer, const OffscreenTarget& target, const Scene& scene) {
    if (!renderer.prepare(scene, "").ok()) {
        state.SkipWithError("prepare failed");
        return false;
    }
    const FrameInput frame{target.width(), target.height(), 0.0, 0};
    target.bind();
    renderer.draw(scene, frame);
    glFinish();
    for (auto _ : state) {
        target.bind();
        renderer.draw(scene, frame);
        glFinish();
    }
    return true;
}

}  // namespace sp
