#!/usr/bin/env bash
# Writes the generated parts of the docs from the code they describe, on purpose only (tests fail
# while they differ): docs/presets.md's key tables from the preset schema
# (scripts/update_preset_reference.sh) and the uniform table of docs/custom_shaders.md from
# app/render/uniform_table.cpp (the unit test UniformTable.DocsListEveryUniform, told to write it).
#   scripts/update_generated_docs.sh [BUILD_DIR]      (default: build)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
cmake --build "$build" --target playground unit_tests
scripts/update_preset_reference.sh "$build/playground"
SP_UPDATE_DOCS=1 "$build/tests/unit_tests" --gtest_filter='UniformTable.DocsListEveryUniform' > /dev/null
git diff --stat -- docs/presets.md docs/custom_shaders.md
