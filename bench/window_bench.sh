#!/usr/bin/env bash
# Window benchmark of issue #3: frame time of the window with its panels open,
# with --hide-ui, and of headless --frames, for the headless benchmark's scene
# (bench/sphere_130k.toml) at 1280x720, under a private Xvfb, vsync off.
# Window: the median interval between swaps it logs itself (--log-frame-times);
# headless: (t(N2 frames) - t(N1 frames)) / (N2 - N1). Medians of RUNS runs.
#   bench/window_bench.sh [BUILD_DIR] [RUNS]
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${1:-build-bench}
RUNS=${2:-11}
N1=10
N2=610
source bench/common.sh
bench_build "$BUILD" playground
if [ -z "${SP_BENCH_UNDER_XVFB:-}" ]; then
  SP_BENCH_UNDER_XVFB=1 exec tests/window/with_xvfb.sh "$0" "$@"
fi
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT
PRESET=bench/sphere_130k.toml

median() { sort -g | awk '{a[NR]=$1} END {if (NR%2) print a[(NR+1)/2]; else print (a[NR/2]+a[NR/2+1])/2}'; }
seconds() { /usr/bin/time -f "%e" -o "$OUT/t" "$@" >/dev/null 2>&1; cat "$OUT/t"; }
# The window measures itself: the median interval between swaps over N2 frames. Each run gets a config
# folder of its own (window.toml, imgui.ini: the window remembers its size and docking), from CONFIG.
# CONFIG=float: panels floating over the view; CONFIG=narrow: the window as wide as the view that the
# docked column leaves at --ui-scale 2 (1280 - 576 = 704), so that the docked UI's cost is measured
# against the same 3D view without it.
window_ms() {
  local cfg; cfg=$(mktemp -d -p "$OUT")
  mkdir -p "$cfg/shader-playground"
  case "${CONFIG:-}" in
    float) printf '[window]\ndocked = false\n' > "$cfg/shader-playground/window.toml" ;;
    narrow) printf '[window]\nwidth = 704\nheight = 720\n' > "$cfg/shader-playground/window.toml" ;;
  esac
  XDG_CONFIG_HOME=$cfg "$BUILD/playground" --preset "$PRESET" --no-vsync --log-frame-times --frames "$N2" "$@" 2>/dev/null |
    awk '/frame-time-median-ms/ {print $2}'
}

ui_runs=(); ui2_runs=(); ui2f_runs=(); hidden_runs=(); narrow_runs=(); headless_runs=()
for _ in $(seq "$RUNS"); do  # interleaved, so drifts of the machine hit all alike
  ui_runs+=("$(window_ms)")
  # Classroom mode (issue #12): panels and font twice the size, docked in a column beside the view
  # (the default at scale >= 1.5), and floating over it.
  ui2_runs+=("$(window_ms --ui-scale 2)")
  ui2f_runs+=("$(CONFIG=float window_ms --ui-scale 2)")
  hidden_runs+=("$(window_ms --hide-ui)")
  narrow_runs+=("$(CONFIG=narrow window_ms --hide-ui)")
  a=$(seconds "$BUILD/playground" --headless --preset "$PRESET" --out "$OUT/h.png" --frames "$N1")
  b=$(seconds "$BUILD/playground" --headless --preset "$PRESET" --out "$OUT/h.png" --frames "$N2")
  headless_runs+=("$(awk -v a="$a" -v b="$b" -v n=$((N2 - N1)) 'BEGIN {print (b - a) / n * 1000}')")
done
ui=$(printf '%s\n' "${ui_runs[@]}" | median)
ui2=$(printf '%s\n' "${ui2_runs[@]}" | median)
ui2f=$(printf '%s\n' "${ui2f_runs[@]}" | median)
narrow=$(printf '%s\n' "${narrow_runs[@]}" | median)
hidden=$(printf '%s\n' "${hidden_runs[@]}" | median)
headless=$(printf '%s\n' "${headless_runs[@]}" | median)

echo "machine: $(bench_machine), Xvfb 1280x800x24"
echo "renderer: $("$BUILD/playground" --headless --gl-info)"
echo "window: median swap interval over $N2 frames (from frame 10); headless: (t($N2) - t($N1)) / $((N2 - N1)); $RUNS interleaved runs, medians; Mesa shader cache warm"
awk -v ui="$ui" -v ui2="$ui2" -v ui2f="$ui2f" -v nar="$narrow" -v hid="$hidden" -v hl="$headless" 'BEGIN {
  printf "  window, panels open : %.2f ms/frame\n", ui;
  printf "  window, --hide-ui   : %.2f ms/frame\n", hid;
  printf "  headless --frames   : %.2f ms/frame\n", hl;
  printf "  UI cost             : %.2f ms = %.1f%% of the frame with panels (goal <= 10%%)\n", ui - hid, (ui - hid) / ui * 100;
  printf "  window, --ui-scale 2, floating: %.2f ms/frame, UI cost %.2f ms = %.1f%% (goal <= 10%%)\n", ui2f, ui2f - hid, (ui2f - hid) / ui2f * 100;
  printf "  window, --ui-scale 2, docked  : %.2f ms/frame, UI cost against the window with --hide-ui %.2f ms = %.1f%% (goal <= 10%%);\n", ui2, ui2 - hid, (ui2 - hid) / ui2 * 100;
  printf "                                  against the same 704x720 view with --hide-ui (%.2f ms) %.2f ms = %.1f%%\n", nar, ui2 - nar, (ui2 - nar) / ui2 * 100;
}'
