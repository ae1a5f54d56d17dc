#!/usr/bin/env bash
# Kills a maneuver job with plots at random moments and checks that the
# output folder is always whole: either the previous complete folder or the
# new complete one, never a mix, never a partial one; after SIGTERM also no
# staging folder of that run and no gnuplot left; and at the end, after one
# more complete run, no staging folder at all. Then the catchable signals
# (SIGTERM, SIGINT, SIGHUP in turn) at random moments of runs into a fresh
# nested folder (new-K/deep/out): after each, either that folder is whole or
# nothing of the run is left, no lock file and no parent folder the job
# made. Usage: scripts/kill-test.sh [KILLS]
# (default 50; ANTENNA=path/to/antenna, default build/src/antenna).
set -euo pipefail
cd "$(dirname "$0")/.."
KILLS="${1:-50}"
ANTENNA="${ANTENNA:-build/src/antenna}"
PROBLEM=problems/report-1992/pitch-maneuver.yaml
WORK="$(mktemp -d)"
trap 'rm -rf "$WORK"' EXIT
OUT="$WORK/out"

check_folder() {  # the folder is one job's complete output
  python3 - "$OUT" <<'PY'
import json, os, sys
out = sys.argv[1]
s = json.load(open(os.path.join(out, "summary.json")))
points = int(s["overrides"][0].split("=")[1])
rows = sum(1 for _ in open(os.path.join(out, "maneuver.csv"))) - 1
# the output grid: `points` uniform times plus the switch times inside
assert points <= rows <= points + 2, (points, rows)
stems = ["theta1", "theta2", "theta3", "theta3_rate", "theta4", "energy", "gimbal_forces", "mast_moments"]
names = set(os.listdir(out))
expected = {".antenna-output", "summary.json", "maneuver.csv"} | {f"{t}.{e}" for t in stems for e in ("png", "svg")}
assert names == expected, names ^ expected
PY
}

gnuplot_dying() {  # process $1 is gone, a zombie, exiting (PF_EXITING) or has SIGKILL pending
  python3 - "$1" <<'PY'
import sys
pid = sys.argv[1]
try:
    stat = open(f"/proc/{pid}/stat").read()
    status = open(f"/proc/{pid}/status").read()
except OSError:
    sys.exit(0)  # gone
fields = stat[stat.rindex(")") + 2:].split()
state, flags = fields[0], int(fields[6])
pending = 0
for line in status.splitlines():
    key, _, value = line.partition(":")
    if key in ("SigPnd", "ShdPnd"):
        pending |= int(value.strip(), 16)
sigkill = 1 << (9 - 1)
sys.exit(0 if state in "ZX" or flags & 0x4 or pending & sigkill else 1)
PY
}

# A complete folder to start from, and the time of a whole run.
start=$(date +%s%N)
"$ANTENNA" run "$PROBLEM" --plots --quiet --out "$OUT" --set maneuver.output_points=301
full_ms=$(( ($(date +%s%N) - start) / 1000000 ))
check_folder
echo "kill-test: a whole run takes ${full_ms} ms; ${KILLS} kills at random delays in [0, $((full_ms * 12 / 10))] ms"

