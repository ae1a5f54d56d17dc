#!/usr/bin/env bash
# Regenerates the committed results of the report problems (summaries,
# CSV time histories and the PNG/SVG diagrams) under results/.
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x build/src/antenna ] || bash scripts/build.sh
for f in problems/report-1992/*.yaml problems/consistent/*.yaml; do
  ./build/src/antenna run "$f"
done
./build/src/antenna compare problems/report-1992 > /dev/null
./build/src/antenna compare problems/consistent > /dev/null
