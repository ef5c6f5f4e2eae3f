# The two commands the README shows first.
# Build trees are the presets' (CMakePresets.json): build/release, build/asan, build/tsan.
BUILD := build
JOBS ?= $(shell nproc)

.PHONY: run test test-ros build setup clean check-sanitize fuzz-smoke soak-smoke

setup:
	@scripts/setup.sh

build: setup
	@cmake --preset release >/dev/null
	@cmake --build --preset release -j $(JOBS)

# Builds Release and runs the main job: the GA across the paper's medium-density
# scenario (run 0 of the table1 row with 80 obstacles), writing a picture, a replay
# page and a trace under out/.
run: build
	@mkdir -p out
	@$(BUILD)/release/apps/gaplan gen --suite table1 --obstacles 80 --seed 1 --run 0 > out/demo-scenario.json
	@$(BUILD)/release/apps/gaplan run out/demo-scenario.json --svg out/demo.svg --html out/demo.html \
	  --trace out/demo-trace.jsonl --convergence-svg out/demo-convergence.svg
	@echo "wrote out/demo.svg (picture), out/demo.html (replay page), out/demo-convergence.svg, out/demo-trace.jsonl"

# Builds and runs every test with ctest.
test: build
	@ctest --preset release -j $(JOBS)

# Only the tests against real ROS processes and schedulers (also part of `make test`):
# gaplan_node and a rosmaster, bags, a one-node Slurm and GNU parallel (docs/ros.md, docs/cluster.md).
test-ros: build
	@ctest --preset release -R '^(ros_|Ros|sweep_schedulers)'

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

# libFuzzer (clang 14): every fuzz/fuzz_*.cpp target (the loader, a whole short run), FUZZ_SECONDS each.
FUZZ_SECONDS ?= 30
fuzz-smoke: setup build
	@scripts/fuzz.sh $(FUZZ_SECONDS)

# A 5,000-cycle run with flat memory, and a 5,000-obstacle world under 256 MiB.
soak-smoke: build
	@scripts/soak.sh $(BUILD)/release/apps/gaplan 5000

clean:
	rm -rf $(BUILD) out
