// Hostile input, in process: bounded reads, linear scanners, include rules,
// atomic saves killed at every point, image headers.
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <random>
#include <sys/stat.h>
#include <sys/wait.h>
#include <dlfcn.h>
#include <unistd.h>

#include <stb/stb_image.h>

#include <gtest/gtest.h>

#include "core/atomic_file.h"
#include "core/bounded_read.h"
#include "gl/shader_program.h"
#include "gl/glsl_include.h"
#include "io/image_loader.h"
#include "io/model_loader.h"
#include "render/program_cache.h"
#include "render/renderer.h"
#include "scene/preset.h"

namespace sp {
namespace {

namespace fs = std::filesystem;

std::string dir(const std::string& name) {
    std::string d = std::string(SP_TEST_OUTPUT_DIR) + "/hardening_" + name;
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}
std::string put(const std::string& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
    return path;
}
std::string refusal(const std::string& path, size_t cap) {
    try {
        readRegularFile(path, cap);
    } catch (const FileRefused& e) {
        return e.reason;
    }
    return "";
}

TEST(BoundedRead, RefusesWhatIsNotARegularFileOrTooBig) {
    const std::string d = dir("read");
    EXPECT_EQ(refusal("/dev/zero", 1024), "is a device, not a regular file");
    EXPECT_EQ(refusal(d, 1024), "is a folder, not a file");
    EXPECT_EQ(refusal(d + "/none", 1024), "no such file");
    ASSERT_EQ(::mkfifo((d + "/fifo").c_str(), 0644), 0);
    EXPECT_EQ(refusal(d + "/fifo", 1024), "is a FIFO (named pipe), not a regular file");  // and does not block
    put(d + "/big", std::string(2000, 'x'));
    EXPECT_EQ(refusal(d + "/big", 1024), "is 2000 bytes; the limit for this kind of file is 1024 bytes");
    EXPECT_EQ(readRegularFile(d + "/big", 2000).size(), 2000u);
    // A symlink to a regular file is read through.
    fs::create_symlink(d + "/big", d + "/link");
    EXPECT_EQ(readRegularFile(d + "/link", 4096).size(), 2000u);
    EXPECT_THROW(checkRegularFile("/dev/urandom", 1 << 20), FileRefused);
}

TEST(BoundedRead, PresetFromASpecialFileIsAPresetErrorSayingWhy) {
    try {
        loadPresetFile("/dev/zero");
        FAIL();
    } catch (const PresetError& e) {
        EXPECT_EQ(std::string(e.what()), "/dev/zero: is a device, not a regular file");
    }
}

IncludeError includeError(const std::string& main) {
    try {
        expandShaderFile(main, {});
    } catch (const IncludeError& e) {
        return e;
    }
    return IncludeError("", 0, "no error");
}

TEST(GlslIncludeHardening, IncludesOutsideTheAllowedFoldersAreRefused) {
    const std::string d = dir("include_outside");
    fs::create_directories(d + "/shaders/sub");
    put(d + "/secret.glsl", "float secret;\n");
    put(d + "/shaders/sub/ok.glsl", "float ok;\n");
    put(d + "/shaders/main.frag", "#version 330 core\n#include \"sub/ok.glsl\"\n#include \"../secret.glsl\"\n");
    IncludeError e = includeError(d + "/shaders/main.frag");
    EXPECT_EQ(e.line, 3);
    EXPECT_EQ(e.message.rfind("include outside the allowed folders", 0), 0u) << e.what();
    // A symlink inside that points outside is outside.
    put(d + "/shaders/main.frag", "#version 330 core\n#include \"link.glsl\"\n");
    fs::create_symlink(d + "/secret.glsl", d + "/shaders/link.glsl");
    EXPECT_EQ(includeError(d + "/shaders/main.frag").message.rfind("include outside", 0), 0u);
    // A library folder is allowed.
    put(d + "/custom.frag", "#version 330 core\n#include \"sub/ok.glsl\"\n");
    EXPECT_NO_THROW(expandShaderFile(d + "/custom.frag", {}, {d + "/shaders"}));
}

TEST(GlslIncludeHardening, ExpansionIsBudgetedAndNestingBounded) {
    const std::string d = dir("include_budget");
    // Each level includes the next twice: 2^24 lines of 200 bytes if nothing counted.
    for (int i = 0; i < 24; ++i)
        put(d + "/l" + std::to_string(i) + ".glsl", std::string(200, '/') + "\n#include \"l" + std::to_string(i + 1) +
                                                       ".glsl\"\n#include \"l" + std::to_string(i + 1) + ".glsl\"\n");
    put(d + "/l24.glsl", "float x;\n");
    put(d + "/main.frag", "#version 330 core\n#include \"l0.glsl\"\n");
    const auto start = std::chrono::steady_clock::now();
    IncludeError e = includeError(d + "/main.frag");
    EXPECT_NE(std::string(e.what()).find("1 MiB"), std::string::npos) << e.what();
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
    // A chain deeper than the limit.
    for (int i = 0; i < 40; ++i) put(d + "/c" + std::to_string(i) + ".glsl", "#include \"c" + std::to_string(i + 1) + ".glsl\"\n");
    put(d + "/c40.glsl", "float y;\n");
    put(d + "/chain.frag", "#version 330 core\n#include \"c0.glsl\"\n");
    EXPECT_NE(std::string(includeError(d + "/chain.frag").what()).find("nest more than 32"), std::string::npos);
}

TEST(GlslIncludeHardening, HugeLinesAreScannedInLinearTime) {
    const std::string d = dir("include_lines");
    const std::string huge_space(300000, ' '), huge_name(300000, 'a');  // the three lines just under 1 MiB
    put(d + "/a.frag", "#version 330 core\n" + huge_space + "\nfloat " + huge_name + ";\n#" + huge_space + "include\n");
    const auto start = std::chrono::steady_clock::now();
    IncludeError e = includeError(d + "/a.frag");
    EXPECT_EQ(e.line, 4);
    EXPECT_EQ(e.message.rfind("malformed #include", 0), 0u);
    put(d + "/b.frag", "#version 330 core\n#include \"" + huge_name + "\"\n");
    IncludeError long_name = includeError(d + "/b.frag");
    EXPECT_EQ(long_name.line, 2);
    EXPECT_NE(long_name.message.find("300000 characters; at most 1024"), std::string::npos) << long_name.message;
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(2));
}

TEST(ScannerHardening, CompilerLogsAndAnnotationsOfAnySize) {
    const std::string long_digits(100000, '9');
    auto d = gl::parseInfoLog("0:" + long_digits + "(1): error: x\n" + std::string(200000, ' ') + "0:2(3): error: y\n",
                              nullptr, "f.frag");
    ASSERT_EQ(d.size(), 2u);
    EXPECT_EQ(d[0].line, 0);  // too many digits: not a line number, the whole line is the message
    EXPECT_EQ(d[1].line, 2);
    EXPECT_EQ(d[1].message, "error: y");

    auto notes = parseUniformAnnotations("uniform float k; // ui: " + std::string(300000, '7') + " 0 1 nan inf 0.5\n" +
                                         "uniform float " + std::string(300000, 'q') + "\n" +
                                         "uniform vec3 c = vec3(1); // ui: 1 0 color\n");
    ASSERT_EQ(notes.count("k"), 1u);
    ASSERT_EQ(notes.count("c"), 1u);
    EXPECT_TRUE(notes["c"].color);
    EXPECT_EQ(notes["c"].min, 0.0f);  // min and max in either order
    EXPECT_EQ(notes["c"].max, 1.0f);
}

TEST(AtomicSave, RefusesSpecialTargetsAndFollowsSymlinksToFiles) {
    const std::string d = dir("save_targets");
    ASSERT_EQ(::mkfifo((d + "/fifo").c_str(), 0644), 0);
    EXPECT_THROW(writeFileAtomically(d + "/fifo", "x"), WriteRefused);
    EXPECT_THROW(writeFileAtomically("/dev/full", "x"), WriteRefused);
    EXPECT_THROW(writeFileAtomically(d, "x"), WriteRefused);
    EXPECT_THROW(writeFileAtomically(d + "/none/x", "x"), WriteRefused);
    put(d + "/real", "old");
    fs::create_symlink(d + "/real", d + "/link");
    writeFileAtomically(d + "/link", "new");
    EXPECT_TRUE(fs::is_symlink(d + "/link"));
    std::ifstream in(d + "/real");
    std::string got;
    in >> got;
    EXPECT_EQ(got, "new");
}

// kill -9 at 1,000 points of a save (fault-injection hook, not timing): the
// preset always parses, as the old or the new scene, and the temporaries left
// are swept by the next start.
TEST(AtomicSave, KilledAtAnyPointLeavesOldOrNewAndTemporariesAreSwept) {
    const std::string d = dir("save_kill");
    const std::string path = d + "/scene.toml";
    Scene scenes[2];
    scenes[0].title = "old";
    scenes[1].title = "new";
    scenes[1].fog.enabled = true;
    savePresetFile(scenes[0], path);
    std::mt19937 rng(9);
    int olds = 0, news = 0;
    for (int i = 0; i < 1000; ++i) {
        const Scene& saved = scenes[i % 2];
        const size_t size = savePresetToString(saved).size();
        // Every point of interest first, for both scenes (start, middle, the end of the bytes, after the
        // flush, after the rename), then random ones.
        const size_t points[] = {0, size / 2, size, size + 1, size + 2};
        const size_t point = i < 10 ? points[i / 2] : std::uniform_int_distribution<size_t>(0, size + 2)(rng);
        const pid_t pid = ::fork();
        ASSERT_GE(pid, 0);
        if (pid == 0) {
            ::setenv("SP_FAULT_KILL_DURING_SAVE", std::to_string(point).c_str(), 1);
            savePresetFile(saved, path);
            ::_exit(0);
        }
        int status = 0;
        ::waitpid(pid, &status, 0);
        ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "point " << point;
        Scene got = loadPresetFile(path);  // throws (fails the test) if the file does not parse
        ASSERT_TRUE(got.title == "old" || got.title == "new") << got.title;
        (got.title == "old" ? olds : news)++;
    }
    EXPECT_GT(olds, 0);
    EXPECT_GT(news, 0);
    int temporaries = 0;
    for (auto& e : fs::directory_iterator(d)) {
        EXPECT_TRUE(e.path().filename() == "scene.toml" || isTemporaryName(e.path().filename().string())) << e.path();
        if (isTemporaryName(e.path().filename().string())) {
            ++temporaries;
            fs::last_write_time(e.path(), fs::file_time_type::clock::now() - std::chrono::minutes(2));
        }
    }
    EXPECT_GT(temporaries, 0) << "kills before the rename leave temporaries";
    EXPECT_EQ(removeStaleTemporaries(d), temporaries);
    EXPECT_EQ(std::distance(fs::directory_iterator(d), fs::directory_iterator()), 1);
}

TEST(ImageHeaders, ClaimedSizesAreReadWithoutStb) {
    long long w = 0, h = 0;
    std::string png = std::string("\x89PNG\r\n\x1a\n\0\0\0\x0dIHDR\x00\x01\x86\xa0\x00\x00\x00\x10", 24);
    ASSERT_TRUE(headerImageSize(png, w, h));
    EXPECT_EQ(w, 100000);
    EXPECT_EQ(h, 16);
    std::string bmp(26, '\0');
    bmp[0] = 'B', bmp[1] = 'M', bmp[18] = char(0x40), bmp[19] = char(0x42), bmp[20] = char(0x0f), bmp[22] = 2;
    ASSERT_TRUE(headerImageSize(bmp, w, h));
    EXPECT_EQ(w, 1000000);
    EXPECT_EQ(h, 2);
    EXPECT_FALSE(headerImageSize("\xff\xd8\xff\x01", w, h));
    EXPECT_FALSE(headerImageSize("not an image", w, h));
    const std::string d = dir("image_header");
    put(d + "/huge.png", png + std::string(8, '\0'));
    try {
        loadImageFile(d + "/huge.png");
        FAIL();
    } catch (const AssetError& e) {
        EXPECT_NE(std::string(e.what()).find("image is 100000x16; the limit is 16384 texels a side"), std::string::npos)
            << e.what();
    }
}

// Fuzzing finding (image target, libFuzzer timeout): a 37-byte GIF whose canvas is 7710 x 7710 made
// stb allocate and clear 59 Mi texels before finding its LZW data corrupt (1.2 s, 12 s under ASan).
// It stays within the texel cap, so it is refused as corrupt, not for its size; the replayed corpus
// holds it too.
TEST(ImageHeaders, FuzzFindingTinyGifWithAHugeCanvasIsRefused) {
    const std::string path = std::string(SP_SOURCE_DIR) + "/tests/fuzz/corpus/image/finding-gif-huge-canvas-timeout.gif";
    long long w = 0, h = 0;
    ASSERT_TRUE(headerImageSize(readRegularFile(path, 1024), w, h));
    EXPECT_EQ(w, 7710);
    EXPECT_EQ(h, 7710);
    try {
        loadImageFile(path);
        FAIL();
    } catch (const AssetError& e) {
        EXPECT_NE(std::string(e.what()).find("corrupt image"), std::string::npos) << e.what();
    }
}

// Fuzzing findings of the model target that are assimp's own (leaks, crashes on broken files; the
// first byte is the format hint of fuzz_model.cpp): through the sandbox each is loaded or refused,
// and this process never sees the fault.
TEST(ModelSandbox, FuzzFindingsInsideAssimpAreContainedByTheChildProcess) {
    static const char* kHints[] = {"obj", "ply", "stl", "off", "gltf", "glb", "fbx", "dae", "3ds", "raw", "x", "ac"};
    const std::string d = dir("model_findings");
    int n = 0;
    for (auto& e : fs::directory_iterator(std::string(SP_SOURCE_DIR) + "/tests/fuzz/findings/model")) {
        const std::string bytes = readRegularFile(e.path().string(), kMaxModelFileBytes);
        ASSERT_FALSE(bytes.empty());
        const std::string file = d + "/" + e.path().stem().string() + "." + kHints[uint8_t(bytes[0]) % 12];
        put(file, bytes.substr(1));
        ModelImportLimits limits;
        limits.seconds = 5.0;  // the timeouts among them (assimp loops) are stopped at the deadline
        try {
            LoadedModel m = loadModelFile(file, limits);
            EXPECT_FALSE(m.mesh.vertices.empty()) << file;
        } catch (const AssetError& err) {
            EXPECT_EQ(std::string(err.what()).rfind(file + ": ", 0), 0u) << err.what();
        }
        ++n;
    }
    EXPECT_GT(n, 0);
}

// Fuzzing finding (image target, libFuzzer out-of-memory): a 168-byte PNG whose IDAT chunk claims
// 1,845,493,745 bytes made stb_image reserve 1.8 GB before reading it (Debian's libstb and the copy
// bundled in assimp's libdraco alike; draco's, loaded first, had been answering every stbi_* call).
// The loader now checks that PNG chunks fit in the file before stb sees it, and the link puts libstb
// first (CMakeLists.txt); these check both.
TEST(ImageHeaders, StbImageComesFromDebiansLibstb) {
    Dl_info info{};
    ASSERT_NE(dladdr(reinterpret_cast<void*>(&stbi_load_from_file), &info), 0);
    ASSERT_NE(info.dli_fname, nullptr);
    EXPECT_NE(std::string(info.dli_fname).find("libstb.so"), std::string::npos) << info.dli_fname;
}

TEST(ImageHeaders, FuzzFindingPngChunkClaimingGigabytesIsRefusedCheaply) {
    const std::string path = std::string(SP_SOURCE_DIR) + "/tests/fuzz/corpus/image/finding-png-idat-claims-1.8GB.png";
    try {
        loadImageFile(path);
        FAIL();
    } catch (const AssetError& e) {
        EXPECT_NE(std::string(e.what()).find("corrupt image: a PNG chunk claims 1845493745 bytes, but the file holds"),
                  std::string::npos)
            << e.what();
    }
}

TEST(ModelSandbox, ByteSizesAndRefusals) {
    EXPECT_EQ(parseByteSize("2G"), size_t(2) << 30);
    EXPECT_EQ(parseByteSize("512M"), size_t(512) << 20);
    EXPECT_EQ(parseByteSize("64KiB"), size_t(64) << 10);
    EXPECT_EQ(parseByteSize("1000"), size_t(1000) << 20);  // MiB
    EXPECT_THROW(parseByteSize("lots"), std::invalid_argument);
    EXPECT_THROW(parseByteSize("5T"), std::invalid_argument);
    EXPECT_THROW(parseByteSize("99999999999999999999G"), std::invalid_argument);
    EXPECT_EQ(parseByteSize("1B"), 1u);
    try {
        loadModelFile("/dev/zero");
        FAIL();
    } catch (const AssetError& e) {
        EXPECT_NE(std::string(e.what()).find("is a device"), std::string::npos) << e.what();
    }
}

TEST(ModelSandbox, AnImportPastItsBudgetsIsStopped) {
    const std::string d = dir("model_budget");
    // An OFF file whose header promises 50 million vertices: assimp reserves for them up front.
    put(d + "/big.off", "OFF\n50000000 50000000 0\n0 0 0\n");
    ModelImportLimits small;
    small.memory_bytes = size_t(64) << 20;
    const auto start = std::chrono::steady_clock::now();
    try {
        loadModelFile(d + "/big.off", small);
        FAIL() << "no error";
    } catch (const AssetError& e) {
        EXPECT_NE(std::string(e.what()).find(d + "/big.off: "), std::string::npos) << e.what();
    }
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(10));
    // A file that takes longer than the time limit to import: a large generated OBJ.
    {
        std::ofstream obj(d + "/slow.obj");
        for (int i = 0; i < 300000; ++i) obj << "v " << i % 1000 << " " << i / 1000 << " " << (i * 7) % 13 << "\n";
        for (int i = 0; i + 2 < 300000; i += 3) obj << "f " << i + 1 << " " << i + 2 << " " << i + 3 << "\n";
    }
    ModelImportLimits quick;
    quick.seconds = 0.05;
    const auto slow_start = std::chrono::steady_clock::now();
    try {
        loadModelFile(d + "/slow.obj", quick);
        FAIL() << "no error";
    } catch (const AssetError& e) {
        EXPECT_NE(std::string(e.what()).find("import took longer than the model time limit of 0.05 s"), std::string::npos)
            << e.what();
    }
    EXPECT_LT(std::chrono::steady_clock::now() - slow_start, std::chrono::seconds(2));
    // A real model within the budgets comes back whole.
    LoadedModel m = loadModelFile(std::string(SP_SOURCE_DIR) + "/assets/models/cube_with_normals.obj", small);
    EXPECT_EQ(m.mesh.triangleCount(), 12u);
}

