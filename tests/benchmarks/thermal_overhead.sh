#!/bin/bash
# What the thermal plugin costs and what it gives (issue #5): the same bag
# through `thermal_slam run` with the plugin off, on without thermal residuals,
# on as shipped, and on with its non-wall filters off. Per variant: CPU time
# (user + system), wall time and peak RSS from /usr/bin/time (median of REPEATS
# runs, CPU ratio against the plugin-off run of this script), the share of the
# wall time spent in thermal odometry (the run summary's figure, median), the
# ATE against the simulator's ground truth and, with the plugin on,
# evaluate_thermal's error, coverage and off-surface share of the thermal map
# (last run).
#
# Variants: off (plugin off), no_residuals (no thermal residuals in the
# optimisation), on (sim_robot.lua as shipped), no_odometry (no thermal
# odometry in local SLAM; VARIANTS="no_odometry on" gives its cost),
# no_nonwall_filter (non_wall_filter off), no_free_space_test
# (map.drop_points_in_free_space off), no_filters (non_wall_filter, the
# free-space test and the column continuity cut off). VARIANTS="off on" picks
# some of them.
#
# Usage: [VARIANTS="..."] [KEEP=DIR] tests/benchmarks/thermal_overhead.sh BUILD_DIR [SCENARIO] [SEED] [REPEATS] [DURATION_S]
#   e.g. tests/benchmarks/thermal_overhead.sh build-thermal site_floor 1 3 90
# DURATION_S cuts the simulation (simulate --duration_s); default: the
# scenario's own duration.
set -euo pipefail

