// loadModelFile: the import in a child process under budgets (model_loader.h).
//
// Why a child and not a thread: a budgeted allocator cannot see what assimp
// allocates through its own containers, and a crash or an endless loop in a
// thread takes the whole program down or cannot be stopped. The child gets
// RLIMIT_DATA = its current data size + the budget, so an allocation past
// the budget fails inside the child (std::bad_alloc), and the parent kills it
// at the deadline. The mesh comes back over a pipe; the parent checks every
// size it reads against the same budget before allocating.
//
// How the child starts: the playground names its own executable
// (useImportChildProgram) and the child is that program started afresh with
// posix_spawn, which shares the parent's memory until the exec instead of
// copying its page tables. fork() marked every page of the window's process
// copy-on-write: the frame that started a load then spent 54.6 ms in
// swapBuffers (llvmpipe writing its own pages again, each a fault) against
// about 1 ms, and fork itself took 6 to 10 ms (docs/performance.md). Other
// callers (tests, fuzzers) have no such entry point and fork.
#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <new>
#include <optional>
#include <mutex>
#include <poll.h>
#include <sys/resource.h>
#include <unistd.h>

#include "core/bounded_read.h"
#include "core/subprocess.h"
#include "io/model_loader.h"


namespace sp {

size_t parseByteSize(const std::string& text) {
    size_t i = 0;
    unsigned long long v = 0;
    while (i < text.size() && text[i] >= '0' && text[i] <= '9') {
        if (v > (1ull << 50)) throw std::invalid_argument("too large: " + text);
        v = v * 10 + unsigned(text[i++] - '0');
    }
    if (i == 0) throw std::invalid_argument("expected a size such as 2G, 512M or 2048 (MiB), not '" + text + "'");
    std::string unit = text.substr(i);
    const bool plain = unit.empty();
    if (!unit.empty() && (unit.back() == 'B' || unit.back() == 'b')) unit.pop_back();
    if (!unit.empty() && (unit.back() == 'i')) unit.pop_back();
    unsigned shift = 0;
    if (plain) shift = 20;  // a plain number is MiB: nobody budgets an import by the byte
    else if (unit.empty()) shift = 0;  // "1B"
    else if (unit == "K" || unit == "k") shift = 10;
    else if (unit == "M" || unit == "m") shift = 20;
    else if (unit == "G" || unit == "g") shift = 30;
    else throw std::invalid_argument("unknown unit '" + unit + "' in '" + text + "' (use K, M or G)");
    if (v > (~0ull >> shift)) throw std::invalid_argument("too large: " + text);
    return size_t(v << shift);
}

namespace {

constexpr uint32_t kMagic = 0x53504d31;  // "SPM1"
enum : uint8_t { kOk = 0, kFailed = 1, kOutOfMemory = 2, kProgress = 3 };
constexpr size_t kMaxMessage = 64 * 1024;
constexpr uint32_t kMaxWarnings = 1000;

// The data segment's current size (VmData), the base the budget is added to.
size_t dataSegmentBytes() {
    std::ifstream in("/proc/self/status");
    std::string line;
    while (std::getline(in, line))
        if (line.rfind("VmData:", 0) == 0) return size_t(std::strtoull(line.c_str() + 7, nullptr, 10)) * 1024;
    return 0;
}

// ---- child side: write everything, then _exit (no destructors, no atexit of the parent's state).

struct Writer {
    int fd;
    bool ok = true;
    void bytes(const void* p, size_t n) {
        const char* c = static_cast<const char*>(p);
        while (ok && n > 0) {
            ssize_t w = ::write(fd, c, n);
            if (w < 0 && errno == EINTR) continue;
            if (w <= 0) {
                ok = false;
                return;
            }
            c += w;
            n -= size_t(w);
        }
    }
    template <class T>
    void value(const T& v) { bytes(&v, sizeof v); }
    void text(const std::string& s, size_t limit = kMaxMessage) {
        const uint32_t n = uint32_t(std::min(s.size(), limit));
        value(n);
        bytes(s.data(), n);
    }
    template <class T>
    void optional(const std::optional<T>& v) {
        value(uint8_t(v.has_value()));
        if (v) value(*v);
    }
    void material(const FileMaterial& m) {
        text(m.name);
        optional(m.color);
        optional(m.ambient);
        optional(m.specular);
        optional(m.shininess);
        optional(m.normal_strength);
        text(m.diffuse_map);
        text(m.normal_map);
        text(m.specular_map);
    }
    template <class T>
    void array(const std::vector<T>& v) {
        value(uint64_t(v.size()));
        bytes(v.data(), v.size() * sizeof(T));
    }
};

bool g_out_of_memory = false;

// What the child wrote to stderr (it is a pipe to the parent), at most 64 KiB, read once it has
// ended. Under AddressSanitizer an operator new refused by RLIMIT_DATA ends the child with ASan's
// "out of memory" report instead of std::bad_alloc (allocator_may_return_null covers malloc only):
// the report says it was the budget. (Counting bytes with ASan's allocation hooks instead was tried:
// they run only after ASan has poisoned the shadow of the whole block, 2 GB and 10 s for
// OutOfMemory.off.)
std::string drain(int fd) {
    std::string out;
    char buf[4096];
    while (out.size() < kMaxMessage) {
        ssize_t n = ::read(fd, buf, sizeof buf);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) break;
        out.append(buf, size_t(n));
    }
    return out;
}

// The end of what a child that died wrote (a sanitizer's report, assimp's last message), for the
// error, after it: the error's first line stays the one that names the preset key.
std::string lastWords(const std::string& err) {
    std::string s = err;
    while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
    if (s.empty()) return {};
    if (s.size() > 600) s = "..." + s.substr(s.size() - 600);
    return "\n    the importer's last output: " + s;
}

bool reportsOutOfMemory(const std::string& err) {
    return err.find("out of memory") != std::string::npos || err.find("out-of-memory") != std::string::npos ||
           err.find("allocation-size-too-big") != std::string::npos;
}

[[noreturn]] void runChild(int fd, const std::string& path, const ModelImportLimits& limits, size_t base) {
    ::signal(SIGPIPE, SIG_DFL);  // a parent that stopped reading (cancel, deadline) ends the child
    // The budget: the heap may grow by memory_bytes from what the parent already had.
    rlimit data{base + limits.memory_bytes, base + limits.memory_bytes};
    ::setrlimit(RLIMIT_DATA, &data);
    // A second stop beside the parent's deadline, should the parent be gone.
    const rlim_t cpu = rlim_t(limits.seconds) + 5;
    rlimit cpu_limit{cpu, cpu + 1};
    ::setrlimit(RLIMIT_CPU, &cpu_limit);
    std::set_new_handler([] {
        g_out_of_memory = true;
        std::set_new_handler(nullptr);
        throw std::bad_alloc();
    });
    Writer w{fd};
    w.value(kMagic);
    // Progress frames before the reply, at most one per percent of a phase.
    int last_phase = -1;
    float last_fraction = -2.0f;
    const ImportProgress progress = [&](LoadPhase phase, float f) {
        if (int(phase) == last_phase && f >= 0.0f && f - last_fraction < 0.01f) return;
        if (int(phase) == last_phase && f < 0.0f && last_fraction < 0.0f) return;
        last_phase = int(phase);
        last_fraction = f;
        w.value(kProgress);
        w.value(uint8_t(phase));
        w.value(f);
    };
    try {
        LoadedModel m = importModelInProcess(path, progress);
        w.value(kOk);
        w.array(m.mesh.vertices);
        w.array(m.mesh.indices);
        w.array(m.mesh.line_indices);
        w.array(m.mesh.point_indices);
        w.array(m.mesh.parts);
        w.value(m.origin);
        w.value(uint32_t(std::min<size_t>(m.dependencies.size(), 256)));
        for (size_t i = 0; i < m.dependencies.size() && i < 256; ++i) w.text(m.dependencies[i]);
        w.value(uint32_t(m.materials.size()));
        for (const FileMaterial& fm : m.materials) w.material(fm);
        w.value(uint32_t(m.images.size()));
        for (const EmbeddedImage& img : m.images) {
            w.text(img.bytes, kMaxModelFileBytes);
            w.value(img.width);
            w.value(img.height);
        }
        const uint32_t n = uint32_t(std::min<size_t>(m.warnings.size(), kMaxWarnings));
        w.value(n);
        for (uint32_t i = 0; i < n; ++i) w.text(m.warnings[i]);
    } catch (const std::bad_alloc&) {
        w.value(kOutOfMemory);
    } catch (const AssetError& e) {
        // assimp turns a std::bad_alloc inside it into an error string.
        const bool oom = g_out_of_memory || std::strstr(e.what(), "bad_alloc") != nullptr;
        w.value(oom ? kOutOfMemory : kFailed);
        w.text(e.what());
    } catch (const std::exception& e) {
        w.value(g_out_of_memory ? kOutOfMemory : kFailed);
        w.text(path + ": cannot be loaded: " + e.what());
    }
    ::_exit(w.ok ? 0 : 3);
}

// ---- parent side: read with a deadline, budget every size before allocating.

struct Deadline {};

struct Cancelled {};

struct Reader {
    int fd;
    std::chrono::steady_clock::time_point deadline;
    const std::atomic<bool>* cancel = nullptr;
    void bytes(void* p, size_t n) {
        char* c = static_cast<char*>(p);
        while (n > 0) {
            const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
            if (left.count() <= 0) throw Deadline{};
            if (cancel && *cancel) throw Cancelled{};
            pollfd pfd{fd, POLLIN, 0};
            // Short waits: a cancel is heard within 50 ms.
            int r = ::poll(&pfd, 1, int(std::min<long long>(left.count(), cancel ? 50 : 1000)));
            if (r < 0 && errno == EINTR) continue;
            if (r < 0) throw std::runtime_error(std::strerror(errno));
            if (r == 0) continue;
            ssize_t got = ::read(fd, c, n);
            if (got < 0 && errno == EINTR) continue;
            if (got <= 0) throw std::runtime_error("the importer stopped before sending the whole mesh");
            c += got;
            n -= size_t(got);
        }
    }
    template <class T>
    T value() {
        T v{};
        bytes(&v, sizeof v);
        return v;
    }
    std::string text(size_t limit = kMaxMessage) {
        const uint32_t n = value<uint32_t>();
        if (n > limit) throw std::runtime_error("the importer sent a malformed reply");
        std::string s(n, '\0');
        bytes(s.data(), n);
        return s;
    }
    template <class T>
    void optional(std::optional<T>& v) {
        if (value<uint8_t>()) v = value<T>();
    }
    FileMaterial material() {
        FileMaterial m;
        m.name = text();
        optional(m.color);
        optional(m.ambient);
        optional(m.specular);
        optional(m.shininess);
        optional(m.normal_strength);
        m.diffuse_map = text();
        m.normal_map = text();
        m.specular_map = text();
        return m;
    }
    template <class T>
    void array(std::vector<T>& v, size_t& budget) {
        const uint64_t n = value<uint64_t>();
        if (n > budget / sizeof(T)) throw std::runtime_error("the mesh is larger than the memory budget");
        budget -= size_t(n) * sizeof(T);
        v.resize(size_t(n));
        bytes(v.data(), size_t(n) * sizeof(T));
    }
};

std::string secondsText(double s) {
    std::string t = std::to_string(s);
    t.erase(t.find_last_not_of('0') + 1);
    if (!t.empty() && t.back() == '.') t.pop_back();
    return t;
}

std::mutex g_program_mutex;
std::string g_program;  // the executable that answers kImportChildFlag; empty: fork

constexpr int kChildReplyFd = 3;  // where the spawned child finds the reply pipe

std::string limitText(double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

// Starts `program --import-child 3 MEMORY SECONDS PATH` with the reply pipe as
// fd 3 and stderr on `err_fd`; nullopt when no program is set or it cannot start.
std::optional<Subprocess> spawnChild(int reply_fd, int err_fd, const std::string& path, const ModelImportLimits& limits) {
    std::string program;
    {
        std::lock_guard<std::mutex> lock(g_program_mutex);
        program = g_program;
    }
    if (program.empty()) return std::nullopt;
    // The loader thread may block signals: the child starts with none blocked and SIGPIPE default.
    return Subprocess::spawn({program,
                              {program, kImportChildFlag, std::to_string(kChildReplyFd), std::to_string(limits.memory_bytes),
                               limitText(limits.seconds), path},
                              {ChildFd::dup(reply_fd, kChildReplyFd), ChildFd::dup(err_fd, 2)},
                              true});
}

}  // namespace

void useImportChildProgram(const std::string& executable) {
    std::lock_guard<std::mutex> lock(g_program_mutex);
    g_program = executable;
}

bool isImportChildInvocation(int argc, char** argv) {
    return argc >= 2 && std::strcmp(argv[1], kImportChildFlag) == 0;
}

int runImportChild(int argc, char** argv) {
    if (argc != 6) {
        std::fprintf(stderr, "%s: internal use: %s FD MEMORY_BYTES SECONDS PATH\n", argv[0], kImportChildFlag);
        return 2;
    }
    ModelImportLimits limits;
    const int fd = std::atoi(argv[2]);
    limits.memory_bytes = size_t(std::strtoull(argv[3], nullptr, 10));
    limits.seconds = std::strtod(argv[4], nullptr);
    if (fd < 0 || !(limits.seconds > 0.0) || limits.memory_bytes == 0) {
        std::fprintf(stderr, "%s: bad %s arguments\n", argv[0], kImportChildFlag);
        return 2;
    }
    // The base is this fresh process's own data segment: the parent's heap is not here.
    runChild(fd, argv[5], limits, dataSegmentBytes());
}

namespace {

// The reply of an import that succeeded: the mesh, its parts and materials, embedded images and
// warnings, each array within the memory budget and every count checked before it is believed.
void readModel(Reader& r, const ModelImportLimits& limits, LoadedModel& out) {
    size_t budget = limits.memory_bytes;
    r.array(out.mesh.vertices, budget);
    r.array(out.mesh.indices, budget);
    r.array(out.mesh.line_indices, budget);
    r.array(out.mesh.point_indices, budget);
    r.array(out.mesh.parts, budget);
    out.origin = r.value<MeshOrigin>();
    const uint32_t dependencies = r.value<uint32_t>();
    if (dependencies > 256) throw std::runtime_error("the importer sent a malformed reply");
    for (uint32_t i = 0; i < dependencies; ++i) out.dependencies.push_back(r.text());
    const uint32_t materials = r.value<uint32_t>();
    if (materials > out.mesh.parts.size()) throw std::runtime_error("the importer sent a malformed reply");
    for (uint32_t i = 0; i < materials; ++i) out.materials.push_back(r.material());
    // The parts must tile the triangle indices and name a material each.
    size_t next = 0;
    for (const MeshPart& part : out.mesh.parts) {
        if (part.first != next || part.count % 3 != 0 || part.material >= materials ||
            size_t(part.first) + part.count > out.mesh.indices.size())
            throw std::runtime_error("the importer sent a malformed reply");
        next = size_t(part.first) + part.count;
    }
    if (!out.mesh.parts.empty() && next != out.mesh.indices.size())
        throw std::runtime_error("the importer sent a malformed reply");
    const uint32_t images = r.value<uint32_t>();
    if (images > 65536) throw std::runtime_error("the importer sent a malformed reply");
    for (uint32_t i = 0; i < images; ++i) {
        EmbeddedImage img;
        img.bytes = r.text(std::min(budget, kMaxModelFileBytes));
        budget -= img.bytes.size();
        img.width = r.value<int>();
        img.height = r.value<int>();
        out.images.push_back(std::move(img));
    }
    const uint32_t n = r.value<uint32_t>();
    if (n > kMaxWarnings) throw std::runtime_error("the importer sent a malformed reply");
    for (uint32_t i = 0; i < n; ++i) out.warnings.push_back(r.text());
}

// How the child's reply ended.
struct Reply {
    std::string failure;   // why the import failed; "" when it did not
    bool timed_out = false, replied = false, cancelled = false;
};

// Reads the child's progress and its reply into `out`; a reply that is malformed, late or cancelled
// is said in the Reply, never thrown.
Reply readReply(Reader& r, const std::string& path, const ModelImportLimits& limits, const std::string& memory_text,
                LoadProgress* progress, LoadedModel& out) {
    Reply reply;
    try {
        if (r.value<uint32_t>() != kMagic) throw std::runtime_error("the importer sent a malformed reply");
        uint8_t status = r.value<uint8_t>();
        while (status == kProgress) {
            const uint8_t phase = r.value<uint8_t>();
            const float f = r.value<float>();
            if (phase > uint8_t(LoadPhase::Import) || !(f <= 1.0f)) throw std::runtime_error("the importer sent a malformed reply");
            if (progress) progress->set(LoadPhase(phase), f);
            status = r.value<uint8_t>();
        }
        if (status == kOk) {
            readModel(r, limits, out);
        } else if (status == kOutOfMemory) {
            reply.failure = path + ": " + memory_text;
            reply.replied = true;
        } else {
            reply.failure = r.text();
            reply.replied = true;  // the child said why itself; what it printed besides is noise
        }
    } catch (const Deadline&) {
        reply.timed_out = true;
    } catch (const Cancelled&) {
        reply.cancelled = true;
    } catch (const std::exception& e) {
        reply.failure = e.what();
    }
    return reply;
}

// The child started: spawned from the program that answers kImportChildFlag, else forked from here.
Subprocess startImporter(int fds[2], int err[2], const std::string& path, const ModelImportLimits& limits) {
    std::optional<Subprocess> child = spawnChild(fds[1], err[1], path, limits);
    if (child) return std::move(*child);
    const size_t base = dataSegmentBytes();
    const pid_t pid = ::fork();
    if (pid < 0) {
        for (int f : {fds[0], fds[1], err[0], err[1]}) ::close(f);
        throw std::runtime_error(std::string("cannot start the model importer: ") + std::strerror(errno));
    }
    if (pid == 0) {
        ::close(fds[0]);
        ::dup2(err[1], 2);  // the child's messages (assimp's, a sanitizer's) go to the parent
        runChild(fds[1], path, limits, base);
    }
    return Subprocess::adopt(pid);
}

// Throws the AssetError (or LoadCancelled) of an import that did not succeed.
void throwFailure(const std::string& path, const ModelImportLimits& limits, const std::string& memory_text, Reply reply,
                  const ExitStatus& status, const std::string& child_err) {
    if (reply.cancelled) throw LoadCancelled(path);
    if (reply.timed_out)
        throw AssetError(path, "import took longer than the model time limit of " + secondsText(limits.seconds) +
                                   " s and was stopped (--model-time-limit raises it)");
    if (reply.failure.empty() && !status.success()) reply.failure = "the importer did not finish";
    if (reply.failure.empty()) return;
    if (reportsOutOfMemory(child_err)) throw AssetError(path, memory_text);
    if (status.signal != 0 && status.signal != SIGKILL) {
        const int sig = status.signal;
        if (sig == SIGXCPU) throw AssetError(path, "import used more CPU time than the model time limit allows");
        throw AssetError(path, std::string("the model importer crashed on this file (signal ") + std::to_string(sig) +
                                   ", " + strsignal(sig) + "); the file is broken or unsupported" + lastWords(child_err));
    }
    if (!reply.replied) reply.failure += lastWords(child_err);
    if (reply.failure.rfind(path + ": ", 0) == 0) throw AssetError(path, reply.failure.substr(path.size() + 2));
    throw AssetError(path, reply.failure);
}

}  // namespace

LoadedModel loadModelFile(const std::string& path, const ModelImportLimits& limits, LoadProgress* progress) {
    int fds[2], err[2];
    if (::pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error(std::string("cannot create a pipe: ") + std::strerror(errno));
    // A large mesh crosses in 1 MiB pieces rather than the default 64 KiB (fewer wake-ups of either
    // side); refused by the system's pipe-max-size, the default stays.
    ::fcntl(fds[1], F_SETPIPE_SZ, 1 << 20);
    if (::pipe2(err, O_CLOEXEC | O_NONBLOCK) != 0) {
        ::close(fds[0]);
        ::close(fds[1]);
        throw std::runtime_error(std::string("cannot create a pipe: ") + std::strerror(errno));
    }
    Subprocess child = startImporter(fds, err, path, limits);
    ::close(fds[1]);
    ::close(err[1]);
    const std::string memory_text = "needs more than the model memory budget of " +
                                    std::to_string(limits.memory_bytes >> 20) +
                                    " MiB to import (--model-memory-limit raises it)";
    Reader r{fds[0],
             std::chrono::steady_clock::now() + std::chrono::milliseconds(static_cast<long long>(limits.seconds * 1000.0)),
             progress ? &progress->cancel : nullptr};
    LoadedModel out;
    const Reply reply = readReply(r, path, limits, memory_text, progress, out);
    ::close(fds[0]);
    if (reply.timed_out || reply.cancelled || !reply.failure.empty()) child.kill(SIGKILL);
    const ExitStatus status = child.wait();
    const std::string child_err = drain(err[0]);
    ::close(err[0]);
    throwFailure(path, limits, memory_text, reply, status, child_err);
    return out;
}

}  // namespace sp
