#!/bin/sh
# Rewrites the generated part of docs/presets.md (between the BEGIN and END
# markers) with `playground --print-preset-reference`. The test
# preset_reference_matches_docs fails while the two differ.
# Usage: scripts/update_preset_reference.sh [PLAYGROUND_BINARY]
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
bin=${1:-$root/build/playground}
doc=$root/docs/presets.md
tmp=$(mktemp "$root/docs/.presets.md.tmp-XXXXXX")
ref=$(mktemp)
trap 'rm -f "$tmp" "$ref"' EXIT
"$bin" --print-preset-reference > "$ref"
awk -v ref="$ref" '
  /^<!-- BEGIN preset-reference -->$/ { print; while ((getline line < ref) > 0) print line; skipping = 1; next }
  /^<!-- END preset-reference -->$/ { skipping = 0 }
  !skipping { print }
' "$doc" > "$tmp"
mv "$tmp" "$doc"
