#!/usr/bin/env bash
# Per-frame cost of each parallax mode at 8, 32 and 128 steps and of
# anisotropy 1 vs 16, full screen at 1280x720, headless (issue #5).
# Medians of REPS repetitions of Google Benchmark's timing; Mesa's shader
# cache plays no part (programs are built before timing).
#   bench/texture_bench.sh [BUILD_DIR] [REPS]
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${1:-build-bench}
REPS=${2:-5}
source bench/common.sh
bench_build "$BUILD" bench/texture_bench playground
unset DISPLAY WAYLAND_DISPLAY
echo "machine: $(bench_machine)"
echo "renderer: $("$BUILD/playground" --headless --gl-info)"
"$BUILD/bench/texture_bench" --benchmark_repetitions="$REPS" --benchmark_report_aggregates_only=true \
  --benchmark_format=console 2>&1 | grep -E "median|Benchmark|---|^BM_.*real_time +[0-9]"
