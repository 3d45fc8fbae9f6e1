// Model files through assimp: triangulated, node transforms applied, every
// mesh of the file merged into one MeshData, its triangles grouped by
// material (MeshData::parts) and the file's materials read (scene/file_material.h). Faces that are lines or points
// are kept apart so that a file of only those still draws something.
//
// Model files are hostile input, and assimp is large C++ that trusts them:
// loadModelFile imports in a child process under a memory budget
// (RLIMIT_DATA: the child's heap may grow by at most `memory_bytes`) and a
// time budget (the parent kills it at the deadline), so a runaway allocation
// (invalid/OutOfMemory.off asks for 16 GB), an endless loop or a crash inside
// the importer is a refusal with a clear message, never the end of the
// program. docs/reliability.md has the design.
#pragma once

#include <cstddef>
#include <functional>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/file_identity.h"
#include "geometry/mesh_data.h"
#include "io/asset_error.h"
#include "io/load_progress.h"
#include "scene/file_material.h"

namespace sp {

// An image inside the model file (a .glb's, a data URI's): what
// FileMaterial's "*N" names. Compressed (PNG, JPEG: `height` 0, `bytes` the
// file) or raw RGBA8 texels, top row first.
struct EmbeddedImage {
    std::string bytes;
    int width = 0, height = 0;
    bool operator==(const EmbeddedImage&) const = default;
};

// Which attributes the file itself gave (every mesh of it), for the mesh inspector.
struct MeshOrigin {
    bool normals = false, uvs = false, colors = false;
    bool operator==(const MeshOrigin&) const = default;
};

// Seconds each phase of a load took (the mesh inspector): the import (read and parse, in the sandbox
// child, with the transfer back), welding / normals / fitting, tangents, and the GPU upload.
struct LoadPhases {
    double import = 0.0, normals = 0.0, tangents = 0.0, upload = 0.0;
};

struct LoadedModel {
    MeshData mesh;                        // mesh.parts index `materials`
    std::vector<FileMaterial> materials;  // empty when the file has none of its own
    std::vector<EmbeddedImage> images;
    std::vector<std::string> warnings;  // what was skipped or repaired, for the user
    bool tangents = false;              // whether Vertex::tangent holds them (io/mesh_source.h)
    // The other files the import read (an OBJ's MTL, a glTF's .bin): live reload watches them too.
    std::vector<std::string> dependencies;
    MeshOrigin origin;
    LoadPhases phases;
    MeshFit fit;  // what [mesh] fit applied (identity when off)
};

// What one import may cost: --model-memory-limit and --model-time-limit.
struct ModelImportLimits {
    size_t memory_bytes = size_t(2) << 30;  // 2 GiB
    double seconds = 30.0;
    // Not an import's but the whole scene's: its textures and meshes (--scene-memory-limit,
    // render/scene_memory.h). Here because it travels with these from the command line to the renderer.
    size_t scene_memory_bytes = size_t(1) << 30;
};

// Throws AssetError when the file cannot be read, holds nothing drawable, or
// its import exceeds `limits`, crashes or fails. With `progress`, the child's
// read and import progress is set there as it arrives, and a set `cancel`
// ends the child and throws LoadCancelled.
LoadedModel loadModelFile(const std::string& path, const ModelImportLimits& limits = {},
                          LoadProgress* progress = nullptr);

// The child process: with a program set (the playground sets its own
// executable, /proc/self/exe), loadModelFile starts it with posix_spawn as
// `program --import-child FD MEMORY SECONDS PATH`, which answers through
// runImportChild; without one it forks (tests, fuzzers). A spawned child does
// not copy the caller's page tables: forking the window's process made the
// next frame 50 ms slower (copy-on-write faults in the GL driver).
constexpr const char* kImportChildFlag = "--import-child";
void useImportChildProgram(const std::string& executable);
bool isImportChildInvocation(int argc, char** argv);
// Runs the import and writes the reply to FD, then exits; returns 2 only on bad arguments.
int runImportChild(int argc, char** argv);

// What an importer reports as it goes: the phase and how far into it (0..1, -1 unknown).
using ImportProgress = std::function<void(LoadPhase, float)>;

// The import itself, in this process, without budgets: for the sandbox's
// child and for the fuzzer. Throws AssetError.
LoadedModel importModelInProcess(const std::string& path, const ImportProgress& progress = {});
// assimp's import of any format it reads, OBJ and PLY included (the tests compare our readers with it).
LoadedModel importModelWithAssimp(const std::string& path, const ImportProgress& progress = {});
// The same from bytes in memory (`hint`: the format's file extension, "obj").
LoadedModel importModelFromMemory(const std::string& bytes, const std::string& hint, const std::string& name);

// Shared by the importers (assimp's, io/obj_reader.h):
// A texture a material names, as the file wrote it, to a path: '\' read as '/' (MTL files from Windows
// write `map_Kd .\tex.jpg`), %XX decoded (glTF URIs), relative to the model's folder `dir`; then its bare
// name in that folder; never a file outside the folder (after `..` and links). A file found nowhere keeps the
// path it would have beside the model: the texture set shows the checker there and says so.
std::string resolveModelTexture(const std::string& written, const std::filesystem::path& dir);
// The folder of a model file ("." for a bare name), and whether `file` lies in it or below once `..`
// and links are resolved: every file a model names (buffers, images, material libraries) must.
std::string modelFolder(const std::string& model);
bool insideModelFolder(const std::string& file, const FileIdentity& folder);
// The warnings every import ends with (faces skipped, zero-area triangles, only lines and points), and
// the refusal of a file with nothing to draw (throws AssetError).
void summarizeModel(LoadedModel& model, size_t skipped_faces, size_t degenerate_faces, const std::string& path);

// "2G", "512M", "64K", "2GiB" (powers of 1024), or a plain number of MiB ("2048") -> bytes;
// throws std::invalid_argument.
size_t parseByteSize(const std::string& text);

}  // namespace sp
