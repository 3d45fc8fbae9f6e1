#!/bin/sh
# Regenerates tests/golden/presets/NAME.png: every shipped preset without
# [[objects]] rendered at 64x36, the pictures the test
# ShippedPresetsRenderAsTheirGoldens compares with (tolerance: 2/255 per channel
# on every pixel; the goldens were made with Mesa 22.3.6 llvmpipe, as
# tests/golden/presets/RENDERER says). Run it on purpose only, after a change
# that is meant to change pictures, and look at what changed before committing.
# Usage: scripts/regenerate_preset_goldens.sh [PLAYGROUND_BINARY]
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
bin=${1:-$root/build/playground}
out=$root/tests/golden/presets
mkdir -p "$out"
for preset in "$root"/presets/*.toml; do
  name=$(basename "$preset" .toml)
  grep -q '^\[\[objects\]\]' "$preset" && continue
  "$bin" --headless --preset "$preset" --out "$out/$name.png" --width 64 --height 36
done
"$bin" --headless --gl-info > "$out/RENDERER"
echo "$(ls "$out"/*.png | wc -l) goldens in $out"
