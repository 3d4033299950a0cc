#!/usr/bin/env bash
# Speed and accuracy of `thermal_slam run` on the public MIT CSAIL log and on the
# simulated construction site (site_floor). Not a unit test: the figures depend
# on the machine and its load. Prints one table row per run and the median of
# each dataset's runs.
#
# Usage: tests/benchmarks/slam_benchmark.sh [options]
#   --program=PATH      thermal_slam binary (default: build/bin/thermal_slam)
#   --runs=N            runs per dataset (default 3; medians are reported)
#   --out=DIR           scratch directory (default: /tmp/slam_benchmark)
#   --site_bag=FILE     a site_floor bag to map (with --site_ground_truth=TUM)
#   --simulate_site     simulate site_floor (seed 1) instead of using a bag
#   --no_mit            skip MIT CSAIL
#   --site_thermal_off  also map site_floor with the thermal plugin off
#                       (rows site_floor_nothermal): the memory and time the
#                       plugin costs (site_floor rows: the robot's default, on)
#   --configuration_directory=DIR  robot files to use instead of the shipped ones
#
# Columns: data duration (s), wall time (s), CPU time user+sys (s), real-time
# factor data/wall and data/CPU, peak RSS (MB), accuracy (MIT: relations mean
# translation m / rotation deg; site_floor: ATE RMSE m).
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
shared=$(cd "$root/.." && pwd)/shared
program="$root/build/bin/thermal_slam"
runs=3
out=/tmp/slam_benchmark
site_bag=""
site_ground_truth=""
simulate_site=0
mit=1
site_thermal_off=0
configuration=()
for argument in "$@"; do
  case "$argument" in
    --program=*) program=${argument#*=} ;;
    --runs=*) runs=${argument#*=} ;;
    --out=*) out=${argument#*=} ;;
    --site_bag=*) site_bag=${argument#*=} ;;
    --site_ground_truth=*) site_ground_truth=${argument#*=} ;;
    --simulate_site) simulate_site=1 ;;
    --no_mit) mit=0 ;;
    --site_thermal_off) site_thermal_off=1 ;;
    --configuration_directory=*) configuration=("$argument") ;;
    *) echo "slam_benchmark: unknown argument '$argument'" >&2; exit 1 ;;
  esac
done
if [[ ! -x "$program" ]]; then
  echo "slam_benchmark: no program at $program (build it or pass --program=)" >&2
  exit 1
fi
if ! [[ "$runs" =~ ^[1-9][0-9]*$ ]]; then
  echo "slam_benchmark: --runs expects a positive integer, got '$runs'" >&2
  exit 1
fi
mkdir -p "$out"
rows="$out/rows.tsv"
: > "$rows"

