#!/usr/bin/env python3
"""A binary little-endian PLY of a UV sphere: (N+1)^2 vertices (x y z float) and 2 N^2 triangles
(uchar count, int indices), the shape of the scanned meshes PLY usually holds.
   bench/make_big_ply.py OUT.ply N        (N = 1224: 1,500,625 vertices, 2,996,352 triangles, 57 MB)"""
import math, struct, sys

out, n = sys.argv[1], int(sys.argv[2])
verts = (n + 1) * (n + 1)
tris = 2 * n * n
with open(out, "wb") as f:
    f.write(("ply\nformat binary_little_endian 1.0\ncomment bench/make_big_ply.py\n"
             f"element vertex {verts}\nproperty float x\nproperty float y\nproperty float z\n"
             f"element face {tris}\nproperty list uchar int vertex_indices\nend_header\n").encode())
    row = bytearray()
    for j in range(n + 1):
        v = j / n
        phi = math.pi * (v - 0.5)
        row.clear()
        for i in range(n + 1):
            a = 2 * math.pi * i / n
            row += struct.pack("<3f", math.cos(phi) * math.sin(a), math.sin(phi), math.cos(phi) * math.cos(a))
        f.write(row)
    face = struct.Struct("<B3i")
    for j in range(n):
        row.clear()
        for i in range(n):
            a = j * (n + 1) + i
            b, c, d = a + 1, a + n + 1, a + n + 2
            row += face.pack(3, a, b, d)
            row += face.pack(3, a, d, c)
        f.write(row)
