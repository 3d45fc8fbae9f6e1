// Per-vertex tangent frames for normal and parallax mapping.
//
// For each triangle with edges E1 = p1 - p0, E2 = p2 - p0 and UV deltas
// (du1, dv1), (du2, dv2), the course's 2x2 system
//
//   [E1]   [du1 dv1] [T]          [T]       1       [ dv2 -dv1] [E1]
//   [E2] = [du2 dv2] [B]   ==>    [B] = ----------- [-du2  du1] [E2]
//                                       du1 dv2 - du2 dv1
//
// gives the directions T = dp/du and B = dp/dv. They are summed over the
// triangles around each vertex (vertices split only by a UV seam share the
// sum), then T is orthonormalized against the normal
// (Gram-Schmidt: T' = normalize(T - (N.T) N)) and the handedness
// w = sign((N x T') . B) says whether B = w (N x T') — a mirrored UV layout
// gives w = -1.
#pragma once

#include "geometry/mesh_data.h"

namespace sp {

// Fills Vertex::tangent for every vertex of `mesh`. Vertices whose triangles
// have no usable UVs (all UVs equal, or degenerate faces) get some unit vector
// perpendicular to their normal and w = 1.
void computeTangents(MeshData& mesh);

}  // namespace sp
