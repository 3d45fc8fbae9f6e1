#!/usr/bin/env bash
# The one place that knows Shader Playground's dependencies: installs the
# Debian 12 packages that are missing, then configures and builds.
#   scripts/setup.sh [BUILD_DIR]      (default: build)
#   scripts/setup.sh --fuzz-tools     only installs what scripts/fuzz.sh needs
#                                     beside the above (clang's libFuzzer)
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(
  build-essential cmake ninja-build pkg-config git
  libglfw3-dev libglm-dev libimgui-dev libstb-dev libepoxy-dev
  libassimp-dev libtomlplusplus-dev libcli11-dev
  # JSON in and out (reports, --probe, --mesh-info, --merge-reports): strict reading, valid UTF-8 written
  nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libegl1 libegl-mesa0 libgl1-mesa-dri libgl-dev libegl-dev
  assimp-testmodels
  xvfb xauth xdotool imagemagick x11-utils time
  # split-view labels and the UI font: DejaVu Sans (Greek letters, sharp at 2x)
  fonts-dejavu-core
  # bench/model_bench.sh: tinyobjloader's parse beside ours and assimp's, and its arithmetic
  libtinyobjloader-dev bc
  # PNG output: libpng with zlib at level 1 encodes a 1280x720 frame in 7 ms, stb_image_write in 58 ms
  libpng-dev
  # --video (optional at run time: a clear message without it), and the man page built from --help
  ffmpeg help2man
  # the .deb that cpack builds (dpkg-shlibdeps finds its dependencies), checked by Debian's lintian and
  # the .desktop file by desktop-file-validate (tests/install/check_install.sh)
  dpkg-dev file lintian desktop-file-utils
)
# libFuzzer: clang with its runtime (scripts/fuzz.sh). The sanitizer build of
# the test suite uses gcc's own ASan/UBSan and needs nothing more.
FUZZ_PACKAGES=(clang libclang-rt-14-dev)

install_missing() {
  local missing=()
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if [ ${#missing[@]} -gt 0 ]; then
    echo "setup: installing ${missing[*]}"
    local SUDO=""
    [ "$(id -u)" -eq 0 ] || SUDO="sudo"
    $SUDO apt-get update -q
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
  fi
}

if [ "${1:-}" = "--fuzz-tools" ]; then
  install_missing "${PACKAGES[@]}" "${FUZZ_PACKAGES[@]}"
  exit 0
fi

BUILD_DIR=${1:-build}
shift || true
install_missing "${PACKAGES[@]}"
# Further arguments are CMake options for this build folder (scripts/test.sh's sanitizer build).
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo "$@"
cmake --build "$BUILD_DIR" -j "$(nproc)"
