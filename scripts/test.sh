#!/usr/bin/env bash
# The README's test command: installs what is missing, builds, runs every test.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/scripts/build.sh"
cd "$root/build"
ctest --output-on-failure --parallel "${THERMAL_SLAM_JOBS:-$(nproc)}" "$@"
# The second build: bazel test //... offline and the CMake/Bazel unit-test list check.
THERMAL_SLAM_CMAKE_BUILD_DIR="$root/build" bash "$root/scripts/bazel_test.sh"
