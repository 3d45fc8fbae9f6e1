#include "headless/mesh_info_json.h"

#include <cmath>

#include "batch/json.h"

namespace sp {

namespace {

using json::Json;
using json::number;
using json::vec3;

Json seconds(double s) { return number(std::round(s * 1e6) / 1e6); }

// The fields of one entry, in the order docs/models.md lists them.
Json fields(const MeshInfoEntry& e) {
    const MeshInfo& m = e.info;
    const MeshReport& r = m.report;
    // The bounds in the file's own units (before [mesh] fit).
    const glm::vec3 lo = r.bounds_min / m.fit.scale + m.fit.centre, hi = r.bounds_max / m.fit.scale + m.fit.centre;
    const bool file = !m.path.empty();
    const LoadPhases& p = m.phases;
    return {{"object", e.object},
            {"source", m.source},
            {"file", file ? Json(m.path) : Json()},
            {"vertices", r.vertices},
            {"triangles", r.triangles},
            {"lines", r.lines},
            {"points", r.points},
            {"bounding_box", {{"min", vec3(lo)}, {"max", vec3(hi)}, {"size", vec3(hi - lo)}}},
            {"fit", {{"centre", vec3(m.fit.centre)}, {"scale", number(m.fit.scale)}}},
            {"edges", r.edges},
            {"boundary_edges", r.boundary_edges},
            {"non_manifold_edges", r.non_manifold_edges},
            {"degenerate_triangles", r.degenerate_triangles},
            {"duplicated_positions", r.duplicated_positions},
            {"seams", {{"uv", r.uv_seam_vertices}, {"normal", r.normal_seam_vertices}}},
            {"from_file", {{"normals", file && m.origin.normals}, {"uvs", file && m.origin.uvs},
                           {"colors", file && m.origin.colors}}},
            {"materials", m.materials},
            {"phases_seconds", {{"import", seconds(p.import)}, {"normals", seconds(p.normals)},
                                {"tangents", seconds(p.tangents)}, {"upload", seconds(p.upload)}}},
            {"load_seconds", seconds(p.import + p.normals + p.tangents + p.upload)}};
}

}  // namespace

std::string meshInfoJson(const std::vector<MeshInfoEntry>& entries) {
    // With one object, its fields are at the top level too, before "objects".
    Json out = entries.size() == 1 ? fields(entries[0]) : Json::object();
    Json objects = Json::array();
    for (const MeshInfoEntry& e : entries) objects.push_back(fields(e));
    out["objects"] = std::move(objects);
    return json::write(out) + "\n";
}

}  // namespace sp
