#!/usr/bin/env bash
# Scenes of several objects, headless at 1280x720 (issue #10): 64 objects of
# 2,048 triangles against one merged mesh of the same triangles; 1,000
# instances of a 1,024-triangle tree against one merged mesh of 1,024,000;
# the CPU time of submitting N instances; a click's pick. Medians of REPS
# repetitions; Mesa's shader cache plays no part (programs are built before timing).
#   bench/objects_bench.sh [BUILD_DIR] [REPS]
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${1:-build-bench}
REPS=${2:-5}
source bench/common.sh
bench_build "$BUILD" bench/objects_bench playground
unset DISPLAY WAYLAND_DISPLAY
echo "machine: $(bench_machine)"
echo "renderer: $("$BUILD/playground" --headless --gl-info)"
OUT=$(mktemp)
trap 'rm -f "$OUT"' EXIT
"$BUILD/bench/objects_bench" --benchmark_repetitions="$REPS" --benchmark_report_aggregates_only=true \
  --benchmark_format=console 2>&1 | tee "$OUT" | grep -E "median|Benchmark|---"
med() { grep -E "^$1/.*_median " "$OUT" | awk '{print $2}'; }
awk -v a="$(med BM_SixtyFourObjects)" -v b="$(med BM_SixtyFourMerged)" -v c="$(med BM_ThousandInstances)" \
    -v d="$(med BM_ThousandMerged)" -v p="$(med BM_PickSixtyFour)" 'BEGIN {
  printf "64 objects / one merged mesh: %.2f (goal <= 1.2)\n", a / b;
  printf "1,000 instances / one merged mesh: %.2f (goal <= 1.1)\n", c / d;
  printf "click to outline: pick %.2f ms + one frame %.2f ms (goal <= 1 frame + 5 ms)\n", p, a;
}'
echo "without the allocator tuning (SP_BENCH_DEFAULT_MALLOC=1, glibc's defaults):"
SP_BENCH_DEFAULT_MALLOC=1 "$BUILD/bench/objects_bench" --benchmark_filter='SixtyFour|Thousand' --benchmark_repetitions="$REPS" \
  --benchmark_report_aggregates_only=true --benchmark_format=console 2>&1 | grep -E "median"
