// Model files through assimp: triangulated, node transforms applied, every
// mesh of the file merged into one MeshData. Faces that are lines or points
// are kept apart so that a file of only those still draws something.
//
// Model files are hostile input, and assimp is large C++ that trusts them:
// loadModelFile imports in a child process (fork) under a memory budget
// (RLIMIT_DATA: the child's heap may grow by at most `memory_bytes`) and a
// time budget (the parent kills it at the deadline), so a runaway allocation
// (invalid/OutOfMemory.off asks for 16 GB), an endless loop or a crash inside
// the importer is a refusal with a clear message, never the end of the
// program. docs/reliability.md has the design.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "geometry/mesh_data.h"
#include "io/asset_error.h"

namespace sp {

struct LoadedModel {
    MeshData mesh;
    std::vector<std::string> warnings;  // what was skipped or repaired, for the user
};

// What one import may cost: --model-memory-limit and --model-time-limit.
struct ModelImportLimits {
    size_t memory_bytes = size_t(2) << 30;  // 2 GiB
    double seconds = 30.0;
};

// Throws AssetError when the file cannot be read, holds nothing drawable, or
// its import exceeds `limits`, crashes or fails.
LoadedModel loadModelFile(const std::string& path, const ModelImportLimits& limits = {});

// The import itself, in this process, without budgets: for the sandbox's
// child and for the fuzzer. Throws AssetError.
LoadedModel importModelInProcess(const std::string& path);
// The same from bytes in memory (`hint`: the format's file extension, "obj").
LoadedModel importModelFromMemory(const std::string& bytes, const std::string& hint, const std::string& name);

// "2G", "512M", "64K", "2GiB" (powers of 1024), or a plain number of MiB ("2048") -> bytes;
// throws std::invalid_argument.
size_t parseByteSize(const std::string& text);

}  // namespace sp
