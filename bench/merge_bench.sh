#!/usr/bin/env bash
# Issue #23: --merge-reports of large reports, peak memory and time against the reports' size. Makes
# N_SHARDS reports of ENTRIES entries in all (as a sharded batch writes them: each entry with its
# place in the whole batch, a comparison on every other one), merges them to JSON and to JUnit XML,
# and prints wall time, peak RSS (GNU time's %M) and the peak over the baseline (a merge of one
# one-entry report) as a multiple of the input size.
#   bench/merge_bench.sh [BUILD_DIR] [ENTRIES] [N_SHARDS]     (defaults: build 2000000 4)
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${1:-build}
ENTRIES=${2:-2000000}
SHARDS=${3:-4}
source bench/common.sh
BIN="$BUILD/playground"
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT
python3 - "$OUT" "$ENTRIES" "$SHARDS" <<'PY'
import json, sys
out, n, shards = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
for s in range(shards):
    with open(f"{out}/shard{s}.json", "w") as f:
        f.write('{\n  "tool": "shader-playground",\n  "summary": {"rendered": 0, "ok": 0, "failed": 0, "errors": 0, '
                '"seconds": 1.5, "line": "written by bench/merge_bench.sh"},\n  "results": [\n')
        first = True
        for i in range(s, n, shards):
            e = {"name": f"sub/p{i}.toml", "preset": f"presets/sub/p{i}.toml", "status": "ok", "seconds": 0.0123,
                 "output": f"out/sub/p{i}.png", "message": "", "index": i}
            if i % 2:
                e["compare"] = {"verdict": "pass", "width": 320, "height": 180, "reference_width": 320,
                                "reference_height": 180, "max_diff": 1, "mean_diff": 0.01, "failing_pixels": 0,
                                "failing_percent": 0, "warning_pixels": 0, "pixels": 57600, "worst": {"x": 3, "y": 4},
                                "warning": False}
            f.write(("" if first else ",\n") + "    " + json.dumps(e))
            first = False
        f.write("\n  ]\n}\n")
with open(f"{out}/one.json", "w") as f:
    f.write('{"tool": "shader-playground", "summary": {"seconds": 0}, "results": [{"name": "a", "preset": "a", '
            '"status": "ok", "seconds": 0, "output": null, "message": ""}]}\n')
PY
size=$(cat "$OUT"/shard*.json | wc -c)
/usr/bin/time -f "%e %M" -o "$OUT/t" "$BIN" --merge-reports "$OUT/one.json" --report "$OUT/one_merged.json" >/dev/null
read -r _ base < <(tail -1 "$OUT/t")
echo "machine: $(bench_machine)"
echo "input: $SHARDS reports, $ENTRIES entries, $((size / 1000000)) MB; baseline (one entry) $((base / 1024)) MB"
for fmt in json xml; do
  /usr/bin/time -f "%e %M" -o "$OUT/t" "$BIN" --merge-reports "$OUT"/shard*.json --report "$OUT/merged.$fmt" >/dev/null
  read -r t m < <(tail -1 "$OUT/t")
  printf '%-4s %6.1f s  peak %5d MB  (baseline + %.2fx the input)  output %d MB\n' "$fmt" "$t" "$((m / 1024))" \
    "$(echo "($m - $base) * 1024 / $size" | bc -l)" "$(($(wc -c < "$OUT/merged.$fmt") / 1000000))"
done
