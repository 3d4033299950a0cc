#!/usr/bin/env bash
# The README's main job: installs what is missing, builds, simulates the built-in
# construction site (site_floor: rooms, openings, columns, a handrail, two loops)
# and runs ThermalSLAM on it. Outputs in out/demo/:
#   sim/site_floor.bag, sim/ground_truth.tum, sim/wall_truth.ply   (the simulator)
#   slam/trajectory.tum, slam/map.png, slam/map.pgm, slam/map.yaml (ThermalSLAM)
# and the accuracy of the trajectory against the ground truth.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/scripts/build.sh"
out="$root/out/demo"
program="$root/build/bin/thermal_slam"
mkdir -p "$out/sim" "$out/slam"
echo "== Simulating the construction site (scenario site_floor, seed 1)"
"$program" simulate --scenario=site_floor --seed=1 --output_dir="$out/sim"
echo "== Mapping it (configuration_files/sim_robot.lua)"
"$program" run --configuration_basename=sim_robot.lua \
  --input="$out/sim/site_floor.bag" --output_dir="$out/slam"
echo "== Accuracy against the simulator's ground truth"
"$program" evaluate --trajectory="$out/slam/trajectory.tum" \
  --ground_truth="$out/sim/ground_truth.tum"
echo "== Outputs in $out/slam (open map.png)"
