// The built-in meshes, unit-sized at the origin, with normals and UVs in [0,1]^2.
// Parametric surfaces are (u,v) grids of (resolution+1)^2 vertices and
// 2 resolution^2 triangles, wound so that dP/du x dP/dv points outwards.
#pragma once

#include <optional>
#include <string>

#include "geometry/mesh_data.h"

namespace sp {

MeshData makeSphere(int resolution);    // radius 1; u around +Y from -Z (seam at the back), v from -Y to +Y
MeshData makeCube();                    // [-1,1]^3, 24 vertices, one normal per face
MeshData makePlane(int resolution);     // [-1,1]^2 in XZ facing +Y
MeshData makeQuad();                    // [-1,1]^2 in XY facing +Z, two triangles
MeshData makeTriangle();                // (-1,-1,0) red, (1,-1,0) green, (0,1,0) blue, facing +Z
MeshData makeTorus(int resolution);     // in XZ, radii 1 and 0.4
MeshData makeCylinder(int resolution);  // radius 1 around Y, y in [-1,1], with caps

// The vertices and triangles the built-in of that name will have, counted without building it (the
// scene memory budget); nothing when the name is not a built-in.
struct MeshSize {
    size_t vertices = 0, triangles = 0;
};
std::optional<MeshSize> builtinMeshSize(const std::string& name, int resolution);

// The built-in of that name, or nothing when the name is not a built-in.
std::optional<MeshData> makeBuiltinMesh(const std::string& name, int resolution);

}  // namespace sp
