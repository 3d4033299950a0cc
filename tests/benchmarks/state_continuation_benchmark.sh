#!/bin/bash
# State files on full simulated sites (not part of CTest; minutes per run):
#   1. site_floor at 24 h mapped -> state; 48 h loaded and continued, and
#      localised only; ATE of the second trajectory in the first map's frame
#      (target <= 0.05 m).
#   2. state file size, save time (printed by run), load time (`info`, which
#      reads and validates everything) and `export` time vs the run's time, for
#      site_floor and large_site.
# Usage: tests/benchmarks/state_continuation_benchmark.sh BIN_DIR [WORK_DIR]
#   (BIN_DIR holds the thermal_slam program, e.g. build/bin). Environment:
#   STATE_BENCHMARK_LARGE=0 skips large_site (a 2000 s recording);
#   STATE_BENCHMARK_LARGE_S=600 cuts it to its first 600 s;
#   STATE_BENCHMARK_PARALLEL=1 runs the continued and the localise-only run at
#   the same time (both only read the first state).
# Every step's output stays in WORK_DIR/<step>.log; times are wall seconds,
# CPU seconds (user + system) are in the logs' last line.
set -euo pipefail
build=${1:?usage: $0 BIN_DIR [WORK_DIR]}
work=${2:-$(mktemp -d)}
here=$(cd "$(dirname "$0")" && pwd)
slam="$build/thermal_slam"
run="$slam run --configuration_basename=sim_robot.lua --progress=false"
mkdir -p "$work"

# timed NAME COMMAND...: runs COMMAND into WORK/NAME.log, writes its wall
# seconds to WORK/NAME.seconds and fails if it fails.
timed() {
  local name=$1
  shift
  local s=$(date +%s.%N)
  if ! /usr/bin/time -f "cpu %U user %S system s, max rss %M kB" "$@" \
      > "$work/$name.log" 2>&1; then
    echo "$name failed:" >&2
    tail -20 "$work/$name.log" >&2
    return 1
  fi
  echo "$(date +%s.%N) - $s" | bc > "$work/$name.seconds"
}
seconds() { cat "$work/$1.seconds"; }

for hours in 24 48; do
  # Same site and robot path at both ages; the seed gives independent noise.
  timed sim$hours $slam simulate --scenario=site_floor --seed=$hours \
    --hours_since_pour=$hours --output_dir="$work/sim$hours"
done
timed run24 $run --hours_since_pour=24 --input="$work/sim24/site_floor.bag" \
  --output_dir="$work/run24"
continued() {
  timed cont48 $run --hours_since_pour=48 \
    --load_state="$work/run24/state.pbstream" \
    --input="$work/sim48/site_floor.bag" --output_dir="$work/cont48"
}
localised() {
  timed loc48 $run --localize_only --hours_since_pour=48 \
    --load_state="$work/run24/state.pbstream" \
    --input="$work/sim48/site_floor.bag" --output_dir="$work/loc48"
}
if [ "${STATE_BENCHMARK_PARALLEL:-0}" = 1 ]; then
  continued &
  pid=$!
  localised
  wait $pid
else
  continued
  localised
fi
for name in run24 cont48 loc48; do
  echo "== $name: $(seconds $name) s wall; $(tail -1 "$work/$name.log")"
  grep "state:\|loaded\|loop closures\|constraints" "$work/$name.log" || true
  $slam info --state="$work/$name/state.pbstream" | grep "trajectory\|constraints"
done
for name in cont48 loc48; do
  echo "== $name, second trajectory in the first map's frame:"
  /usr/bin/python3 "$here/state_ate_in_first_frame.py" \
    "$work/run24/trajectory.tum" "$work/sim24/ground_truth.tum" \
    "$work/$name/trajectory.tum" "$work/sim48/ground_truth.tum"
done

report() {  # NAME RUN_STEP
  timed info_$1 $slam info --state="$work/$2/state.pbstream"
  timed export_$1 $slam export --state="$work/$2/state.pbstream" \
    --output_dir="$work/export_$1"
  local t_run t_info
  t_run=$(seconds $2)
  t_info=$(seconds info_$1)
  echo "$1: $(stat -c %s "$work/$2/state.pbstream") bytes; run ${t_run} s;" \
    "load (info) ${t_info} s; export $(seconds export_$1) s;" \
    "run/load $(echo "$t_run / $t_info" | bc -l | cut -c1-6)x"
}
report site_floor run24
[ "${STATE_BENCHMARK_LARGE:-1}" = 0 ] && exit 0
duration=()
[ -n "${STATE_BENCHMARK_LARGE_S:-}" ] &&
  duration=(--duration_s="$STATE_BENCHMARK_LARGE_S")
timed sim_large $slam simulate --scenario=large_site --seed=1 "${duration[@]}" \
  --output_dir="$work/sim_large"
timed run_large $run --input="$work/sim_large/large_site.bag" \
  --output_dir="$work/run_large"
echo "== run_large: $(seconds run_large) s wall; $(tail -1 "$work/run_large.log")"
grep "state:" "$work/run_large.log" || true
report large_site run_large
