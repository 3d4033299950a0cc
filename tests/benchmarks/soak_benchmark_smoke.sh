#!/usr/bin/env bash
# CTest (soak_benchmark_smoke, ~20 s): soak_benchmark.sh on a 60 s recording,
# sampled every 0.1 s (its first minute, the robot standing still, maps in
# ~2 s), to check that the RSS sampler and the report work (the figures
# themselves are the long benchmark's business).
# Usage: tests/benchmarks/soak_benchmark_smoke.sh PROGRAM OUT_DIR
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
program=${1:?usage: $0 PROGRAM OUT_DIR}
out=${2:?usage: $0 PROGRAM OUT_DIR}
rm -rf "$out"
bash "$here/soak_benchmark.sh" --program="$program" --out="$out" --duration_s=60 \
  --sample_s=0.1 --marks=10,30,60 > "$out.log" 2>&1 || { cat "$out.log"; exit 1; }
fail() { cat "$out.log"; echo "soak_benchmark_smoke: FAILED: $*" >&2; exit 1; }
samples=$(($(wc -l < "$out/rss.tsv") - 1))
[[ $samples -ge 3 ]] || fail "$samples RSS samples, expected >= 3"
# Recording time never decreases and RSS is a positive number of kB.
awk 'NR > 1 && ($2 < last || $3 <= 0) { exit 1 } NR > 1 { last = $2 }' "$out/rss.tsv" \
  || fail "bad samples in $out/rss.tsv"
for mark in 10 30 60; do
  grep -qE "^\| $mark s \(sample at [0-9]+ s\) \| [0-9]+ s \| [0-9]+ MB \|$" "$out/soak.md" \
    || fail "no RSS at $mark s in the report"
done
grep -q "^Peak of the samples: [0-9]* MB" "$out/soak.md" || fail "no peak in the report"
grep -q "^1200 scans, " "$out/soak.md" || fail "no run summary in the report"
rm -rf "$out" "$out.log"
echo "soak_benchmark_smoke: OK ($samples samples)"
