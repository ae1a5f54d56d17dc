#!/usr/bin/env bash
# A Monte Carlo with 2 MPI ranks equals the single-process run: the same
# members.csv and histogram.csv byte for byte, the same summary but for
# execution and the wall times (ctest Mpi.TwoRanksEqualTheSerialRun).
# Usage: ANTENNA=build/src/antenna scripts/mpi-test.sh
set -euo pipefail
cd "$(dirname "$0")/.."
ANTENNA="${ANTENNA:-build/src/antenna}"
PROBLEM=problems/robust/mc-consistent-eigop-stiffness20.yaml
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
# Root in a container is common on CI machines; OpenMPI refuses it unless told.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
"$ANTENNA" run "$PROBLEM" --no-plots --quiet --out "$work/serial"
mpirun --oversubscribe -n 2 "$ANTENNA" run "$PROBLEM" --no-plots --quiet --out "$work/mpi"
cmp "$work/serial/members.csv" "$work/mpi/members.csv"
cmp "$work/serial/histogram.csv" "$work/mpi/histogram.csv"
python3 - "$work/serial/summary.json" "$work/mpi/summary.json" <<'PY'
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
assert b["execution"]["ranks"] == 2, b["execution"]
for d in (a, b):
    for k in ("execution", "wall_time_s", "job_wall_time_s"):
        d.pop(k, None)
assert a == b, "the MPI summary differs from the serial one"
print("mpi-test: 2 ranks equal the serial run (%d members)" % a["members"])
PY