// The playground's way: the child is the executable started afresh (posix_spawn), told what to
// import on its command line. A wrapper script that leaves a mark shows that it ran, and the
// budgets hold in the spawned child as in a forked one.
TEST(ModelSandbox, TheSpawnedChildImportsAndKeepsTheBudgets) {
    const std::string d = dir("model_spawn");
    const std::string mark = d + "/spawned";
    fs::remove(mark);
    put(d + "/child.sh", "#!/bin/sh\ntouch '" + mark + "'\nexec '" PLAYGROUND_BIN "' \"$@\"\n");
    fs::permissions(d + "/child.sh", fs::perms::owner_all);
    useImportChildProgram(d + "/child.sh");
    struct Reset {
        ~Reset() { useImportChildProgram(""); }
    } reset;
    ModelImportLimits small;
    small.memory_bytes = size_t(64) << 20;
    LoadedModel m = loadModelFile(std::string(SP_SOURCE_DIR) + "/assets/models/cube_with_normals.obj", small);
    EXPECT_EQ(m.mesh.triangleCount(), 12u);
    EXPECT_TRUE(fs::exists(mark));
    put(d + "/big.off", "OFF\n50000000 50000000 0\n0 0 0\n");
    try {
        loadModelFile(d + "/big.off", small);
        FAIL() << "no error";
    } catch (const AssetError& e) {
        EXPECT_NE(std::string(e.what()).find(d + "/big.off: "), std::string::npos) << e.what();
    }
    // A program that cannot start is no failure: the import forks instead.
    useImportChildProgram(d + "/no-such-program");
    EXPECT_EQ(loadModelFile(std::string(SP_SOURCE_DIR) + "/assets/models/cube_with_normals.obj").mesh.triangleCount(), 12u);
}

}  // namespace
}  // namespace sp

