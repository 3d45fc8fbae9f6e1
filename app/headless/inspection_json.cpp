#include "headless/inspection_json.h"

#include "ui/formula_text.h"

#include "batch/json.h"

namespace sp {

namespace {

using json::Json;
using json::number;
using json::vec2;
using json::vec3;
using json::vec4;

Json rgb255(const std::array<int, 3>& c) { return Json::array({c[0], c[1], c[2]}); }

// A matrix as its rows: [[m00, m01, m02, m03], ...] (glm stores columns: m[column][row]).
Json rows(const glm::mat4& m) {
    Json out = Json::array();
    for (int r = 0; r < 4; ++r) out.push_back(Json::array({number(m[0][r]), number(m[1][r]), number(m[2][r]), number(m[3][r])}));
    return out;
}

// Formulas in the notes' notation, as the window's tooltips and panels draw them (ui/formula_text.h).
Json term(const TermValue& t) { return {{"value", vec3(t.value)}, {"formula", notationText(t.formula)}}; }

Json lightJson(const LightInspection& l) {
    Json o = {{"index", l.index}, {"enabled", l.enabled}};
    if (!l.enabled) return o;
    o["u_l"] = vec3(l.u_l);
    o["u_r"] = vec3(l.u_r);
    o["distance"] = number(l.distance);
    o["attenuation"] = number(l.attenuation);
    o["attenuation_formula"] = notationText(l.attenuation_formula);
    o["c_l"] = vec3(l.c_l);
    o["n_dot_u_l"] = number(l.n_dot_l);
    o["u_r_dot_u_v"] = number(l.r_dot_v);
    o["ambient"] = term(l.ambient);
    o["diffuse"] = term(l.diffuse);
    o["specular"] = term(l.specular);
    return o;
}

Json matricesJson(const MatrixChain& m) {
    return {{"model", rows(m.model)},
            {"view", rows(m.view)},
            {"projection", rows(m.projection)},
            {"mvp", rows(m.mvp)},
            {"model_formula", notationText(m.model_formula)},
            {"view_formula", notationText(m.view_formula)},
            {"projection_formula", notationText(m.projection_formula)}};
}

Json vertexJson(const VertexTrace& v) {
    return {{"index", v.index}, {"local", vec3(v.local)}, {"world", vec3(v.world)}, {"eye", vec4(v.eye)},
            {"clip", vec4(v.clip)},   {"ndc", vec3(v.ndc)},     {"window", vec3(v.window)}};
}

// The fields of a probe that hit an object: the fragment, its lighting term by term, the matrices.
void objectFields(Json& o, const Inspection& r) {
    o["object"] = r.object;
    o["object_label"] = r.object_label;
    if (!r.material.empty()) o["material"] = r.material;
    o["triangle"] = r.triangle;
    o["instance"] = r.instance;
    o["vertex_indices"] = Json::array({r.indices[0], r.indices[1], r.indices[2]});
    o["barycentric"] = vec3(r.barycentric);
    o["barycentric_areas"] = {{"A", number(r.areas.whole)}, {"A1", number(r.areas.a1)}, {"A2", number(r.areas.a2)},
                              {"A3", number(r.areas.a3)}, {"formula", notationText(r.barycentric_formula)}};
    o["shading_model"] = r.shading_model;
    o["evaluated_at"] = r.evaluated_at;
    o["p"] = vec3(r.p);
    o["n_interpolated"] = vec3(r.n_interp);
    o["n"] = vec3(r.n);
    o["u_v"] = vec3(r.u_v);
    o["uv"] = vec2(r.uv_in);
    o["uv_parallax"] = vec2(r.uv);
    o["texel"] = vec3(r.texel);
    o["specular_scale"] = number(r.specular_scale);
    if (const auto& k = r.normal_map)
        o["normal_map"] = {{"texel", vec3(k->texel)}, {"n_tangent", vec3(k->n_tangent)}, {"T", vec3(k->t)},
                           {"B", vec3(k->b)}, {"N", vec3(k->n_geometric)}, {"handedness", number(k->handedness)},
                           {"n", vec3(k->n)}, {"formula", notationText(k->formula)}};
    if (const auto& k = r.parallax)
        o["parallax"] = {{"mode", k->mode}, {"h", number(k->h)}, {"height_scale", number(k->scale)},
                         {"V_tangent", vec3(k->v_tangent)}, {"offset", {number(k->offset.x), number(k->offset.y)}},
                         {"layers", k->layers}, {"layers_down", number(k->layers_down)}, {"formula", notationText(k->formula)}};
    if (r.mip.sampled) o["mip"] = {{"lambda", number(r.mip.lambda)}, {"level", number(r.mip.level)}, {"how", notationText(r.mip.how)}};
    o["c_o"] = vec3(r.c_o);
    Json lights = Json::array();
    for (const LightInspection& l : r.lights) lights.push_back(lightJson(l));
    o["lights"] = std::move(lights);
    o["ambient"] = term(r.ambient);
    o["diffuse"] = term(r.diffuse);
    o["specular"] = term(r.specular);
    o["sum"] = term(r.lit);
    o["environment"] = r.environment ? Json{{"k", number(r.k)}, {"R", vec3(r.reflected)}, {"sky", vec3(r.sky)},
                                            {"result", term(r.after_environment)}}
                                     : Json();
    o["toon"] = r.toon_levels > 0 ? Json{{"levels", r.toon_levels}, {"result", term(r.after_toon)}} : Json();
    o["fog"] = r.fog ? Json{{"g", number(r.g)}, {"result", term(r.after_fog)}} : Json();
    o["matrices"] = matricesJson(r.matrices);
    Json trace = Json::array();
    for (const VertexTrace& v : r.trace) trace.push_back(vertexJson(v));
    o["vertices"] = std::move(trace);
    o["z_eye"] = number(r.z_eye);
    o["z_ndc"] = number(r.z_ndc);
    o["depth_buffer"] = {{"value", number(r.depth)}, {"bits24", r.depth_bits}, {"gl_FragCoord_z", number(r.frag_z)}};
}

Json entry(const Inspection& r) {
    Json o = {{"x", r.x}, {"y", r.y}, {"hit", r.hit}};
    if (r.hit == "object") objectFields(o, r);
    else if (r.hit == "light_marker") o["light"] = r.object;
    if (r.sky_hit) {
        const SkyInspection& k = *r.sky_hit;
        o["sky"] = {{"direction", vec3(k.direction)},
                    {"face", k.face},
                    {"face_size", k.face_size},
                    {"st", {number(k.st.x), number(k.st.y)}},
                    {"texel", {k.texel.x, k.texel.y}},
                    {"texel_color", k.texel_color ? vec3(*k.texel_color) : Json()},
                    {"formula", notationText(k.formula)}};
    }
    o["debug_view"] = r.debug_view;
    o["evaluated"] = r.evaluated;
    o["notes"] = r.notes;
    o["final"] = vec3(r.final_color);
    o["final_255"] = rgb255(r.final_255);
    if (r.hit == "object") o["probe_255"] = rgb255(r.probe_255);
    o["framebuffer"] = r.framebuffer ? rgb255(*r.framebuffer) : Json();
    return o;
}

}  // namespace

std::string inspectionsJson(const std::vector<Inspection>& probes) {
    Json out = Json::array();
    for (const Inspection& p : probes) out.push_back(entry(p));
    return json::write(out) + "\n";
}

}  // namespace sp
