// Fuzz target: the model import wrapper (assimp from memory, then our
// collection of meshes, nodes, faces and normals). The first byte picks the
// format hint; the rest is the file. In the program this runs in the
// budgeted child process (io/model_import_sandbox.cpp); here it runs in
// process, so that the fuzzer sees its coverage, under libFuzzer's own
// -rss_limit_mb and -malloc_limit_mb.
#include <cstddef>
#include <cstdint>
#include <string>

#include "io/model_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    static const char* kHints[] = {"obj", "ply", "stl", "off", "gltf", "glb", "fbx", "dae", "3ds", "raw", "x", "ac"};
    if (size < 1) return 0;
    const char* hint = kHints[data[0] % (sizeof kHints / sizeof kHints[0])];
    const std::string bytes(reinterpret_cast<const char*>(data + 1), size - 1);
    try {
        sp::importModelFromMemory(bytes, hint, std::string("fuzz.") + hint);
    } catch (const sp::AssetError&) {
    } catch (const std::exception&) {
        // assimp's own exceptions that escape it (std::bad_alloc under -malloc_limit_mb) are refusals too.
    }
    return 0;
}
