// Scenes of several objects, headless at 1280x720 (issue #10):
//   - 64 objects of 2,048 triangles (spheres of resolution 32) against one
//     merged mesh of the same 131,072 triangles;
//   - 1,000 instances of the 1,024-triangle tree (assets/models/tree.obj),
//     one instanced draw call, against one merged mesh of the same 1,024,000;
//   - the CPU time of Renderer::draw() (submitting, no glFinish) for 1 to
//     1,000 instances of a one-triangle mesh into an 8x8 target: what the
//     application spends per frame, apart from the driver's shading;
//   - a click: Renderer::pick() (the ID buffer at one pixel) on the 64 objects.
// The merged meshes are written as binary PLY files into a temporary folder
// and loaded like any model file. Each frame iteration draws into the
// offscreen target and waits (glFinish): on llvmpipe that is the vertex,
// raster and fragment work on the CPU. Programs are built before timing.
//   bench/objects_bench.sh  (runs this with repetitions and writes the table)
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <epoxy/gl.h>

#include "frame_timing.h"
#include "geometry/builtin_meshes.h"
#include "io/mesh_source.h"
#include "io/resource_paths.h"
#include "platform/allocator_tuning.h"
#include "platform/egl_context.h"
#include "render/offscreen_target.h"
#include "render/renderer.h"
#include "scene/preset.h"

