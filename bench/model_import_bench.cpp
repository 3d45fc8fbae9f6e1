// What the model import's child process costs (issue #9): the same files
// imported in process and through loadModelFile's budgeted child (fork, pipe,
// the mesh copied back). A small model (the shipped cube) and a generated OBJ
// of 200,000 triangles. bench/model_import_bench.sh runs it.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "io/model_loader.h"

namespace {

const std::string kCube = std::string(SP_SOURCE_DIR) + "/assets/models/cube_with_normals.obj";

const std::string& bigObj() {
    static const std::string path = [] {
        std::string p = "/tmp/sp-model-import-bench.obj";
        std::ofstream obj(p);
        // A 300 x 334 grid: about 100,000 vertices and 200,000 triangles.
        const int w = 300, h = 334;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) obj << "v " << x * 0.01 << " " << y * 0.01 << " " << ((x * y) % 7) * 0.001 << "\n";
        for (int y = 0; y + 1 < h; ++y)
            for (int x = 0; x + 1 < w; ++x) {
                const int a = y * w + x + 1, b = a + 1, c = a + w, d = c + 1;
                obj << "f " << a << " " << b << " " << d << "\nf " << a << " " << d << " " << c << "\n";
            }
        return p;
    }();
    return path;
}

void InProcess(benchmark::State& state, const std::string& path) {
    for (auto _ : state) benchmark::DoNotOptimize(sp::importModelInProcess(path).mesh.vertices.size());
}
void Sandboxed(benchmark::State& state, const std::string& path) {
    for (auto _ : state) benchmark::DoNotOptimize(sp::loadModelFile(path).mesh.vertices.size());
}

}  // namespace

BENCHMARK_CAPTURE(InProcess, cube, kCube)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Sandboxed, cube, kCube)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(InProcess, grid_200k_triangles, bigObj())->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Sandboxed, grid_200k_triangles, bigObj())->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