// The window watchdog's projection (docs/reliability.md, "Runaway shaders"): test frame time x
// frame pixels / 4096 against 10 x the limit, only for a test frame that took a tenth of the limit.
TEST(ProgramTrial, ASlowTestFrameIsProjectedToTheWindowsFrame) {
    using sp::slowTrialRejection;
    const double window = 1280.0 * 720.0;  // 225 test frames
    // llvmpipe's runaway loop, just under the 2 s limit: about 439 s a window frame.
    std::optional<std::string> r = slowTrialRejection(1.95, 2.0, window);
    ASSERT_TRUE(r.has_value());
    EXPECT_NE(r->find("program rejected: a 64x64 test frame took 1.95 s, so a frame of 921600 pixels would take "
                      "about 439 s (a shader may loop forever)"),
              std::string::npos) << *r;
    // The 20 s boundary: 0.2 s x 409,600 / 4096 is 20 s exactly (kept); one column more is over.
    EXPECT_FALSE(slowTrialRejection(0.2, 2.0, 640.0 * 640.0).has_value());
    EXPECT_TRUE(slowTrialRejection(0.2, 2.0, 641.0 * 640.0).has_value());
    // A heavy but drawable shader: 30 ms x 225 = 6.75 s a frame, under 20 s.
    EXPECT_FALSE(slowTrialRejection(0.03, 2.0, window).has_value());
    // Under a tenth of the limit nothing is projected, however large the frame: a hiccup is no verdict.
    EXPECT_FALSE(slowTrialRejection(0.19, 2.0, 3840.0 * 2160.0 * 4.0).has_value());
    // At the test frame's own size nothing slower than the limit is left to catch.
    EXPECT_FALSE(slowTrialRejection(1.99, 2.0, 64.0 * 64.0).has_value());
}
