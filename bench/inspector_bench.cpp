// The pixel inspector and the split view, headless at 1280x720 (issue #12):
//   - BM_Frame: one frame of a shipped preset (draw + glFinish);
//   - BM_Probe: Renderer::probe at the centre pixel, the fast way (the 2x2 target under a moved
//     viewport), given the frame's pixel so it is checked as the window and --probe check it;
//   - BM_ProbeExact: the same probe the exact way (a target of the frame's size), what a probe that
//     disagrees with the frame costs;
//   - BM_SplitFrame: one split frame, the left half scissored with the preset, the right half with
//     shading.model = gouraud (each half's prepare() included, as the window and --split do it).
// Programs are built before timing (one untimed run of each).
//   bench/inspector_bench.sh  (runs this with repetitions and writes the table)
#include <benchmark/benchmark.h>

#include <array>
#include <string>

#include <epoxy/gl.h>

#include "frame_timing.h"
#include "io/resource_paths.h"
#include "platform/egl_context.h"
#include "render/offscreen_target.h"
#include "render/renderer.h"
#include "scene/preset.h"

namespace sp {
namespace {

constexpr int kWidth = 1280, kHeight = 720;
const char* kPresets[] = {"default", "two_lights", "bricks_normal_mapped", "forest_instances"};

struct Fixture : RenderFixture {
    Fixture() : RenderFixture(kWidth, kHeight) {}
};

Fixture& fixture() {
    static Fixture f;
    return f;
}

Scene preset(int i, const std::vector<Override>& overrides = {}) {
    Scene s = loadPresetFile(fixture().dirs.presets + "/" + kPresets[i] + ".toml", overrides);
    s.output.width = kWidth;
    s.output.height = kHeight;
    return s;
}

std::string presetDir() { return fixture().dirs.presets; }

void drawFrame(const Scene& scene) {
    Fixture& f = fixture();
    f.target.bind();
    f.renderer.draw(scene, FrameInput{kWidth, kHeight, 0.0, 0});
    glFinish();
}

std::array<int, 3> centrePixel() {
    unsigned char px[4] = {0, 0, 0, 0};
    glReadPixels(kWidth / 2, kHeight / 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    return {px[0], px[1], px[2]};
}

void BM_Frame(benchmark::State& state) {
    const Scene scene = preset(int(state.range(0)));
    fixture().renderer.prepare(scene, presetDir());
    drawFrame(scene);
    for (auto _ : state) drawFrame(scene);
    state.SetLabel(kPresets[state.range(0)]);
}

void probeBench(benchmark::State& state, bool exact) {
    Fixture& f = fixture();
    const Scene scene = preset(int(state.range(0)));
    f.renderer.prepare(scene, presetDir());
    drawFrame(scene);
    // The exact way is taken when the given pixel disagrees with the probe's: give it an impossible one.
    const std::array<int, 3> pixel = exact ? std::array<int, 3>{-9, -9, -9} : centrePixel();
    const FrameInput frame{kWidth, kHeight, 0.0, 0};
    f.renderer.probe(scene, frame, kWidth / 2, kHeight / 2, pixel);  // builds the probe variants
    bool slow = false;
    for (auto _ : state) {
        auto s = f.renderer.probe(scene, frame, kWidth / 2, kHeight / 2, pixel);
        glFinish();
        slow = s && s->exact;
    }
    state.SetLabel(std::string(kPresets[state.range(0)]) + (slow ? " (exact)" : ""));
}
void BM_Probe(benchmark::State& state) { probeBench(state, false); }
void BM_ProbeExact(benchmark::State& state) { probeBench(state, true); }

void BM_SplitFrame(benchmark::State& state) {
    Fixture& f = fixture();
    const Scene left = preset(int(state.range(0)));
    const Scene right = preset(int(state.range(0)), {parseOverride("shading.model=gouraud")});
    auto frame = [&] {
        f.target.bind();
        glEnable(GL_SCISSOR_TEST);
        for (int side = 0; side < 2; ++side) {
            f.renderer.prepare(side ? right : left, presetDir());
            glScissor(side ? kWidth / 2 : 0, 0, kWidth / 2, kHeight);
            f.renderer.draw(side ? right : left, FrameInput{kWidth, kHeight, 0.0, 0});
        }
        glDisable(GL_SCISSOR_TEST);
        glFinish();
    };
    frame();
    for (auto _ : state) frame();
    state.SetLabel(kPresets[state.range(0)]);
}

BENCHMARK(BM_Frame)->DenseRange(0, 3)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Probe)->DenseRange(0, 3)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ProbeExact)->Arg(0)->Arg(3)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_SplitFrame)->DenseRange(0, 3)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace sp

BENCHMARK_MAIN();
