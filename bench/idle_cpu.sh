#!/usr/bin/env bash
# CPU time the window uses while nothing changes (it renders on demand), against
# the same window drawing continuously (--log-frame-times keeps it drawing).
# Under a private Xvfb; the default preset, panels shown, vsync on.
#   bench/idle_cpu.sh [BUILD_DIR] [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${1:-build-bench}
SECS=${2:-5}
source bench/common.sh
[ -x "$BUILD/playground" ] || { echo "build $BUILD first (bench/run_bench.sh does)" >&2; exit 1; }
if [ -z "${IDLE_CPU_INNER:-}" ]; then
  echo "machine: $(bench_machine), Xvfb 1280x800x24"
  IDLE_CPU_INNER=1 exec tests/window/with_xvfb.sh "$0" "$BUILD" "$SECS"
fi
ticks() { awk '{print $14 + $15}' "/proc/$1/stat"; }
measure() {  # label, extra args
  local label=$1; shift
  "$BUILD/playground" --preset presets/default.toml "$@" >/dev/null 2>&1 &
  local pid=$!
  sleep 3  # started, first second of activity over
  local a; a=$(ticks $pid)
  sleep "$SECS"
  local b; b=$(ticks $pid)
  kill $pid; wait $pid 2>/dev/null || true
  awk -v l="$label" -v t=$((b - a)) -v hz="$(getconf CLK_TCK)" -v s="$SECS" \
    'BEGIN { printf "  %-22s %5.1f%% of one core (%d ticks in %d s)\n", l, 100 * t / hz / s, t, s }'
}
measure "idle (on demand)"
measure "drawing continuously" --log-frame-times
