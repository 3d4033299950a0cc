#!/usr/bin/env bash
# Installs ThermalSLAM into a fresh temporary prefix (BUILD_DIR/embedding_test/
# prefix) and checks what a host gets:
#   1. the install layout (program, libraries, CMake package, pkg-config file,
#      configuration files, public headers; no internal headers or tests);
#   2. the installed program finds the installed configuration files without
#      flags;
#   3. the example host of tests/embedding/ (its own CMake project, only
#      find_package(thermal_slam)) builds against the prefix, runs SLAM on a
#      short simulated run and writes a thermal map and a state file; the live
#      example (live_replay) of the same project replays a short MCAP;
#   4. the installed `thermal_slam info` reads that state file;
#   5. a small program builds with `pkg-config --cflags --libs thermal_slam`.
# Usage: scripts/embedding_test.sh [BUILD_DIR]
#   BUILD_DIR: an existing build of this tree to install from (default: build/,
#   configured if needed); the program and libraries are built if out of date.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=$(realpath -m "${1:-$root/build}")
jobs=${THERMAL_SLAM_JOBS:-$(nproc)}

# A fresh work folder inside the build folder: the same paths on every run, so
# that ccache can serve the example's compilation; removed on success, kept for
# a look on failure.
tmp=$build/embedding_test
rm -rf "$tmp"
mkdir -p "$tmp"
prefix=$tmp/prefix
start=$(date +%s.%N)
step_start=$start
step() {  # step NAME: prints the time the previous step took, starts NAME
  local now
  now=$(date +%s.%N)
  if [[ -n ${step_name:-} ]]; then
    awk -v a="$step_start" -v b="$now" -v n="$step_name" \
      'BEGIN { printf "embedding_test: %-28s %6.1f s\n", n, b - a }'
  fi
  step_name=$1
  step_start=$now
}
fail() {
  echo "embedding_test: FAILED: $* (files in $tmp)" >&2
  exit 1
}

step "build (install targets)"
if [[ ! -f $build/CMakeCache.txt ]]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
fi
cmake --build "$build" --target thermal_slam_program --parallel "$jobs" >"$tmp/build.log" \
  || { tail -50 "$tmp/build.log"; fail "building $build"; }

step "install"
cmake --install "$build" --prefix "$prefix" >"$tmp/install.log" \
  || { cat "$tmp/install.log"; fail "cmake --install"; }
version=$(sed -n 's/.*kThermalSlamVersion\[\] = "\([0-9.]*\)";.*/\1/p' "$root/common/version.h")
[[ -n $version ]] || fail "no version in common/version.h"
for file in bin/thermal_slam \
    lib/cmake/thermal_slam/thermal_slamConfig.cmake \
    lib/cmake/thermal_slam/thermal_slamConfigVersion.cmake \
    lib/cmake/thermal_slam/thermal_slamTargets.cmake \
    lib/pkgconfig/thermal_slam.pc \
    lib/libthermal_slam_thermal_slam.a lib/libthermal_slam_proto.a \
    share/thermal_slam/configuration_files/sim_robot.lua \
    share/thermal_slam/configuration_files/scenarios/site_floor.lua \
    include/thermal_slam/mapping/map_builder.h \
    include/thermal_slam/common/lua_configuration.h \
    include/thermal_slam/proto/thermal_slam_options.pb.h \
    include/thermal_slam/proto/thermal_slam_options.proto \
    include/thermal_slam/thermal_slam/thermal/thermal_plugin.h \
    include/thermal_slam/thermal_slam/live/live_slam.h; do
  [[ -e $prefix/$file ]] || fail "not installed: $file"
done
internal=$(cd "$prefix/include/thermal_slam" &&
  find . \( -name '*_test.*' -o -name '*.cc' -o -path '*/testing/*' \
            -o -path '*/app/*' \) -print)
[[ -z $internal ]] || fail "internal files installed: $internal"
echo "embedding_test: installed $(find "$prefix" -type f | wc -l) files," \
  "$(find "$prefix/include" -name '*.h' | wc -l) headers, version $version"

step "installed program lookup"
# From a directory with no configuration files, without flags: the installed
# folder must be the one searched.
shipped=$prefix/share/thermal_slam/configuration_files
(cd "$tmp" && "$prefix/bin/thermal_slam" config --configuration_basename=sim_robot.lua \
  >"$tmp/config.txt") || fail "installed program cannot load sim_robot.lua"
