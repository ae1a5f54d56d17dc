#!/usr/bin/env bash
# Fuzzes the problem loader (ParseProblem and --set) with libFuzzer under
# AddressSanitizer and UndefinedBehaviorSanitizer (clang, build-fuzz/).
# Usage: scripts/fuzz.sh [RUNS]   (default 1000000 executions)
# The seed corpus is tests/fuzz/corpus (the problem files and a few
# override and duplicate-key cases); new inputs go to build-fuzz/corpus.
set -euo pipefail
cd "$(dirname "$0")/.."
RUNS="${1:-1000000}"
bash scripts/setup.sh
cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ -DANTENNA_FUZZ=ON \
  -DANTENNA_BUILD_TESTS=OFF > build-fuzz.log 2>&1 || { cat build-fuzz.log; exit 1; }
cmake --build build-fuzz -j"$(nproc)" --target problem_fuzzer >> build-fuzz.log 2>&1 || { tail -50 build-fuzz.log; exit 1; }
mkdir -p build-fuzz/corpus
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
./build-fuzz/tests/fuzz/problem_fuzzer -runs="$RUNS" -max_len=65536 -timeout=10 -rss_limit_mb=4096 \
  -print_final_stats=1 build-fuzz/corpus tests/fuzz/corpus
