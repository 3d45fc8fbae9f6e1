#include "geometry/builtin_meshes.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/constants.hpp>

namespace sp {

namespace {

constexpr float kPi = glm::pi<float>();

struct SurfacePoint {
    glm::vec3 position;
    glm::vec3 normal;
};

// How a grid closes on itself. Wrap: the last column (row) is the first one's points again, to the bit,
// with u (v) = 1: a UV seam, its vertices duplicated on purpose for their texture coordinates, where
// sin(2 pi) != 0 in float would leave a crack of 1e-7. Poles: the first and last rows are one point
// each (the sphere), and the triangle of each of their quads with two corners on the pole, which has
// no area, is left out.
struct GridClosure {
    bool wrap_u = false, wrap_v = false, poles = false;
};

// Appends the (u,v) grid of a parametric surface to `mesh`.
template <typename Surface>
void appendGrid(MeshData& mesh, int res_u, int res_v, Surface surface, GridClosure closure = {}) {
    const uint32_t base = static_cast<uint32_t>(mesh.vertices.size());
    auto at = [&](int i, int j) { return base + uint32_t(j * (res_u + 1) + i); };
    for (int j = 0; j <= res_v; ++j) {
        for (int i = 0; i <= res_u; ++i) {
            float u = float(i) / float(res_u), v = float(j) / float(res_v);
            const int si = closure.wrap_u && i == res_u ? 0 : i, sj = closure.wrap_v && j == res_v ? 0 : j;
            SurfacePoint p = surface(float(si) / float(res_u), float(sj) / float(res_v));
            if (si != i || sj != j) p = SurfacePoint{mesh.vertices[at(si, sj)].position, mesh.vertices[at(si, sj)].normal};
            mesh.vertices.push_back(Vertex{p.position, p.normal, {u, v}, glm::vec3(1.0f)});
        }
    }
    for (int j = 0; j < res_v; ++j) {
        for (int i = 0; i < res_u; ++i) {
            if (!(closure.poles && j == 0)) mesh.indices.insert(mesh.indices.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1)});
            if (!(closure.poles && j == res_v - 1))
                mesh.indices.insert(mesh.indices.end(), {at(i, j), at(i + 1, j + 1), at(i, j + 1)});
        }
    }
}

// A disc cap of the cylinder at height y, facing sign(y), as a triangle fan.
void appendCap(MeshData& mesh, int res, float y) {
    const glm::vec3 n(0.0f, y > 0.0f ? 1.0f : -1.0f, 0.0f);
    const uint32_t centre = static_cast<uint32_t>(mesh.vertices.size());
    mesh.vertices.push_back(Vertex{{0.0f, y, 0.0f}, n, {0.5f, 0.5f}, glm::vec3(1.0f)});
    for (int i = 0; i <= res; ++i) {
        // The rim is the side's edge, to the bit (the side's angle from -Z, its last point its first),
        // so that the cap and the side share their edges: a closed cylinder.
        float a = 2.0f * kPi * float(i == res ? 0 : i) / float(res);
        float x = -std::sin(a), z = -std::cos(a);
        // Planar mapping seen from outside: u along +x, v along -z on top, +z below.
        glm::vec2 uv(0.5f + 0.5f * x, 0.5f - 0.5f * z * n.y);
        mesh.vertices.push_back(Vertex{{x, y, z}, n, uv, glm::vec3(1.0f)});
    }
    for (int i = 0; i < res; ++i) {
        uint32_t a = centre + 1 + uint32_t(i), b = a + 1;
        if (y > 0.0f) mesh.indices.insert(mesh.indices.end(), {centre, a, b});
        else mesh.indices.insert(mesh.indices.end(), {centre, b, a});
    }
}

}  // namespace

MeshData makeSphere(int res) {
    MeshData m;
    // p(u,v) = (-sin(pi v) sin(2 pi u), -cos(pi v), -sin(pi v) cos(2 pi u)); n = p.
    // The seam u = 0 is at the back (-Z), so a camera on +Z looks at u = 0.5.
    appendGrid(
        m, res, res,
        [](float u, float v) {
            // The poles exactly (0, -+1, 0): sin(pi) is -8.7e-8 in float, which would mirror the top ring.
            if (v <= 0.0f || v >= 1.0f) {
                const glm::vec3 pole(0.0f, v <= 0.0f ? -1.0f : 1.0f, 0.0f);
                return SurfacePoint{pole, pole};
            }
            float theta = kPi * v, phi = 2.0f * kPi * u;
            glm::vec3 p(-std::sin(theta) * std::sin(phi), -std::cos(theta), -std::sin(theta) * std::cos(phi));
            return SurfacePoint{p, p};
        },
        GridClosure{true, false, true});
    return m;
}

