#!/usr/bin/env bash
# Live-reload latency benchmark (issue #4), under a private Xvfb.
#   bench/reload_bench.sh [BUILD_DIR] [SAVES]
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${1:-build-bench}
SAVES=${2:-100}
if [ ! -x "$BUILD/bench/reload_latency" ]; then
  cmake -S . -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release -DSP_BUILD_BENCH=ON -DSP_BUILD_TESTS=OFF >/dev/null
fi
cmake --build "$BUILD" >/dev/null
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), Xvfb 1280x800x24"
echo "renderer: $("$BUILD/playground" --headless --gl-info)"
echo "scene: 1280x720 window, custom program on the 131,072-triangle sphere, --no-vsync, Mesa shader cache warm"
exec tests/window/with_xvfb.sh "$BUILD/bench/reload_latency" "$BUILD/playground" "$(mktemp -d)/reload" "$SAVES"
