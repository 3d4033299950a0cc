#!/usr/bin/env bash
# Soak: does `thermal_slam run` hold its memory on a long recording? large_site
# driven round and round (tests/benchmarks/large_site_loop.lua: its whole path
# four times, each pass ~2115 s) for 2 h of recording, mapped with the shipped
# sim_robot.lua; the program's RSS (VmRSS of /proc/PID/status) is sampled every
# 10 s of wall time, each sample with the recording time processed by then (the
# run's progress line, read through a pseudo-terminal so that it comes every
# 0.5 s: fraction of the bag read x recording length). Not part of CTest (an hour
# or so); tests/benchmarks/soak_benchmark_smoke.sh runs a 60 s version.
#
# Usage: tests/benchmarks/soak_benchmark.sh [options]
#   --program=PATH    thermal_slam binary (default: build/bin/thermal_slam)
#   --out=DIR         scratch directory (default: /tmp/soak_benchmark); the
#                     recording is kept there and reused by the next run
#   --duration_s=S    recording length (default 7200)
#   --sample_s=S      wall seconds between RSS samples (default 10)
#   --marks=S,S,...   recording times to report RSS at (default 600,3600,7200)
#   --update_docs     also write the result into docs/benchmarks.md (section
#                     "Soak", replaced on every run)
#
# Prints (and writes to OUT/soak.md) RSS at each mark, the peak, and the growth
# after the first pass; OUT/rss.tsv holds every sample, OUT/run.log the run's
# output and summary. "Flat" means RSS grows by less than 5 % from the end of the
# first pass to the end of the recording.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
here=$root/tests/benchmarks
program="$root/build/bin/thermal_slam"
out=/tmp/soak_benchmark
duration_s=7200
sample_s=10
marks=600,3600,7200
update_docs=0
for argument in "$@"; do
  case "$argument" in
    --program=*) program=${argument#*=} ;;
    --out=*) out=${argument#*=} ;;
    --duration_s=*) duration_s=${argument#*=} ;;
    --sample_s=*) sample_s=${argument#*=} ;;
    --marks=*) marks=${argument#*=} ;;
    --update_docs) update_docs=1 ;;
    *) echo "soak_benchmark: unknown argument '$argument'" >&2; exit 1 ;;
  esac
done
if [[ ! -x "$program" ]]; then
  echo "soak_benchmark: no program at $program (build it or pass --program=)" >&2
  exit 1
fi
for number in "$duration_s" "$sample_s"; do
  if ! [[ "$number" =~ ^[0-9]+([.][0-9]+)?$ ]] || [[ "$number" =~ ^0*([.]0*)?$ ]]; then
    echo "soak_benchmark: expected a positive number of seconds, got '$number'" >&2
    exit 1
  fi
done
mkdir -p "$out"
out=$(cd "$out" && pwd)
start=$(date +%s.%N)
elapsed() { awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }'; }

# 1. The recording (kept: simulating 2 h takes ~15 min; redone when the
#    duration or the scenario changed).
sim=$out/sim
bag=$sim/large_site_loop.bag
stamp="large_site_loop seed 1 duration $duration_s $(md5sum < "$here/large_site_loop.lua")"
if [[ ! -s $bag || "$(cat "$sim/stamp" 2>/dev/null)" != "$stamp" ]]; then
  rm -rf "$sim"
  echo "soak_benchmark: simulating $duration_s s of large_site_loop into $sim"
  "$program" simulate --scenario="$here/large_site_loop.lua" --seed=1 \
    --duration_s="$duration_s" --output_dir="$sim" > "$out/simulate.log" 2>&1 \
    || { tail -20 "$out/simulate.log" >&2; exit 1; }
  echo "$stamp" > "$sim/stamp"
  cp "$out/simulate.log" "$sim/simulate.log"
fi
# "path 5031.4 m (driven in 8461.4 s)": four passes of the same path.
pass_s=$(sed -n 's/.*(driven in \([0-9.]*\) s).*/\1/p' "$sim/simulate.log" |
  awk '{ printf "%.1f", $1 / 4 }')
echo "soak_benchmark: recording $bag ($(du -h "$bag" | cut -f1)), one pass ${pass_s} s"

# 2. The run, on a pseudo-terminal (progress every 0.5 s), sampled.
rm -rf "$out/run" "$out/rss.tsv" "$out/run.log" "$out/pid"
mkdir -p "$out/run"
time=""
[[ -x /usr/bin/time ]] && time="/usr/bin/time -f 'cpu %U user %S system s, max rss %M kB'"
# The shell writes its PID and becomes /usr/bin/time (or the program itself).
command="echo \$\$ > '$out/pid'; exec $time \
'$program' run --configuration_basename=sim_robot.lua --input='$bag' --output_dir='$out/run'"
script -qefc "$command" "$out/run.log" < /dev/null > /dev/null &
script_pid=$!
printf 'wall_s\trecording_s\trss_kB\n' > "$out/rss.tsv"
program_pid=""
t0=$(date +%s.%N)
while kill -0 "$script_pid" 2>/dev/null; do
  if [[ -z $program_pid && -s $out/pid ]]; then
    program_pid=$(cat "$out/pid")
    [[ -n $time ]] && program_pid=$(pgrep -P "$program_pid" || true)
  fi
  if [[ -n $program_pid ]]; then
    rss=$(awk '/^VmRSS:/ { print $2 }' "/proc/$program_pid/status" 2>/dev/null || true)
    # The last "42.0 %  real-time factor 3.1x" of the log (lines end in \r).
    percent=$(tail -c 2000 "$out/run.log" | tr '\r' '\n' |
      sed -n 's/^ *\([0-9.]*\) %  real-time factor.*/\1/p' | tail -1)
    if [[ -n $rss ]]; then
      awk -v t0="$t0" -v now="$(date +%s.%N)" -v p="${percent:-0}" -v d="$duration_s" \
        -v rss="$rss" 'BEGIN { printf "%.1f\t%.1f\t%d\n", now - t0, p / 100 * d, rss }' \
        >> "$out/rss.tsv"
    fi
  fi
  sleep "$sample_s"
done
status=0
wait "$script_pid" || status=$?
tr -d '\r' < "$out/run.log" | grep -v '%  real-time factor' > "$out/summary.log" || true
if [[ $status != 0 ]]; then
  tail -20 "$out/summary.log" >&2
  echo "soak_benchmark: the run failed (exit $status)" >&2
  exit 1
fi

# 3. The report.
python3 "$here/soak_report.py" --samples="$out/rss.tsv" --summary="$out/summary.log" \
  --duration_s="$duration_s" --pass_s="$pass_s" --marks="$marks" \
  --command="tests/benchmarks/soak_benchmark.sh $*" > "$out/soak.md"
cat "$out/soak.md"
if [[ $update_docs == 1 ]]; then
  python3 "$here/soak_report.py" --update_docs="$root/docs/benchmarks.md" \
    --report="$out/soak.md"
  echo "soak_benchmark: wrote the Soak section of docs/benchmarks.md"
fi
echo "soak_benchmark: done in $(elapsed) s"
