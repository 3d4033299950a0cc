#!/usr/bin/env bash
# The README's test command: installs what is missing, builds, runs every test.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/scripts/build.sh"
cd "$root/build"
ctest --output-on-failure --parallel "${THERMAL_SLAM_JOBS:-$(nproc)}" "$@"
# A smoke run of every fuzz target (a clang build in build-fuzz/ of only the
# libraries they need); the long runs are tests/fuzz/run.sh with more seconds.
bash "$root/tests/fuzz/run.sh" "${THERMAL_SLAM_FUZZ_SECONDS:-10}"
# The second build: bazel test //... offline and the CMake/Bazel unit-test list check.
THERMAL_SLAM_CMAKE_BUILD_DIR="$root/build" bash "$root/scripts/bazel_test.sh"
