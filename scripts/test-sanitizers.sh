#!/usr/bin/env bash
# The test suite with AddressSanitizer and UndefinedBehaviorSanitizer
# (build-asan/, clang: GCC 12 spends 4 to 9 times as long on one
# translation unit at -O1 -g under the sanitizers, its variable tracking;
# torque_peaks.cc took 418 s with g++ and 45 s with clang++ here). Two modes:
#   scripts/test-sanitizers.sh          the full suite, Debug (-O0): tens of minutes
#   scripts/test-sanitizers.sh --fast   the tests at -O1 (what .ci/run runs):
#                                       all but the kill test
set -euo pipefail
cd "$(dirname "$0")/.."
MODE="${1:-full}"
bash scripts/setup.sh
FLAGS=()
FILTER=()
if [[ "$MODE" == "--fast" ]]; then
  FLAGS=(-DCMAKE_CXX_FLAGS_DEBUG="-O1 -g")
  # All but the kill test (covered by the Release run). The committed
  # problems' runs are in, their values against the committed results
  # holding in this build too (measured at -O1: Reproduce.ConsistentProblemsRun
  # 79 s, RobustDesign.CommittedProblemsRun 77 s, FeModesJob.SlewResponsesRun
  # 86 s; 156 s for the three with -j2). The MPI test is not built with the
  # sanitizers (tests/CMakeLists.txt).
  FILTER=(-E "KillTest\\.")
fi
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_COMPILER=clang++ -DANTENNA_SANITIZE=ON "${FLAGS[@]}" \
  > build-asan.log 2>&1 \
  || { cat build-asan.log; exit 1; }
cmake --build build-asan -j"$(nproc)" >> build-asan.log 2>&1 || { tail -50 build-asan.log; exit 1; }
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
cd build-asan
ctest --output-on-failure -j"$(nproc)" --timeout 1800 "${FILTER[@]}"