namespace sp {
namespace {

namespace fs = std::filesystem;
constexpr int kWidth = 1280, kHeight = 720;

struct Fixture : RenderFixture {
    Fixture() : RenderFixture(kWidth, kHeight) {}
    OffscreenTarget tiny{8, 8, 0};
    std::string tmp = [] {
        char pattern[] = "/tmp/objects_bench.XXXXXX";
        const char* d = mkdtemp(pattern);
        return std::string(d ? d : "/tmp");
    }();
    ~Fixture() {
        std::error_code ec;
        fs::remove_all(tmp, ec);
    }
};

Fixture& fixture() {
    static Fixture f;
    return f;
}

// Copies of `mesh` at `offsets`, as one mesh, written as a binary PLY with normals.
std::string writeMerged(const std::string& path, const MeshData& mesh, const std::vector<glm::vec3>& offsets) {
    std::ofstream out(path, std::ios::binary);
    const size_t nv = mesh.vertices.size() * offsets.size(), nf = mesh.triangleCount() * offsets.size();
    out << "ply\nformat binary_little_endian 1.0\nelement vertex " << nv
        << "\nproperty float x\nproperty float y\nproperty float z\nproperty float nx\nproperty float ny\nproperty float nz\n"
        << "element face " << nf << "\nproperty list uchar int vertex_indices\nend_header\n";
    for (const glm::vec3& o : offsets)
        for (const Vertex& v : mesh.vertices) {
            const float f[6] = {v.position.x + o.x, v.position.y + o.y, v.position.z + o.z, v.normal.x, v.normal.y, v.normal.z};
            out.write(reinterpret_cast<const char*>(f), sizeof f);
        }
    for (size_t c = 0; c < offsets.size(); ++c)
        for (size_t t = 0; t < mesh.indices.size(); t += 3) {
            const unsigned char three = 3;
            out.write(reinterpret_cast<const char*>(&three), 1);
            for (int k = 0; k < 3; ++k) {
                const int32_t i = int32_t(c * mesh.vertices.size() + mesh.indices[t + size_t(k)]);
                out.write(reinterpret_cast<const char*>(&i), 4);
            }
        }
    return path;
}

Scene baseScene(const char* camera) {
    Scene s = loadPresetFromString(camera, "objects_bench.toml");
    s.objects.clear();
    return s;
}

SceneObject object(const std::string& source, const glm::vec3& at = glm::vec3(0.0f), float scale = 1.0f) {
    SceneObject o;
    o.mesh.source = source;
    o.mesh.fit = false;
    o.mesh.fit_given = true;
    o.mesh.resolution = 32;
    o.transform.translate = {at.x, at.y, at.z};
    o.transform.scale = {scale, scale, scale};
    return o;
}

const char* kGridCamera = "[camera]\nposition = [0, 0, 15]\nfov_y = 45\n[[lights]]\nposition = [5, 5, 10]\n";
const char* kForestCamera = "[camera]\nposition = [0, 14, 34]\nfov_y = 45\n[[lights]]\nposition = [20, 40, 30]\n";

// The 8x8 grid of spheres (radius 0.5, 1.2 apart) and the tree grid (40 x 25, 2 apart).
std::vector<glm::vec3> gridOffsets() {
    std::vector<glm::vec3> o;
    for (int j = 0; j < 8; ++j)
        for (int i = 0; i < 8; ++i) o.push_back({(float(i) - 3.5f) * 1.2f, (float(j) - 3.5f) * 1.2f, 0.0f});
    return o;
}
std::vector<glm::vec3> forestOffsets() {
    std::vector<glm::vec3> o;
    for (int k = 0; k < 25; ++k)
        for (int i = 0; i < 40; ++i) o.push_back({(float(i) - 19.5f) * 2.0f, 0.0f, (float(k) - 12.0f) * 2.0f});
    return o;
}

void drawFrames(benchmark::State& state, const Scene& scene) {
    Fixture& f = fixture();
    if (!timeFrames(state, f.renderer, f.target, scene)) return;
    size_t triangles = 0;
    for (size_t i = 0; i < scene.objects.size(); ++i)
        triangles += f.renderer.stats(i).triangles * size_t(scene.objects[i].instances.total());
    state.counters["triangles"] = double(triangles);
    state.counters["objects"] = double(scene.objects.size());
}

void BM_SixtyFourObjects(benchmark::State& state) {
    Scene s = baseScene(kGridCamera);
    for (const glm::vec3& o : gridOffsets()) s.objects.push_back(object("sphere", o, 0.5f));
    drawFrames(state, s);
}

void BM_SixtyFourMerged(benchmark::State& state) {
    MeshData sphere = *makeBuiltinMesh("sphere", 32);
    for (Vertex& v : sphere.vertices) v.position *= 0.5f;
    const std::string path = writeMerged(fixture().tmp + "/spheres64.ply", sphere, gridOffsets());
    Scene s = baseScene(kGridCamera);
    s.objects.push_back(object(path));
    drawFrames(state, s);
}

MeshData treeMesh() {
    std::vector<std::string> warnings;
    MeshSettings m;
    m.source = fixture().dirs.assets + "/models/tree.obj";
    m.fit = false;
    m.fit_given = true;
    return loadSceneMesh(m, "", fixture().dirs.assets, warnings, false).mesh;
}

void BM_ThousandInstances(benchmark::State& state) {
    Scene s = baseScene(kForestCamera);
    SceneObject trees = object("models/tree.obj");
    trees.instances.count = {40, 1, 25};
    trees.instances.spacing = {2.0f, 1.0f, 2.0f};
    s.objects.push_back(trees);
    drawFrames(state, s);
}

void BM_ThousandMerged(benchmark::State& state) {
    // The instances' grid is centred on the object: offsets (i - 19.5) 2 and (k - 12) 2.
    const std::string path = writeMerged(fixture().tmp + "/forest.ply", treeMesh(), forestOffsets());
    Scene s = baseScene(kForestCamera);
    s.objects.push_back(object(path));
    drawFrames(state, s);
}

// What the application spends submitting one frame of N instances: draw() without waiting,
// a one-triangle mesh into an 8x8 target so that the driver's shading is negligible.
void BM_SubmitInstances(benchmark::State& state) {
    Fixture& f = fixture();
    Scene s = baseScene(kGridCamera);
    SceneObject tri = object("triangle");
    const int n = int(state.range(0));
    tri.instances.count = {n, 1, 1};
    tri.instances.spacing = {0.01f, 0.0f, 0.0f};
    s.objects.push_back(tri);
    if (!f.renderer.prepare(s, "").ok()) {
        state.SkipWithError("prepare failed");
        return;
    }
    FrameInput frame{8, 8, 0.0, 0};
    f.tiny.bind();
    f.renderer.draw(s, frame);
    glFinish();
    for (auto _ : state) {
        f.tiny.bind();
        f.renderer.draw(s, frame);
        state.PauseTiming();
        glFinish();
        state.ResumeTiming();
    }
    state.counters["instances"] = n;
    state.counters["draw_calls"] = f.renderer.drawCalls();
}

void BM_PickSixtyFour(benchmark::State& state) {
    Fixture& f = fixture();
    Scene s = baseScene(kGridCamera);
    for (const glm::vec3& o : gridOffsets()) s.objects.push_back(object("sphere", o, 0.5f));
    if (!f.renderer.prepare(s, "").ok()) {
        state.SkipWithError("prepare failed");
        return;
    }
    FrameInput frame{kWidth, kHeight, 0.0, 0};
    f.target.bind();
    (void)f.renderer.pick(s, frame, kWidth / 2 + 40, kHeight / 2 + 40);  // builds the ID program
    int hit = -1;
    for (auto _ : state) {
        f.target.bind();
        hit = f.renderer.pick(s, frame, kWidth / 2 + 40, kHeight / 2 + 40).object;
    }
    state.counters["picked"] = hit;
}

BENCHMARK(BM_SixtyFourObjects)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0);
BENCHMARK(BM_SixtyFourMerged)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0);
BENCHMARK(BM_ThousandInstances)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
BENCHMARK(BM_ThousandMerged)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
BENCHMARK(BM_SubmitInstances)->ArgName("instances")->Arg(1)->Arg(10)->Arg(100)->Arg(1000)
    ->Unit(benchmark::kMicrosecond)->MinTime(0.5);
BENCHMARK(BM_PickSixtyFour)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0);

}  // namespace
}  // namespace sp

// As the playground does first thing (platform/allocator_tuning.h); SP_BENCH_DEFAULT_MALLOC=1
// measures without it, to show what it changes.
int main(int argc, char** argv) {
    if (!std::getenv("SP_BENCH_DEFAULT_MALLOC")) sp::tuneAllocatorForSoftwareGl();
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
