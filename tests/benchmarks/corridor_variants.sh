#!/bin/bash
# Thermal odometry away from the built-in corridor (issue #26): the corridor
# driven twice as fast, seen by a camera mounted elsewhere, and with a weaker,
# finer texture (tests/benchmarks/corridor_variants/*.lua), each mapped with
# sim_robot.lua (corridor_mount with its mounting stated). Per variant and
# seed: ATE RMSE and max (m), and the run summary's thermal odometry line.
# About 2 minutes per variant and seed on one core.
#
#   tests/benchmarks/corridor_variants.sh BUILD_DIR [SEEDS] [OUT_DIR]
#   e.g. tests/benchmarks/corridor_variants.sh build "1 2"
set -euo pipefail
build=$(realpath "${1:?usage: corridor_variants.sh BUILD_DIR [SEEDS] [OUT_DIR]}")
seeds=${2:-1}
out=${3:-$(mktemp -d /tmp/corridor_variants.XXXXXX)}
here=$(cd "$(dirname "$0")" && pwd)/corridor_variants
program="$build/bin/thermal_slam"
[[ -x "$program" ]] || { echo "$program: not built" >&2; exit 2; }
mkdir -p "$out"
printf '%-16s %4s %9s %9s  %s\n' variant seed ate_rmse ate_max "thermal odometry"
for variant in corridor_fast corridor_mount corridor_weak; do
  robot=sim_robot.lua
  [[ -f "$here/${variant}_robot.lua" ]] && robot=${variant}_robot.lua
  for seed in $seeds; do
    run="$out/$variant.$seed"
    "$program" simulate --scenario="$here/$variant.lua" --seed="$seed" \
      --output_dir="$run/data" >/dev/null
    "$program" run --configuration_directory="$here" \
      --configuration_basename="$robot" --input="$run/data/$variant.bag" \
      --output_dir="$run" --progress=false >"$run/log.txt" 2>&1 ||
      { echo "run ($variant, seed $seed) failed:" >&2; tail "$run/log.txt" >&2; exit 1; }
    "$program" evaluate ate --estimate="$run/trajectory.tum" \
      --ground_truth="$run/data/ground_truth.tum" >"$run/ate.txt"
    line=$(grep -m1 'ATE |translation|' "$run/ate.txt")
    rmse=$(sed -E 's/.*rmse ([0-9.]+).*/\1/' <<<"$line")
    max=$(sed -E 's/.*max ([0-9.]+).*/\1/' <<<"$line")
    odometry=$(grep -m1 'thermal odometry:' "$run/log.txt" |
      sed -E 's/.*direction: ([0-9]+ fixed), ([0-9]+) on thermally flat.*; ([0-9.]+ s) in.*/\1, \2 flat, \3/')
    printf '%-16s %4s %9s %9s  %s\n' "$variant" "$seed" "$rmse" "$max" "$odometry"
  done
done
