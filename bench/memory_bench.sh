#!/usr/bin/env bash
# Issue #23: peak memory (GNU time's %M: the process or its largest child, the model import sandbox)
# and wall time of the inputs the issue names, each within the documented caps, against the baseline
# of a one-cube preset; and assimp's bare import (aiProcess_Triangulate only, bench/assimp_bare.cpp)
# of the large meshes. Inputs are made here (bench/make_big_ply.py and the generators below).
#   bench/memory_bench.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${1:-build-bench}
source bench/common.sh
bench_build "$BUILD" bench/assimp_bare playground
unset DISPLAY WAYLAND_DISPLAY
D="$BUILD/bench-data/memory"
mkdir -p "$D"
[ -s "$D/big.ply" ] || python3 bench/make_big_ply.py "$D/big.ply" 1224
python3 - "$D" <<'PY'
import base64, json, math, os, struct, sys, zlib
d = sys.argv[1]
def png(path, side, depth):
    if os.path.exists(path): return
    bpp = 4 * depth // 8
    row = b'\0' + bytes((i * 7) & 255 for i in range(side * bpp))
    z = zlib.compressobj(6); data = b''.join(z.compress(row) for _ in range(side)) + z.flush()
    chunk = lambda t, b: struct.pack('>I', len(b)) + t + b + struct.pack('>I', zlib.crc32(t + b) & 0xffffffff)
    open(path, 'wb').write(b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', side, side, depth, 6, 0, 0, 0))
                           + chunk(b'IDAT', data) + chunk(b'IEND', b''))
png(f"{d}/t16.png", 8192, 16)
for i in range(4): png(f"{d}/t8_{i}.png", 8192, 8)
# A glTF whose image is a data: URI of a PNG of 8192^2 texels (1 MB of file).
if not os.path.exists(f"{d}/bomb.gltf"):
    buf = struct.pack('<9f', 0,0,0, 1,0,0, 0,1,0) + struct.pack('<6f', 0,0, 1,0, 0,1) + struct.pack('<3H', 0,1,2) + b'\0\0'
    g = {"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
         "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1}, "indices": 2, "material": 0}]}],
         "materials": [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}], "textures": [{"source": 0}],
         "images": [{"uri": "data:image/png;base64," + base64.b64encode(open(f"{d}/t8_0.png", 'rb').read()).decode()}],
         "buffers": [{"byteLength": len(buf), "uri": "data:application/octet-stream;base64," + base64.b64encode(buf).decode()}],
         "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 24},
                         {"buffer": 0, "byteOffset": 60, "byteLength": 6}],
         "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0,0,0], "max": [1,1,0]},
                       {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC2"},
                       {"bufferView": 2, "componentType": 5123, "count": 3, "type": "SCALAR"}]}
    json.dump(g, open(f"{d}/bomb.gltf", 'w'))
# The PLY's sphere as glTF with a .bin: 1,500,625 vertices, 2,996,352 triangles.
if not os.path.exists(f"{d}/big.gltf"):
    n = 1224; pos = bytearray(); idx = bytearray()
    for j in range(n + 1):
        phi = math.pi * (j / n - 0.5)
        for i in range(n + 1):
            a = 2 * math.pi * i / n
            pos += struct.pack('<3f', math.cos(phi) * math.sin(a), math.sin(phi), math.cos(phi) * math.cos(a))
    for j in range(n):
        for i in range(n):
            a = j * (n + 1) + i
            idx += struct.pack('<6I', a, a + 1, a + n + 2, a, a + n + 2, a + n + 1)
    open(f"{d}/big.bin", 'wb').write(pos + idx)
    json.dump({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
               "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
               "buffers": [{"byteLength": len(pos) + len(idx), "uri": "big.bin"}],
               "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": len(pos)},
                               {"buffer": 0, "byteOffset": len(pos), "byteLength": len(idx)}],
               "accessors": [{"bufferView": 0, "componentType": 5126, "count": (n + 1) ** 2, "type": "VEC3",
                              "min": [-1, -1, -1], "max": [1, 1, 1]},
                             {"bufferView": 1, "componentType": 5125, "count": 6 * n * n, "type": "SCALAR"}]},
              open(f"{d}/big.gltf", 'w'))
PY
printf '[mesh]\nsource = "cube"\n' > "$D/cube.toml"
printf '[mesh]\nsource = "cube"\n[texture]\ndiffuse = "t16.png"\n' > "$D/tex16.toml"
{ for i in 0 1 2 3; do printf '[[objects]]\n[objects.mesh]\nsource = "cube"\n[objects.texture]\ndiffuse = "t8_%d.png"\n' "$i"; done; } > "$D/tex4.toml"
{ for i in $(seq 993 1024); do printf '[[objects]]\n[objects.mesh]\nsource = "sphere"\nresolution = %d\n' "$i"; done; } > "$D/spheres.toml"
printf '[mesh]\nsource = "bomb.gltf"\n' > "$D/bomb.toml"
printf '[mesh]\nsource = "big.ply"\n' > "$D/ply.toml"
printf '[mesh]\nsource = "big.gltf"\n' > "$D/gltf.toml"

echo "machine: $(bench_machine); renderer: $("$BUILD/playground" --headless --gl-info | head -1)"
run() {  # name, command...
  local name=$1; shift
  /usr/bin/time -f "%e %M" -o "$D/t" "$@" >/dev/null 2>"$D/err" && rc=0 || rc=$?
  read -r t m < <(tail -1 "$D/t")  # GNU time writes "Command exited with non-zero status N" first
  printf '%-30s %6.2f s  %5d MB  exit %d  %s\n' "$name" "$t" "$((m / 1024))" "$rc" "$(grep -o 'scene memory budget of [^ ]* [^ ]*' "$D/err" | head -1)"
}
for p in cube tex16 tex4 spheres bomb ply gltf; do
  run "playground $p" "$BUILD/playground" --headless --preset "$D/$p.toml" --out "$D/$p.png" --width 320 --height 180
done
run "assimp bare big.ply" "$BUILD/bench/assimp_bare" "$D/big.ply"
run "assimp bare big.gltf" "$BUILD/bench/assimp_bare" "$D/big.gltf"
echo "big.ply $(($(stat -c %s "$D/big.ply") / 1000000)) MB; big.gltf + big.bin $((($(stat -c %s "$D/big.gltf") + $(stat -c %s "$D/big.bin")) / 1000000)) MB"
