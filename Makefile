# The two commands the README shows first.
BUILD ?= build
JOBS ?= $(shell nproc)

.PHONY: run test build setup clean check-sanitize fuzz-smoke soak-smoke

setup:
	@scripts/setup.sh

build: setup
	@cmake --preset release >/dev/null
	@cmake --build --preset release -j $(JOBS)

# Builds Release and runs the main job on the embedded default scenario.
run: build
	@mkdir -p out
	$(BUILD)/release/apps/gaplan demo --trace out/demo-trace.jsonl --svg out/demo.svg

# Builds and runs every test with ctest.
test: build
	@ctest --preset release -j $(JOBS)

# The whole suite under AddressSanitizer + UBSan (build/asan), then ThreadSanitizer
# (build/tsan) on what uses threads: `gaplan bench --jobs 2` on a tiny suite.
check-sanitize: setup
	@cmake --preset asan >/dev/null
	@cmake --build --preset asan -j $(JOBS)
	@ctest --preset asan -j $(JOBS)
	@cmake --preset tsan >/dev/null
	@cmake --build --preset tsan -j $(JOBS) --target gaplan_cli
	@TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1 $(BUILD)/tsan/apps/gaplan bench --runs 2 --rows 20 \
	  --planner ga,straight --jobs 2 --quiet > /dev/null && echo "tsan: bench --jobs 2 clean"

# libFuzzer (clang 14) on the loader and on a whole short run, FUZZ_SECONDS per target.
FUZZ_SECONDS ?= 30
fuzz-smoke: setup build
	@scripts/fuzz.sh $(FUZZ_SECONDS)

# A 5,000-cycle run with flat memory, and a 5,000-obstacle world under 256 MiB.
soak-smoke: build
	@scripts/soak.sh $(BUILD)/release/apps/gaplan 5000

clean:
	rm -rf $(BUILD) out
