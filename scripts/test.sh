#!/usr/bin/env bash
# Installs the dependencies, builds (Release), runs the whole test suite
# (ctest) and the report reproduction (antenna reproduce).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
(cd build && ctest --output-on-failure -j"$(nproc)")
./build/src/antenna reproduce --problems problems/report-1992 | tail -n 4
