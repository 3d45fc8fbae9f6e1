// Per-frame cost of texturing features, headless at 1280x720 (issue #5):
// each parallax mode at 8, 32 and 128 steps, and anisotropy 1 vs 16.
//
// The scene is a plane seen from above at 45 degrees, filling the whole
// frame, with the bricks' diffuse, normal and height maps, uv_scale 8, one
// light, Phong shading. Each iteration draws one frame into the offscreen
// target and waits for it (glFinish): on llvmpipe that is the rasterizer's
// and fragment shaders' CPU time. Programs are built before timing starts.
//   bench/texture_bench.sh  (runs this with repetitions and writes the table)
#include <benchmark/benchmark.h>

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

Scene benchScene() {
    Scene s = loadPresetFromString(R"(
[mesh]
source = "plane"
resolution = 4
[transform]
scale = [6, 1, 6]
[camera]
position = [0, 2, 2]
target = [0, 0, 0]
[material]
color = [1, 1, 1]
[texture]
diffuse = "bricks"
normal = "bricks"
height = "bricks"
uv_scale = [8, 8]
[normal_map]
enabled = true
[parallax]
height_scale = 0.05
)", "texture_bench.toml");
    s.output.width = kWidth;
    s.output.height = kHeight;
    return s;
}

struct Fixture : RenderFixture {
    Fixture() : RenderFixture(kWidth, kHeight) {}
};

Fixture& fixture() {
    static Fixture f;
    return f;
}

void drawFrames(benchmark::State& state, const Scene& scene) {
    Fixture& f = fixture();
    if (timeFrames(state, f.renderer, f.target, scene)) state.SetLabel(f.renderer.stats().program);
}

void BM_Parallax(benchmark::State& state) {
    Scene s = benchScene();
    s.objects[0].parallax.mode = ParallaxMode(state.range(0));
    s.objects[0].parallax.steps = int(state.range(1));
    drawFrames(state, s);
}

void BM_Anisotropy(benchmark::State& state) {
    Scene s = benchScene();
    s.objects[0].texture.normal = s.objects[0].texture.height = "";
    s.objects[0].texture.diffuse = "checker";
    s.objects[0].texture.uv_scale = {40.0f, 40.0f};
    s.objects[0].texture.anisotropy = float(state.range(0));
    drawFrames(state, s);
}

BENCHMARK(BM_Parallax)
    ->ArgNames({"mode", "steps"})
    ->Args({0, 0})
    ->Args({1, 0})
    ->Args({2, 8})->Args({2, 32})->Args({2, 128})
    ->Args({3, 8})->Args({3, 32})->Args({3, 128})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()  // llvmpipe's threads do the work while this one waits in glFinish
    ->MinTime(1.0);
BENCHMARK(BM_Anisotropy)
    ->ArgName("anisotropy")
    ->Arg(1)
    ->Arg(16)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(1.0);

}  // namespace
}  // namespace sp

BENCHMARK_MAIN();
