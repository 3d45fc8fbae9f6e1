#!/usr/bin/env bash
# Renders every lesson of presets/lessons.txt headless into docs/gallery/
# (320x180 PNGs, small enough to commit) and writes docs/gallery.md, a page of
# them by chapter with each preset's title and look_at line. Run it after a
# change that changes the pictures; nothing runs it on its own.
#   scripts/gallery.sh [PLAYGROUND_BINARY]
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${1:-build/playground}
OUT=docs/gallery
mkdir -p "$OUT"
unset DISPLAY WAYLAND_DISPLAY
page=$(mktemp)
trap 'rm -f "$page"' EXIT
{
  echo "# Gallery"
  echo
  echo "Every lesson of [presets/lessons.txt](../presets/lessons.txt), rendered headless at"
  echo "320x180 by \`scripts/gallery.sh\` ($("$BIN" --headless --gl-info | head -1))."
  echo "[lessons.md](lessons.md) says what each chapter is about."
} > "$page"
chapter=""
while IFS= read -r line || [ -n "$line" ]; do
  line="${line%%$'\r'}"
  case "$line" in
    "## "*) chapter="${line#\#\# }"; printf '\n## %s\n\n' "$chapter" >> "$page"; continue ;;
    "#"*|"") continue ;;
  esac
  name=$(basename "$line" .toml)
  "$BIN" --headless --preset "presets/$line" --out "$OUT/$name.png" --width 320 --height 180 2>/dev/null
  title=$(sed -n 's/^title = "\(.*\)"$/\1/p' "presets/$line" | head -1)
  look=$(sed -n 's/^look_at = "\(.*\)"$/\1/p' "presets/$line" | head -1)
  printf '![%s](gallery/%s.png)\n\n**%s** (`%s`)%s\n\n' "$name" "$name" "${title:-$name}" "$line" \
    "${look:+: look at $look}" >> "$page"
done < presets/lessons.txt
mv "$page" docs/gallery.md
trap - EXIT
echo "gallery: $(ls "$OUT" | wc -l) images in $OUT, docs/gallery.md"
