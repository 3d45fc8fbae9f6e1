#include "inspect/fragment_inspector.h"

#include "geometry/cube_map.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "inspect/formulas.h"
#include "geometry/transforms.h"

namespace sp {

namespace f = formulas;

std::string formatNumber(float v) {
    if (!std::isfinite(v)) return std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", double(v));
    std::string s = buf;
    return s == "-0" ? "0" : s;
}

std::string formatVector(const glm::vec3& v) {
    return "(" + formatNumber(v.x) + ", " + formatNumber(v.y) + ", " + formatNumber(v.z) + ")";
}

std::string formatVector(const glm::vec2& v) { return "(" + formatNumber(v.x) + ", " + formatNumber(v.y) + ")"; }

namespace {

std::array<int, 3> to255(const glm::vec3& c) {
    const glm::vec3 s = glm::clamp(c, glm::vec3(0.0f), glm::vec3(1.0f));
    return {int(std::lround(s.x * 255.0f)), int(std::lround(s.y * 255.0f)), int(std::lround(s.z * 255.0f))};
}

// One light's three terms at one point, with what went into them.
struct PointTerms {
    glm::vec3 u_l{0.0f}, u_r{0.0f}, c_l{0.0f};
    float distance = 0.0f, attenuation = 1.0f, n_dot_l = 0.0f, r_dot_v = 0.0f;
    glm::vec3 ambient{0.0f}, diffuse{0.0f}, specular{0.0f};
};

// `cel_levels` > 0: toon_target = diffuse, the diffuse factor quantized to that many levels.
PointTerms lightAt(const Light& light, const glm::vec3& p, const glm::vec3& n, const glm::vec3& eye,
                   const MaterialSettings& m, float alpha_s, const glm::vec3& c_o, int cel_levels) {
    PointTerms t;
    const glm::vec3 p_l = toGlm(light.position);
    t.u_l = f::unitToLight(p, p_l);
    t.distance = glm::length(p_l - p);
    t.attenuation = f::attenuationFactor(t.distance, light.attenuation_distance);
    t.c_l = toGlm(light.color) * t.attenuation;
    t.u_r = f::reflectedLight(t.u_l, n);
    const glm::vec3 u_v = f::unitToEye(p, eye);
    t.n_dot_l = glm::dot(n, t.u_l);
    t.r_dot_v = glm::dot(t.u_r, u_v);
    t.ambient = f::ambientTerm(m.ambient, t.c_l, c_o);
    t.diffuse = cel_levels > 0 ? f::diffuseTermOfFactor(m.diffuse, f::toonDiffuseFactor(t.n_dot_l, cel_levels), t.c_l, c_o)
                               : f::diffuseTerm(m.diffuse, n, t.u_l, t.c_l, c_o);
    t.specular = f::specularTerm(alpha_s, t.u_r, u_v, m.shininess, t.c_l);
    return t;
}

std::string ambientFormula(float alpha_a, const glm::vec3& c_l, const glm::vec3& c_o, const glm::vec3& v) {
    return "alpha_a C_l C_o = " + formatNumber(alpha_a) + " x " + formatVector(c_l) + " x " + formatVector(c_o) +
           " = " + formatVector(v);
}
std::string diffuseFormula(float alpha_d, float n_dot_l, const glm::vec3& c_l, const glm::vec3& c_o,
                           const glm::vec3& v, int cel_levels) {
    if (cel_levels > 0)
        return "alpha_d floor((n . u_l)+ N) / N C_l C_o = " + formatNumber(alpha_d) + " x floor(" +
               formatNumber(std::max(n_dot_l, 0.0f)) + " x " + std::to_string(cel_levels) + ") / " +
               std::to_string(cel_levels) + " x " + formatVector(c_l) + " x " + formatVector(c_o) + " = " + formatVector(v);
    return "alpha_d (n . u_l)+ C_l C_o = " + formatNumber(alpha_d) + " x " + formatNumber(std::max(n_dot_l, 0.0f)) +
           " x " + formatVector(c_l) + " x " + formatVector(c_o) + " = " + formatVector(v);
}
std::string specularFormula(float alpha_s, float r_dot_v, float s, const glm::vec3& c_l, const glm::vec3& v) {
    return "alpha_s (u_r . u_v)+^s C_l = " + formatNumber(alpha_s) + " x " + formatNumber(std::max(r_dot_v, 0.0f)) +
           "^" + formatNumber(s) + " x " + formatVector(c_l) + " = " + formatVector(v);
}

// A wrap mode folding a texture coordinate into [0, 1] (surface.glsl's wrapCoordinate).
float wrapCoordinate(float x, WrapMode mode) {
    if (mode == WrapMode::Repeat) return x - std::floor(x);
    if (mode == WrapMode::MirroredRepeat) {
        const float m = x - 2.0f * std::floor(x / 2.0f);
        return m > 1.0f ? 2.0f - m : m;
    }
    return std::clamp(x, 0.0f, 1.0f);
}

MipInspection mipOf(const ProbeSample& s) {
    MipInspection mip;
    const ProbeTexture& t = s.diffuse_texture;
    if (!s.program.diffuse_map || t.width <= 0) return mip;
    const TextureSettings& ts = s.surface.texture;
    mip.sampled = true;
    mip.lambda = f::mipLambda(s.uv_derivatives, t.width, t.height, ts.lod_bias, ts.min_lod, ts.max_lod);
    const int top = std::max(0, t.levels - 1);
    const std::string size = std::to_string(t.width) + "x" + std::to_string(t.height);
    const std::string rho = "lambda = log2(rho) + bias = " + formatNumber(mip.lambda) + " (texture " + size + ", " +
                            std::to_string(t.levels) + " level" + (t.levels == 1 ? "" : "s") + ")";
    if (mip.lambda <= 0.0f) {
        mip.how = rho + ": magnified, mag_filter " + toString(ts.mag_filter) + " reads level 0";
        return mip;
    }
    if (!usesMipmaps(ts.min_filter) || top == 0) {
        mip.how = rho + ": minified, min_filter " + std::string(toString(ts.min_filter)) + " reads level 0";
        return mip;
    }
    if (ts.min_filter == TextureFilter::NearestMipmapNearest || ts.min_filter == TextureFilter::LinearMipmapNearest) {
        // GL 4.6 (8.15): d = 0 for lambda <= 1/2, else ceil(lambda + 1/2) - 1, at most q.
        const float d = mip.lambda <= 0.5f ? 0.0f : std::ceil(mip.lambda + 0.5f) - 1.0f;
        mip.level = std::min(d, float(top));
        mip.how = rho + ": the nearest level, " + formatNumber(mip.level);
    } else {
        mip.level = std::min(mip.lambda, float(top));
        const float lo = std::floor(mip.level);
        mip.how = rho + ": levels " + formatNumber(lo) + " and " + formatNumber(std::min(lo + 1.0f, float(top))) +
                  " blended, " + formatNumber(100.0f * (mip.level - lo)) + "% of the second";
    }
    if (ts.anisotropy > 1.0f) mip.how += "; anisotropic filtering picks its level from the shorter axis instead";
    return mip;
}

}  // namespace

// The projection in the notes' form, its entries named and then given their numbers: θ = fov_y and the
// aspect ratio r = W / H of the frame (the window's view, or the image).
std::string projectionFormula(const CameraSettings& c, int frame_width, int frame_height) {
    const float r = float(frame_width) / float(std::max(frame_height, 1));
    const std::string n = formatNumber(c.near), f = formatNumber(c.far);
    const std::string depth = "−(f + n)/(f − n) = " + formatNumber(-(c.far + c.near) / (c.far - c.near)) +
                              ", −2 f n/(f − n) = " + formatNumber(-2.0f * c.far * c.near / (c.far - c.near));
    const std::string frame = "r = W/H = " + std::to_string(frame_width) + "/" + std::to_string(frame_height) + " = " +
                              formatNumber(r) + ", n = " + n + ", f = " + f;
    if (c.projection == Projection::Orthographic) {
        const float h = 0.5f * c.ortho_height;
        return "P = diag(1/(r h), 1/h, −2/(f − n), 1) with the last column (0, 0, −(f + n)/(f − n), 1); h = ortho_height/2 = " +
               formatNumber(h) + ", " + frame + ": 1/(r h) = " + formatNumber(1.0f / (r * h)) + ", 1/h = " +
               formatNumber(1.0f / h) + ", −2/(f − n) = " + formatNumber(-2.0f / (c.far - c.near));
    }
    const float cot = 1.0f / std::tan(glm::radians(c.fov_y) * 0.5f);
    return "P = [1/(r tan(θ/2)) 0 0 0; 0 1/tan(θ/2) 0 0; 0 0 −(f + n)/(f − n) −2 f n/(f − n); 0 0 −1 0], θ = fov_y = " +
           formatNumber(c.fov_y) + "°, " + frame + ": 1/tan(θ/2) = " + formatNumber(cot) + ", 1/(r tan(θ/2)) = " +
           formatNumber(cot / r) + ", " + depth;
}

MatrixChain matrixChain(const Scene& scene, size_t object, int frame_width, int frame_height) {
    MatrixChain m;
    const CameraSettings& c = scene.camera;
    const float aspect = float(frame_width) / float(std::max(frame_height, 1));
    if (object < scene.objects.size()) {
        const TransformSettings& t = scene.objects[object].transform;
        m.model = modelMatrix(t);
        m.model_formula = "Model = T R S, T = translate " + formatVector(toGlm(t.translate)) +
                          ", R = Rz Ry Rx of " + formatVector(toGlm(t.rotate)) + " degrees, S = scale " +
                          formatVector(toGlm(t.scale));
    }
    m.view = viewMatrix(c);
    m.view_formula = "View = look-at(eye " + formatVector(toGlm(c.position)) + ", target " + formatVector(toGlm(c.target)) +
                     ", up " + formatVector(toGlm(c.up)) + ")";
    m.projection = projectionMatrix(c, aspect);
    m.projection_formula = projectionFormula(c, frame_width, frame_height);
    m.mvp = m.projection * m.view * m.model;
    return m;
}

VertexTrace traceVertex(const MatrixChain& m, const glm::vec3& local, const glm::vec3& instance_offset, int frame_width,
                        int frame_height) {
    VertexTrace v;
    v.local = local;
    v.world = glm::vec3(m.model * glm::vec4(local, 1.0f)) + instance_offset;
    v.eye = m.view * glm::vec4(v.world, 1.0f);
    v.clip = m.projection * v.eye;
    v.ndc = glm::vec3(v.clip) / v.clip.w;
    v.window = {(v.ndc.x + 1.0f) * 0.5f * float(frame_width), (v.ndc.y + 1.0f) * 0.5f * float(frame_height),
                0.5f * v.ndc.z + 0.5f};
    return v;
}

namespace {

// The sky through the pixel: the direction, the cube face and the texel there. The colour is the cube map
// sampled with the skybox's filter, as the frame drew it (the probe draws the sky too).
void inspectSky(const ProbeSample& s, Inspection& r) {
    const ProbeSample::Sky& sky = *s.sky_hit;
    SkyInspection k;
    k.direction = sky.direction;
    k.face = cubeFaceName(sky.lookup.face);
    k.face_size = sky.face_size;
    k.st = sky.lookup.st;
    k.texel = sky.lookup.texel;
    k.texel_color = sky.texel_color;
    k.formula = "d = normalize((P R)⁻¹ (x_ndc, y_ndc, 1, 1)) = " + formatVector(sky.direction) + "; face " + k.face +
                " (its largest |component|), (s, t) = " + formatVector(k.st) + ", texel (" + std::to_string(k.texel.x) +
                ", " + std::to_string(k.texel.y) + ") of " +
                std::to_string(k.face_size) + " x " + std::to_string(k.face_size);
    r.notes.push_back("the skybox: the cube map in the direction d through the pixel's centre");
    r.final_color = glm::clamp(s.probe_color, 0.0f, 1.0f);
    r.sky_hit = k;
}

// A pixel that is not a surface's fragment: the observer inset, a light marker or the background.
// False when the probe hit an object.
bool inspectNotAnObject(const Scene& scene, const ProbeSample& s, Inspection& r) {
    if (s.hit == ProbeSample::Hit::Observer) {
        r.hit = "observer";
        r.evaluated = false;
        r.notes.push_back("the observer inset ([debug] observer): the scene and this camera's frustum seen from a "
                          "second camera, not a fragment of this view");
        if (s.framebuffer) r.final_color = glm::vec3((*s.framebuffer)[0], (*s.framebuffer)[1], (*s.framebuffer)[2]) / 255.0f;
        r.final_255 = to255(r.final_color);
        return true;
    }
    if (s.hit == ProbeSample::Hit::LightMarker) {
        r.hit = "light_marker";
        r.object = s.light_marker;
        r.object_label = "lights." + std::to_string(s.light_marker);
        r.evaluated = false;
        r.notes.push_back("a light marker ([debug] show_lights): drawn unlit in the light's colour");
        if (s.light_marker >= 0 && size_t(s.light_marker) < scene.lights.size()) {
            const Light& l = scene.lights[size_t(s.light_marker)];
            const float peak = std::max({l.color[0], l.color[1], l.color[2], 1.0f});
            r.final_color = l.enabled ? toGlm(l.color) / peak : glm::vec3(0.25f);
            r.evaluated = true;
        }
        r.final_255 = to255(r.final_color);
        return true;
    }
    if (s.hit == ProbeSample::Hit::Background || s.object < 0 || size_t(s.object) >= scene.objects.size()) {
        r.hit = "background";
        r.final_color = toGlm(scene.background.color);
        if (s.sky_hit) inspectSky(s, r);
        else if (!scene.skybox.source.empty()) r.final_color = s.probe_color;
        r.final_255 = to255(r.final_color);
        return true;
    }
    return false;
}

// The triangle the fragment came from, in world space, as mesh.vert moves its vertices.
struct WorldTriangle {
    std::array<glm::vec3, 3> p, n;
    glm::vec3 eye{0.0f};
};

// mesh.vert: the triangle through Model (with the instance's offset), the barycentric coordinates,
// the transformation chain with each vertex traced through it, and the depth of the fragment.
WorldTriangle inspectVertexStage(const Scene& scene, const SceneObject& obj, const ProbeSample& s, int frame_width,
                                 int frame_height, Inspection& r) {
    WorldTriangle t;
    t.eye = toGlm(scene.camera.position);
    r.u_v = f::unitToEye(s.p, t.eye);
    const glm::mat4 model = modelMatrix(obj.transform);
    const glm::mat3 normal_matrix = normalMatrix(model);
    const glm::vec3 offset = obj.instances.total() > 1
                                 ? f::instanceOffset(s.instance, obj.instances.count, toGlm(obj.instances.spacing))
                                 : glm::vec3(0.0f);
    for (int k = 0; k < 3; ++k) {
        t.p[size_t(k)] = glm::vec3(model * glm::vec4(s.vertices[size_t(k)].position, 1.0f)) + offset;
        t.n[size_t(k)] = glm::normalize(normal_matrix * s.vertices[size_t(k)].normal);
    }
    r.barycentric = f::barycentric(s.p, t.p);
    r.areas = f::barycentricAreas(s.p, t.p);
    const auto ratio = [&](const char* name, const char* sub, float a, float b) {
        return std::string(name) + " = A_" + sub + " / A = " + formatNumber(a) + " / " + formatNumber(r.areas.whole) + " = " +
               formatNumber(b);
    };
    r.barycentric_formula = "p = alpha p_1 + beta p_2 + gamma p_3 (p_1, p_2, p_3 the triangle's vertices in order); A = "
                            "|(p_2 - p_1) x (p_3 - p_1)| / 2, A_1 = area(p, p_2, p_3), A_2 = area(p_1, p, p_3), A_3 = "
                            "area(p_1, p_2, p) in world space: " + ratio("alpha", "1", r.areas.a1, r.barycentric.x) + ", " +
                            ratio("beta", "2", r.areas.a2, r.barycentric.y) + ", " +
                            ratio("gamma", "3", r.areas.a3, r.barycentric.z);
    r.matrices = matrixChain(scene, size_t(s.object), frame_width, frame_height);
    for (int k = 0; k < 3; ++k) {
        r.trace[size_t(k)] = traceVertex(r.matrices, s.vertices[size_t(k)].position, offset, frame_width, frame_height);
        r.trace[size_t(k)].index = s.indices[size_t(k)];
    }
    // Depth: z_eye, z_ndc = z_clip / w_clip, d = (z_ndc + 1) / 2.
    const float aspect = float(frame_width) / float(std::max(frame_height, 1));
    const glm::vec4 eye_p = viewMatrix(scene.camera) * glm::vec4(s.p, 1.0f);
    const glm::vec4 clip = projectionMatrix(scene.camera, aspect) * eye_p;
    r.z_eye = eye_p.z;
    r.z_ndc = clip.z / clip.w;
    r.depth = f::depthBufferValue(r.z_ndc);
    r.depth_bits = f::depthBufferBits(r.depth);
    return t;
}

void copyGeometry(const PointTerms& t, const Light& light, LightInspection& li) {
    const float d_att = light.attenuation_distance;
    li.attenuation_formula =
        d_att > 0.0f ? "1 - min(d / d_att, 1) = 1 - min(" + formatNumber(t.distance) + " / " + formatNumber(d_att) +
                           ", 1) = " + formatNumber(t.attenuation) + "; C_l = " + formatNumber(t.attenuation) + " x " +
                           formatVector(toGlm(light.color)) + " = " + formatVector(t.c_l)
                     : "d_att = 0: no attenuation (factor 1); C_l = " + formatVector(t.c_l);
    li.u_l = t.u_l;
    li.u_r = t.u_r;
    li.distance = t.distance;
    li.attenuation = t.attenuation;
    li.c_l = t.c_l;
    li.n_dot_l = t.n_dot_l;
    li.r_dot_v = t.r_dot_v;
}

// gouraud.vert: one light's terms lit at each vertex with its own normal and colour, then interpolated.
void inspectGouraudLight(const Light& light, const ProbeSample& s, const WorldTriangle& t, const glm::vec3& b, int cel,
                         LightInspection& li) {
    const ProbeProgram& prog = s.program;
    const MaterialSettings& m = s.surface.material;
    const glm::vec3 eye = t.eye;
    const auto& pw = t.p;
    const auto& nw = t.n;
    // Lit at each vertex with its own normal and colour, then interpolated: T = alpha T0 + beta T1 + gamma T2.
    std::array<PointTerms, 3> at;
    for (int k = 0; k < 3; ++k) {
        const glm::vec3 c_o = prog.vertex_color ? s.vertices[size_t(k)].color : toGlm(m.color);
        at[size_t(k)] = lightAt(light, pw[size_t(k)], nw[size_t(k)], eye, m, m.specular, c_o, cel);
    }
    const PointTerms here = lightAt(light, s.p, s.n, eye, m, m.specular, toGlm(m.color), cel);
    copyGeometry(here, light, li);
    auto mix3 = [&](glm::vec3 PointTerms::*term) {
        return b.x * (at[0].*term) + b.y * (at[1].*term) + b.z * (at[2].*term);
    };
    auto describe = [&](const char* what, glm::vec3 PointTerms::*term, const glm::vec3& factor,
                        const char* factor_name, const glm::vec3& v) {
        return std::string(what) + " at the vertices " + formatVector(at[0].*term) + ", " +
               formatVector(at[1].*term) + ", " + formatVector(at[2].*term) + "; interpolated with " +
               formatVector(b) + ", times " + factor_name + " " + formatVector(factor) + " = " +
               formatVector(v);
    };
    const glm::vec3 scale(s.specular_scale);
    li.ambient.value = s.texel * mix3(&PointTerms::ambient);
    li.diffuse.value = s.texel * mix3(&PointTerms::diffuse);
    li.specular.value = scale * mix3(&PointTerms::specular);
    li.ambient.formula = describe("alpha_a C_l C_o", &PointTerms::ambient, s.texel, "the texel", li.ambient.value);
    li.diffuse.formula =
        describe("alpha_d (n_k . u_l)+ C_l C_o", &PointTerms::diffuse, s.texel, "the texel", li.diffuse.value);
    li.specular.formula = describe("alpha_s (u_r . u_v)+^s C_l", &PointTerms::specular, scale,
                                   "the specular map", li.specular.value);
}

// phong.frag, flat.frag: one light's terms at the fragment; flat once for the face, at its centroid with
// its geometric normal.
void inspectFragmentLight(const Light& light, const ProbeSample& s, const WorldTriangle& t, int cel, LightInspection& li) {
    const ProbeProgram& prog = s.program;
    const MaterialSettings& m = s.surface.material;
    const auto& pw = t.p;
    const auto& nw = t.n;
    // Phong at the fragment; flat once for the face, at its centroid with its geometric normal.
    glm::vec3 p = s.p, n = s.n, c_o = s.texel * s.base;
    float alpha_s = m.specular * s.specular_scale;
    if (prog.model == ShadingModel::Flat) {
        p = (pw[0] + pw[1] + pw[2]) / 3.0f;
        n = f::faceNormal(pw, nw);
        c_o = prog.vertex_color ? (s.vertices[0].color + s.vertices[1].color + s.vertices[2].color) / 3.0f
                                : toGlm(m.color);
        alpha_s = m.specular;
    }
    const PointTerms terms = lightAt(light, p, n, t.eye, m, alpha_s, c_o, cel);
    copyGeometry(terms, light, li);
    li.ambient.value = terms.ambient;
    li.diffuse.value = terms.diffuse;
    li.specular.value = terms.specular;
    li.ambient.formula = ambientFormula(m.ambient, terms.c_l, c_o, terms.ambient);
    li.diffuse.formula = diffuseFormula(m.diffuse, terms.n_dot_l, terms.c_l, c_o, terms.diffuse, cel);
    li.specular.formula = specularFormula(alpha_s, terms.r_dot_v, m.shininess, terms.c_l, terms.specular);
    if (prog.model == ShadingModel::Flat) {
        // The face's lighting, then this fragment's texel and specular map (flat.frag).
        li.ambient.value *= s.texel;
        li.diffuse.value *= s.texel;
        li.specular.value *= s.specular_scale;
        li.ambient.formula += ", times the texel " + formatVector(s.texel) + " = " + formatVector(li.ambient.value);
        li.diffuse.formula += ", times the texel " + formatVector(s.texel) + " = " + formatVector(li.diffuse.value);
        if (prog.specular_map)
            li.specular.formula += ", times the specular map " + formatNumber(s.specular_scale) + " = " +
                                   formatVector(li.specular.value);
    }
}

// lighting.glsl's sum over the lights, each light's terms as they enter this fragment's colour.
void inspectLights(const Scene& scene, const ProbeSample& s, const WorldTriangle& t, Inspection& r) {
    const ProbeProgram& prog = s.program;
    const int only_light = debugViewLight(scene.debug.view);
    // toon_target = diffuse: the bands are in the diffuse factor (the term views show them too).
    const int cel = (prog.toon_target == ToonTarget::Diffuse) ? prog.toon_levels : 0;
    for (size_t i = 0; i < scene.lights.size(); ++i) {
        const Light& light = scene.lights[i];
        LightInspection li;
        li.index = int(i);
        li.enabled = light.enabled;
        if (!light.enabled || (only_light >= 0 && only_light != int(i))) {
            li.enabled = false;
            if (light.enabled) li.ambient.formula = "not in the light_" + std::to_string(only_light) + " view";
        } else if (prog.model == ShadingModel::Gouraud) {
            inspectGouraudLight(light, s, t, r.barycentric, cel, li);
        } else {
            inspectFragmentLight(light, s, t, cel, li);
        }
        r.lights.push_back(li);
    }
}

// Where the shading model evaluates the terms, and C_o there.
void inspectShadingModel(const ProbeSample& s, Inspection& r) {
    const ProbeProgram& prog = s.program;
    const MaterialSettings& m = s.surface.material;
    const glm::vec3 b = r.barycentric;
    switch (prog.model) {
        case ShadingModel::Gouraud:
            r.evaluated_at = "vertices";
            r.c_o = s.texel * (prog.vertex_color ? b.x * s.vertices[0].color + b.y * s.vertices[1].color +
                                                       b.z * s.vertices[2].color
                                                 : toGlm(m.color));
            r.notes.push_back("Gouraud: each term is computed at the triangle's three vertices, with their normals, and "
                              "interpolated with the barycentric coordinates; u_l, u_r and d are shown at the fragment");
            break;
        case ShadingModel::Flat:
            r.evaluated_at = "face";
            r.c_o = s.texel * (prog.vertex_color ? (s.vertices[0].color + s.vertices[1].color + s.vertices[2].color) / 3.0f
                                                 : toGlm(m.color));
            r.notes.push_back("flat: the face is lit once, at its centroid with its geometric normal n = normalize((p1 - "
                              "p0) x (p2 - p0)); the texel and specular map are this fragment's");
            break;
        default:
            r.evaluated_at = "fragment";
            r.c_o = s.texel * s.base;
            break;
    }
}

// The terms summed over the lights: C = ambient + diffuse + specular.
glm::vec3 sumTerms(Inspection& r) {
    glm::vec3 a(0.0f), d(0.0f), sp(0.0f);
    for (const LightInspection& li : r.lights) {
        if (!li.enabled) continue;
        a += li.ambient.value;
        d += li.diffuse.value;
        sp += li.specular.value;
    }
    r.ambient = {a, "sum over the lights = " + formatVector(a)};
    r.diffuse = {d, "sum over the lights = " + formatVector(d)};
    r.specular = {sp, "sum over the lights = " + formatVector(sp)};
    const glm::vec3 lit = a + d + sp;
    r.lit = {lit, "ambient + diffuse + specular = " + formatVector(a) + " + " + formatVector(d) + " + " +
                      formatVector(sp) + " = " + formatVector(lit)};
    return lit;
}

// surface.glsl in the shaded view: environment reflection, toon, fog.
glm::vec3 inspectSurfaceStage(const Scene& scene, const ProbeSample& s, const glm::vec3& eye, glm::vec3 c, Inspection& r) {
    const ProbeProgram& prog = s.program;
    if (prog.environment) {
        r.environment = true;
        r.k = scene.environment.reflect;
        r.reflected = f::reflectedView(r.u_v, s.n);
        r.sky = s.sky;
        const glm::vec3 before = c;
        c = f::environmentMix(c, s.sky, r.k);
        r.after_environment = {c, "(1 - k) C + k sky(R) = " + formatNumber(1.0f - r.k) + " x " +
                                      formatVector(before) + " + " + formatNumber(r.k) + " x " +
                                      formatVector(s.sky) + " = " + formatVector(c)};
    }
    if (prog.toon_levels > 0 && (prog.toon_target == ToonTarget::Diffuse)) {
        r.toon_levels = prog.toon_levels;
        r.after_toon = {c, "toon_target = diffuse: the diffuse factor was quantized, floor((n . u_l)+ N) / N with N = " +
                               std::to_string(prog.toon_levels) + "; the colour is not"};
    } else if (prog.toon_levels > 0) {
        r.toon_levels = prog.toon_levels;
        const glm::vec3 before = c;
        c = f::toonQuantize(c, prog.toon_levels);
        r.after_toon = {c, "floor(C N) / N = floor(" + formatVector(before) + " x " +
                               std::to_string(prog.toon_levels) + ") / " + std::to_string(prog.toon_levels) + " = " +
                               formatVector(c)};
    }
    if (prog.fog) {
        r.fog = true;
        r.g = f::fogFactor(s.p, eye, scene.fog.distance);
        const glm::vec3 before = c;
        c = f::applyFog(c, r.g, toGlm(scene.fog.color));
        r.after_fog = {c, "g = min(|p - p_eye| / d_fog, 1) = min(" + formatNumber(glm::length(s.p - eye)) + " / " +
                              formatNumber(scene.fog.distance) + ", 1) = " + formatNumber(r.g) + "; (1 - g) C + g C_fog = " +
                              formatNumber(1.0f - r.g) + " x " + formatVector(before) + " + " + formatNumber(r.g) +
                              " x " + formatVector(toGlm(scene.fog.color)) + " = " + formatVector(c)};
    }
    return c;
}

// surface.glsl's debug views other than the shaded one and the term views.
glm::vec3 inspectDebugView(const Scene& scene, const ProbeSample& s, Inspection& r) {
    const DebugView view = scene.debug.view;
    glm::vec3 c(0.0f);
    if (view == DebugView::Normals) {
        c = 0.5f * s.n + 0.5f;
        r.notes.push_back("debug view normals: 0.5 n + 0.5");
    } else if (view == DebugView::Tangents) {
        c = 0.5f * s.tangent + 0.5f;
        r.notes.push_back("debug view tangents: 0.5 T + 0.5");
    } else if (view == DebugView::Uv) {
        const TextureSettings& ts = s.surface.texture;
        const bool border = (ts.wrap_s == WrapMode::ClampToBorder && (s.uv.x < 0.0f || s.uv.x > 1.0f)) ||
                            (ts.wrap_t == WrapMode::ClampToBorder && (s.uv.y < 0.0f || s.uv.y > 1.0f));
        c = border ? glm::vec3(ts.border_color[0], ts.border_color[1], ts.border_color[2])
                   : glm::vec3(wrapCoordinate(s.uv.x, ts.wrap_s), wrapCoordinate(s.uv.y, ts.wrap_t), 0.0f);
        r.notes.push_back("debug view uv: (u, v, 0) folded by the wrap modes");
    } else if (view == DebugView::Depth) {
        const float z = -r.z_eye, near = scene.camera.near, far = scene.camera.far;
        c = glm::vec3(1.0f - std::clamp((z - near) / (far - near), 0.0f, 1.0f));
        r.notes.push_back("debug view depth: 1 - (z_eye - near) / (far - near)");
    } else if (view == DebugView::DepthBuffer) {
        c = glm::vec3(1.0f - s.frag_z);
        r.notes.push_back("debug view depth_buffer: 1 - d");
    } else {
        r.evaluated = false;
        r.notes.push_back(std::string("debug view ") + toString(view) + ": not evaluated here; the colour is the probe's");
        c = s.probe_color;
    }
    return c;
}

// The colour clamped as the framebuffer stores it, and what is drawn over the surface.
void finishInspection(const Scene& scene, const ProbeSample& s, glm::vec3 c, Inspection& r) {
    if (s.program.show_backfaces && !s.front_facing) {
        // surface.glsl's faceColor: a back face is drawn flat, whatever its lighting.
        c = toGlm(scene.debug.backface_color);
        r.notes.push_back("a back face (gl_FrontFacing false): drawn in [debug] backface_color " + formatVector(c) +
                          "; the terms above are its lighting, unused");
    }
    if (scene.debug.normal_lines > 0.0f)
        r.notes.push_back("[debug] normal_lines is drawn over the frame: the framebuffer may show a line here");
    r.final_color = glm::clamp(c, glm::vec3(0.0f), glm::vec3(1.0f));
    r.final_255 = to255(c);
    if ((scene.debug.axes || scene.debug.light_lines) && r.framebuffer) {
        int worst = 0;
        for (int i = 0; i < 3; ++i) worst = std::max(worst, std::abs((*r.framebuffer)[size_t(i)] - r.final_255[size_t(i)]));
        if (worst > 1) {
            // The framebuffer holds the line's colour, not the surface's: the numbers are the surface's.
            r.notes.push_back("a gizmo line ([debug] axes, light_lines) is drawn over this pixel: the framebuffer "
                              "holds its colour; the numbers are the surface's under it");
            r.evaluated = false;
        }
    }
}

// The tangent frame as the fragment's program builds it, from the probe's T (after Gram-Schmidt), its
// handedness and the interpolated normal.
glm::mat3 probedTangentFrame(const ProbeSample& s) {
    const glm::vec3 n = glm::normalize(s.n_interp), t = glm::normalize(s.tangent);
    return glm::mat3(t, s.handedness * glm::cross(n, t), n);
}

void inspectNormalMap(const ProbeSample& s, Inspection& r) {
    NormalMapInspection k;
    const glm::mat3 tbn = probedTangentFrame(s);
    const float strength = s.surface.normal_map.strength;
    k.texel = s.normal_texel;
    k.n_tangent = s.normal_texel * 2.0f - 1.0f;
    k.n_tangent.x *= strength;
    k.n_tangent.y *= strength;
    k.t = tbn[0];
    k.b = tbn[1];
    k.n_geometric = tbn[2];
    k.handedness = s.handedness;
    k.n = f::mappedNormal(s.normal_texel, tbn, strength);
    k.formula = "n_t = 2 texel - 1 = 2 x " + formatVector(k.texel) + " - 1" +
                (strength != 1.0f ? ", x and y times the strength " + formatNumber(strength) : std::string()) + " = " +
                formatVector(k.n_tangent) + "; T = " + formatVector(k.t) + ", B = w (N x T) = " + formatNumber(k.handedness) +
                " x " + formatVector(k.b * k.handedness) + ", N = " + formatVector(k.n_geometric) +
                "; n = normalize(TBN n_t) = normalize(" + formatNumber(k.n_tangent.x) + " T + " + formatNumber(k.n_tangent.y) +
                " B + " + formatNumber(k.n_tangent.z) + " N) = " + formatVector(k.n);
    r.normal_map = k;
}

void inspectParallax(const Scene& scene, const SceneObject& obj, const ProbeSample& s, Inspection& r) {
    ParallaxInspection k;
    const ParallaxSettings& ps = obj.parallax;
    const glm::mat3 tbn = probedTangentFrame(s);
    k.mode = s.program.parallax == ParallaxMode::Offset ? "offset" : s.program.parallax == ParallaxMode::Steep ? "steep" : "occlusion";
    k.h = s.height;
    k.scale = ps.height_scale;
    k.v_tangent = glm::normalize(glm::transpose(tbn) * (toGlm(scene.camera.position) - s.p));
    k.offset = s.uv - s.uv_in;
    const glm::vec2 reach = ps.height_scale * glm::vec2(k.v_tangent) / k.v_tangent.z;  // uv_top - uv
    const std::string v = "V_t = TBN^T (p_eye - p) / |p_eye - p| = " + formatVector(k.v_tangent);
    if (s.program.parallax == ParallaxMode::Offset) {
        k.formula = "h = " + formatNumber(k.h) + " (the height map at uv), " + v + "; offset = h s V_t.xy / V_t.z = " +
                    formatNumber(k.h) + " x " + formatNumber(k.scale) + " x " + formatVector(glm::vec2(k.v_tangent)) + " / " +
                    formatNumber(k.v_tangent.z) + " = " + formatVector(k.offset) + "; uv' = uv + offset = " + formatVector(s.uv);
    } else {
        k.layers = ps.steps;
        const float step = glm::length(reach) / float(std::max(ps.steps, 1));
        k.layers_down = step > 0.0f ? glm::length(s.uv_in + reach - s.uv) / step : 0.0f;
        k.formula = v + "; " + std::to_string(k.layers) + " layers from uv_top = uv + s V_t.xy / V_t.z = " +
                    formatVector(s.uv_in + reach) + " down to uv, a step of " + formatNumber(step) + " in uv; the march stopped " +
                    formatNumber(k.layers_down) + " layers down" + (k.mode == "occlusion" ? " (between two layers: interpolated)" : "") +
                    ", at uv' = " + formatVector(s.uv) + ", offset " + formatVector(k.offset) + "; h there = " + formatNumber(k.h);
    }
    r.parallax = k;
}

}  // namespace

Inspection inspectFragment(const Scene& scene, const ProbeSample& s, int frame_width, int frame_height) {
    Inspection r;
    r.x = s.x;
    r.y = frame_height - 1 - s.y;
    r.framebuffer = s.framebuffer;
    r.debug_view = toString(scene.debug.view);
    r.probe_255 = to255(s.probe_color);
    if (s.exact)
        r.notes.push_back("probed again with the frame's own viewport: the fast probe's fragment differed from the frame's "
                          "(a depth tie such as z-fighting, decided by the last bits of the vertices' positions)");
    if (inspectNotAnObject(scene, s, r)) return r;

    const SceneObject& obj = scene.objects[size_t(s.object)];
    const ProbeProgram& prog = s.program;
    r.hit = "object";
    r.object = s.object;
    r.object_label = objectLabel(obj, size_t(s.object));
    r.material = s.part_material;
    r.triangle = s.triangle;
    r.instance = s.instance;
    r.indices = s.indices;
    r.shading_model = toString(prog.model);
    r.p = s.p;
    r.n_interp = s.n_interp;
    r.n = s.n;
    r.uv_in = s.uv_in;
    r.uv = s.uv;
    r.texel = s.texel;
    r.specular_scale = s.specular_scale;
    r.frag_z = s.frag_z;
    r.mip = mipOf(s);
    if (prog.normal_mapping) inspectNormalMap(s, r);
    if (prog.parallax != ParallaxMode::Off) inspectParallax(scene, obj, s, r);

    const WorldTriangle t = inspectVertexStage(scene, obj, s, frame_width, frame_height, r);
    inspectLights(scene, s, t, r);
    inspectShadingModel(s, r);
    const glm::vec3 lit = sumTerms(r);

    const DebugView view = scene.debug.view;
    glm::vec3 c = lit;
    if (prog.model == ShadingModel::Custom) {
        r.evaluated = false;
        r.notes.push_back("a custom shader: the numbers above are the built-in Phong model's at this fragment; the "
                          "colour is the shader's own");
        c = s.probe_color;
    } else if (isTermView(view)) {
        if (view == DebugView::Ambient) c = r.ambient.value;
        else if (view == DebugView::Diffuse) c = r.diffuse.value;
        else if (view == DebugView::Specular) c = r.specular.value;
        r.notes.push_back(std::string("debug view ") + toString(view) +
                          ": the term itself, with no environment, toon or fog");
    } else if (view == DebugView::Shaded) {
        c = inspectSurfaceStage(scene, s, t.eye, c, r);
    } else {
        c = inspectDebugView(scene, s, r);
    }
    finishInspection(scene, s, c, r);
    return r;
}
}  // namespace sp
