#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test (headless, no GPU or
# display needed: window tests start their own Xvfb). Then builds the same
# tree with AddressSanitizer + UndefinedBehaviorSanitizer (build-asan) and
# runs the whole suite again under them (SP_SKIP_SANITIZERS=1 skips that).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh build
# Tests must not depend on a display the developer happens to have.
unset DISPLAY WAYLAND_DISPLAY
# As root (CI), install_and_package also installs the .deb with dpkg, runs it from /usr/bin and removes
# it again (only when no shader-playground package is installed already).
[ "$(id -u)" = 0 ] && export SP_TEST_DPKG_INSTALL=${SP_TEST_DPKG_INSTALL:-1}
ctest --test-dir build --output-on-failure -j 2 "$@"

if [ "${SP_SKIP_SANITIZERS:-0}" = 1 ]; then exit 0; fi
echo "test: the same suite under ASan + UBSan (build-asan)"
scripts/setup.sh build-asan -DSP_SANITIZE=ON
export SP_TEST_DPKG_INSTALL=0  # the package test installed the normal build's package already
# allocator_may_return_null: a hostile file's huge allocation must fail as std::bad_alloc (the model
# import's budget relies on it), as it does without ASan. Leak checks: on for the tests without a GL
# context (unit tests, corpus replays: tests/CMakeLists.txt turns them on), off for processes with
# one, where gcc 12's LeakSanitizer crashed now and then ("Tracer caught signal 11") while stopping
# llvmpipe's threads (docs/reliability.md); the suppressions name the GL stack only.
export ASAN_OPTIONS="allocator_may_return_null=1:detect_leaks=0:abort_on_error=0:strict_string_checks=1"
export LSAN_OPTIONS="suppressions=$PWD/tests/sanitizers/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
ctest --test-dir build-asan --output-on-failure -j 2 "$@"
