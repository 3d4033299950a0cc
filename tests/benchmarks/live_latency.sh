#!/bin/bash
# Live use (thermal_slam/live/live_slam.h, issue #28 item 4): the per-scan
# latency of site_floor replayed at its recorded speed through LiveSlam with
# the thermal plugin on (configuration_files/sim_robot.lua as shipped), and how
# far the live trajectory is from the offline one.
#
# One MCAP recording (simulate --format=mcap), mapped once offline (`thermal_slam
# run`) and REPEATS times live by the example tests/embedding/live_replay.cc,
# which pushes each message at its stamp's time and measures each scan's
# latency: wall time from the scan's push to its pose (waiting in the
# collator until the IMU has caught up with the scan's stamp, plus matching).
# Per run: the latency median, p99 and max over the scans, and the largest
# distance between the live and offline trajectory.tum positions (same stamps;
# "identical" when the files are byte for byte the same). The last lines give
# the median over the runs (the machine is shared: quote medians).
#
# Usage: [KEEP=DIR] tests/benchmarks/live_latency.sh BUILD_DIR [DURATION_S] [REPEATS] [SEED]
#   e.g. tests/benchmarks/live_latency.sh build 360 3 1
# DURATION_S: simulated seconds (default: the scenario's whole run, 360 s);
# each live run takes that long in wall time.
set -euo pipefail

if [[ $# -lt 1 ]]; then
  echo "usage: $0 BUILD_DIR [DURATION_S] [REPEATS] [SEED]" >&2
  exit 2
fi
BUILD=$(realpath "$1")
DURATION=${2:-0}
REPEATS=${3:-3}
SEED=${4:-1}
PROGRAM="$BUILD/bin/thermal_slam"
REPLAY="$BUILD/tests/live_replay"
for binary in "$PROGRAM" "$REPLAY"; do
  [[ -x "$binary" ]] || { echo "$binary: not built" >&2; exit 2; }
done
[[ "$REPEATS" =~ ^[1-9][0-9]*$ ]] || { echo "REPEATS must be a positive integer, got '$REPEATS'" >&2; exit 2; }
[[ "$DURATION" =~ ^[0-9]+([.][0-9]+)?$ ]] || { echo "DURATION_S must be a number of seconds, got '$DURATION'" >&2; exit 2; }
if [[ -n "${KEEP:-}" ]]; then
  mkdir -p "$KEEP"; WORK=$(realpath "$KEEP")
else
  WORK=$(mktemp -d)
  trap 'rm -rf "$WORK"' EXIT
fi

duration_flag=()
[[ "$DURATION" != 0 ]] && duration_flag=(--duration_s="$DURATION")
"$PROGRAM" simulate --scenario=site_floor --seed="$SEED" "${duration_flag[@]}" \
  --format=mcap --output_dir="$WORK/data" > /dev/null
MCAP=$WORK/data/site_floor.mcap
"$PROGRAM" run --progress=false --configuration_basename=sim_robot.lua \
  --input="$MCAP" --output_dir="$WORK/offline" > "$WORK/offline.txt" 2>&1 \
  || { cat "$WORK/offline.txt"; echo "offline run failed" >&2; exit 1; }

# max_distance A.tum B.tum: the largest distance between the positions of two
# TUM files with the same stamps.
max_distance() {
  python3 - "$1" "$2" <<'PY'
import math, sys
def read(path):
    rows = [line.split() for line in open(path) if line.strip() and not line.startswith("#")]
    return [(r[0], tuple(map(float, r[1:4]))) for r in rows]
a, b = read(sys.argv[1]), read(sys.argv[2])
if len(a) != len(b) or any(x[0] != y[0] for x, y in zip(a, b)):
    print("different stamps (%d and %d poses)" % (len(a), len(b)))
    sys.exit(1)
print("%.3g m over %d poses" % (max(math.dist(x[1], y[1]) for x, y in zip(a, b)), len(a)))
PY
}

echo "site_floor, seed $SEED, $(du -h "$MCAP" | cut -f1) MCAP, thermal plugin on (sim_robot.lua); $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
medians=() p99s=()
for ((run = 1; run <= REPEATS; run++)); do
  out=$WORK/live$run
  "$REPLAY" "$MCAP" "$out" --quiet > "$WORK/live$run.txt" 2>&1 \
    || { cat "$WORK/live$run.txt"; echo "live run $run failed" >&2; exit 1; }
  summary=$(grep '^pushed ' "$WORK/live$run.txt")
  latency=$(grep '^latency: ' "$WORK/live$run.txt")
  medians+=("$(sed 's/.*median \([0-9.]*\) ms.*/\1/' <<< "$latency")")
  p99s+=("$(sed 's/.*p99 \([0-9.]*\) ms.*/\1/' <<< "$latency")")
  if cmp -s "$out/trajectory.tum" "$WORK/offline/trajectory.tum"; then
    same="identical"
  else
    same="max distance $(max_distance "$WORK/offline/trajectory.tum" "$out/trajectory.tum")"
  fi
  echo "run $run: $latency; live vs offline trajectory.tum: $same"
  [[ $run == 1 ]] && echo "  ${summary#pushed }"
done
median() { printf '%s\n' "$@" | sort -g | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }
echo "median over $REPEATS runs: per-scan latency median $(median "${medians[@]}") ms, p99 $(median "${p99s[@]}") ms"
