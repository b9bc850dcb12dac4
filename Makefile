# The two commands a newcomer needs: `make demo` and `make test`.
BUILD_DIR ?= build
JOBS      ?= 2
DEMO_OUT  ?= $(BUILD_DIR)/demo-out

.PHONY: all deps configure build demo test test-sanitize fuzz bench clean

all: build

deps:
	@scripts/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release > $(BUILD_DIR).configure.log 2>&1 || \
	  { cat $(BUILD_DIR).configure.log; exit 1; }

build: configure
	@cmake --build $(BUILD_DIR) -j$(JOBS)

# The demo needs the gondola binary (the launcher starts it once per process) and the ground
# station's page (`gondola ground` beside it), not the tests.
demo: configure
	@cmake --build $(BUILD_DIR) -j$(JOBS) --target gondola gondola_web
	@$(BUILD_DIR)/gondola launch deploy/sim-distributed.xml --scenario sine-scan-short --duration 60 --domain 42 --probe 10 --out $(DEMO_OUT)

# After the tests, the short soak's per-fault table (tests/soak; docs/soak.md), which a passing
# test's output would not show.
test: build
	@ctest --test-dir $(BUILD_DIR) --output-on-failure -j$(JOBS) --timeout 900; status=$$?; \
	  if [ -f $(BUILD_DIR)/soak-short/table.txt ]; then \
	    echo "short soak under faults ($(BUILD_DIR)/soak-short/report.json, soak.png):"; cat $(BUILD_DIR)/soak-short/table.txt; fi; \
	  exit $$status

# The tests again under ASan+UBSan (every unit and integration test) and TSan (the threaded parts),
# in build-asan/ and build-tsan/, then each fuzz target for 30 s: scripts/test-sanitize.sh.
test-sanitize: deps
	@scripts/test-sanitize.sh $(JOBS)

# libFuzzer over the input decoders (tests/fuzz/README.md), clang-14 in build-fuzz/, FUZZ_SECONDS
# each (scripts/fuzz.sh).
FUZZ_SECONDS ?= 60
fuzz: deps
	@scripts/fuzz.sh $(FUZZ_SECONDS) $(JOBS)

# Every measurement side by side in one run, written to docs/performance.md (about 7 minutes).
bench: build
	@scripts/performance-report.sh $(BUILD_DIR) docs/performance.md

clean:
	@rm -rf $(BUILD_DIR) $(BUILD_DIR).configure.log build-asan build-asan.configure.log build-tsan build-tsan.configure.log build-fuzz build-fuzz.configure.log
