#!/usr/bin/env bash
# Live-reload latency benchmark (issue #4), under a private Xvfb.
#   bench/reload_bench.sh [BUILD_DIR] [SAVES]
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${1:-build-bench}
SAVES=${2:-100}
source bench/common.sh
bench_build "$BUILD" bench/reload_latency playground
echo "machine: $(bench_machine), Xvfb 1280x800x24"
echo "renderer: $("$BUILD/playground" --headless --gl-info)"
echo "scene: 1280x720 window, custom program on the sphere at resolution 256 (130,560 triangles), --no-vsync, Mesa shader cache warm"
exec tests/window/with_xvfb.sh "$BUILD/bench/reload_latency" "$BUILD/playground" "$(mktemp -d)/reload" "$SAVES"
