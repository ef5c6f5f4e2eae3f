# The two commands the README shows first.
BUILD ?= build
JOBS ?= $(shell nproc)

.PHONY: run test build setup clean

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

clean:
	rm -rf $(BUILD) out
