#!/usr/bin/env bash
# Runs every benchmark binary of a build folder, 5 repetitions, reporting medians.
set -euo pipefail
dir=${1:-build/bench}
for b in "$dir"/bin/bench_*; do
  echo "== $(basename "$b")"
  "$b" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true --benchmark_min_time=0.2
done