grep -q 'robot_name: "sim_robot"' "$tmp/config.txt" || fail "config output: $(head -3 "$tmp/config.txt")"
if (cd "$tmp" && "$prefix/bin/thermal_slam" config \
      --configuration_basename=no_such_robot.lua >/dev/null 2>"$tmp/config.err"); then
  fail "config accepted a missing file"
fi
grep -qF "$shipped/no_such_robot.lua" "$tmp/config.err" \
  || fail "the installed program did not search $shipped: $(cat "$tmp/config.err")"

step "example: configure + build"
launcher=()
compiler=(g++)
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  compiler=(ccache g++)
fi
cmake -S "$root/tests/embedding" -B "$tmp/host-build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_PREFIX_PATH="$prefix" "${launcher[@]}" >"$tmp/host-configure.log" \
  || { cat "$tmp/host-configure.log"; fail "configuring the example"; }
grep -qF "thermal_slam $version: configuration files in $shipped" "$tmp/host-configure.log" \
  || fail "the example did not find the package in $prefix: $(grep thermal_slam "$tmp/host-configure.log")"
cmake --build "$tmp/host-build" --parallel "$jobs" >"$tmp/host-build.log" \
  || { tail -50 "$tmp/host-build.log"; fail "building the example"; }

step "example: run"
"$tmp/host-build/host" "$tmp/out" | tee "$tmp/host.txt" || fail "the example failed"
[[ -s $tmp/out/thermal_map.ply ]] || fail "no thermal_map.ply"
[[ -s $tmp/out/host.state ]] || fail "no host.state"

step "example: live replay"
# The live example (tests/embedding/live_replay.cc) on a short recording of
# the installed simulator, as fast as possible.
"$prefix/bin/thermal_slam" simulate --scenario=site_floor --duration_s=6 --format=mcap \
  --output_dir="$tmp/live_data" >/dev/null || fail "simulate --format=mcap"
"$tmp/host-build/live_replay" "$tmp/live_data/site_floor.mcap" "$tmp/live_out" \
  --as_fast_as_possible >"$tmp/live.txt" 2>&1 || { tail -20 "$tmp/live.txt"; fail "live_replay failed"; }
grep -q '^latency: [1-9]' "$tmp/live.txt" || fail "live_replay gave no poses: $(tail -3 "$tmp/live.txt")"
[[ -s $tmp/live_out/trajectory.tum ]] || fail "live_replay wrote no trajectory.tum"
tail -1 "$tmp/live.txt"

step "installed info on its state"
"$prefix/bin/thermal_slam" info --state="$tmp/out/host.state" | tee "$tmp/info.txt" \
  || fail "thermal_slam info cannot read the example's state file"
# What the example saved (its own read-back) must be what info reads.
nodes=$(sed -n 's/.*wrote .*host.state (\([0-9]*\) nodes.*/\1/p' "$tmp/host.txt")
points=$(sed -n 's/.*host.state (.* \([0-9]*\) thermal map points.*/\1/p' "$tmp/host.txt")
[[ -n $nodes && -n $points ]] || fail "the example did not report its state file"
for expected in "written by thermal_slam $version" 'site "site_floor", robot "sim_robot"' \
    "trajectory 0: $nodes nodes" "thermal map: $points points"; do
  grep -qF "$expected" "$tmp/info.txt" || fail "info does not show '$expected'"
done

step "pkg-config"
export PKG_CONFIG_PATH=$prefix/lib/pkgconfig
[[ $(pkg-config --modversion thermal_slam) == "$version" ]] || fail "pkg-config version"
[[ $(pkg-config --variable=configuration_dir thermal_slam) -ef $shipped ]] \
  || fail "pkg-config configuration_dir: $(pkg-config --variable=configuration_dir thermal_slam)"
# shellcheck disable=SC2046  # the flags are words
# (and the caller's CXXFLAGS/LDFLAGS, e.g. scripts/sanitize.sh's -fsanitize=...)
"${compiler[@]}" -std=c++17 -O0 ${CXXFLAGS:-} -c -o "$tmp/pkg_config_check.o" \
  "$root/tests/embedding/pkg_config_check.cc" $(pkg-config --cflags thermal_slam) \
  && g++ ${LDFLAGS:-} -o "$tmp/pkg_config_check" "$tmp/pkg_config_check.o" \
       $(pkg-config --libs thermal_slam) \
  || fail "building with pkg-config"
"$tmp/pkg_config_check" "$shipped" sim_robot.lua | tee "$tmp/pkg.txt"
grep -q "robot sim_robot, laser on /scan" "$tmp/pkg.txt" || fail "pkg_config_check output"

step ""
rm -rf "$tmp"
awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "embedding_test: OK in %.1f s\n", b - a }'
