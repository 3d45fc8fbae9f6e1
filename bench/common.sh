# Shared by the bench/*.sh scripts (sourced, from the project root).

# bench_build BUILD_DIR BINARY...: configures BUILD_DIR as a Release build with
# the benchmarks when one of the BINARYs (paths under it) is missing, then builds it.
bench_build() {
  local build=$1; shift
  local bin
  for bin in "$@"; do
    if [ ! -x "$build/$bin" ]; then
      cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DSP_BUILD_BENCH=ON -DSP_BUILD_TESTS=OFF >/dev/null
      break
    fi
  done
  cmake --build "$build" >/dev/null
}

# The machine a figure was measured on: cores and CPU model.
bench_machine() {
  echo "$(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
}