kept=0 replaced=0
for i in $(seq 1 "$KILLS"); do
  points=$((301 + i))
  signal=TERM; if (( i % 2 == 0 )); then signal=KILL; fi
  "$ANTENNA" run "$PROBLEM" --plots --quiet --out "$OUT" --set maneuver.output_points=$points 2> "$WORK/stderr" &
  pid=$!
  delay_ms=$(( RANDOM * full_ms * 12 / 10 / 32768 ))
  sleep "$(awk -v ms="$delay_ms" 'BEGIN { printf "%.3f", ms / 1000 }')"
  kill -s "$signal" "$pid" 2>/dev/null || true
  wait "$pid" 2>/dev/null || true
  # No gnuplot outlives its antenna, whatever the signal (it dies with it):
  # once antenna has been reaped, each gnuplot of this folder is gone, a
  # zombie, exiting, or has SIGKILL pending (PR_SET_PDEATHSIG sent it at
  # antenna's exit). Its state, not a wait: no sleep to be too short; checked
  # at once, before a gnuplot whose input closed could finish on its own.
  for g in $(pgrep -x gnuplot || true); do
    if readlink "/proc/$g/cwd" 2>/dev/null | grep -q "$WORK" && ! gnuplot_dying "$g"; then
      echo "kill-test: FAILED: gnuplot $g still running after SIG$signal"; exit 1
    fi
  done
  if ! check_folder; then echo "kill-test: FAILED after kill $i (SIG$signal at ${delay_ms} ms)"; exit 1; fi
  now=$(python3 -c "import json;print(json.load(open('$OUT/summary.json'))['overrides'][0])")
  if [[ "$now" == "maneuver.output_points=$points" ]]; then replaced=$((replaced + 1)); else kept=$((kept + 1)); fi
  if [[ "$signal" == TERM ]]; then
    # This run's staging folder must be gone (one left by an earlier SIGKILL
    # is removed by the next run that claims the folder).
    if [[ -e "$WORK/.out.staging-$pid" ]]; then
      echo "kill-test: FAILED: staging folder left after SIGTERM at ${delay_ms} ms:"
      ls -la "$WORK/.out.staging-$pid" || true
      cat "$WORK/stderr"
      exit 1
    fi
  fi
done
"$ANTENNA" run "$PROBLEM" --plots --quiet --out "$OUT" --set maneuver.output_points=301
check_folder
if ls -a "$WORK" | grep -q staging; then echo "kill-test: FAILED: a staging folder survived a complete run"; exit 1; fi
if [[ -e "$WORK/.out.lock" ]]; then echo "kill-test: FAILED: a lock file survived a complete run"; exit 1; fi

# The catchable signals into fresh nested folders: the run's parents, lock
# and staging go with it (or its output is whole, if it committed first).
committed=0 vanished=0
signals=(TERM INT HUP)
for i in $(seq 1 $(( KILLS / 2 ))); do
  signal=${signals[$(( i % 3 ))]}
  fresh="$WORK/new-$i"
  "$ANTENNA" run "$PROBLEM" --plots --quiet --out "$fresh/deep/out" --set maneuver.output_points=301 \
    2> "$WORK/stderr" &
  pid=$!
  delay_ms=$(( RANDOM * full_ms * 12 / 10 / 32768 ))
  sleep "$(awk -v ms="$delay_ms" 'BEGIN { printf "%.3f", ms / 1000 }')"
  kill -s "$signal" "$pid" 2>/dev/null || true
  wait "$pid" 2>/dev/null || true
  if [[ -e "$fresh/deep/out" ]]; then
    OUT="$fresh/deep/out" check_folder || { echo "kill-test: FAILED: $fresh/deep/out not whole after SIG$signal"; exit 1; }
    committed=$((committed + 1))
    leftovers=$(ls -a "$fresh/deep" | grep -v -x -e . -e .. -e out || true)
    if [[ -n "$leftovers" ]]; then
      echo "kill-test: FAILED: left beside the output after SIG$signal at ${delay_ms} ms: $leftovers"; exit 1
    fi
  elif [[ -e "$fresh" ]]; then
    echo "kill-test: FAILED: SIG$signal at ${delay_ms} ms left:"; find "$fresh"; cat "$WORK/stderr"; exit 1
  else
    vanished=$((vanished + 1))
  fi
done
echo "kill-test: ${KILLS} kills, folder always whole (${kept} times the previous one, ${replaced} times the new one)"
echo "kill-test: $(( KILLS / 2 )) SIGTERM/SIGINT/SIGHUP into fresh folders, nothing left (${vanished} times nothing, ${committed} times the whole output)"
