#include "render/gizmos.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/type_ptr.hpp>

#include "geometry/transforms.h"

namespace sp {

std::vector<GizmoLine> axisLines() {
    return {{{0, 0, 0}, {kAxisLength, 0, 0}, {1.0f, 0.2f, 0.2f}},
            {{0, 0, 0}, {0, kAxisLength, 0}, {0.2f, 1.0f, 0.2f}},
            {{0, 0, 0}, {0, 0, kAxisLength}, {0.3f, 0.5f, 1.0f}}};
}

std::vector<GizmoLine> lightLines(const Scene& scene, int object) {
    std::vector<GizmoLine> out;
    if (object < 0 || size_t(object) >= scene.objects.size()) return out;
    const glm::vec3 centre = toGlm(scene.objects[size_t(object)].transform.translate);
    for (const Light& l : scene.lights) {
        if (!l.enabled) continue;
        const float peak = std::max({l.color[0], l.color[1], l.color[2], 1e-6f});
        out.push_back({toGlm(l.position), centre, toGlm(l.color) / std::max(peak, 1.0f)});
    }
    return out;
}

namespace {

struct Frame3 {
    glm::vec3 eye, forward, right, up;
};
Frame3 cameraFrame(const CameraSettings& c) {
    Frame3 f;
    f.eye = toGlm(c.position);
    f.forward = glm::normalize(toGlm(c.target) - f.eye);
    f.right = glm::normalize(glm::cross(f.forward, toGlm(c.up)));
    f.up = glm::cross(f.right, f.forward);
    return f;
}

// The corners of the frustum's cross-section at distance d in front of the eye: bl, br, tr, tl.
std::array<glm::vec3, 4> section(const CameraSettings& c, const Frame3& f, float aspect, float d) {
    float h = c.projection == Projection::Perspective ? d * std::tan(glm::radians(c.fov_y) * 0.5f) : c.ortho_height * 0.5f;
    float w = h * aspect;
    const glm::vec3 centre = f.eye + f.forward * d;
    return {centre - f.right * w - f.up * h, centre + f.right * w - f.up * h, centre + f.right * w + f.up * h,
            centre - f.right * w + f.up * h};
}

void rectangle(std::vector<GizmoLine>& out, const std::array<glm::vec3, 4>& r, const glm::vec3& colour, bool dashed) {
    for (int i = 0; i < 4; ++i) {
        const glm::vec3 a = r[size_t(i)], b = r[size_t((i + 1) % 4)];
        if (!dashed) {
            out.push_back({a, b, colour});
            continue;
        }
        const int dashes = 12;
        for (int k = 0; k < dashes; k += 2)
            out.push_back({glm::mix(a, b, float(k) / dashes), glm::mix(a, b, float(k + 1) / dashes), colour});
    }
}

float shownFar(const CameraSettings& c) {
    const float distance = glm::distance(toGlm(c.position), toGlm(c.target));
    return std::min(c.far, std::max(kObserverFarCut * distance, c.near * 2.0f));
}

}  // namespace

std::vector<GizmoLine> frustumLines(const CameraSettings& c, float aspect) {
    std::vector<GizmoLine> out;
    const Frame3 f = cameraFrame(c);
    const float far = shownFar(c);
    const auto n = section(c, f, aspect, c.near), fr = section(c, f, aspect, far);
    rectangle(out, n, {1.0f, 0.9f, 0.2f}, false);
    rectangle(out, fr, {1.0f, 0.55f, 0.1f}, far < c.far);
    for (int i = 0; i < 4; ++i) out.push_back({n[size_t(i)], fr[size_t(i)], {0.9f, 0.9f, 0.9f}});
    if (c.projection == Projection::Perspective)
        for (int i = 0; i < 4; ++i) out.push_back({f.eye, n[size_t(i)], {0.9f, 0.9f, 0.9f}});
    out.push_back({f.eye, f.eye + f.forward * far, {0.5f, 0.5f, 0.5f}});  // the line of sight
    const float icon = 0.1f * glm::distance(toGlm(c.position), toGlm(c.target));
    if (icon > c.near) {
        const auto body = section(c, f, aspect, icon);
        rectangle(out, body, {0.3f, 0.9f, 1.0f}, false);
        for (const glm::vec3& p : body) out.push_back({f.eye, p, {0.3f, 0.9f, 1.0f}});
    }
    return out;
}

CameraSettings observerCamera(const CameraSettings& main, float aspect) {
    const Frame3 f = cameraFrame(main);
    const float far = shownFar(main);
    const auto fr = section(main, f, aspect, far);
    // Look at the middle of the shown frustum, from the right and above, back far enough for all of it.
    const glm::vec3 middle = f.eye + f.forward * (0.5f * far);
    float radius = glm::distance(middle, f.eye);
    for (const glm::vec3& p : fr) radius = std::max(radius, glm::distance(middle, p));
    const glm::vec3 from = glm::normalize(f.right * 1.0f + f.up * 0.9f - f.forward * 0.1f);
    CameraSettings o;
    o.projection = Projection::Perspective;
    o.fov_y = 45.0f;
    const float back = radius / std::tan(glm::radians(o.fov_y) * 0.5f);
    auto vec = [](const glm::vec3& v) { return Vec3{v.x, v.y, v.z}; };
    o.position = vec(middle + from * back);
    o.target = vec(middle);
    o.up = vec(f.up);
    o.near = std::max(back * 0.01f, 1e-3f);
    o.far = back * 3.0f;
    return o;
}

InsetRect observerInset(int origin_x, int origin_y, int width, int height) {
    InsetRect r;
    r.width = std::max(16, width * 2 / 5);
    r.height = std::max(16, height * 2 / 5);
    r.x = origin_x + width - r.width - 8;
    r.y = origin_y + 8;
    return r;
}

float gizmoLineWidth(int frame_height) {
    GLfloat range[2] = {1.0f, 1.0f};
    glGetFloatv(GL_ALIASED_LINE_WIDTH_RANGE, range);
    return std::clamp(std::round(float(frame_height) / 540.0f), 2.0f, std::max(range[1], 1.0f));
}

void GizmoRenderer::draw(const CachedProgram& program, const std::vector<GizmoLine>& lines, const glm::mat4& vp,
                         float width) {
    if (lines.empty()) return;
    glLineWidth(width);
    if (!vao_) {
        vao_ = gl::makeVertexArray("gizmo lines");
        buffer_ = gl::makeBuffer("gizmo lines");
        glBindVertexArray(vao_.id());
        glBindBuffer(GL_ARRAY_BUFFER, buffer_.id());
        glEnableVertexAttribArray(0);
        glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
        glEnableVertexAttribArray(1);
        glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));
    }
    std::vector<float> data;
    data.reserve(lines.size() * 12);
    for (const GizmoLine& l : lines)
        for (const glm::vec3& p : {l.a, l.b}) data.insert(data.end(), {p.x, p.y, p.z, l.color.r, l.color.g, l.color.b});
    glBindVertexArray(vao_.id());
    glBindBuffer(GL_ARRAY_BUFFER, buffer_.id());
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(data.size() * sizeof(float)), data.data(), GL_STREAM_DRAW);
    glUseProgram(program.id());
    glUniformMatrix4fv(program.location(UniformId::GizmoViewProjection), 1, GL_FALSE, glm::value_ptr(vp));
    const GLint alpha = program.location(UniformId::GizmoAlpha);
    glDisable(GL_CULL_FACE);
    glDepthMask(GL_FALSE);
    // Through surfaces, faint; then in front of them, full.
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDisable(GL_DEPTH_TEST);
    glUniform1f(alpha, 0.3f);
    glDrawArrays(GL_LINES, 0, GLsizei(lines.size() * 2));
    glDisable(GL_BLEND);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glUniform1f(alpha, 1.0f);
    glDrawArrays(GL_LINES, 0, GLsizei(lines.size() * 2));
    glDepthMask(GL_TRUE);
    glDepthFunc(GL_LESS);
    glBindVertexArray(0);
    glLineWidth(1.0f);
}

}  // namespace sp