# run_one NAME ROBOT INPUT INDEX CONFIGURATION_DIRECTORY EVALUATE_ARGS...: one
# timed run, appends a row (an empty CONFIGURATION_DIRECTORY: the default).
run_one() {
  local name=$1 robot=$2 input=$3 index=$4 directory=$5
  shift 5
  local run_configuration=("${configuration[@]}")
  if [[ -n "$directory" ]]; then
    run_configuration=("--configuration_directory=$directory")
  fi
  local dir="$out/$name-$index"
  rm -rf "$dir"
  mkdir -p "$dir"
  if ! /usr/bin/time -v -o "$dir/time.txt" "$program" run "${run_configuration[@]}" \
      --configuration_basename="$robot" --input="$input" \
      --output_dir="$dir" --progress=false > "$dir/run.log" 2>&1; then
    echo "slam_benchmark: $name run $index failed, see $dir/run.log" >&2
    exit 1
  fi
  local duration wall cpu rss accuracy
  duration=$(grep -oE '[0-9.]+ s of data' "$dir/run.log" | tail -1 | cut -d' ' -f1)
  wall=$(awk -F': ' '/Elapsed \(wall clock\)/ {
    n = split($2, p, ":"); s = 0; for (i = 1; i <= n; ++i) s = 60 * s + p[i];
    print s }' "$dir/time.txt")
  cpu=$(awk -F': ' '/User time/ {u = $2} /System time/ {s = $2}
    END {printf "%.2f", u + s}' "$dir/time.txt")
  rss=$(awk -F': ' '/Maximum resident/ {printf "%.0f", $2 / 1024}' "$dir/time.txt")
  "$program" evaluate "$@" --estimate="$dir/trajectory.tum" > "$dir/eval.txt" 2>&1
  if [[ "$1" == relations ]]; then
    accuracy=$(awk '/relations \|translation\|/ {t = $5 " +- " $7}
      /relations \|rotation\|/ {r = $5 " +- " $7}
      END {print t " m / " r " deg"}' "$dir/eval.txt")
  else
    accuracy=$(awk '/ATE \|translation\|/ {print "ATE " $5 " +- " $7 " m, rmse " $10 " m"}' \
      "$dir/eval.txt")
  fi
  printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$name" "$index" "$duration" \
    "$wall" "$cpu" \
    "$(awk -v d="$duration" -v w="$wall" 'BEGIN {printf "%.1f", d / w}')" \
    "$(awk -v d="$duration" -v c="$cpu" 'BEGIN {printf "%.1f", d / c}')" \
    "$rss" "$accuracy" >> "$rows"
}

if (( mit )); then
  for ((i = 1; i <= runs; ++i)); do
    run_one mit_csail carmen_flaser.lua "$shared/data/mit-csail/mit-csail.clf" \
      "$i" "" relations --relations="$shared/data/mit-csail/mit-csail.relations"
  done
fi
if (( simulate_site )) && [[ -z "$site_bag" ]]; then
  "$program" simulate --scenario=site_floor --seed=1 --output_dir="$out/sim" \
    > "$out/simulate.log" 2>&1
  site_bag="$out/sim/site_floor.bag"
  site_ground_truth="$out/sim/ground_truth.tum"
fi
if [[ -n "$site_bag" ]]; then
  if [[ -z "$site_ground_truth" ]]; then
    echo "slam_benchmark: --site_bag needs --site_ground_truth=TUM" >&2
    exit 1
  fi
  for ((i = 1; i <= runs; ++i)); do
    run_one site_floor sim_robot.lua "$site_bag" "$i" "" ate \
      --ground_truth="$site_ground_truth"
  done
  if (( site_thermal_off )); then
    # The same robot files with `options.thermal.enabled = false` appended to
    # the robot's.
    config_dir="$root/configuration_files"
    if (( ${#configuration[@]} )); then config_dir=${configuration[0]#*=}; fi
    thermal_off="$out/configuration_thermal_off"
    rm -rf "$thermal_off"
    mkdir -p "$thermal_off"
    cp "$config_dir"/*.lua "$thermal_off/"
    sed -i 's/^return options$/options.thermal.enabled = false\nreturn options/' \
      "$thermal_off/sim_robot.lua"
    if ! grep -q '^options.thermal.enabled = false$' "$thermal_off/sim_robot.lua"; then
      echo "slam_benchmark: cannot switch the thermal plugin off in" \
        "$thermal_off/sim_robot.lua (no 'return options' line)" >&2
      exit 1
    fi
    for ((i = 1; i <= runs; ++i)); do
      run_one site_floor_nothermal sim_robot.lua "$site_bag" "$i" \
        "$thermal_off" ate --ground_truth="$site_ground_truth"
    done
  fi
fi

header='dataset\trun\tdata_s\twall_s\tcpu_s\tRTF_wall\tRTF_cpu\tpeak_MB\taccuracy'
{
  printf "$header\n"
  cat "$rows"
  # Medians per dataset of the numeric columns; accuracy: the run of median
  # wall time.
  for name in $(cut -f1 "$rows" | sort -u); do
    grep "^$name"$'\t' "$rows" > "$out/$name.tsv"
    n=$(wc -l < "$out/$name.tsv")
    m=$(( (n + 1) / 2 ))
    line="$name"$'\t'median
    for c in 3 4 5 6 7 8; do
      line+=$'\t'$(cut -f$c "$out/$name.tsv" | sort -g | sed -n "${m}p")
    done
    line+=$'\t'$(sort -t$'\t' -k4,4g "$out/$name.tsv" | sed -n "${m}p" | cut -f9)
    printf '%s\n' "$line"
  done
} | column -t -s $'\t'
