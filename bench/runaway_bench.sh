#!/usr/bin/env bash
# The window while a runaway shader is tried (issue #23): a custom program on the 130,560-triangle
# sphere at 1280x720, drawn continuously (--log-frame-times). One second in, its fragment shader is
# saved as a loop of 32 statements that llvmpipe runs 65,535 times a fragment; once the window says
# it is rejected, the working shader is saved again. The window's slowest frame and median, from the
# whole run, and how long rejection and the fix took to show in the log.
#   bench/runaway_bench.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${1:-build-bench}
source bench/common.sh
bench_build "$BUILD" playground
echo "machine: $(bench_machine), Xvfb 1280x800x24"
echo "renderer: $("$BUILD/playground" --headless --gl-info)"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cat > "$work/solid.vert" <<'GLSL'
#version 330 core
layout(location = 0) in vec3 position;
uniform mat4 model, view, projection;
void main() { gl_Position = projection * view * model * vec4(position, 1.0); }
GLSL
good='#version 330 core
layout(location = 0) out vec4 FragColor;
void main() { FragColor = vec4(0.2, 0.4, 0.6, 1.0); }'
printf '%s\n' "$good" > "$work/solid.frag"
{
  printf '#version 330 core\nlayout(location = 0) out vec4 FragColor;\nvoid main() {\n  float x = gl_FragCoord.x;\n  while (true) {\n'
  for i in $(seq 10 41); do printf '    x = fract(x * 1.%d + 0.1);\n' "$i"; done
  printf '    if (x > 2.0) break;\n  }\n  FragColor = vec4(vec3(x), 1.0);\n}\n'
} > "$work/loop.frag"
printf '[mesh]\nsource = "sphere"\nresolution = 256\n[shading]\nmodel = "custom"\nvertex = "solid.vert"\nfragment = "solid.frag"\n' > "$work/bench.toml"
cat > "$work/run.sh" <<SH
#!/usr/bin/env bash
set -u
"$BUILD/playground" --preset "$work/bench.toml" --hide-ui --no-vsync --log-frame-times --frames 2500 > "$work/log" 2>&1 &
pid=\$!
sleep 1
start=\$(date +%s.%N)
cp "$work/loop.frag" "$work/solid.frag.new" && mv "$work/solid.frag.new" "$work/solid.frag"
until grep -q "program rejected" "$work/log"; do sleep 0.01; done
rejected=\$(date +%s.%N)
printf '%s\n' '$good' > "$work/solid.frag.new" && mv "$work/solid.frag.new" "$work/solid.frag"
wait \$pid
echo "runaway saved -> rejected: \$(echo "\$rejected - \$start" | bc) s"
SH
chmod +x "$work/run.sh"
tests/window/with_xvfb.sh "$work/run.sh"
grep -E "program rejected|frame-time" "$work/log"
