#!/usr/bin/env bash
# Fuzzes one target of tests/fuzz with clang's libFuzzer (ASan + UBSan):
#   scripts/fuzz.sh TARGET SECONDS      TARGET: preset glsl compiler_log image model
# The corpus grows in build-fuzz/corpus/TARGET, seeded by tests/fuzz/corpus/TARGET
# (committed findings and seeds), the shipped presets and shaders, and Debian's
# assimp-testmodels. A crash, leak or timeout is written to
# build-fuzz/artifacts/TARGET/; commit it under tests/fuzz/corpus/TARGET/
# with a regression test, then CI replays it (fuzz_replay_TARGET).
set -euo pipefail
cd "$(dirname "$0")/.."
TARGET=${1:?usage: scripts/fuzz.sh TARGET SECONDS}
SECONDS_TO_RUN=${2:?usage: scripts/fuzz.sh TARGET SECONDS}
case "$TARGET" in preset|glsl|compiler_log|image|model) ;; *) echo "fuzz: unknown target $TARGET" >&2; exit 2 ;; esac

scripts/setup.sh --fuzz-tools
if [ ! -f build-fuzz/build.ninja ]; then
  cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DSP_FUZZ=ON
fi
cmake --build build-fuzz --target "fuzz_$TARGET"

seeds=build-fuzz/seeds/$TARGET
rm -rf "$seeds"
mkdir -p "$seeds" "build-fuzz/corpus/$TARGET" "build-fuzz/artifacts/$TARGET"
models=/usr/share/assimp/models
case "$TARGET" in
  preset) cp presets/*.toml "$seeds"/ ;;
  glsl) cp shaders/* presets/custom/* "$seeds"/ ;;
  model)
    # The target's first byte picks the format hint (fuzz_model.cpp's kHints order).
    i=0
    for ext in obj ply stl off gltf glb fbx dae 3ds raw x ac; do
      find "$models" -iname "*.$ext" -size -64k 2>/dev/null | head -n 40 | while read -r f; do
        n=$(basename "$f" | tr -c 'A-Za-z0-9._-' _)
        { printf "\\$(printf '%03o' "$i")"; cat "$f"; } > "$seeds/$ext-$n"
      done
      i=$((i + 1))
    done ;;
  image) find "$models" -iname '*.png' -size -64k -o -iname '*.jpg' -size -64k -o -iname '*.bmp' -size -64k \
           -o -iname '*.tga' -size -64k 2>/dev/null | head -n 100 | while read -r f; do cp "$f" "$seeds/"; done ;;
  compiler_log) ;;
esac

# -timeout: 10 s an input; 30 for images, where a GIF of a few bytes may ask for a canvas at the
# texel cap (64 Mi), which stb allocates and clears (12 s under ASan; tests/fuzz/corpus/image/finding-*).
timeout=10
[ "$TARGET" = image ] && timeout=30
# -rss_limit_mb / -malloc_limit_mb: the program's own budget for a model import is 2 GiB in a child
# process; in process here, an allocation past 1 GiB counts as a finding only if it is ours.
# model: assimp leaks and crashes on broken files of its own (in the program each import is a child
# process that exits, so neither can reach it). Fork mode keeps fuzzing past them, each written to
# the artifacts folder for a regression test through the sandbox (tests/fuzz/findings/model/).
extra=()
[ "$TARGET" = model ] && extra=(-fork=1 -ignore_crashes=1 -ignore_ooms=1 -ignore_timeouts=1 -detect_leaks=0)
exec "build-fuzz/tests/fuzz/fuzz_$TARGET" "${extra[@]}" -max_total_time="$SECONDS_TO_RUN" -timeout="$timeout" -rss_limit_mb=2560 \
  -malloc_limit_mb=1024 -print_final_stats=1 -artifact_prefix="build-fuzz/artifacts/$TARGET/" \
  "build-fuzz/corpus/$TARGET" "tests/fuzz/corpus/$TARGET" "$seeds"
