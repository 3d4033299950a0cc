#!/usr/bin/env bash
# ASan + UBSan: builds the unit and integration tests (and the program they run)
# with gcc -fsanitize=address,undefined into build-sanitize/, then runs the whole
# CTest suite there. Undefined behaviour is fatal (-fno-sanitize-recover), leaks
# are reported (LeakSanitizer), and a report from any process a test starts (the
# thermal_slam program, the embedding example) fails the run too: every process
# writes its reports to build-sanitize/sanitizer_reports/, which must stay empty.
# Suppressions (scripts/sanitize/*.supp) are only for third-party Debian
# libraries, each with its reason (none needed so far).
# The Debian libraries themselves are not instrumented. Eigen objects must not
# be allocated on one side and freed on the other: under ASan Eigen stops
# assuming malloc is aligned (__SANITIZE_ADDRESS__) and frees with its own
# scheme, which does not match libceres' plain malloc.
# Not part of scripts/test.sh (CI): on this project's 2-core machine (shared,
# load 7-16) the build from scratch took 67 min wall (1510 CPU s) and the tests
# more than 30 min, far over what fits beside CI's ~30 min and the fuzz smoke
# within 90 min. Run it by hand before merging changes to parsers or memory.
# Usage: scripts/sanitize.sh [ctest arguments]
# Environment: THERMAL_SLAM_JOBS (default nproc), THERMAL_SLAM_SANITIZE_BUILD_DIR
# (default build-sanitize/), THERMAL_SLAM_SANITIZE_TIMEOUT_SCALE (default 3: the
# CTest time limits are multiplied by it; the tests run 2-3x slower).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=$(realpath -m "${THERMAL_SLAM_SANITIZE_BUILD_DIR:-$root/build-sanitize}")
jobs=${THERMAL_SLAM_JOBS:-$(nproc)}
start=$(date +%s.%N)
elapsed() { awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.0f", b - a }'; }
# cpu_now: sets cpu_s to the CPU seconds (user + system) of everything this
# script has run so far (bash's `times`, in this shell, not a subshell): on a
# busy machine a better measure than wall time of what the run costs.
cpu_now() {
  times > "$build/.sanitize_times"
  cpu_s=$(awk 'NR == 2 { for (i = 1; i <= 2; ++i) { split($i, t, "m");
    s += t[1] * 60 + t[2] } printf "%.0f", s }' "$build/.sanitize_times")
}

bash "$root/scripts/install_dependencies.sh"
sanitize="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
# Through the environment rather than -DCMAKE_CXX_FLAGS so that what the tests
# build themselves (the embedding example, a fresh CMake project) is
# instrumented the same way.
export CFLAGS="$sanitize" CXXFLAGS="$sanitize" LDFLAGS="-fsanitize=address,undefined"
export CC=gcc CXX=g++
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DTHERMAL_SLAM_BUILD_BENCHMARKS=OFF \
  -DTHERMAL_SLAM_TEST_TIMEOUT_SCALE="${THERMAL_SLAM_SANITIZE_TIMEOUT_SCALE:-3}" >/dev/null
cmake --build "$build" --parallel "$jobs"
built=$(elapsed)
cpu_now
built_cpu=$cpu_s
echo "sanitize: built in $built s ($built_cpu CPU s)"

reports=$build/sanitizer_reports
rm -rf "$reports"
mkdir -p "$reports"
supp=$root/scripts/sanitize
export ASAN_OPTIONS="log_path=$reports/asan:exitcode=86:detect_leaks=1:check_initialization_order=1:strict_init_order=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="log_path=$reports/ubsan:exitcode=86:print_stacktrace=1:halt_on_error=1:suppressions=$supp/ubsan.supp"
export LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0"
status=0
(cd "$build" && ctest --output-on-failure --parallel "$jobs" "$@") || status=$?
found=$(find "$reports" -type f | sort)
if [[ -n $found ]]; then
  for f in $found; do
    echo "==== $f"
    head -60 "$f"
  done
  echo "sanitize: FAILED: $(echo "$found" | wc -l) sanitizer report(s) in $reports" >&2
  status=1
fi
cpu_now
echo "sanitize: build $built s ($built_cpu CPU s), total $(elapsed) s ($cpu_s CPU s)," \
  "ctest status $status"
exit "$status"
