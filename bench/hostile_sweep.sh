#!/usr/bin/env bash
# Every file of Debian's assimp-testmodels as mesh.source, headless at 64x64,
# with no ulimit: exit codes, signals, hangs, peak RSS and time of each.
# Prints a summary and the worst cases; the figures in docs/reliability.md.
#   bench/hostile_sweep.sh [BUILD_DIR] [MODELS_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
source bench/common.sh
BUILD=${1:-build}
MODELS=${2:-/usr/share/assimp/models}
[ -x "$BUILD/playground" ] || scripts/setup.sh "$BUILD"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
results=$work/results.tsv
: > "$results"
while IFS= read -r -d '' f; do
  esc=${f//\\/\\\\}; esc=${esc//\"/\\\"}
  printf '[mesh]\nsource = "%s"\n' "$esc" > "$work/p.toml"
  /usr/bin/time -o "$work/time" -f '%e %M' timeout -s KILL 120 "$BUILD/playground" --headless \
    --preset "$work/p.toml" --out "$work/out.png" --width 64 --height 64 >/dev/null 2>"$work/err" && rc=0 || rc=$?
  read -r secs rss < <(tail -n 1 "$work/time")
  printf '%s\t%s\t%s\t%s\n' "$rc" "$secs" "$rss" "${f#$MODELS/}" >> "$results"
done < <(find "$MODELS" -type f -print0 | sort -z)

echo "assimp-testmodels sweep, $(wc -l < "$results") files, $(date -u +%F), $(bench_machine)"
echo "exit codes (count code):"
cut -f1 "$results" | sort | uniq -c | sed 's/^/  /'
awk -F'\t' '$1 > 2 { bad++ } END { printf "signals or hangs (exit > 2): %d\n", bad + 0 }' "$results"
awk -F'\t' 'BEGIN { m = 0 } $3 > m { m = $3; f = $4 } END { printf "peak RSS: %.0f MB (%s)\n", m / 1024, f }' "$results"
awk -F'\t' 'BEGIN { m = 0 } $2 > m { m = $2; f = $4 } END { printf "longest: %.2f s (%s)\n", m, f }' "$results"
awk -F'\t' '{ s += $2 } END { printf "total: %.0f s\n", s }' "$results"
echo "slowest five:"
sort -t$'\t' -k2,2 -g -r "$results" | head -n 5 | awk -F'\t' '{ printf "  %6.2f s %5.0f MB exit %s %s\n", $2, $3 / 1024, $1, $4 }'
awk -F'\t' '$1 > 2 { printf "  exit %s: %s\n", $1, $4 }' "$results"
