#!/bin/bash
# Issue #7's "must show": three simulated sessions of site_floor at 24 h, 48 h
# and 72 h after pour, started from different places (--start_waypoint),
# mapped with `thermal_slam run`, added to one site database with
# `thermal_slam monitor add`, then compared with the simulator's truth
# (curing_three_sessions.py): registration error, temperature MAE, maturity.
# Heavy (3 simulations + 3 SLAM runs of 6 minutes of data each). The three
# simulate + run pipelines are independent and run at the same time (JOBS=1
# runs them one after the other); each writes WORK_DIR/session_H.log. The
# sessions are added to the database in order once all have finished.
#
#   [JOBS=N] [DURATION_S=S] tests/benchmarks/curing_three_sessions.sh \
#       BUILD_DIR [WORK_DIR]
set -euo pipefail
build=${1:?usage: curing_three_sessions.sh BUILD_DIR [WORK_DIR]}
work=${2:-$(mktemp -d /tmp/curing_three_sessions.XXXXXX)}
jobs=${JOBS:-3}
program="$build/bin/thermal_slam"
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$work"
rm -f "$work/site.db"
duration=()
if [[ -n "${DURATION_S:-}" ]]; then duration=(--duration_s="$DURATION_S"); fi
# Start waypoints: the path's start, the north-east corner of the hall, the
# hall's south-west corner before the rooms (configuration_files/scenarios/
# site_floor.lua).
specs=("24 0 1" "48 2 2" "72 5 3")

session() {
  local hours=$1 start=$2 seed=$3
  local sim="$work/sim_$hours" out="$work/out_$hours"
  # (set -e does not apply in a function called from `||`: return on error.)
  echo "== session at $hours h: simulate (start waypoint $start, seed $seed)"
  /usr/bin/time -f "simulate: %e s wall, %U s user" \
    "$program" simulate --scenario=site_floor --seed="$seed" \
    --hours_since_pour="$hours" --start_waypoint="$start" "${duration[@]}" \
    --output_dir="$sim" || return
  echo "== session at $hours h: run"
  /usr/bin/time -f "run: %e s wall, %U s user, %M kB max RSS" \
    "$program" run --configuration_basename=sim_robot.lua \
    --input="$sim/site_floor.bag" --output_dir="$out" --progress=false \
    --hours_since_pour="$hours" || return
  echo "== session at $hours h: evaluate"
  "$program" evaluate --trajectory="$out/trajectory.tum" \
    --ground_truth="$sim/ground_truth.tum" || return
}

for spec in "${specs[@]}"; do
  read -r hours start seed <<<"$spec"
  rm -f "$work/session_$hours.rc"
  (
    rc=0
    session "$hours" "$start" "$seed" >"$work/session_$hours.log" 2>&1 || rc=$?
    echo "$rc" >"$work/session_$hours.rc"
  ) &
  echo "session at $hours h started (pid $!, log $work/session_$hours.log)"
  while (($(jobs -rp | wc -l) >= jobs)); do wait -n || true; done
done
wait
failed=0
for spec in "${specs[@]}"; do
  read -r hours _ _ <<<"$spec"
  if [[ "$(cat "$work/session_$hours.rc" 2>/dev/null)" != 0 ]]; then
    echo "session at $hours h failed: see $work/session_$hours.log" >&2
    failed=1
  fi
done
for spec in "${specs[@]}"; do
  read -r hours _ _ <<<"$spec"
  echo "== session at $hours h:"
  grep -E "^(simulate|run):|ATE|ate" "$work/session_$hours.log" | head -n 6 ||
    true
done
((failed == 0)) || exit 1
args=()
for spec in "${specs[@]}"; do
  read -r hours _ _ <<<"$spec"
  echo "== monitor add: session at $hours h"
  "$program" monitor add --site="$work/site.db" \
    --state="$work/out_$hours/state.pbstream"
  args+=("$work/sim_$hours" "$work/out_$hours")
done
"$program" monitor status --site="$work/site.db"
datum=$(grep -o 'datum_temperature *= *[-0-9.]*' \
  "$here/../../configuration_files/curing.lua" | grep -o '[-0-9.]*$')
/usr/bin/python3 "$here/curing_three_sessions.py" "$work/site.db" "$datum" \
  "${args[@]}"
echo "work directory: $work"
