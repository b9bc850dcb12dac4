#!/usr/bin/env bash
# Does the ground station slow the flight processes? The same distributed scan (deploy/
# sim-distributed.xml, sine-scan-short, real time) alternately without and with `gondola ground
# --record` and the dashboard open in headless Chromium, ROUNDS times each, back to back on one
# machine; per run the acs process's slips (its 13 kHz task's missed releases) and the az rate
# error. Measured, never asserted: timing on a shared VM is noisy (README, "The ground station").
#   scripts/ground-interference.sh [BUILD_DIR] [SECONDS] [ROUNDS]
# GROUND_CPUS=LIST (e.g. 0): the ground is given --deployment (so it keeps off the real-time
# task's CPU by itself) and the browser is started on LIST only (taskset). NO_PAGE=1: the ground records, no page is open.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
seconds=${2:-90}
rounds=${3:-2}
domain=58
port=18158
out=$(mktemp -d /tmp/gondola-interference-XXXX)
pin=()
[[ -n "${GROUND_CPUS:-}" ]] && pin=(taskset -c "$GROUND_CPUS")

run_scan() {  # $1: label
  local dir="$out/$1"
  "$build/gondola" launch deploy/sim-distributed.xml --scenario sine-scan-short --duration "$seconds" \
    --domain $domain --out "$dir" > "$dir.log" 2>&1
  python3 - "$dir/report.json" "$1" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
fast = r["processes"]["acs"]["report"]["tasks"]["fast"]
print(f"{sys.argv[2]:<12} acs 13 kHz task: slips {fast['slips']:6d} ({fast['slip_pct']:.2f} %), lateness p99 "
      f"{fast['lateness_us']['p99']:6.1f} us; az rate error {r['az']['rate_err_rms_dps']:.4f} deg/s RMS")
PY
}

for round in $(seq 1 "$rounds"); do
  run_scan "without-$round"
  "$build/gondola" ground --domain $domain --listen 127.0.0.1:$port --record "$out/archive-$round" \
    --read-only ${GROUND_CPUS:+--deployment deploy/sim-distributed.xml} --seconds $((seconds + 10)) > "$out/ground-$round.log" 2>&1 &
  ground=$!
  [[ -n "${NO_PAGE:-}" ]] || (sleep 3 && cd ground/web && "${pin[@]}" node test/hold_page.mjs --url "http://127.0.0.1:$port/" --seconds $((seconds - 5)) \
    > "$out/page-$round.log" 2>&1) &
  page=$!
  run_scan "with-$round"
  wait $page 2>/dev/null || true
  kill -INT $ground 2>/dev/null || true
  wait $ground || true
  [[ -n "${NO_PAGE:-}" ]] || tail -1 "$out/page-$round.log"
done
echo "logs and reports: $out"
