#!/bin/bash
# State files on full simulated sites (not part of CTest; minutes per run):
#   1. site_floor at 24 h mapped -> state; 48 h loaded and continued, and
#      localised only; ATE of the second trajectory in the first map's frame
#      (target <= 0.05 m).
#   2. state file size, save time (printed by run), load time (`info`, which
#      reads and validates everything) and `export` time vs the run's time, for
#      site_floor and large_site.
# Usage: tests/benchmarks/state_continuation_benchmark.sh BIN_DIR [WORK_DIR]
#   (BIN_DIR holds the thermal_slam program, e.g. build/bin; set
#   STATE_BENCHMARK_LARGE=0 to skip large_site, a 2000 s recording)
set -euo pipefail
build=${1:?usage: $0 BIN_DIR [WORK_DIR]}
work=${2:-$(mktemp -d)}
here=$(cd "$(dirname "$0")" && pwd)
slam="$build/thermal_slam"
run="$slam run --configuration_basename=sim_robot.lua --progress=false"
mkdir -p "$work"

seconds() { local s=$(date +%s.%N); "$@" > "$work/last.log" 2>&1; \
  echo "$(date +%s.%N) - $s" | bc; }

for hours in 24 48; do
  $slam simulate --scenario=site_floor --seed=$hours --hours_since_pour=$hours \
    --output_dir="$work/sim$hours" > /dev/null
done
t_run=$(seconds $run --hours_since_pour=24 --input="$work/sim24/site_floor.bag" \
  --output_dir="$work/run24")
grep "state:" "$work/last.log"
t_cont=$(seconds $run --hours_since_pour=48 --load_state="$work/run24/state.pbstream" \
  --input="$work/sim48/site_floor.bag" --output_dir="$work/cont48")
grep "loaded\|state:" "$work/last.log"
t_loc=$(seconds $run --localize_only --hours_since_pour=48 \
  --load_state="$work/run24/state.pbstream" \
  --input="$work/sim48/site_floor.bag" --output_dir="$work/loc48")
echo "site_floor run ${t_run} s, continued ${t_cont} s, localise-only ${t_loc} s"
echo "continued:"
/usr/bin/python3 "$here/state_ate_in_first_frame.py" "$work/run24/trajectory.tum" \
  "$work/sim24/ground_truth.tum" "$work/cont48/trajectory.tum" \
  "$work/sim48/ground_truth.tum"
echo "localise-only:"
/usr/bin/python3 "$here/state_ate_in_first_frame.py" "$work/run24/trajectory.tum" \
  "$work/sim24/ground_truth.tum" "$work/loc48/trajectory.tum" \
  "$work/sim48/ground_truth.tum"

report() {  # NAME RUN_DIR RUN_SECONDS
  local t_info t_export
  t_info=$(seconds $slam info --state="$2/state.pbstream")
  t_export=$(seconds $slam export --state="$2/state.pbstream" --output_dir="$work/export_$1")
  echo "$1: $(stat -c %s "$2/state.pbstream") bytes; run $3 s; load (info) ${t_info} s;" \
    "export ${t_export} s; run/load $(echo "$3 / $t_info" | bc -l | cut -c1-6)x"
}
report site_floor "$work/run24" "$t_run"
[ "${STATE_BENCHMARK_LARGE:-1}" = 0 ] && exit 0
$slam simulate --scenario=large_site --seed=1 --output_dir="$work/sim_large" > /dev/null
t_large=$(seconds $run --input="$work/sim_large/large_site.bag" --output_dir="$work/run_large")
grep "state:" "$work/last.log"
report large_site "$work/run_large" "$t_large"
