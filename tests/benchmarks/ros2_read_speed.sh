#!/bin/bash
# Reading speed of the MCAP reader (zstd chunks, the simulator's default) and
# the rosbag2 reader against the ROS 1 bag reader on the same content: one
# simulated run written in the three formats (simulate --format), each read by
# source_read_benchmark (every message decoded and converted, no SLAM), median
# of REPEATS runs. MB/s of content count the ROS 1 bag's size for every format.
# Usage: tests/benchmarks/ros2_read_speed.sh BUILD_DIR [DURATION_S] [REPEATS]
#   e.g. tests/benchmarks/ros2_read_speed.sh build 120 3
set -euo pipefail

if [[ $# -lt 1 ]]; then
  echo "usage: $0 BUILD_DIR [DURATION_S] [REPEATS]" >&2
  exit 2
fi
BUILD=$(realpath "$1")
DURATION=${2:-120}
REPEATS=${3:-3}
PROGRAM="$BUILD/bin/thermal_slam"
BENCHMARK="$BUILD/benchmarks/source_read_benchmark"
for binary in "$PROGRAM" "$BENCHMARK"; do
  [[ -x "$binary" ]] || { echo "$binary: not built" >&2; exit 2; }
done
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT

for format in ros1 mcap db3; do
  "$PROGRAM" simulate --scenario=site_floor --seed=1 --duration_s="$DURATION" \
    --format="$format" --output_dir="$WORK/$format" > /dev/null
done
content=$(stat -c %s "$WORK/ros1/site_floor.bag")
echo "site_floor, seed 1, ${DURATION} s simulated; content = the ROS 1 bag's $((content / 1000000)) MB"
for input in "$WORK/ros1/site_floor.bag" "$WORK/mcap/site_floor.mcap" "$WORK/db3/site_floor"; do
  "$BENCHMARK" "$input" "$REPEATS" "$content" | sed "s|$WORK/||"
done
