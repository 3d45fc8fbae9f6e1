#include "headless/mesh_info_json.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "batch/json_text.h"

namespace sp {

namespace {

using json::number;
using json::quoted;
using json::vec3;

std::string seconds(double s) { return number(std::round(s * 1e6) / 1e6); }

// The fields of one entry, each line indented by `pad`.
std::string fields(const MeshInfoEntry& e, const std::string& pad) {
    const MeshInfo& m = e.info;
    const MeshReport& r = m.report;
    // The bounds in the file's own units (before [mesh] fit).
    const glm::vec3 lo = r.bounds_min / m.fit.scale + m.fit.centre, hi = r.bounds_max / m.fit.scale + m.fit.centre;
    std::ostringstream o;
    auto line = [&](const std::string& key, const std::string& value, bool last = false) {
        o << pad << quoted(key) << ": " << value << (last ? "\n" : ",\n");
    };
    line("object", quoted(e.object));
    line("source", quoted(m.source));
    line("file", m.path.empty() ? "null" : quoted(m.path));
    line("vertices", std::to_string(r.vertices));
    line("triangles", std::to_string(r.triangles));
    line("lines", std::to_string(r.lines));
    line("points", std::to_string(r.points));
    line("bounding_box", "{\"min\": " + vec3(lo) + ", \"max\": " + vec3(hi) + ", \"size\": " + vec3(hi - lo) + "}");
    line("fit", "{\"centre\": " + vec3(m.fit.centre) + ", \"scale\": " + number(m.fit.scale) + "}");
    line("edges", std::to_string(r.edges));
    line("boundary_edges", std::to_string(r.boundary_edges));
    line("non_manifold_edges", std::to_string(r.non_manifold_edges));
    line("degenerate_triangles", std::to_string(r.degenerate_triangles));
    line("duplicated_positions", std::to_string(r.duplicated_positions));
    const bool file = !m.path.empty();
    line("from_file", std::string("{\"normals\": ") + (file && m.origin.normals ? "true" : "false") +
                          ", \"uvs\": " + (file && m.origin.uvs ? "true" : "false") +
                          ", \"colors\": " + (file && m.origin.colors ? "true" : "false") + "}");
    std::string materials = "[";
    for (size_t i = 0; i < m.materials.size(); ++i) materials += (i ? ", " : "") + quoted(m.materials[i]);
    line("materials", materials + "]");
    const LoadPhases& p = m.phases;
    line("phases_seconds", "{\"import\": " + seconds(p.import) + ", \"normals\": " + seconds(p.normals) +
                               ", \"tangents\": " + seconds(p.tangents) + ", \"upload\": " + seconds(p.upload) + "}");
    line("load_seconds", seconds(p.import + p.normals + p.tangents + p.upload), true);
    return o.str();
}

}  // namespace

std::string meshInfoJson(const std::vector<MeshInfoEntry>& entries) {
    std::string out = "{\n";
    if (entries.size() == 1) {
        std::string f = fields(entries[0], "  ");
        f.insert(f.size() - 1, ",");  // more follows: "objects"
        out += f;
    }
    out += "  \"objects\": [";
    for (size_t i = 0; i < entries.size(); ++i)
        out += std::string(i ? "," : "") + "\n    {\n" + fields(entries[i], "      ") + "    }";
    out += entries.empty() ? "]\n" : "\n  ]\n";
    return out + "}\n";
}

}  // namespace sp
