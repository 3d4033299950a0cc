#!/usr/bin/env bash
# Builds the libFuzzer targets (clang-14, ASan + UBSan) into build-fuzz/ when
# needed and runs each for SECONDS, one after the other, starting from its seed
# corpus (tests/fuzz/corpus/NAME) plus what earlier runs found
# (build-fuzz/corpus/NAME). Prints per target the executions and crashes;
# crashing inputs go to build-fuzz/artifacts/NAME/. Exits 1 when any crashed.
# Usage: tests/fuzz/run.sh SECONDS [NAME...]   (NAME e.g. ply; default: all)
# Environment: THERMAL_SLAM_FUZZ_BUILD_DIR (default ROOT/build-fuzz),
#   THERMAL_SLAM_JOBS (build jobs, default nproc).
set -euo pipefail
if [[ $# -lt 1 || ! "$1" =~ ^[0-9]+$ ]]; then
  echo "usage: $0 SECONDS [NAME...]" >&2
  exit 2
fi
seconds=$1
shift
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${THERMAL_SLAM_FUZZ_BUILD_DIR:-$root/build-fuzz}
jobs=${THERMAL_SLAM_JOBS:-$(nproc)}

if [[ ! -f "$build/CMakeCache.txt" ]]; then
  # Only the libraries the targets link are built (not the tests, not
  # mapping/ or thermal_slam/ whole), so the normal gcc build is untouched.
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
    -DTHERMAL_SLAM_BUILD_FUZZERS=ON -DTHERMAL_SLAM_BUILD_TESTS=OFF \
    -DTHERMAL_SLAM_BUILD_BENCHMARKS=OFF >/dev/null
fi
cmake --build "$build" --target thermal_slam_fuzzers --parallel "$jobs" \
  >"$build/fuzz_build.log" 2>&1 || { cat "$build/fuzz_build.log"; exit 1; }

names=("$@")
if [[ ${#names[@]} -eq 0 ]]; then
  for binary in "$build"/fuzz/*_fuzzer; do
    names+=("$(basename "$binary" _fuzzer)")
  done
fi

failed=0
for name in "${names[@]}"; do
  binary="$build/fuzz/${name}_fuzzer"
  [[ -x "$binary" ]] || { echo "$name: no such fuzz target ($binary)" >&2; exit 2; }
  corpus="$build/corpus/$name"
  artifacts="$build/artifacts/$name"
  mkdir -p "$corpus" "$artifacts"
  log="$build/logs/$name.log"
  mkdir -p "$(dirname "$log")"
  seeds=()
  [[ -d "$root/tests/fuzz/corpus/$name" ]] && seeds=("$root/tests/fuzz/corpus/$name")
  # The shipped configuration files seed the Lua targets in place.
  case $name in
    lua_configuration) seeds+=("$root/configuration_files") ;;
    scenario) seeds+=("$root/configuration_files/scenarios") ;;
  esac
  dict=()
  [[ -f "$root/tests/fuzz/$name.dict" ]] && dict=("-dict=$root/tests/fuzz/$name.dict")
  # A crash, leak, UB report, timeout (> 25 s for one input) or out-of-memory
  # (> 2 GB) ends the run with the input in 'artifacts'.
  rc=0
  "$binary" "$corpus" "${seeds[@]}" "${dict[@]}" -max_total_time="$seconds" \
    -timeout=25 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$artifacts/" >"$log" 2>&1 || rc=$?
  executions=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  crashes=0
  if [[ $rc -ne 0 ]]; then
    crashes=1
    failed=1
  fi
  echo "$name: ${seconds} s, ${executions:-?} executions, $crashes crashes" \
    "(log $log)"
  if [[ $rc -ne 0 ]]; then
    grep -m3 -E "ERROR|runtime error|SUMMARY|Test unit written" "$log" | sed 's/^/  /' || true
  fi
done
exit $failed
