#include "headless/headless_runner.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>

#include <epoxy/gl.h>

#include "io/file_listing.h"
#include "io/png_writer.h"
#include "io/resource_paths.h"
#include "platform/egl_context.h"
#include "render/offscreen_target.h"
#include "render/renderer.h"

namespace sp {

namespace fs = std::filesystem;

namespace {

struct BadInput : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Renders one preset to one PNG. Throws PresetError / BadInput for bad input.
void renderOne(const HeadlessOptions& opt, const ResourceDirs& dirs, const std::string& preset_path,
               const std::string& out_path) {
    Scene scene = loadPresetFile(preset_path, opt.overrides);
    if (opt.width > 0) scene.output.width = opt.width;
    if (opt.height > 0) scene.output.height = opt.height;

    Renderer renderer({dirs.shaders, dirs.assets});
    PrepareReport report = renderer.prepare(scene, fs::path(preset_path).parent_path().string());
    for (const auto& w : report.warnings) std::cerr << attributedWarning(w, preset_path) << "\n";
    if (!report.ok()) {
        std::string msg;
        for (const auto& e : report.asset_errors) msg += (msg.empty() ? "" : "\n") + e;
        for (const auto& d : report.shader_errors) {
            msg += (msg.empty() ? "" : "\n") + d.format();
            if (!d.source_line.empty()) msg += "\n    " + d.source_line;
        }
        throw BadInput(msg);
    }
    OffscreenTarget target(scene.output.width, scene.output.height, scene.output.msaa);
    if (scene.output.msaa && target.samples() != scene.output.msaa)
        std::cerr << preset_path << ": warning: output.msaa " << scene.output.msaa << " exceeds this driver's "
                  << "maximum; using " << target.samples() << "\n";
    FrameInput frame{scene.output.width, scene.output.height, 0.0, 0};
    for (int i = 0; i < opt.frames; ++i) {
        // A fixed 60 Hz clock: the same preset gives the same pixels every run.
        frame.frame_index = uint64_t(i);
        frame.time_seconds = double(i) / 60.0;
        target.bind();
        renderer.draw(scene, frame);
        // Submit the frame as a swap would; the readback below waits for the last one.
        glFlush();
    }
    GLenum err = glGetError();
    if (err != GL_NO_ERROR) throw std::runtime_error("OpenGL error 0x" + std::to_string(err) + " while rendering");
    std::vector<uint8_t> rgb = target.readRgb();
    try {
        writePng(out_path, scene.output.width, scene.output.height, rgb);
    } catch (const std::exception& e) {
        throw BadInput(e.what());
    }
}

}  // namespace

int printGlInfo() {
    try {
        EglContext context;
        std::cout << context.description() << std::endl;
        return kExitOk;
    } catch (const EnvironmentError& e) {
        std::cerr << "playground: " << e.what() << "\n";
        return kExitEnvironment;
    }
}

int runHeadless(const HeadlessOptions& opt, const ResourceDirs& dirs) {
    // Jobs: one preset, or every *.toml of a folder in name order.
    std::vector<std::pair<std::string, std::string>> jobs;
    if (!opt.all_dir.empty()) {
        std::error_code ec;
        if (!fs::is_directory(opt.all_dir, ec)) {
            std::cerr << "playground: --all " << opt.all_dir << ": not a directory\n";
            return kExitBadInput;
        }
        const std::vector<std::string> presets = listFiles({opt.all_dir}, {".toml"}, false);
        fs::create_directories(opt.out_dir, ec);
        if (ec) {
            std::cerr << "playground: --out-dir " << opt.out_dir << ": " << ec.message() << "\n";
            return kExitBadInput;
        }
        for (const auto& p : presets)
            jobs.emplace_back(p, (fs::path(opt.out_dir) / fs::path(p).stem()).string() + ".png");
        if (jobs.empty()) {
            std::cerr << "playground: --all " << opt.all_dir << ": no *.toml presets there\n";
            return kExitBadInput;
        }
    } else {
        jobs.emplace_back(opt.preset, opt.out);
    }

    std::unique_ptr<EglContext> context;
    try {
        context = std::make_unique<EglContext>();
    } catch (const EnvironmentError& e) {
        std::cerr << "playground: " << e.what() << "\n";
        return kExitEnvironment;
    }

    int worst = kExitOk;
    for (size_t i = 0; i < jobs.size(); ++i) {
        const auto& [preset, out] = jobs[i];
        auto start = std::chrono::steady_clock::now();
        int code = kExitOk;
        std::string error;
        try {
            renderOne(opt, dirs, preset, out);
        } catch (const PresetError& e) {
            code = kExitBadInput;
            error = e.what();
        } catch (const BadInput& e) {
            code = kExitBadInput;
            error = e.what();
        } catch (const std::bad_alloc&) {
            code = kExitEnvironment;
            error = preset + ": out of memory";
        } catch (const std::exception& e) {
            code = kExitEnvironment;
            error = preset + ": " + e.what();
        }
        if (!error.empty()) std::cerr << error << "\n";
        if (jobs.size() > 1) {
            double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
            std::cout << "[" << (i + 1) << "/" << jobs.size() << "] " << preset << " -> "
                      << (code == kExitOk ? out : std::string("FAILED")) << " (" << int(ms) << " ms)" << std::endl;
        }
        // Environment faults outrank bad input: they say the machine is wrong.
        if (code == kExitEnvironment || (code == kExitBadInput && worst == kExitOk)) worst = code;
    }
    return worst;
}

}  // namespace sp
