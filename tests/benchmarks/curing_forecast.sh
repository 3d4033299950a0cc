#!/bin/bash
# Issue #30's forecast check: the readiness forecast made after each of three
# simulated sessions of site_floor (24, 48 and 72 h after the pour) against
# the time the simulator's true wall temperatures reach the strength, per
# wall. Two strengths: 5 MPa (vertical formwork, the default) and 70 % of
# f'c = 30 MPa (21 MPa, still ahead at 72 h).
#
# The sessions come from curing_three_sessions.sh (run here first unless
# WORK_DIR already holds them); then, for k = 1, 2, 3, a site database of the
# first k sessions, `monitor report` for each pour-time variant and strength,
# and curing_forecast.py's tables.
#
#   [JOBS=N] [DURATION_S=S] tests/benchmarks/curing_forecast.sh BUILD_DIR \
#       [WORK_DIR]
set -euo pipefail
build=${1:?usage: curing_forecast.sh BUILD_DIR [WORK_DIR]}
work=${2:-$(mktemp -d /tmp/curing_forecast.XXXXXX)}
program="$build/bin/thermal_slam"
here=$(cd "$(dirname "$0")" && pwd)
hours=(24 48 72)
mkdir -p "$work"
have_sessions=1
for h in "${hours[@]}"; do
  [[ -f "$work/out_$h/state.pbstream" && -f "$work/sim_$h/scenario.pbtxt" ]] ||
    have_sessions=0
done
if ((have_sessions == 0)); then
  bash "$here/curing_three_sessions.sh" "$build" "$work"
fi

curing_lua="$here/../../configuration_files/curing.lua"
value() { grep -o "$1 *= *[-0-9.]*" "$curing_lua" | head -n 1 | grep -o '[-0-9.]*$'; }
evaluate=(/usr/bin/python3 "$here/curing_forecast.py")

# Two pour-time variants: what the sessions say (one pour for the site: the
# simulator's partitions were poured 12 h later, which no session can say),
# and the per-wall pour times a site's pour log gives (from the truth).
# Two strengths: the default 5 MPa, and 70 % of f'c = 30 MPa.
for k in 1 2 3; do
  db="$work/forecast_$k.db"
  rm -f "$db"
  for h in "${hours[@]:0:k}"; do
    "$program" monitor add --site="$db" --state="$work/out_$h/state.pbstream" \
      >/dev/null
  done
done
"${evaluate[@]}" pours "$work" >"$work/pour_log.lua.part"
for variant in sessions pour_log; do
  for strength in 5mpa 21mpa; do
    lua="$work/forecast_${variant}_$strength.lua"
    {
      echo 'include "monitor.lua"'
      if [[ $variant == pour_log ]]; then cat "$work/pour_log.lua.part"; fi
      if [[ $strength == 21mpa ]]; then
        echo 'MONITOR.curing.strength.specified_strength = 30.'
        echo 'MONITOR.curing.strength.required_fraction_of_specified_strength = 0.7'
      fi
      echo 'return MONITOR'
    } >"$lua"
    for k in 1 2 3; do
      "$program" monitor report --site="$work/forecast_$k.db" \
        --output_dir="$work/report_${k}_${variant}_$strength" \
        --configuration_directory="$work" \
        --configuration_basename="$(basename "$lua")" >/dev/null
    done
  done
done

"${evaluate[@]}" table "$work" "$(value datum_temperature)" "$(value log_a)" \
  "$(value log_b)"
echo "work directory: $work"
