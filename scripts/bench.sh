#!/usr/bin/env bash
# Benchmarks: the Google Benchmark kernels (results/kernels_benchmark.json)
# and the solver-variant harness (results/benchmarks.md, .json). Extra
# arguments go to `antenna bench` (e.g. --problem report-1992 --repeats 1).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh -DANTENNA_BUILD_BENCHMARKS=ON
taskset -c 0 ./build/benchmarks/kernels_benchmark --benchmark_repetitions=5 \
  --benchmark_report_aggregates_only=true \
  --benchmark_out=results/kernels_benchmark.json --benchmark_out_format=json
taskset -c 0 ./build/src/antenna bench --out results "$@"
