#!/usr/bin/env bash
# The main job: installs the dependencies, builds, and reproduces the report's
# published numbers (antenna reproduce over problems/report-1992).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
./build/src/antenna reproduce --problems problems/report-1992 "$@"
