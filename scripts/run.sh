#!/usr/bin/env bash
# Installs what is missing, builds, and opens the playground on the default preset.
# Extra arguments go to the playground: scripts/run.sh --preset presets/fog.toml
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh build
exec build/playground --preset presets/default.toml "$@"
