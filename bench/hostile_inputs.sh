#!/usr/bin/env bash
# The rows of issue #9's table, each run headless with no ulimit: exit code,
# wall time, peak RSS and the first line of the message, as a Markdown table
# (docs/reliability.md). Inputs are generated here.
#   bench/hostile_inputs.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
source bench/common.sh
BUILD=${1:-build}
[ -x "$BUILD/playground" ] || scripts/setup.sh "$BUILD"
P=$PWD/$BUILD/playground
ROOT=$PWD
M=/usr/share/assimp/models
w=$(mktemp -d)
trap 'rm -rf "$w"' EXIT
cd "$w"

custom() {  # custom NAME FRAGMENT: a preset using the fragment shader FRAGMENT
  printf '[shading]\nmodel = "custom"\nvertex = "%s/presets/custom/wave.vert"\nfragment = "%s"\n' "$ROOT" "$2" > "$1.toml"
}
head_frag='#version 330 core
out vec4 FragColor;'
body='void main() { FragColor = vec4(1); }'

row() {  # row LABEL ARGS...: one table row
  local label=$1; shift
  /usr/bin/time -o time.txt -f '%e %M' timeout -s KILL 120 "$P" --headless "$@" >/dev/null 2>err.txt && rc=0 || rc=$?
  read -r secs rss < <(tail -n 1 time.txt)
  msg=$(head -n 1 err.txt | sed "s|$w/||g; s|$ROOT/||g" | cut -c1-110 | sed 's/|/\\|/g')
  printf '| %s | %s | %.2f | %.0f | %s |\n' "$label" "$rc" "$secs" "$((rss / 1024))" "$msg"
}

printf '[mesh]\nsource = "sphere"\n' > ok.toml
for f in WithColor WithTexture; do printf '[mesh]\nsource = "%s/RAW/%s.raw"\n' "$M" "$f" > "raw_$f.toml"; done
printf '[mesh]\nsource = "%s/invalid/OutOfMemory.off"\n' "$M" > oom.toml
{ echo "$head_frag"; printf '%*s\n' 40000 ''; echo "$body"; } > spaces.frag; custom spaces spaces.frag
{ echo "$head_frag"; echo "float $(head -c 100000 /dev/zero | tr '\0' a);"; echo "$body"; } > ident.frag; custom ident ident.frag
{ echo "$head_frag"; echo "uniform float k; // ui: $(head -c 100000 /dev/zero | tr '\0' 7)"; echo "$body"; } > ui.frag; custom ui ui.frag
{ echo "$head_frag"; echo "#include \"$(head -c 100000 /dev/zero | tr '\0' a)\""; echo "$body"; } > inc.frag; custom inc inc.frag
{ echo "$head_frag"; echo '#include "/dev/zero"'; echo "$body"; } > zero.frag; custom zero zero.frag
custom urandom /dev/urandom
mkdir -p dir.toml incdir; { echo "$head_frag"; echo '#include "incdir"'; echo "$body"; } > incdir.frag; custom incdir incdir.frag
{ echo "$head_frag"; echo '#include "/etc/passwd"'; echo "$body"; } > passwd.frag; custom passwd passwd.frag
{ echo "$head_frag"; echo '#include "../../../../../../etc/passwd"'; echo "$body"; } > up.frag; custom up up.frag
mkfifo fifo.png; ln -s ok.png link.png; touch ok.png
printf '\x89PNG\r\n\x1a\n\0\0\0\x0dIHDR\x00\x01\x86\xa0\x00\x01\x86\xa0\x08\x02\0\0\0\0\0\0\0' > huge.png
printf '[texture]\ndiffuse = "huge.png"\n' > huge.toml
printf 'title = "x"\n[mesh]\nsource = "sphese"\n' > sphese.toml
printf '[texture]\ndiffuse = "nope.png"\n' > nope.toml
printf '[skybox]\nsource = "incdir"\n' > sky.toml
loop="float x = gl_FragCoord.x; while (true) {"; for i in $(seq 10 73); do loop="$loop x = fract(x * 1.$i + 0.1);"; done
{ echo "$head_frag"; echo "void main() { $loop if (x > 2.0) break; } FragColor = vec4(x); }"; } > loop.frag; custom loop loop.frag

echo "Measured $(date -u +%F) on $(bench_machine); $("$P" --headless --gl-info 2>/dev/null | head -n 1)"
echo
echo "| input | exit | s | peak RSS MB | message (first line) |"
echo "| --- | --- | --- | --- | --- |"
row "RAW/WithColor.raw" --preset raw_WithColor.toml --out out.png --width 64 --height 64
row "RAW/WithTexture.raw" --preset raw_WithTexture.toml --out out.png --width 64 --height 64
row "invalid/OutOfMemory.off" --preset oom.toml --out out.png
row "GLSL line of 40,000 spaces" --preset spaces.toml --out out.png --width 64 --height 64
row "100,000-character identifier" --preset ident.toml --out out.png --width 64 --height 64
row "100,000-character // ui: comment" --preset ui.toml --out out.png --width 64 --height 64
row "#include of a 100,000-character name" --preset inc.toml --out out.png --width 64 --height 64
row "#include \"/dev/zero\"" --preset zero.toml --out out.png
row "shading.fragment = \"/dev/urandom\"" --preset urandom.toml --out out.png
row "--preset /dev/zero" --preset /dev/zero --out out.png
row "--preset DIR" --preset dir.toml --out out.png
row "#include \"DIR\"" --preset incdir.toml --out out.png
row "#include \"/etc/passwd\"" --preset passwd.toml --out out.png
row "#include \"../../x\"" --preset up.toml --out out.png
row "--out FIFO" --preset ok.toml --out fifo.png
row "--out /dev/full" --preset ok.toml --out /dev/full
row "--out symlink to a regular file" --preset ok.toml --out link.png --width 64 --height 64
row "PNG header claiming 100000x100000" --preset huge.toml --out out.png
row "mesh.source = \"sphese\"" --preset sphese.toml --out out.png
row "texture.diffuse missing" --preset nope.toml --out out.png
row "skybox folder without faces" --preset sky.toml --out out.png
row "heavy while (true) at 64x64, --timeout 5" --preset loop.toml --out out.png --width 64 --height 64 --timeout 5
row "--width 16384 --height 16384" --preset ok.toml --out out.png --width 16384 --height 16384
