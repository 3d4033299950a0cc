#!/usr/bin/env bash
# The Bazel build's check (docs/development.md, "Building with Bazel"): builds everything and runs the
# unit tests with Bazel, offline, then checks that Bazel builds the same unit tests as
# the CMake build (scripts/compare_test_lists.py; the CMake build folder must be
# current, scripts/test.sh runs this after ctest).
# Usage: scripts/bazel_test.sh [extra `bazel test` arguments]
# Environment: THERMAL_SLAM_CMAKE_BUILD_DIR (default <repo>/build).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/scripts/install_dependencies.sh"
cd "$root"
start=$(date +%s)
bazel test //... "$@"
echo "bazel test //...: $(($(date +%s) - start)) s (output base: $(bazel info output_base))"
/usr/bin/python3 "$root/scripts/compare_test_lists.py" \
  --cmake-build-dir "${THERMAL_SLAM_CMAKE_BUILD_DIR:-$root/build}"
