#!/usr/bin/env bash
# Issue #11: a 1,002,528-triangle OBJ (positions, UVs, normals; 105 MB, made by
# bench/make_big_obj.py) from file to the first frame, side by side with
# assimp's bare import of the same file (aiProcess_Triangulate only,
# bench/assimp_bare.cpp) and, when installed, tinyobjloader's parse. For each:
# whole-process wall time and peak RSS (GNU time's %M: the process, or its
# largest child, such as the playground's import sandbox), medians of RUNS runs
# taken in turn, with the file in the page cache (warm) and evicted from it
# before every run (cold, posix_fadvise DONTNEED). The Mesa shader cache is warm.
#   bench/model_bench.sh [BUILD_DIR] [RUNS]
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${1:-build-bench}
RUNS=${2:-5}
source bench/common.sh
bench_build "$BUILD" bench/assimp_bare playground
unset DISPLAY WAYLAND_DISPLAY
DATA="$BUILD/bench-data"
MODEL="$DATA/sphere_1m.obj"
mkdir -p "$DATA"
[ -s "$MODEL" ] || python3 bench/make_big_obj.py "$MODEL" 708
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT
printf '[mesh]\nsource = "%s"\n' "$(realpath "$MODEL")" > "$OUT/big.toml"

median() { sort -g | awk '{a[NR]=$1} END {if (NR%2) print a[(NR+1)/2]; else print (a[NR/2]+a[NR/2+1])/2}'; }
evict() { python3 -c 'import os,sys; fd=os.open(sys.argv[1], os.O_RDONLY); os.fsync(fd); os.posix_fadvise(fd, 0, 0, os.POSIX_FADV_DONTNEED)' "$MODEL"; }

declare -A CMD=(
  [assimp]="$BUILD/bench/assimp_bare $MODEL"
  [playground]="$BUILD/playground --headless --preset $OUT/big.toml --out $OUT/big.png"
)
NAMES=(assimp playground)
if [ -x "$BUILD/bench/tinyobj_bare" ]; then CMD[tinyobj]="$BUILD/bench/tinyobj_bare $MODEL"; NAMES+=(tinyobj); fi

echo "machine: $(bench_machine); $(du -m "$MODEL" | cut -f1) MB OBJ, $RUNS runs each"
for cache in warm cold; do
  declare -A T=() M=()
  [ "$cache" = warm ] && cat "$MODEL" > /dev/null
  for _ in $(seq "$RUNS"); do
    for n in "${NAMES[@]}"; do
      [ "$cache" = cold ] && evict
      /usr/bin/time -f "%e %M" -o "$OUT/t" ${CMD[$n]} >/dev/null 2>&1
      read -r t m < "$OUT/t"
      T[$n]+="$t "; M[$n]+="$m "
    done
  done
  base=$(echo ${T[assimp]} | tr ' ' '\n' | median)
  for n in "${NAMES[@]}"; do
    t=$(echo ${T[$n]} | tr ' ' '\n' | median); m=$(echo ${M[$n]} | tr ' ' '\n' | median)
    printf '%-5s %-11s %6.2f s  %5d MB  %.2fx assimp\n' "$cache" "$n" "$t" "$((m / 1024))" "$(echo "$t / $base" | bc -l)"
  done
done
