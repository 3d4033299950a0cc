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
# CAMERA_OFFSETS="A B C" gives the sessions a real camera instead
# (scenarios/site_floor_real_camera.lua with offset_celsius A, B, C and the
# robot file stating its emissivity); PROBES=N then adds each session with N
# contact probes from its truth (probes_from_wall_truth.py, in the site's
# frame) to site.db and without them to site_without_probes.db, and both are
# evaluated (issue #27's three-session must-show).
#
#   [JOBS=N] [DURATION_S=S] [CAMERA_OFFSETS="-2 3 1" [PROBES=2]] \
#       tests/benchmarks/curing_three_sessions.sh BUILD_DIR [WORK_DIR]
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
read -r -a offsets <<<"${CAMERA_OFFSETS:-}"
probes=${PROBES:-0}
scenario_of=(site_floor site_floor site_floor)
robot=sim_robot.lua
configuration=()
if ((${#offsets[@]} > 0)); then
  if ((${#offsets[@]} != 3)); then
    echo "CAMERA_OFFSETS needs 3 values" >&2
    exit 1
  fi
  mkdir -p "$work/configuration/scenarios"
  for i in 0 1 2; do
    scenario_of[i]="site_floor_camera_$i"
    cat >"$work/configuration/scenarios/site_floor_camera_$i.lua" <<EOF
include "scenarios/site_floor_real_camera.lua"
scenario.name = "site_floor_camera_$i"
scenario.thermal_camera.realism.offset_celsius = ${offsets[i]}
return scenario
EOF
  done
  # What the robot file states about the recording: concrete's emissivity and
  # the surroundings that site_floor_real_camera.lua reflects.
  cat >"$work/configuration/real_camera_robot.lua" <<EOF
include "sim_robot.lua"
options.sensors.thermal_camera.encoding.emissivity = 0.93
options.sensors.thermal_camera.encoding.reflected_temperature_celsius = 15.
return options
EOF
  robot=real_camera_robot.lua
  configuration=(--configuration_directory="$work/configuration")
fi

session() {
  local hours=$1 start=$2 seed=$3 scenario=$4
  local sim="$work/sim_$hours" out="$work/out_$hours"
  # (set -e does not apply in a function called from `||`: return on error.)
  echo "== session at $hours h: simulate (start waypoint $start, seed $seed)"
  /usr/bin/time -f "simulate: %e s wall, %U s user" \
    "$program" simulate --scenario="$scenario" "${configuration[@]}" \
    --seed="$seed" --hours_since_pour="$hours" --start_waypoint="$start" \
    "${duration[@]}" --output_dir="$sim" || return
  echo "== session at $hours h: run"
  /usr/bin/time -f "run: %e s wall, %U s user, %M kB max RSS" \
    "$program" run "${configuration[@]}" --configuration_basename="$robot" \
    --input="$sim/$scenario.bag" --output_dir="$out" --progress=false \
    --hours_since_pour="$hours" || return
  echo "== session at $hours h: evaluate"
  "$program" evaluate --trajectory="$out/trajectory.tum" \
    --ground_truth="$sim/ground_truth.tum" || return
}

index=0
for spec in "${specs[@]}"; do
  read -r hours start seed <<<"$spec"
  scenario=${scenario_of[index]}
  index=$((index + 1))
  rm -f "$work/session_$hours.rc"
  (
    rc=0
    session "$hours" "$start" "$seed" "$scenario" \
      >"$work/session_$hours.log" 2>&1 || rc=$?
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
first_hours=${specs[0]%% *}
rm -f "$work/site_without_probes.db"
for spec in "${specs[@]}"; do
  read -r hours _ _ <<<"$spec"
  state="$work/out_$hours/state.pbstream"
  probe_flag=()
  if ((probes > 0)); then
    # Positions in the site's frame: that of the first session's map.
    /usr/bin/python3 "$here/probes_from_wall_truth.py" "$work/sim_$hours" \
      "$work/out_$hours" "$probes" "$work/probes_$hours.csv" \
      "$work/sim_$first_hours" "$work/out_$first_hours"
    probe_flag=(--reference_temperatures="$work/probes_$hours.csv")
    echo "== monitor add without probes: session at $hours h"
    "$program" monitor add --site="$work/site_without_probes.db" \
      --state="$state"
  fi
  echo "== monitor add: session at $hours h"
  "$program" monitor add --site="$work/site.db" --state="$state" \
    "${probe_flag[@]}"
  args+=("$work/sim_$hours" "$work/out_$hours")
done
"$program" monitor status --site="$work/site.db"
datum=$(grep -o 'datum_temperature *= *[-0-9.]*' \
  "$here/../../configuration_files/curing.lua" | grep -o '[-0-9.]*$')
if ((probes > 0)); then
  echo "== without probes"
  /usr/bin/python3 "$here/curing_three_sessions.py" \
    "$work/site_without_probes.db" "$datum" "${args[@]}"
  echo "== with $probes probes per session"
fi
/usr/bin/python3 "$here/curing_three_sessions.py" "$work/site.db" "$datum" \
  "${args[@]}"
echo "work directory: $work"
