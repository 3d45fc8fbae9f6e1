#!/usr/bin/env bash
# The model import's child process (fork + pipe + copy) against the same
# import in process, for a small and a 200,000-triangle model (issue #9).
# Medians of REPS repetitions.
#   bench/model_import_bench.sh [BUILD_DIR] [REPS]
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${1:-build-bench}
REPS=${2:-5}
source bench/common.sh
bench_build "$BUILD" bench/model_import_bench
echo "machine: $(bench_machine)"
"$BUILD/bench/model_import_bench" --benchmark_repetitions="$REPS" --benchmark_report_aggregates_only=true \
  --benchmark_format=console 2>&1 | grep -E "median|Benchmark|---"
