#!/usr/bin/env bash
# Benchmarks: the Google Benchmark kernels on one core
# (results/kernels_benchmark.json) and the solver-variant harness (results/benchmarks.md, .json). Extra
# arguments go to `antenna bench` (e.g. --problem report-1992 --repeats 1).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh -DANTENNA_BUILD_BENCHMARKS=ON
taskset -c 0 ./build/benchmarks/kernels_benchmark --benchmark_repetitions=5 \
  --benchmark_report_aggregates_only=true \
  --benchmark_out=results/kernels_benchmark.json --benchmark_out_format=json
# The harness is not pinned: a multi-start design runs its starts on all
# cores (the table gives the time of one start and of the whole design).
./build/src/antenna bench --out results "$@"
