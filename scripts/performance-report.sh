#!/usr/bin/env bash
# Measures what docs/performance.md reports, in one run, and writes it (`make bench` calls this).
#   scripts/performance-report.sh [BUILD_DIR] [OUT.md]
# Needs root for the real-time parts (SCHED_FIFO, cyclictest); takes about 7 minutes.
set -uo pipefail
build=${1:-build}
out=${2:-docs/performance.md}
dir=$build/performance
g=$build/gondola
rm -rf "$dir" && mkdir -p "$dir"
step() { echo "bench: $*" >&2; }

step "1/5 the distributed deployment for 60 s, after 10 s each of the timing probe and cyclictest ..."
"$g" launch deploy/sim-distributed.xml --scenario sine-scan-short --duration 60 --domain 47 --probe 10 \
  --out "$dir/launch" > "$dir/launch.log" 2>&1 || step "   the launch failed: $dir/launch.log"

step "2/5 cross-process latency, gondola's ports against raw Fast DDS, 60 s a path ..."
"$g" bench latency --seconds 60 --pinned --json > "$dir/latency.json" 2> "$dir/latency.log" || step "   failed: $dir/latency.log"

step "3/5 simulated time: 300 s of sine scan, then the coverage day ..."
"$g" run deploy/sim.xml --scenario sine-scan --duration 300 --out "$dir/sim" > /dev/null 2> "$dir/sim.log" ||
  step "   failed: $dir/sim.log"
"$g" coverage --lat -77.85 --lon 166.67 --start 2015-01-02T00:00:00Z --hours 24 --nside 256 --out "$dir/coverage" \
  > /dev/null 2> "$dir/coverage.log" || step "   failed: $dir/coverage.log"

step "4/5 Google Benchmark ..."
for b in "$build"/bench/*_bench "$build"/bench/gondola_bench; do
  [ -x "$b" ] || continue
  name=$(basename "$b")
  "$b" --benchmark_out="$dir/gbench_$name.json" --benchmark_out_format=json > /dev/null 2> "$dir/gbench_$name.log" ||
    step "   $name failed: $dir/gbench_$name.log"
done

step "5/5 writing $out"
"$build/bench/performance_report" "$dir" > "$out.tmp" && mv "$out.tmp" "$out" && step "   wrote $out"
