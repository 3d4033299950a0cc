#!/bin/bash
# Issue #7's "must show": three simulated sessions of site_floor at 24 h, 48 h
# and 72 h after pour, started from different places (--start_waypoint),
# mapped with `thermal_slam run`, added to one site database with
# `thermal_slam monitor add`, then compared with the simulator's truth
# (curing_three_sessions.py): registration error, temperature MAE, maturity.
# Heavy (3 simulations + 3 SLAM runs of 6 minutes of data each).
#
#   tests/benchmarks/curing_three_sessions.sh BUILD_DIR [WORK_DIR]
set -euo pipefail
build=${1:?usage: curing_three_sessions.sh BUILD_DIR [WORK_DIR]}
work=${2:-$(mktemp -d /tmp/curing_three_sessions.XXXXXX)}
program="$build/bin/thermal_slam"
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$work"
rm -f "$work/site.db"
args=()
# Start waypoints: the path's start, the north-east corner of the hall, the
# hall's south-west corner before the rooms (configuration_files/scenarios/
# site_floor.lua).
for spec in "24 0 1" "48 2 2" "72 5 3"; do
  read -r hours start seed <<<"$spec"
  sim="$work/sim_$hours"
  out="$work/out_$hours"
  echo "== session at $hours h: simulate (start waypoint $start), run, add"
  "$program" simulate --scenario=site_floor --seed="$seed" \
    --hours_since_pour="$hours" --start_waypoint="$start" \
    --output_dir="$sim" | tail -n 1
  "$program" run --configuration_basename=sim_robot.lua \
    --input="$sim/site_floor.bag" --output_dir="$out" --progress=false \
    --hours_since_pour="$hours" \
    | tail -n 2
  "$program" evaluate --trajectory="$out/trajectory.tum" \
    --ground_truth="$sim/ground_truth.tum" | grep -i "ate" | head -n 2 || true
  "$program" monitor add --site="$work/site.db" --state="$out/state.pbstream"
  args+=("$sim" "$out")
done
"$program" monitor status --site="$work/site.db"
datum=$(grep -o 'datum_temperature *= *[-0-9.]*' \
  "$here/../../configuration_files/curing.lua" | grep -o '[-0-9.]*$')
/usr/bin/python3 "$here/curing_three_sessions.py" "$work/site.db" "$datum" \
  "${args[@]}"
echo "work directory: $work"
