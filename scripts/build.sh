#!/usr/bin/env bash
# Installs the Debian packages ThermalSLAM needs (once) and builds it into build/.
# Usage: scripts/build.sh [extra cmake arguments]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/scripts/install_dependencies.sh"
jobs=${THERMAL_SLAM_JOBS:-$(nproc)}
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=RelWithDebInfo "$@" >/dev/null
cmake --build "$root/build" --parallel "$jobs"
