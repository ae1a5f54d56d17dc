#!/usr/bin/env bash
# Regenerates the committed results of the report problems (summaries,
# CSV time histories and the PNG/SVG diagrams) under results/.
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x build/src/antenna ] || bash scripts/build.sh
# Exit 3 (a result that is a failure, e.g. a solver at its evaluation cap)
# still writes the whole folder with success: false; anything else stops.
for f in problems/report-1992/*.yaml problems/consistent/*.yaml problems/robust/*.yaml problems/fe/*.yaml problems/slew/*.yaml; do
  ./build/src/antenna run --quiet "$f" || [ $? -eq 3 ]
done
./build/src/antenna compare problems/report-1992 > /dev/null
./build/src/antenna compare problems/consistent > /dev/null
python3 scripts/robust-table.py
python3 scripts/fe-table.py
python3 scripts/slew-table.py
