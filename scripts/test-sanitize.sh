#!/usr/bin/env bash
# `make test-sanitize`: the tests again, built with sanitizers (any finding stops the process, so
# its test fails):
#   1. AddressSanitizer + UndefinedBehaviorSanitizer, every target, every unit and integration
#      test (not the soak: its bar is a real-time figure of the optimised build);
#   2. ThreadSanitizer, the tests of what shares data between threads: ports and their lock-free
#      hand-offs, tasks and the real-time executor, events, the DDS bridge and commander;
#   3. libFuzzer (clang, ASan+UBSan), every target of tests/fuzz for FUZZ_SECONDS (default 30)
#      after the crash inputs kept in tests/fuzz/crashes/ (scripts/fuzz.sh).
# Fast DDS itself is not instrumented; tests/sanitizers/ holds the suppressions, each with its why.
#   scripts/test-sanitize.sh [JOBS]
set -euo pipefail
jobs=${1:-2}
here=$(cd "$(dirname "$0")/.." && pwd)
supp=$here/tests/sanitizers
step() { echo "sanitize: $*" >&2; }

configure() {  # DIR SANITIZERS
  # -O1 -g1: fast enough to run the tests, line numbers in the reports, and several times quicker to
  # build here than -O2 -g (the generated IDL code dominates).
  cmake -S "$here" -B "$1" -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_FLAGS="-O1 -g1" -DCMAKE_C_FLAGS="-O1 -g1" \
    -DGONDOLA_SANITIZE="$2" -DGONDOLA_BENCHMARKS=OFF \
    > "$1.configure.log" 2>&1 || { cat "$1.configure.log"; exit 1; }
}

step "1/3 AddressSanitizer + UndefinedBehaviorSanitizer: build (build-asan) ..."
configure build-asan address,undefined
cmake --build build-asan -j"$jobs"
step "1/3 AddressSanitizer + UndefinedBehaviorSanitizer: every unit and integration test ..."
# new_delete_type_mismatch=0: Fast DDS 2.9.1 deletes its statistics readers (StatisticsReaderImpl,
# 64 bytes) through RTPSReader's destructor (56) at every participant's end; ours are watched by
# -Wdelete-non-virtual-dtor (in -Wall). Suppressions cannot name a library for this check.
ASAN_OPTIONS="abort_on_error=1:detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1:new_delete_type_mismatch=0" \
LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0" \
UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$supp/ubsan.supp" \
  ctest --test-dir build-asan --output-on-failure -j"$jobs" --timeout 900 -LE soak

tsan_tests=(runtime_port_test runtime_task_test runtime_rt_executor_test runtime_events_test runtime_fault_test
            dds_command_test dds_fault_test)
step "2/3 ThreadSanitizer: build (build-tsan): ${tsan_tests[*]} ..."
configure build-tsan thread
cmake --build build-tsan -j"$jobs" --target "${tsan_tests[@]}"
step "2/3 ThreadSanitizer: run ..."
for t in "${tsan_tests[@]}"; do
  TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$supp/tsan.supp" \
    "$(find build-tsan/tests -name "$t" -type f -perm -u+x | head -1)" --gtest_brief=1
done
step "3/3 libFuzzer: every target for ${FUZZ_SECONDS:-30} s ..."
"$here/scripts/fuzz.sh" "${FUZZ_SECONDS:-30}" "$jobs"
step "done: no sanitizer finding"