if [[ $# -lt 1 ]]; then
  echo "usage: $0 BUILD_DIR [SCENARIO] [SEED] [REPEATS]" >&2
  exit 2
fi
BUILD=$(realpath "$1")
SCENARIO=${2:-site_floor}
SEED=${3:-1}
REPEATS=${4:-3}
DURATION=${5:-}
PROGRAM="$BUILD/bin/thermal_slam"
[[ -x "$PROGRAM" ]] || { echo "$PROGRAM: not built" >&2; exit 2; }
[[ -x /usr/bin/time ]] || { echo "/usr/bin/time is missing (apt-get install time)" >&2; exit 2; }
[[ "$REPEATS" =~ ^[1-9][0-9]*$ ]] || { echo "REPEATS must be a positive integer, got '$REPEATS'" >&2; exit 2; }
[[ -z "$DURATION" || "$DURATION" =~ ^[0-9]+([.][0-9]+)?$ ]] || { echo "DURATION_S must be a positive number of seconds, got '$DURATION'" >&2; exit 2; }
command -v bc >/dev/null || { echo "bc is missing (apt-get install bc)" >&2; exit 2; }

if [[ -n "${KEEP:-}" ]]; then
  # Keep the bag, the outputs and the evaluations in KEEP.
  mkdir -p "$KEEP"; WORK=$(realpath "$KEEP")
else
  WORK=$(mktemp -d /tmp/thermal_overhead.XXXXXX)
  trap 'rm -rf "$WORK"' EXIT
fi
DATA="$WORK/data"
"$PROGRAM" simulate --scenario="$SCENARIO" --seed="$SEED" --output_dir="$DATA" \
  ${DURATION:+--duration_s="$DURATION"} >/dev/null
BAG="$DATA/$SCENARIO.bag"

# Robot files that include the shipped one and switch parts of the plugin.
write_robot() {
  { echo 'include "sim_robot.lua"'; cat; echo 'return options'; } >"$WORK/$1.lua"
}
write_robot off <<<'options.thermal.enabled = false'
write_robot no_residuals <<'LUA'
options.thermal.residuals.use_in_periodic_optimization = false
options.thermal.residuals.use_in_final_optimization = false
LUA
write_robot on </dev/null
write_robot no_odometry <<<'options.thermal.odometry.enabled = false'
write_robot no_nonwall_filter <<<'options.thermal.non_wall_filter.enabled = false'
write_robot no_free_space_test <<<'options.thermal.map.drop_points_in_free_space = false'
write_robot no_filters <<'LUA'
options.thermal.non_wall_filter.enabled = false
options.thermal.map.drop_points_in_free_space = false
options.thermal.projection.column_continuity.enabled = false
LUA
VARIANTS=${VARIANTS:-off no_residuals on no_nonwall_filter no_free_space_test no_filters}
for variant in $VARIANTS; do
  [[ -f "$WORK/$variant.lua" ]] || { echo "unknown variant '$variant'" >&2; exit 2; }
done

median() { sort -g | awk '{ v[NR] = $1 } END { if (NR % 2) print v[(NR + 1) / 2]; else print (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
# The value after WORD in the line of evaluate's output starting with PREFIX.
field() { grep -m1 "^$1" | sed -E "s/.*$2 ([0-9.]+).*/\1/"; }

declare -A CPU RSS WALL ODOMETRY ATE ATE_MAX MAE COVERAGE OFF
for variant in $VARIANTS; do
  : >"$WORK/$variant.cpu"; : >"$WORK/$variant.rss"; : >"$WORK/$variant.wall"
  : >"$WORK/$variant.odometry"
  for ((i = 0; i < REPEATS; ++i)); do
    /usr/bin/time -f "%U %S %M %e" -o "$WORK/time.txt" \
      "$PROGRAM" run --configuration_directory="$WORK" \
      --configuration_basename="$variant.lua" --input="$BAG" \
      --output_dir="$WORK/out_$variant" --progress=false >"$WORK/log.txt" 2>&1 ||
      { echo "run ($variant) failed:" >&2; tail -20 "$WORK/log.txt" >&2; exit 1; }
    read -r user system rss wall <"$WORK/time.txt"
    echo "$user + $system" | bc -l >>"$WORK/$variant.cpu"
    echo "$rss" >>"$WORK/$variant.rss"
    echo "$wall" >>"$WORK/$variant.wall"
    # The run summary's time in thermal odometry (0 where it never ran).
    odometry=$(sed -nE 's/.*; ([0-9.]+) s in thermal odometry$/\1/p' "$WORK/log.txt")
    echo "${odometry:-0}" >>"$WORK/$variant.odometry"
  done
  CPU[$variant]=$(median <"$WORK/$variant.cpu")
  RSS[$variant]=$(median <"$WORK/$variant.rss")
  WALL[$variant]=$(median <"$WORK/$variant.wall")
  ODOMETRY[$variant]=$(median <"$WORK/$variant.odometry")
  "$PROGRAM" evaluate ate --estimate="$WORK/out_$variant/trajectory.tum" \
    --ground_truth="$DATA/ground_truth.tum" >"$WORK/ate.txt"
  ATE[$variant]=$(field 'ATE |translation|' rmse <"$WORK/ate.txt")
  ATE_MAX[$variant]=$(field 'ATE |translation|' max <"$WORK/ate.txt")
  MAE[$variant]=-; COVERAGE[$variant]=-; OFF[$variant]=-
  if [[ -f "$WORK/out_$variant/thermal_map.ply" ]]; then
    "$PROGRAM" evaluate_thermal --thermal_map="$WORK/out_$variant/thermal_map.ply" \
      --wall_truth="$DATA/wall_truth.ply" --ground_truth="$DATA/ground_truth.tum" \
      --trajectory="$WORK/out_$variant/trajectory.tum" --scenario="$SCENARIO" \
      >"$WORK/thermal_$variant.txt"
    MAE[$variant]=$(field 'temperature error' mean <"$WORK/thermal_$variant.txt")
    COVERAGE[$variant]=$(grep -m1 '^coverage of what the camera saw' \
      "$WORK/thermal_$variant.txt" | sed -E 's/.*saw: ([0-9.]+) %.*/\1/')
    OFF[$variant]=$(grep -m1 'from any real surface' "$WORK/thermal_$variant.txt" |
      sed -E 's/.*\(([0-9.]+) %\).*/\1/')
  fi
done

printf "%s seed %s%s, median of %d runs\n" "$SCENARIO" "$SEED" \
  "${DURATION:+, ${DURATION} s}" "$REPEATS"
printf "%-18s %8s %8s %8s %9s %7s %9s %9s %8s %8s %8s\n" variant cpu_s wall_s rss_MB \
  cpu_ratio odom_% ate_rmse ate_max mae_degC seen_cov% off_surf%
base=${CPU[off]:-}
for variant in $VARIANTS; do
  ratio=-
  [[ -n "$base" ]] && ratio=$(printf "%.3f" "$(echo "${CPU[$variant]} / $base" | bc -l)")
  # Thermal odometry's share of the run's wall time (%).
  odometry_share=$(printf "%.1f" "$(echo "100 * ${ODOMETRY[$variant]} / ${WALL[$variant]}" | bc -l)")
  printf "%-18s %8.2f %8.2f %8.0f %9s %7s %9s %9s %8s %8s %8s\n" "$variant" \
    "${CPU[$variant]}" "${WALL[$variant]}" "$(echo "${RSS[$variant]} / 1024" | bc -l)" \
    "$ratio" "$odometry_share" "${ATE[$variant]}" "${ATE_MAX[$variant]}" "${MAE[$variant]}" \
    "${COVERAGE[$variant]}" "${OFF[$variant]}"
done
