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
if [ ! -x "$BUILD/bench/texture_bench" ]; then
  cmake -S . -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release -DSP_BUILD_BENCH=ON -DSP_BUILD_TESTS=OFF >/dev/null
fi
cmake --build "$BUILD" >/dev/null
unset DISPLAY WAYLAND_DISPLAY
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
echo "renderer: $("$BUILD/playground" --headless --gl-info)"
"$BUILD/bench/texture_bench" --benchmark_repetitions="$REPS" --benchmark_report_aggregates_only=true \
  --benchmark_format=console 2>&1 | grep -E "median|Benchmark|---"
