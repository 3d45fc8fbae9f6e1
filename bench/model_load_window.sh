#!/usr/bin/env bash
# Issue #11: frame times of the window while a large model loads in the
# background. Under a private Xvfb, the playground opens a coarse sphere; the
# preset is then switched (live reload) to a UV sphere OBJ of 2 N^2 triangles
# (bench/make_big_obj.py, N = 1000: 2,000,000 triangles, 210 MB), and the
# window's own line "load finished: F frames drawn during it, median M ms,
# max X ms" is reported, RUNS times. Nothing photographs the window meanwhile.
#   bench/model_load_window.sh [BUILD_DIR] [RUNS] [N]
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${1:-build-bench}
RUNS=${2:-3}
N=${3:-1000}
source bench/common.sh
bench_build "$BUILD" playground
DATA="$BUILD/bench-data"
MODEL="$DATA/sphere_n$N.obj"
mkdir -p "$DATA"
[ -s "$MODEL" ] || python3 bench/make_big_obj.py "$MODEL" "$N"
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT
cat > "$OUT/run.sh" <<RUN
#!/usr/bin/env bash
for i in \$(seq $RUNS); do
  printf '[mesh]\nsource = "sphere"\nresolution = 16\n' > "$OUT/scene.toml"
  "$BUILD/playground" --preset "$OUT/scene.toml" --hide-ui > "$OUT/log" 2>&1 &
  pid=\$!
  sleep 2
  printf '[mesh]\nsource = "%s"\n' "$(realpath "$MODEL")" > "$OUT/scene.toml"
  for _ in \$(seq 120); do grep -q "load finished" "$OUT/log" && break; sleep 0.5; done
  grep -h "load finished" "$OUT/log" || echo "no load line"
  kill \$pid; wait \$pid 2>/dev/null || true
done
RUN
chmod +x "$OUT/run.sh"
echo "machine: $(bench_machine); $(( $(stat -c %s "$MODEL") / 1000000 )) MB OBJ, $((2 * N * N)) triangles"
tests/window/with_xvfb.sh "$OUT/run.sh"
