#include "window/inspector_tool.h"

#include <algorithm>
#include <cmath>
#include <iostream>

#include <epoxy/gl.h>

#include "geometry/transforms.h"

namespace sp {

void InspectorTool::pin(int x, int y) {
    pinned_ = {x, y};
    armed_ = false;
    stale_ = true;
}

void InspectorTool::unpin() {
    pinned_.reset();
    result_.reset();
    probed_scene_.reset();
    anchor_.reset();
}

std::optional<std::pair<int, int>> InspectorTool::reprojected(const Scene& scene, const FrameInput& frame) const {
    if (!anchor_) return std::nullopt;
    const float aspect = float(frame.width) / float(std::max(frame.height, 1));
    const glm::vec4 clip = projectionMatrix(scene.camera, aspect) * viewMatrix(scene.camera) * glm::vec4(*anchor_, 1.0f);
    if (!(clip.w > 0.0f)) return std::nullopt;
    const glm::vec3 ndc = glm::vec3(clip) / clip.w;
    const int x = int(std::floor((ndc.x + 1.0f) * 0.5f * float(frame.width))), y = int(std::floor((ndc.y + 1.0f) * 0.5f * float(frame.height)));
    if (x < 0 || y < 0 || x >= frame.width || y >= frame.height) return std::nullopt;
    return std::pair{frame.origin_x + x, y};
}

bool InspectorTool::update(Renderer& renderer, const Scene& scene, const FrameInput& frame) {
    if (!pinned_) return false;
    // The view moved or changed shape since the probe: the pin follows its surface point.
    if (probed_scene_ && (frame.origin_x != probed_origin_x_ || frame.width != probed_w_ || frame.height != probed_h_)) {
        if (auto moved = reprojected(scene, frame)) {
            pinned_ = *moved;
            stale_ = true;
        }
    }
    if (!stale_ && probed_scene_ && *probed_scene_ == scene && probed_w_ == frame.width && probed_h_ == frame.height)
        return false;
    const auto [x, y] = *pinned_;
    // The pixel in the frame's own coordinates (a side-by-side view's right frame starts at origin_x).
    const int local_x = x - frame.origin_x;
    FrameInput local = frame;
    local.origin_x = local.origin_y = 0;
    if (local_x < 0 || local_x >= frame.width || y >= frame.height) {
        unpin();
        return true;
    }
    // The frame's own pixel, as presented (resolved when multisampled).
    GLint previous = 0;
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &previous);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glReadBuffer(GL_BACK);
    unsigned char px[4] = {0, 0, 0, 0};
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(previous));
    std::optional<ProbeSample> sample =
        renderer.probe(scene, local, local_x, y, std::array<int, 3>{px[0], px[1], px[2]});
    if (!sample) return false;
    result_ = inspectFragment(scene, *sample, frame.width, frame.height);
    result_->x += frame.origin_x;
    probed_scene_ = scene;
    probed_w_ = frame.width;
    probed_h_ = frame.height;
    probed_origin_x_ = frame.origin_x;
    if (result_->hit == "object") anchor_ = result_->p;
    else anchor_.reset();
    if (stale_) {
        // Said on the terminal too: what the panel shows, in one line (and for the window tests).
        const Inspection& r = *result_;
        std::cerr << "inspector: pixel " << r.x << "," << r.y << ": " << (r.hit == "object" ? r.object_label : r.hit)
                  << ", final " << r.final_255[0] << "," << r.final_255[1] << "," << r.final_255[2];
        if (r.framebuffer)
            std::cerr << ", framebuffer " << (*r.framebuffer)[0] << "," << (*r.framebuffer)[1] << "," << (*r.framebuffer)[2];
        if (r.hit == "object") std::cerr << ", p " << formatVector(r.p);
        std::cerr << std::endl;
    }
    stale_ = false;
    return true;
}

}  // namespace sp
