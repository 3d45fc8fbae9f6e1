#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test (headless, no GPU or
# display needed: window tests start their own Xvfb).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh build
# Tests must not depend on a display the developer happens to have.
unset DISPLAY WAYLAND_DISPLAY
ctest --test-dir build --output-on-failure -j 2 "$@"
