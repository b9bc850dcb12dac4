#!/usr/bin/env bash
# `make fuzz`: each libFuzzer target of tests/fuzz for SECONDS (default 60), seeded with the
# repository's own files; new inputs go to build-fuzz/corpus/TARGET, and a crash's input to
# tests/fuzz/crashes/ (keep it: it becomes a regression input, replayed by this script first).
#   scripts/fuzz.sh [SECONDS] [JOBS]
set -euo pipefail
seconds=${1:-60}
jobs=${2:-2}
here=$(cd "$(dirname "$0")/.." && pwd)
build=$here/build-fuzz
step() { echo "fuzz: $*" >&2; }

CC=clang-14 CXX=clang++-14 cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_FLAGS="-O1 -g1" \
  -DGONDOLA_FUZZ=ON -DGONDOLA_BENCHMARKS=OFF > "$build.configure.log" 2>&1 || { cat "$build.configure.log"; exit 1; }
targets=(iso8601_fuzz deployment_fuzz fault_plan_fuzz scenario_fuzz onboard_command_fuzz pointing_fuzz)
step "building ${targets[*]} with clang-14 ..."
cmake --build "$build" -j"$jobs" --target "${targets[@]}"

declare -A seeds=(
  [iso8601_fuzz]="$here/tests/fuzz/seeds/iso8601"
  [deployment_fuzz]="$here/deploy $here/tests/data/broken $here/tests/data/broken/wiring"
  [fault_plan_fuzz]="$here/deploy/faults"
  [scenario_fuzz]="$here/sim/scenarios $here/tests/data/broken-scenarios"
  [onboard_command_fuzz]=""  # its input is a byte-driven program (FuzzedDataProvider): no files to seed it
  [pointing_fuzz]=""         # likewise
)
# An input of the on-board target is a program of commands and runs of 120 Hz frames, tens of ms
# each under ASan: with len_control=0 libFuzzer tries inputs up to 512 bytes from the start,
# instead of growing its length limit from 4 bytes over many thousands of runs.
declare -A options=(
  [onboard_command_fuzz]="-max_len=512 -len_control=0"
  [pointing_fuzz]="-max_len=2048 -len_control=0"
)
mkdir -p "$here/tests/fuzz/crashes"
export ASAN_OPTIONS="detect_leaks=0:new_delete_type_mismatch=0"
for t in "${targets[@]}"; do
  exe=$(find "$build/tests/fuzz" -name "$t" -type f | head -1)
  kept=("$here"/tests/fuzz/crashes/"$t"-*)
  if [[ -e "${kept[0]}" ]]; then
    step "$t: replaying ${#kept[@]} kept input(s) ..."
    "$exe" "${kept[@]}"
  fi
  mkdir -p "$build/corpus/$t"
  existing=()
  for d in ${seeds[$t]}; do [[ -d "$d" ]] && existing+=("$d"); done
  step "$t: ${seconds} s ..."
  # shellcheck disable=SC2086
  "$exe" -max_total_time="$seconds" -max_len=4096 ${options[$t]:-} -timeout=60 -print_final_stats=1 \
    -artifact_prefix="$here/tests/fuzz/crashes/$t-" "$build/corpus/$t" "${existing[@]}" 2>&1 |
    grep -E "^#[0-9]+.*(DONE|pulse)|stat::|ERROR|SUMMARY|Test unit written" | tail -6
done
step "done"
