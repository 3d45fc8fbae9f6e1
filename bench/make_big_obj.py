#!/usr/bin/env python3
"""Writes a UV sphere as OBJ with positions, UVs and normals (v/vt/vn):
N x N quads, 2 N^2 triangles. N = 708 gives 1,002,528 triangles, about 105 MB.
  bench/make_big_obj.py OUT.obj [N]
Used by bench/model_bench.sh; nothing of it is committed but this script."""
import math
import sys

out = sys.argv[1]
n = int(sys.argv[2]) if len(sys.argv) > 2 else 708
with open(out, "w") as f:
    f.write("# UV sphere, %d x %d quads, made by bench/make_big_obj.py\n" % (n, n))
    rows = []
    for j in range(n + 1):
        v = j / n
        phi = math.pi * v
        for i in range(n + 1):
            u = i / n
            theta = 2 * math.pi * u
            x, y, z = math.sin(phi) * math.cos(theta), -math.cos(phi), math.sin(phi) * math.sin(theta)
            rows.append("v %.6f %.6f %.6f\nvt %.6f %.6f\nvn %.6f %.6f %.6f\n" % (x, y, z, u, v, x, y, z))
    f.write("".join(rows))
    rows = []
    w = n + 1
    for j in range(n):
        for i in range(n):
            a = j * w + i + 1
            b, c, d = a + 1, a + w + 1, a + w
            rows.append("f %d/%d/%d %d/%d/%d %d/%d/%d\nf %d/%d/%d %d/%d/%d %d/%d/%d\n" %
                        (a, a, a, c, c, c, b, b, b, a, a, a, d, d, d, c, c, c))
        if len(rows) > 20000:
            f.write("".join(rows))
            rows = []
    f.write("".join(rows))
