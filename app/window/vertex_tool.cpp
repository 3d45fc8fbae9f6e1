#include "window/vertex_tool.h"

#include <iostream>

#include "scene/preset.h"

namespace sp {

namespace {
std::string vec(const glm::vec3& v) { return formatVector(v); }
std::string vec(const glm::vec4& v) {
    return "(" + formatNumber(v.x) + ", " + formatNumber(v.y) + ", " + formatNumber(v.z) + ", " + formatNumber(v.w) + ")";
}
}  // namespace

bool VertexTool::pick(Renderer& renderer, const Scene& scene, const FrameInput& frame, int x, int y) {
    std::optional<ProbeSample> sample = renderer.probe(scene, frame, x, y);
    if (!sample) return false;
    const Inspection in = inspectFragment(scene, *sample, frame.width, frame.height);
    if (in.hit != "object" || in.object < 0) {
        std::cerr << "vertex: no object under pixel " << x << "," << frame.height - 1 - y << std::endl;
        return false;
    }
    // The nearest of the three: the corner whose barycentric weight is the largest.
    int k = 0;
    for (int i = 1; i < 3; ++i)
        if (in.barycentric[i] > in.barycentric[k]) k = i;
    VertexPick p;
    p.object = size_t(in.object);
    p.object_label = in.object_label;
    p.index = in.indices[size_t(k)];
    p.local = in.trace[size_t(k)].local;
    p.instance_offset = in.trace[size_t(k)].world - glm::vec3(in.matrices.model * glm::vec4(p.local, 1.0f));
    picked_ = p;
    armed_ = false;
    update(scene, frame.width, frame.height);
    const VertexTrace& t = picked_->trace;
    // Said on the terminal too, in one line (and for the window tests).
    std::cerr << "vertex: " << p.object_label << " vertex " << p.index << ": local " << vec(t.local) << ", world "
              << vec(t.world) << ", eye " << vec(t.eye) << ", clip " << vec(t.clip) << ", ndc " << vec(t.ndc)
              << ", window " << vec(t.window) << std::endl;
    return true;
}

bool VertexTool::update(const Scene& scene, int frame_width, int frame_height) {
    if (!picked_) return false;
    if (picked_->object >= scene.objects.size()) {
        picked_.reset();
        return true;
    }
    VertexPick& p = *picked_;
    const MatrixChain m = matrixChain(scene, p.object, frame_width, frame_height);
    const VertexTrace t = traceVertex(m, p.local, p.instance_offset, frame_width, frame_height);
    const bool changed = t.window != p.trace.window || t.clip != p.trace.clip || t.world != p.trace.world ||
                         frame_width != p.frame_width || frame_height != p.frame_height;
    p.matrices = m;
    p.trace = t;
    p.trace.index = p.index;
    p.frame_width = frame_width;
    p.frame_height = frame_height;
    return changed;
}

}  // namespace sp
