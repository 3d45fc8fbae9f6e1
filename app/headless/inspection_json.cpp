#include "headless/inspection_json.h"

#include <sstream>

#include "batch/json_text.h"

namespace sp {

namespace {

using json::number;
using json::quoted;
using json::vec2;
using json::vec3;

std::string rgb255(const std::array<int, 3>& c) {
    return "[" + std::to_string(c[0]) + ", " + std::to_string(c[1]) + ", " + std::to_string(c[2]) + "]";
}

// A matrix as its rows: [[m00, m01, m02, m03], ...] (glm stores columns: m[column][row]).
std::string rows(const glm::mat4& m) {
    std::string out = "[";
    for (int r = 0; r < 4; ++r) {
        out += r ? ", [" : "[";
        for (int c = 0; c < 4; ++c) out += (c ? ", " : "") + number(m[c][r]);
        out += "]";
    }
    return out + "]";
}

std::string vec4(const glm::vec4& v) {
    return "[" + number(v.x) + ", " + number(v.y) + ", " + number(v.z) + ", " + number(v.w) + "]";
}

std::string term(const TermValue& t) { return "{\"value\": " + vec3(t.value) + ", \"formula\": " + quoted(t.formula) + "}"; }

// One probe's object; `pad` indents its fields.
std::string entry(const Inspection& r) {
    const std::string pad = "    ";
    std::ostringstream o;
    bool first = true;
    auto line = [&](const std::string& key, const std::string& value) {
        o << (first ? "" : ",\n") << pad << quoted(key) << ": " << value;
        first = false;
    };
    line("x", std::to_string(r.x));
    line("y", std::to_string(r.y));
    line("hit", quoted(r.hit));
    if (r.hit == "object") {
        line("object", std::to_string(r.object));
        line("object_label", quoted(r.object_label));
        if (!r.material.empty()) line("material", quoted(r.material));
        line("triangle", std::to_string(r.triangle));
        line("instance", std::to_string(r.instance));
        line("vertex_indices", "[" + std::to_string(r.indices[0]) + ", " + std::to_string(r.indices[1]) + ", " +
                                   std::to_string(r.indices[2]) + "]");
        line("barycentric", vec3(r.barycentric));
        line("shading_model", quoted(r.shading_model));
        line("evaluated_at", quoted(r.evaluated_at));
        line("p", vec3(r.p));
        line("n_interpolated", vec3(r.n_interp));
        line("n", vec3(r.n));
        line("u_v", vec3(r.u_v));
        line("uv", vec2(r.uv_in));
        line("uv_parallax", vec2(r.uv));
        line("texel", vec3(r.texel));
        line("specular_scale", number(r.specular_scale));
        if (r.mip.sampled)
            line("mip", "{\"lambda\": " + number(r.mip.lambda) + ", \"level\": " + number(r.mip.level) +
                            ", \"how\": " + quoted(r.mip.how) + "}");
        line("c_o", vec3(r.c_o));
        std::string lights = "[";
        for (size_t i = 0; i < r.lights.size(); ++i) {
            const LightInspection& l = r.lights[i];
            lights += std::string(i ? "," : "") + "\n" + pad + "  {\"index\": " + std::to_string(l.index) +
                      ", \"enabled\": " + (l.enabled ? "true" : "false");
            if (l.enabled)
                lights += ", \"u_l\": " + vec3(l.u_l) + ", \"u_r\": " + vec3(l.u_r) + ", \"distance\": " +
                          number(l.distance) + ", \"attenuation\": " + number(l.attenuation) + ", \"c_l\": " +
                          vec3(l.c_l) + ", \"n_dot_u_l\": " + number(l.n_dot_l) + ", \"u_r_dot_u_v\": " +
                          number(l.r_dot_v) + ",\n" + pad + "   \"ambient\": " + term(l.ambient) + ",\n" + pad +
                          "   \"diffuse\": " + term(l.diffuse) + ",\n" + pad + "   \"specular\": " + term(l.specular);
            lights += "}";
        }
        line("lights", lights + (r.lights.empty() ? "]" : "\n" + pad + "]"));
        line("ambient", term(r.ambient));
        line("diffuse", term(r.diffuse));
        line("specular", term(r.specular));
        line("sum", term(r.lit));
        line("environment", r.environment ? "{\"k\": " + number(r.k) + ", \"R\": " + vec3(r.reflected) +
                                                ", \"sky\": " + vec3(r.sky) + ", \"result\": " +
                                                term(r.after_environment) + "}"
                                          : "null");
        line("toon", r.toon_levels > 0 ? "{\"levels\": " + std::to_string(r.toon_levels) + ", \"result\": " +
                                             term(r.after_toon) + "}"
                                       : "null");
        line("fog", r.fog ? "{\"g\": " + number(r.g) + ", \"result\": " + term(r.after_fog) + "}" : "null");
        const MatrixChain& m = r.matrices;
        line("matrices", "{\n" + pad + "  \"model\": " + rows(m.model) + ",\n" + pad + "  \"view\": " + rows(m.view) +
                             ",\n" + pad + "  \"projection\": " + rows(m.projection) + ",\n" + pad +
                             "  \"mvp\": " + rows(m.mvp) + ",\n" + pad + "  \"model_formula\": " +
                             quoted(m.model_formula) + ",\n" + pad + "  \"view_formula\": " + quoted(m.view_formula) +
                             ",\n" + pad + "  \"projection_formula\": " + quoted(m.projection_formula) + "}");
        std::string trace = "[";
        for (size_t k = 0; k < 3; ++k) {
            const VertexTrace& v = r.trace[k];
            trace += std::string(k ? "," : "") + "\n" + pad + "  {\"index\": " + std::to_string(v.index) +
                     ", \"local\": " + vec3(v.local) + ", \"world\": " + vec3(v.world) + ", \"eye\": " +
                     vec4(v.eye) + ", \"clip\": " + vec4(v.clip) + ", \"ndc\": " + vec3(v.ndc) +
                     ", \"window\": " + vec3(v.window) + "}";
        }
        line("vertices", trace + "\n" + pad + "]");
        line("z_eye", number(r.z_eye));
        line("z_ndc", number(r.z_ndc));
        line("depth_buffer", "{\"value\": " + number(r.depth) + ", \"bits24\": " + std::to_string(r.depth_bits) +
                                 ", \"gl_FragCoord_z\": " + number(r.frag_z) + "}");
    } else if (r.hit == "light_marker") {
        line("light", std::to_string(r.object));
    }
    line("debug_view", quoted(r.debug_view));
    line("evaluated", r.evaluated ? "true" : "false");
    std::string notes = "[";
    for (size_t i = 0; i < r.notes.size(); ++i) notes += (i ? ", " : "") + quoted(r.notes[i]);
    line("notes", notes + "]");
    line("final", vec3(r.final_color));
    line("final_255", rgb255(r.final_255));
    if (r.hit == "object") line("probe_255", rgb255(r.probe_255));
    line("framebuffer", r.framebuffer ? rgb255(*r.framebuffer) : "null");
    return o.str();
}

}  // namespace

std::string inspectionsJson(const std::vector<Inspection>& probes) {
    std::string out = "[";
    for (size_t i = 0; i < probes.size(); ++i) out += std::string(i ? ",\n" : "\n") + "  {\n" + entry(probes[i]) + "\n  }";
    return out + (probes.empty() ? "]\n" : "\n]\n");
}

}  // namespace sp
