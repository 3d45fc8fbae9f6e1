// Renderer::probe: the pixel inspector's GPU half (renderer.h).
//
// The scene is drawn again as draw() draws it, object by object with the same
// raster state, but with each program's probe variants (shaders/probe.glsl)
// into a 2x2 target that sits over the probed pixel: the viewport is the
// frame's, moved by (-ox, -oy) with ox, oy the pixel's coordinates rounded
// down to even numbers, so every fragment lands where it lands in the frame
// and the 2x2 quads that derivatives are taken over are the frame's quads.
// Two passes, since one has only seven outputs beside the colour. The winning
// fragment's quantities are read back, with its triangle from the mesh.
#include <algorithm>
#include <array>

#include <glm/gtc/type_ptr.hpp>

#include "render/raster_state.h"
#include "render/renderer.h"

#include "gl/scoped_state.h"
#include "geometry/cube_map.h"
#include "geometry/transforms.h"

namespace sp {

namespace {

constexpr int kProbeOutputs = 7;

// The 2x2 target: the colour (RGBA8, as the frame's), seven RGBA32F outputs, depth and stencil.
struct ProbeTarget {
    gl::Renderbuffer color = gl::makeRenderbuffer("probe colour"), depth = gl::makeRenderbuffer("probe depth");
    std::array<gl::Renderbuffer, kProbeOutputs> outputs{
        gl::makeRenderbuffer("probe 1"), gl::makeRenderbuffer("probe 2"), gl::makeRenderbuffer("probe 3"),
        gl::makeRenderbuffer("probe 4"), gl::makeRenderbuffer("probe 5"), gl::makeRenderbuffer("probe 6"),
        gl::makeRenderbuffer("probe 7")};
    gl::Framebuffer fbo;

