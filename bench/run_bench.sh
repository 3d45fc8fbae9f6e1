#!/usr/bin/env bash
# Headless benchmark of issue #2: a 1280x720 Phong sphere of 131,072 triangles.
# Measures, for `playground` and for the minimal EGL program beside it
# (bench/minimal/minimal_egl.cpp, the same work with nothing else):
#   - whole-process time of one render to PNG (median of RUNS runs)
#   - steady per-frame time: (t(--frames 301) - t(--frames 1)) / 300, medians
#   - peak resident memory (max RSS, median)
# with the Mesa shader cache warm (default) and cold (MESA_SHADER_CACHE_DISABLE=true).
#   bench/run_bench.sh [BUILD_DIR] [RUNS]
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${1:-build-bench}
RUNS=${2:-15}
source bench/common.sh
bench_build "$BUILD" bench/minimal_egl playground
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT
unset DISPLAY WAYLAND_DISPLAY

# median of the numbers on stdin
median() { sort -g | awk '{a[NR]=$1} END {if (NR%2) print a[(NR+1)/2]; else print (a[NR/2]+a[NR/2+1])/2}'; }

# measure FRAMES CMD...: prints "seconds maxrss_kib", medians over RUNS
measure() {
  local frames=$1; shift
  local times=() rss=()
  for _ in $(seq "$RUNS"); do
    /usr/bin/time -f "%e %M" -o "$OUT/t" "$@" >/dev/null 2>&1
    read -r t m < "$OUT/t"
    times+=("$t"); rss+=("$m")
  done
  echo "$(printf '%s\n' "${times[@]}" | median) $(printf '%s\n' "${rss[@]}" | median)"
}

report() {
  local label=$1
  read -r o1 om < <(measure 1 "$BUILD/playground" --headless --preset bench/sphere_130k.toml --out "$OUT/ours.png" --frames 1)
  read -r b1 bm < <(measure 1 "$BUILD/bench/minimal_egl" "$OUT/base.png" 1 bench/minimal)
  read -r o301 _ < <(measure 301 "$BUILD/playground" --headless --preset bench/sphere_130k.toml --out "$OUT/ours.png" --frames 301)
  read -r b301 _ < <(measure 301 "$BUILD/bench/minimal_egl" "$OUT/base.png" 301 bench/minimal)
  awk -v l="$label" -v o1="$o1" -v b1="$b1" -v o301="$o301" -v b301="$b301" -v om="$om" -v bm="$bm" 'BEGIN {
    of = (o301 - o1) / 300 * 1000; bf = (b301 - b1) / 300 * 1000;
    printf "%s\n", l;
    printf "  whole process, 1 frame : playground %.3f s   minimal %.3f s   ratio %.2f (goal <= 1.15)\n", o1, b1, o1 / b1;
    printf "  per frame (301 - 1)/300: playground %.2f ms  minimal %.2f ms  ratio %.2f (goal <= 1.05)\n", of, bf, of / bf;
    printf "  peak RSS, 1 frame      : playground %d KiB  minimal %d KiB  ratio %.2f (goal <= 1.2)\n", om, bm, om / bm;
  }'
}

echo "machine: $(bench_machine)"
echo "renderer: $("$BUILD/playground" --headless --gl-info)"
echo "runs per figure: $RUNS (medians)"
report "Mesa shader cache warm"
MESA_SHADER_CACHE_DISABLE=true report "Mesa shader cache cold (MESA_SHADER_CACHE_DISABLE=true)"