MeshData makeCube() {
    MeshData m;
    struct Face {
        glm::vec3 n, s, t;  // s x t = n
    };
    const Face faces[] = {
        {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},   {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
        {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}},  {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
        {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}},  {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
    };
    for (const Face& f : faces) {
        uint32_t base = static_cast<uint32_t>(m.vertices.size());
        const glm::vec2 uvs[] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
        for (const glm::vec2& uv : uvs)
            m.vertices.push_back(
                Vertex{f.n + (2.0f * uv.x - 1.0f) * f.s + (2.0f * uv.y - 1.0f) * f.t, f.n, uv, glm::vec3(1.0f)});
        m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    }
    return m;
}

MeshData makePlane(int res) {
    MeshData m;
    appendGrid(m, res, res, [](float u, float v) {
        return SurfacePoint{{2.0f * u - 1.0f, 0.0f, 1.0f - 2.0f * v}, {0.0f, 1.0f, 0.0f}};
    });
    return m;
}

MeshData makeQuad() {
    MeshData m;
    appendGrid(m, 1, 1, [](float u, float v) {
        return SurfacePoint{{2.0f * u - 1.0f, 2.0f * v - 1.0f, 0.0f}, {0.0f, 0.0f, 1.0f}};
    });
    return m;
}

MeshData makeTriangle() {
    MeshData m;
    const glm::vec3 n(0.0f, 0.0f, 1.0f);
    m.vertices = {Vertex{{-1, -1, 0}, n, {0.0f, 0.0f}, {1, 0, 0}},
                  Vertex{{1, -1, 0}, n, {1.0f, 0.0f}, {0, 1, 0}},
                  Vertex{{0, 1, 0}, n, {0.5f, 1.0f}, {0, 0, 1}}};
    m.indices = {0, 1, 2};
    return m;
}

MeshData makeTorus(int res) {
    MeshData m;
    const float R = 1.0f, r = 0.4f;
    // alpha = 2 pi u around +Y from -Z (the seam at the back), beta = 2 pi v around the tube:
    // p = (-(R + r cos beta) sin alpha, r sin beta, -(R + r cos beta) cos alpha).
    appendGrid(m, res, res, [&](float u, float v) {
        float a = 2.0f * kPi * u, b = 2.0f * kPi * v;
        glm::vec3 n(-std::cos(b) * std::sin(a), std::sin(b), -std::cos(b) * std::cos(a));
        glm::vec3 p(-(R + r * std::cos(b)) * std::sin(a), r * std::sin(b), -(R + r * std::cos(b)) * std::cos(a));
        return SurfacePoint{p, n};
    }, GridClosure{true, true, false});
    return m;
}

MeshData makeCylinder(int res) {
    MeshData m;
    appendGrid(m, res, res, [](float u, float v) {
        float a = 2.0f * kPi * u;  // from -Z, like the sphere: the seam at the back
        glm::vec3 n(-std::sin(a), 0.0f, -std::cos(a));
        return SurfacePoint{{n.x, 2.0f * v - 1.0f, n.z}, n};
    }, GridClosure{true, false, false});
    appendCap(m, res, 1.0f);
    appendCap(m, res, -1.0f);
    return m;
}

std::optional<MeshSize> builtinMeshSize(const std::string& name, int res) {
    const size_t r = size_t(std::max(res, 0)), grid_vertices = (r + 1) * (r + 1), grid_triangles = 2 * r * r;
    if (name == "sphere") return MeshSize{grid_vertices, grid_triangles - 2 * r};  // no triangle on a pole
    if (name == "plane" || name == "torus") return MeshSize{grid_vertices, grid_triangles};
    if (name == "cylinder") return MeshSize{grid_vertices + 2 * (r + 2), grid_triangles + 2 * r};  // and two caps
    if (name == "cube") return MeshSize{24, 12};
    if (name == "quad") return MeshSize{4, 2};
    if (name == "triangle") return MeshSize{3, 1};
    return std::nullopt;
}

std::optional<MeshData> makeBuiltinMesh(const std::string& name, int res) {
    if (name == "sphere") return makeSphere(res);
    if (name == "cube") return makeCube();
    if (name == "plane") return makePlane(res);
    if (name == "quad") return makeQuad();
    if (name == "triangle") return makeTriangle();
    if (name == "torus") return makeTorus(res);
    if (name == "cylinder") return makeCylinder(res);
    return std::nullopt;
}

}  // namespace sp
