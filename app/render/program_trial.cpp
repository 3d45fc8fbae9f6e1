#include "render/program_trial.h"

#include <chrono>
#include <cmath>
#include <sstream>

#include <epoxy/gl.h>

#include "gl/scoped_state.h"

namespace sp {

std::optional<std::string> ProgramTrial::run(const std::function<void()>& draw) {
    if (!target_) target_ = std::make_unique<OffscreenTarget>(kSize, kSize, 0);
    GLenum waited = GL_TIMEOUT_EXPIRED;
    double took = 0.0;
    {
        // Both bindings: the caller may be reading from one framebuffer while drawing into another (pick()).
        const gl::ScopedFramebuffer bound(target_->drawFramebuffer());
        const gl::ScopedViewport viewport(0, 0, kSize, kSize);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        glDisable(GL_CULL_FACE);
        draw();
        // The fence is passed when the GPU (llvmpipe's threads) has finished the draw.
        GLsync fence = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
        const auto start = std::chrono::steady_clock::now();
        waited = glClientWaitSync(fence, GL_SYNC_FLUSH_COMMANDS_BIT, GLuint64(seconds_ * 1e9));
        took = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        glDeleteSync(fence);
    }
    // A driver with robustness (GL 4.5 or KHR_robustness) says when its watchdog reset the GPU.
    if ((epoxy_gl_version() >= 45 || epoxy_has_gl_extension("GL_KHR_robustness")) &&
        glGetGraphicsResetStatus() != GL_NO_ERROR)
        return std::string("the GPU driver reset the context while this program drew a test frame "
                           "(a shader may loop forever); restart the playground");
    if (waited == GL_TIMEOUT_EXPIRED || waited == GL_WAIT_FAILED) {
        std::ostringstream s;
        s << "program rejected: it did not finish drawing a 64x64 test frame in " << seconds_
          << " s (a shader may loop forever); drawing with the last good program";
        return s.str();
    }
    // A frame's cost grows with its pixels: project the test frame's time to the window's frame.
    const double pixels = frame_pixels_ > 0.0 || !scene_
                              ? frame_pixels_
                              : double(scene_->output.width) * double(scene_->output.height);
    return slowTrialRejection(took, seconds_, pixels);
}

std::optional<std::string> slowTrialRejection(double took, double limit, double frame_pixels) {
    // Only a test frame that took a tenth of the limit is projected, so that a scheduling hiccup of a
    // few milliseconds on a loaded machine never rejects an ordinary program (about 1 ms a test frame).
    const double projected = took * frame_pixels / (double(ProgramTrial::kSize) * ProgramTrial::kSize);
    if (took < 0.1 * limit || projected <= 10.0 * limit) return std::nullopt;
    std::ostringstream s;
    s.setf(std::ios::fixed);
    s.precision(2);
    s << "program rejected: a 64x64 test frame took " << took << " s, so a frame of " << std::lround(frame_pixels)
      << " pixels would take about " << std::lround(projected) << " s (a shader may loop forever); "
      << "drawing with the last good program";
    return s.str();
}

}  // namespace sp
