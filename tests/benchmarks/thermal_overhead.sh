#!/bin/bash
# Processing-time and memory overhead of the thermal plugin (issue #5: at most
# +30 % on site_floor): the same bag through `thermal_slam run` with the plugin
# off, on without thermal residuals, and on with them; CPU time (user + system)
# and peak RSS from /usr/bin/time, median of REPEATS runs each, ratios against
# the plugin-off run of this script.
#
# Usage: tests/benchmarks/thermal_overhead.sh BUILD_DIR [SCENARIO] [SEED] [REPEATS] [DURATION_S]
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

WORK=$(mktemp -d /tmp/thermal_overhead.XXXXXX)
trap 'rm -rf "$WORK"' EXIT
DATA="$WORK/data"
"$PROGRAM" simulate --scenario="$SCENARIO" --seed="$SEED" --output_dir="$DATA" \
  ${DURATION:+--duration_s="$DURATION"} >/dev/null
BAG="$DATA/$SCENARIO.bag"

# Robot files that include the shipped one and switch parts of the plugin.
cat >"$WORK/off.lua" <<'LUA'
include "sim_robot.lua"
options.thermal.enabled = false
return options
LUA
cat >"$WORK/no_residuals.lua" <<'LUA'
include "sim_robot.lua"
options.thermal.residuals.use_in_periodic_optimization = false
options.thermal.residuals.use_in_final_optimization = false
return options
LUA
cat >"$WORK/on.lua" <<'LUA'
include "sim_robot.lua"
return options
LUA

median() { sort -g | awk '{ v[NR] = $1 } END { if (NR % 2) print v[(NR + 1) / 2]; else print (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

declare -A CPU RSS WALL
for variant in off no_residuals on; do
  : >"$WORK/$variant.cpu"; : >"$WORK/$variant.rss"; : >"$WORK/$variant.wall"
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
  done
  CPU[$variant]=$(median <"$WORK/$variant.cpu")
  RSS[$variant]=$(median <"$WORK/$variant.rss")
  WALL[$variant]=$(median <"$WORK/$variant.wall")
done

printf "%s seed %s%s, median of %d runs\n" "$SCENARIO" "$SEED" \
  "${DURATION:+, ${DURATION} s}" "$REPEATS"
printf "%-14s %10s %10s %12s %10s\n" variant "cpu_s" "wall_s" "peak_rss_MB" "cpu_ratio"
for variant in off no_residuals on; do
  printf "%-14s %10.2f %10.2f %12.0f %10.3f\n" "$variant" "${CPU[$variant]}" \
    "${WALL[$variant]}" "$(echo "${RSS[$variant]} / 1024" | bc -l)" \
    "$(echo "${CPU[$variant]} / ${CPU[off]}" | bc -l)"
done
