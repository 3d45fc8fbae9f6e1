#!/usr/bin/env python3
"""Writes the lesson meshes of assets/models/ (OBJ, no normals: the playground
computes them, which is the lesson). Run from the project root; the files are
committed, this script says how they were made.

  cube_8_vertices.obj   [-1,1]^3 with 8 shared vertices: smooth normals round it
  cube_24_vertices.obj  the same cube with 4 vertices per face: its edges stay sharp
  open_box.obj          a cube without its front (+Z) face, for back-face culling
  tree.obj              a cone of foliage on a trunk: 1,024 triangles
"""
import math

def write(path, verts, faces, comment, uvs=None):
    """uvs: one (u, v) per vertex, written as vt with f v/vt: vertices that differ in
    UV stay apart (assimp joins vertices only where every attribute is equal)."""
    with open(path, "w") as f:
        f.write("# " + comment + "\n# made by scripts/make_lesson_meshes.py\n")
        for v in verts:
            f.write("v %.6g %.6g %.6g\n" % v)
        for uv in uvs or []:
            f.write("vt %.6g %.6g\n" % uv)
        for t in faces:
            f.write("f " + " ".join(("%d/%d" % (i + 1, i + 1)) if uvs else str(i + 1) for i in t) + "\n")

corners = [(x, y, z) for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]
index = {c: i for i, c in enumerate(corners)}
# Each face as 4 corners counter-clockwise seen from outside.
faces = {
    "+x": [(1, -1, 1), (1, -1, -1), (1, 1, -1), (1, 1, 1)],
    "-x": [(-1, -1, -1), (-1, -1, 1), (-1, 1, 1), (-1, 1, -1)],
    "+y": [(-1, 1, 1), (1, 1, 1), (1, 1, -1), (-1, 1, -1)],
    "-y": [(-1, -1, -1), (1, -1, -1), (1, -1, 1), (-1, -1, 1)],
    "+z": [(-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1)],
    "-z": [(1, -1, -1), (-1, -1, -1), (-1, 1, -1), (1, 1, -1)],
}

def quads_to_triangles(q):
    return [(q[0], q[1], q[2]), (q[0], q[2], q[3])]

tris = []
for q in faces.values():
    tris += quads_to_triangles([index[c] for c in q])
write("assets/models/cube_8_vertices.obj", corners, tris, "a cube of 8 vertices, 12 triangles, no normals")

verts, tris, uvs = [], [], []
for k, q in enumerate(faces.values()):
    base = len(verts)
    verts += q
    # Each face its own strip of the texture, as an unwrapped cube has: no two vertices share (position, uv).
    uvs += [(k / 6, 0), ((k + 1) / 6, 0), ((k + 1) / 6, 1), (k / 6, 1)]
    tris += quads_to_triangles([base, base + 1, base + 2, base + 3])
write("assets/models/cube_24_vertices.obj", verts, tris,
      "a cube of 24 vertices (4 per face, each face its own UVs), 12 triangles, no normals", uvs)

verts, tris = [], []
for name, q in faces.items():
    if name == "+z":
        continue
    base = len(verts)
    verts += q
    tris += quads_to_triangles([base, base + 1, base + 2, base + 3])
write("assets/models/open_box.obj", verts, tris, "a box open at the front (+Z): 5 faces, normals outward")

# Tree: a trunk (cylinder r 0.12, y 0..0.6, closed below) and a cone of foliage (r 0.6 at
# y 0.5, apex at y 2, its base closed by a ring of two bands): 8 n triangles, n = 128: 1,024.
verts, tris = [], []
n = 128
def ring(r, y):
    base = len(verts)
    for i in range(n):
        a = 2 * math.pi * i / n
        verts.append((r * math.cos(a), y, -r * math.sin(a)))
    return base
def point(p):
    verts.append(p)
    return len(verts) - 1
t0, t1 = ring(0.12, 0.0), ring(0.12, 0.6)
bottom = point((0.0, 0.0, 0.0))
c0, c1 = ring(0.6, 0.5), ring(0.3, 1.25)
apex = point((0.0, 2.0, 0.0))
inner = ring(0.3, 0.5)
for i in range(n):
    j = (i + 1) % n
    tris += [(t0 + i, t0 + j, t1 + j), (t0 + i, t1 + j, t1 + i)]          # trunk side: 2n
    tris += [(t0 + j, t0 + i, bottom)]                                    # trunk bottom: n
    tris += [(c0 + i, c0 + j, c1 + j), (c0 + i, c1 + j, c1 + i),          # cone side: 3n
             (c1 + i, c1 + j, apex)]
    tris += [(c0 + j, c0 + i, inner + i), (c0 + j, inner + i, inner + j)]  # cone base, outer band: 2n
# (the inner disc of the base is hidden inside the cone: the outer band closes what shows)
write("assets/models/tree.obj", verts, tris, "a tree: trunk and cone, %d triangles" % len(tris))
print("tree triangles:", len(tris))
