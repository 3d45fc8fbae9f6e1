#!/usr/bin/env bash
# The pixel inspector's probe and the split view against one frame, headless at
# 1280x720, for four shipped presets (issue #12: a probe answers within one
# frame + 10 ms; a split frame costs at most 2.1 frames). Medians of REPS
# repetitions; programs are built before timing, so Mesa's shader cache plays no part.
#   bench/inspector_bench.sh [BUILD_DIR] [REPS]
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${1:-build-bench}
REPS=${2:-5}
source bench/common.sh
bench_build "$BUILD" bench/inspector_bench playground
unset DISPLAY WAYLAND_DISPLAY
echo "machine: $(bench_machine)"
echo "renderer: $("$BUILD/playground" --headless --gl-info)"
OUT=$(mktemp)
trap 'rm -f "$OUT"' EXIT
"$BUILD/bench/inspector_bench" --benchmark_repetitions="$REPS" --benchmark_report_aggregates_only=true \
  --benchmark_format=console 2>&1 | tee "$OUT" | grep -E "median|Benchmark|---"
med() { grep -E "^$1/real_time_median|^$1_median" "$OUT" | awk '{print $2}'; }
for i in 0 1 2 3; do
  name=$(grep -E "^BM_Frame/$i/real_time_median" "$OUT" | awk '{print $NF}')
  awk -v f="$(med BM_Frame/$i)" -v p="$(med BM_Probe/$i)" -v s="$(med BM_SplitFrame/$i)" -v n="$name" 'BEGIN {
    printf "%-22s frame %7.2f ms, probe %6.2f ms (goal <= frame + 10 ms), split %7.2f ms = %.2f frames (goal <= 2.1)\n",
      n, f, p, s, s / f }'
done
