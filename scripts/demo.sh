#!/usr/bin/env bash
# The README's main job: installs what is missing, builds, and runs ThermalSLAM on
# the built-in simulated construction site. Outputs go to out/demo/.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/scripts/build.sh"
out="$root/out/demo"
mkdir -p "$out"
program="$root/build/bin/thermal_slam"
echo "== Resolved configuration of the simulated robot (configuration_files/sim_robot.lua)"
"$program" config --configuration_basename=sim_robot.lua | tee "$out/sim_robot.options.txt"
echo "== Wrote $out/sim_robot.options.txt"