    ProbeTarget(int width, int height) {
        gl::renderbufferStorage(color, GL_RGBA8, width, height);
        gl::renderbufferStorage(depth, GL_DEPTH24_STENCIL8, width, height);
        for (const auto& o : outputs) gl::renderbufferStorage(o, GL_RGBA32F, width, height);
        gl::FramebufferBuilder b("probe");
        b.renderbuffer(GL_COLOR_ATTACHMENT0, color);
        for (int i = 0; i < kProbeOutputs; ++i) b.renderbuffer(GLenum(GL_COLOR_ATTACHMENT1 + i), outputs[size_t(i)]);
        b.renderbuffer(GL_DEPTH_STENCIL_ATTACHMENT, depth);
        fbo = b.build();
    }
    void clear(const Vec3& background) const {
        const float bg[4] = {background[0], background[1], background[2], 1.0f};
        glClearBufferfv(GL_COLOR, 0, bg);
        const float none[4] = {0.0f, 0.0f, 0.0f, -1.0f};  // probe1.w = gl_FragCoord.z >= 0 where drawn
        for (int i = 1; i <= kProbeOutputs; ++i) glClearBufferfv(GL_COLOR, i, none);
        glDepthMask(GL_TRUE);
        glClearBufferfi(GL_DEPTH_STENCIL, 0, 1.0f, 0);
    }
    void drawToAll() const {
        std::array<GLenum, kProbeOutputs + 1> all{};
        for (int i = 0; i <= kProbeOutputs; ++i) all[size_t(i)] = GLenum(GL_COLOR_ATTACHMENT0 + i);
        glDrawBuffers(GLsizei(all.size()), all.data());
    }
    glm::vec4 read(int output, int px, int py) const {
        glm::vec4 v(0.0f);
        glReadBuffer(GLenum(GL_COLOR_ATTACHMENT0 + output));
        glReadPixels(px, py, 1, 1, GL_RGBA, GL_FLOAT, glm::value_ptr(v));
        return v;
    }
};

}  // namespace

// What the probe's two passes read at the pixel: each pass's outputs, and the colour the first drew.
struct Renderer::ProbeOutputs {
    std::array<glm::vec4, kProbeOutputs> pass1{}, pass2{};
    glm::vec3 colour{0.0f};
};

namespace {

ProbeProgram probeProgramOf(const ProgramVariant& v, ShadingModel model) {
    ProbeProgram p;
    static_cast<VariantFlags&>(p) = v;
    p.model = model;
    return p;
}

// The variant's probe twin for `pass`; a custom program is probed as Phong (its geometry only).
ProgramVariant probeVariant(ProgramVariant v, int pass) {
    if (v.kind == ProgramKind::Custom) {
        v.kind = ProgramKind::Phong;
        v.vertex_path.clear();
        v.fragment_path.clear();
        v.preset_dir.clear();
    }
    v.probe = pass;
    return v;
}

}  // namespace

std::optional<ProbeSample> Renderer::probe(const Scene& scene, const FrameInput& frame, int x, int y,
                                          std::optional<std::array<int, 3>> framebuffer) {
    if (x < 0 || y < 0 || x >= frame.width || y >= frame.height) return std::nullopt;
    // The probe's draws are not the frame's: the Stats panel's count stays the frame's.
    struct KeepDrawCalls {
        int& count;
        int frame;
        ~KeepDrawCalls() { count = frame; }
    } keep{draw_calls_, draw_calls_};
    ProbeSample sample;
    sample.x = x;
    sample.y = y;
    // The observer's inset is another camera's picture, not a fragment of this frame.
    if (scene.debug.observer && observerInset(0, 0, frame.width, frame.height).contains(x, y)) {
        sample.hit = ProbeSample::Hit::Observer;
        sample.framebuffer = framebuffer;
        return sample;
    }
    // A light marker in front of everything at the pixel: the picking buffer says so.
    if (scene.debug.show_lights) {
        const PickResult picked = pick(scene, frame, x, y);
        if (picked.light >= 0) {
            sample.hit = ProbeSample::Hit::LightMarker;
            sample.light_marker = picked.light;
            return sample;
        }
    }
    ProbeOutputs out;
    probePasses(scene, frame, x, y, false, out);
    sample.probe_color = out.colour;
    if (framebuffer) {
        const glm::ivec3 c = glm::ivec3(glm::round(glm::clamp(sample.probe_color, 0.0f, 1.0f) * 255.0f));
        const glm::ivec3 fb((*framebuffer)[0], (*framebuffer)[1], (*framebuffer)[2]);
        const glm::ivec3 d = glm::abs(c - fb);
        if (std::max({d.x, d.y, d.z}) > 1) {
            // exact = true: a target the frame's size, scissored to the pixel's quad, for when the fast one
            // disagrees with the frame (probePasses says why).
            probePasses(scene, frame, x, y, true, out);
            sample.probe_color = out.colour;
            sample.exact = true;
        }
        sample.framebuffer = framebuffer;
    }
    if (out.pass1[0].w < 0.0f) {  // nothing drawn there: the background, or the sky
        if (skybox_.ready()) describeSky(scene, frame, x, y, sample);
        return sample;
    }
    describeFragment(scene, out, sample);
    return sample;
}

// exact = false: the 2x2 target under a moved viewport (fast). exact = true: a target the frame's
// size, scissored to the pixel's quad, for when the fast one disagrees with the frame: moving the
// viewport rounds the vertices' window coordinates differently in their last bits, which decides
// a depth tie (z-fighting) the other way. The exact target is larger (up to the frame's size) and
// costs llvmpipe its allocation: 26 ms at the centre of a 1280x720 frame of the default preset, where
// the fast probe takes 1 ms (bench/inspector_bench.sh).
void Renderer::probePasses(const Scene& scene, const FrameInput& frame, int x, int y, bool exact, ProbeOutputs& out) {
    const int ox = x & ~1, oy = y & ~1;
    // The exact target reaches only as far as the pixel's quad: the viewport stays the frame's, and what
    // falls outside the target is not drawn.
    ProbeTarget target(exact ? ox + 2 : 2, exact ? oy + 2 : 2);
    const int px = exact ? x : x - ox, py = exact ? y : y - oy;
    const gl::ScopedFramebuffer bound(target.fbo.id());
    const gl::ScopedViewport viewport(exact ? 0 : -ox, exact ? 0 : -oy, frame.width, frame.height);
    if (exact) {
        glEnable(GL_SCISSOR_TEST);
        glScissor(ox, oy, 2, 2);
    } else {
        glDisable(GL_SCISSOR_TEST);
    }
    glDisable(GL_BLEND);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    skybox_.bind();
    for (int pass = 1; pass <= 2; ++pass) {
        target.clear(scene.background.color);
        if (pass == 1 && skybox_.ready()) {
            // The sky behind, as the frame draws it, into the colour alone: where no object is drawn the
            // probe's colour is the frame's, and its outputs still say "nothing drawn here".
            const GLenum colour_only[1] = {GL_COLOR_ATTACHMENT0};
            glDrawBuffers(1, colour_only);
            drawSky(scene, frame);
            target.drawToAll();
        }
        // The frame's draws, each program swapped for its probe variant, with the ids the probe writes.
        size_t object = 0;
        DrawHooks hooks;
        hooks.program = [&](const CachedProgram&, const ProgramVariant& variant) {
            return programs_.get(probeVariant(variant, pass));
        };
        hooks.uniforms = [&](const CachedProgram& p, int part) {
            glUniform1f(p.location(UniformId::ProbeObject), float(object));
            glUniform1f(p.location(UniformId::ProbePart), float(part));
        };
        hooks.lines_and_points = false;
        for (object = 0; object < scene.objects.size() && object < objects_.size(); ++object) {
            const ObjectGpu& og = objects_[object];
            if (!scene.objects[object].visible || !og.mesh || !og.variant) continue;
            const CachedProgram* program = programs_.find(og.program_key);
            if (!program) continue;
            drawObject(scene, object, frame, *program, &hooks);
            og.textures->unbind();
        }
        auto& outputs = pass == 1 ? out.pass1 : out.pass2;
        for (int o = 0; o < kProbeOutputs; ++o) outputs[size_t(o)] = target.read(o + 1, px, py);
        if (pass == 1) out.colour = glm::vec3(target.read(0, px, py));
    }
    restoreRasterState();
    glDisable(GL_SCISSOR_TEST);
    skybox_.unbind();
}

// The sky at pixel (x, y): the direction through its centre (shaders/skybox.frag), the face and texel
// the GPU's cube-map lookup reads (geometry/cube_map.h), and that texel's colour.
void Renderer::describeSky(const Scene& scene, const FrameInput& frame, int x, int y, ProbeSample& sample) const {
    const SkyMatrices m = skyMatrices(scene, frame);
    const glm::vec2 ndc((float(x) + 0.5f) / float(frame.width) * 2.0f - 1.0f,
                        (float(y) + 0.5f) / float(frame.height) * 2.0f - 1.0f);
    ProbeSample::Sky sky;
    sky.direction = skyDirection(m.view, m.projection, ndc);
    sky.face_size = skybox_.faceSize();
    sky.lookup = cubeMapTexel(sky.direction, sky.face_size);
    sky.texel_color = skybox_.texel(sky.lookup.face, sky.lookup.texel.x, sky.lookup.texel.y);
    sample.sky_hit = sky;
}

// The fragment's quantities as the probe variants wrote them (shaders/probe.glsl), the object and
// part that drew it, its program, surface and triangle.
void Renderer::describeFragment(const Scene& scene, const ProbeOutputs& out, ProbeSample& sample) const {
    const auto& pass1 = out.pass1;
    const auto& pass2 = out.pass2;
    const int object = int(pass2[3].z + 0.5f), part = int(std::lround(pass2[3].w));
    if (object < 0 || size_t(object) >= scene.objects.size() || size_t(object) >= objects_.size()) return;
    const SceneObject& obj = scene.objects[size_t(object)];
    const ObjectGpu& og = objects_[size_t(object)];
    sample.hit = ProbeSample::Hit::Object;
    sample.object = object;
    sample.p = glm::vec3(pass1[0]);
    sample.frag_z = pass1[0].w;
    sample.n_interp = glm::vec3(pass1[1]);
    sample.n = glm::vec3(pass1[2]);
    sample.instance = int(std::lround(pass1[2].w));
    sample.uv_in = glm::vec2(pass1[3].x, pass1[3].y);
    sample.uv = glm::vec2(pass1[3].z, pass1[3].w);
    sample.texel = glm::vec3(pass1[4]);
    sample.specular_scale = pass1[4].w;
    sample.base = glm::vec3(pass1[5]);
    sample.front_facing = pass1[5].w > 0.0f;
    sample.uv_derivatives = pass1[6];
    sample.sky = glm::vec3(pass2[0]);
    sample.normal_texel = glm::vec3(pass2[1]);
    sample.height = pass2[1].w;
    sample.tangent = glm::vec3(pass2[2]);
    sample.handedness = pass2[2].w;

    const ShadingModel model = effectiveShading(scene, obj).model;
    const PartGpu* drawn_part = part >= 0 && size_t(part) < og.parts.size() ? &og.parts[size_t(part)] : nullptr;
    const bool own_program = drawn_part && drawn_part->variant && programs_.find(drawn_part->program_key);
    sample.program = probeProgramOf(own_program ? *drawn_part->variant : *og.variant, model);
    sample.surface = drawn_part ? drawn_part->surface : presetSurface(obj);
    const size_t first_triangle = drawn_part ? drawn_part->range.first / 3 : 0;
    if (drawn_part) {
        sample.part = part;
        sample.part_material = drawn_part->material;
    }
    sample.triangle = uint32_t(first_triangle + size_t(std::max(0.0f, pass1[1].w) + 0.5f));
    og.mesh->readTriangle(sample.triangle, sample.indices, sample.vertices);
    const TextureSet* textures = drawn_part ? drawn_part->textures.get() : og.textures.get();
    if (const GpuTexture* t = textures ? textures->slot(TextureRole::Diffuse) : nullptr)
        sample.diffuse_texture = {t->width, t->height, t->levels};
}

}  // namespace sp
