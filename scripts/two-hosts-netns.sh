#!/usr/bin/env bash
# One deployment across two machines, on one: network namespaces joined by a veth pair, each with
# its own hostname, so Fast DDS sees two hosts and talks UDP between them (shared memory only
# within a host). Machine "acs" runs the ACS (the 13 kHz loop and the plant); machine "fc" runs
# the flight computer (pcm: modes, pivot, elevation at 120 Hz) and, beside it, the ground console
# (monitor). So every 120 Hz control link between the ACS and the flight computer crosses the
# network, both ways. Needs root.
#   scripts/two-hosts-netns.sh [--sim-time] [OUT_DIR] [DURATION_S]
# Prints each process's summary and, for every link that crossed between the machines, the age
# of its samples (p50, p99, max) and any stale-input fallback the loops took.
# --sim-time: the processes on simulated time in lockstep over the veth (docs/lockstep.md), the
# full sine scan (default 300 s), then the same graph in one process, and whether the two agree.
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=$PWD/build/gondola
SIM_TIME=0
if [[ ${1:-} == --sim-time ]]; then SIM_TIME=1; shift; fi
OUT=${1:-/tmp/gondola-two-hosts}
DURATION=${2:-$([[ $SIM_TIME == 1 ]] && echo 300 || echo 70)}
[[ -x $BIN ]] || { echo "build first: make" >&2; exit 1; }
cleanup() { ip netns del gacs 2>/dev/null || true; ip netns del gfc 2>/dev/null || true; }
trap cleanup EXIT
cleanup
ip netns add gacs
ip netns add gfc
ip link add gveth1 type veth peer name gveth2
ip link set gveth1 netns gacs
ip link set gveth2 netns gfc
ip -n gacs addr add 10.77.0.1/24 dev gveth1
ip -n gfc addr add 10.77.0.2/24 dev gveth2
for n in gacs gfc; do ip -n "$n" link set lo up; done
ip -n gacs link set gveth1 up multicast on
ip -n gfc link set gveth2 up multicast on
ip -n gacs route add 224.0.0.0/4 dev gveth1   # DDS discovery is multicast
ip -n gfc route add 224.0.0.0/4 dev gveth2
rm -rf "$OUT"
mkdir -p "$OUT"
common=(launch deploy/sim-distributed.xml --scenario sine-scan-short --duration "$DURATION" --domain 71)
[[ $SIM_TIME == 1 ]] && common=(launch deploy/sim-distributed.xml --sim-time --scenario sine-scan --duration "$DURATION" --domain 71)
started=$(date +%s.%N)
# Two computers share this machine's CPUs: the flight computer keeps to CPU 0, so that the ACS's
# real-time CPU stays its own, as on separate machines (the ACS keeps its other threads off it).
ip netns exec gfc unshare -u taskset -c 0 sh -c "hostname fc; $BIN ${common[*]} --host ground --out $OUT/ground > $OUT/ground.log 2>&1 &
  exec $BIN ${common[*]} --host fc --out $OUT/fc" > "$OUT/fc.log" 2>&1 &
status=0
ip netns exec gacs unshare -u sh -c "hostname acs; exec $BIN ${common[*]} --host acs --out $OUT/acs" \
  > "$OUT/acs.log" 2>&1 || status=$?
wait $! || status=$?
sleep 1  # the ground's launcher ends with the others' processes
if [[ $SIM_TIME == 1 ]]; then
  wall=$(python3 -c "import time; print(f'{time.time() - $started:.1f}')")
  "$BIN" run deploy/sim.xml --scenario sine-scan --duration "$DURATION" --quiet --out "$OUT/one-process" > /dev/null
  python3 - "$OUT" "$DURATION" "$wall" <<'PY'
import json, sys, os
out, duration, wall = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
one = json.load(open(os.path.join(out, "one-process", "report.json")))
acs = json.load(open(os.path.join(out, "acs", "acs", "report.json")))
same = all(acs.get(k) == one.get(k) for k in ("az", "el"))
print(f"  lockstep across two hosts: {duration:.0f} s simulated in {wall} s wall ({duration / wall:.1f}x real time, "
      f"launch to end); acs waited {acs['lockstep']['waited_s']:.1f} s")
print(f"  az rate error {acs['az']['rate_err_rms_dps']:.6f} deg/s; one process: {one['az']['rate_err_rms_dps']:.6f}; "
      f"az and el sections {'bit-identical' if same else 'DIFFERENT'}")
sys.exit(0 if same else 1)
PY
  exit $status
fi
for h in acs fc ground; do
  grep -E '^  (acs|pcm|monitor) |az rate error|^report:' "$OUT/$h.log" || { echo "$h:"; tail -n 5 "$OUT/$h.log"; }
done
python3 - "$OUT" <<'PY' 2>/dev/null || true
import json, sys, os
out = sys.argv[1]
hosts = {"acs": "acs", "pcm": "fc", "monitor": "ground"}
machine = {"acs": "acs", "pcm": "fc", "monitor": "fc"}
writers = {}
for p, h in hosts.items():
    r = json.load(open(os.path.join(out, h, p, "report.json")))
    for t in r.get("dds", []):
        if t["direction"] == "out": writers[t["topic"]] = p
for p, h in hosts.items():
    r = json.load(open(os.path.join(out, h, p, "report.json")))
    for t in r.get("dds", []):
        w = writers.get(t["topic"])
        if t["direction"] == "in" and w and machine[w] != machine[p] and "age_us" in t:
            a = t["age_us"]
            print(f"  link {w} -> {p}: {t['topic']:<24} {t['samples']:>6} samples, lost {t['lost']}, "
                  f"age p50 {a['p50']/1000:.2f} ms, p99 {a['p99']/1000:.2f} ms, max {a['max']/1000:.2f} ms")
    for e in r.get("events", []):
        if "stale" in e["text"] or "old (limit" in e["text"]:
            print(f"  {p} at {e['t_s']:.1f} s: {e['component']}: {e['text']} (x{e['count']})")
PY
exit $status
