#!/bin/bash
# Issue #4's Radish criterion: every log in ../shared/data/radish-corrected/
# mapped laser only with the shipped carmen_flaser.lua. Per log: exit code,
# wall time (s), peak RSS (MB), scan-to-scan steps off the corrected path and
# the ATE against it (radish_path_errors.py), and the run summary's line on
# the scan-to-scans matcher. Compare OUT_DIR/LOG/map.png with the log's PNG.
# Heavy: about 10 minutes on one core.
#
#   tests/benchmarks/radish_laser_only.sh BUILD_DIR [OUT_DIR] [CONFIGURATION_DIRECTORY]
set -euo pipefail
build=${1:?usage: radish_laser_only.sh BUILD_DIR [OUT_DIR] [CONFIGURATION_DIRECTORY]}
out=${2:-$(mktemp -d /tmp/radish_laser_only.XXXXXX)}
configuration=()
if [[ -n "${3:-}" ]]; then configuration=(--configuration_directory="$3"); fi
here=$(cd "$(dirname "$0")" && pwd)
data=$(cd "$here/../../.." && pwd)/shared/data/radish-corrected
mkdir -p "$out"
for log in "$data"/*-corrected.log.gz; do
  name=$(basename "$log" -corrected.log.gz)
  rc=0
  /usr/bin/time -f "%e %M" -o "$out/$name.time" "$build/bin/thermal_slam" run \
    "${configuration[@]}" --configuration_basename=carmen_flaser.lua \
    --progress=false --input="$log" --output_dir="$out/$name" \
    > "$out/$name.log" 2>&1 || rc=$?
  read -r wall rss_kb < <(tail -n 1 "$out/$name.time")
  errors=$(python3 "$here/radish_path_errors.py" "$log" \
    "$out/$name/trajectory.tum" 2>&1 || true)
  searched=$(grep -o "searched wide.*" "$out/$name.log" || echo "no wide search")
  echo "$name: rc $rc, ${wall} s, $((rss_kb / 1024)) MB; $errors; $searched"
done
