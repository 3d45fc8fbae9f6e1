#!/usr/bin/env bash
# Batch throughput of the headless mode (issue #13), side by side in one run:
#   before  `--all presets` of the program as it was before the batch work
#           (git revision BASE, default 2238f2c: one renderer per preset, PNGs by stb)
#   now     `--all presets` of this tree (one renderer for the batch, PNG on a worker thread)
#   shards  this tree as two processes at once, `--shard 1/2` and `--shard 2/2`
#   copies  this tree as two processes at once, each rendering the whole set: what two processes
#           can get from this machine at all, the ceiling of the shards' figure (no split, no imbalance)
# Each figure is the median of ROUNDS interleaved runs of the shipped presets at their own size
# (1280x720), PNGs written to a RAM-backed folder when /dev/shm exists; Mesa's shader cache is warm
# (one run of each first). Prints a Markdown table for docs/performance.md.
#   bench/batch_bench.sh [ROUNDS] [BASE]
set -euo pipefail
cd "$(dirname "$0")/.."
. bench/common.sh
rounds=${1:-7}
base=${2:-2238f2c}
bench_build build-bench playground
now=build-bench/playground
# The program before: built once from a worktree of BASE, kept in build-bench/before-BASE.
before_src=build-bench/before-$base-src
before=build-bench/before-$base/playground
if [ ! -x "$before" ]; then
  [ -d "$before_src" ] || git worktree add --detach "$before_src" "$base" >/dev/null
  cmake -S "$before_src" -B "build-bench/before-$base" -G Ninja -DCMAKE_BUILD_TYPE=Release -DSP_BUILD_TESTS=OFF >/dev/null
  cmake --build "build-bench/before-$base" --target playground >/dev/null
fi
out=$(mktemp -d "${TMPDIR:-/dev/shm}/batch_bench.XXXXXX" 2>/dev/null || mktemp -d)
trap 'rm -rf "$out"' EXIT
presets=presets
count=$(find "$presets" -name '*.toml' | wc -l)

seconds() { local t0 t1; t0=$(date +%s.%N); "$@" > /dev/null 2>&1; t1=$(date +%s.%N); echo "$t1 - $t0" | bc -l; }
run_before() { seconds "$before" --headless --all "$presets" --out-dir "$out/before"; }
run_now() { seconds "$now" --headless --all "$presets" --out-dir "$out/now"; }
run_shards() {
  seconds bash -c "'$now' --headless --all '$presets' --out-dir '$out/shards' --shard 1/2 > /dev/null &
                   '$now' --headless --all '$presets' --out-dir '$out/shards' --shard 2/2 > /dev/null & wait"
}
run_copies() {
  seconds bash -c "'$now' --headless --all '$presets' --out-dir '$out/copy1' > /dev/null &
                   '$now' --headless --all '$presets' --out-dir '$out/copy2' > /dev/null & wait"
}
median() { sort -n | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2}'; }

run_before > /dev/null; run_now > /dev/null; run_shards > /dev/null; run_copies > /dev/null  # warm caches and files
b=(); n=(); s=(); c=()
for ((i = 0; i < rounds; ++i)); do
  b+=("$(run_before)"); n+=("$(run_now)"); s+=("$(run_shards)"); c+=("$(run_copies)")
done
mb=$(printf '%s\n' "${b[@]}" | median); mn=$(printf '%s\n' "${n[@]}" | median); ms=$(printf '%s\n' "${s[@]}" | median)
mc=$(printf '%s\n' "${c[@]}" | median)
# Both programs draw the same pictures: the new ones compared with the old, exactly.
"$now" --headless --all "$presets" --compare-dir "$out/before" --fail 0 > "$out/compare.txt" 2>&1 \
  && same="identical" || same="DIFFERENT: $(tail -1 "$out/compare.txt")"

echo "Batch throughput: $count presets of $presets, median of $rounds interleaved runs, shader cache warm"
echo "Machine: $(bench_machine); $("$now" --version --gl-info | tail -1)"
echo
echo "| run | seconds | presets/s | against before |"
echo "| --- | --- | --- | --- |"
printf '| before (%s): --all | %.2f | %.1f | 1.00x time |\n' "$base" "$mb" "$(echo "$count / $mb" | bc -l)"
printf '| now: --all | %.2f | %.1f | %.2fx time |\n' "$mn" "$(echo "$count / $mn" | bc -l)" "$(echo "$mn / $mb" | bc -l)"
printf '| now: 2 shards at once | %.2f | %.1f | %.2fx time |\n' "$ms" "$(echo "$count / $ms" | bc -l)" "$(echo "$ms / $mb" | bc -l)"
printf '| now: 2 whole copies at once | %.2f | %.1f | |\n' "$mc" "$(echo "2 * $count / $mc" | bc -l)"
echo
printf 'Two shards against one process of this tree: %.2fx the throughput; against one process before: %.2fx.\n' \
  "$(echo "$mn / $ms" | bc -l)" "$(echo "$mb / $ms" | bc -l)"
printf 'Two whole copies at once against one process: %.2fx the throughput (the most two processes get from this machine).\n' \
  "$(echo "2 * $mn / $mc" | bc -l)"
echo "Pixels: now against before, --fail 0: $same."
