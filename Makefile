# The two commands the README shows first.
# Build trees are the presets' (CMakePresets.json): build/release, build/asan, build/tsan.
BUILD := build
JOBS ?= $(shell nproc)

.PHONY: run test test-ros build setup clean check-sanitize check-odr check-tidy fuzz-smoke soak-smoke install mutants
PREFIX ?= /usr/local

setup:
	@scripts/setup.sh

build: setup
	@cmake --preset release >/dev/null
	@cmake --build --preset release -j $(JOBS)

# The demo: builds only the command line (gaplan_cli), then the GA and driving straight
# through one dense scene, both pictures on one page, out/demo.html (scripts/demo.sh).
# Only the build's packages are installed (no browser, no npm step).
run:
	@scripts/setup.sh --no-browser
	@scripts/demo.sh $(JOBS)

# Builds Release (the command line, the library, the Python package) and installs it
# under PREFIX (default /usr/local): PREFIX/bin/gaplan, headers, CMake and pkg-config
# files, and the Python package in the interpreter's site directory under PREFIX; with
# ROS, PREFIX/bin/gaplan_node and the package gaplan_ros in PREFIX/share/gaplan_ros
# (roslaunch gaplan_ros gaplan.launch with ROS_PACKAGE_PATH=PREFIX/share: docs/ros.md).
install: build
	@cmake --install $(BUILD)/release --prefix $(PREFIX)

# Builds and runs every test with ctest.
test: build
	@ctest --preset release -j $(JOBS)

# The hand-picked mutants (scripts/mutants/mutants.txt), one at a time: rebuilds only
# gaplan_tests, expects the named tests to fail on each, prints the kill rate; fails when
# one survives. Not part of `make test`.
mutants: setup
	@cmake --preset release >/dev/null
	@JOBS=$(JOBS) scripts/mutants.sh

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

# The One Definition Rule across the programs that link ROS code (gaplan_node, gaplan with
# --bag): an LTO build with -Werror=odr in build/odr (scripts/check_odr.sh).
check-odr: setup
	@scripts/check_odr.sh $(JOBS)

# libFuzzer (clang 14): every fuzz/fuzz_*.cpp target (the loader, a whole short run), FUZZ_SECONDS each.
FUZZ_SECONDS ?= 30
fuzz-smoke: setup build
	@scripts/fuzz.sh $(FUZZ_SECONDS)

# A 5,000-cycle run with flat memory, and a 5,000-obstacle world under 256 MiB.
soak-smoke: build
	@scripts/soak.sh $(BUILD)/release/apps/gaplan 5000

# clang-tidy-14 (.clang-tidy: bugprone, performance, modernize) over src/ and apps/; any
# finding fails (scripts/check_tidy.sh; about 5 minutes on 2 cores).
check-tidy: build
	@scripts/check_tidy.sh

clean:
	rm -rf $(BUILD) out
