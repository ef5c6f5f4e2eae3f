#!/usr/bin/env bash
# The One Definition Rule across each program that links ROS code with gaplan
# (issue 26, item 6): an LTO build (GAPLAN_ODR_CHECK, -Werror=odr) of gaplan_node, gaplan_sim_node and
# gaplan (the command line, with the bag writer) in build/odr. A type defined twice
# with different layouts (as std::variant is in C++17 and C++20 objects) fails the link.
# Only those programs and the libraries they need are built (no tests, benchmarks or
# Python module). Usage: scripts/check_odr.sh [JOBS]
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="${1:-$(nproc)}"
cmake -S . -B build/odr -G Ninja -DCMAKE_BUILD_TYPE=Release -DGAPLAN_ODR_CHECK=ON -DGAPLAN_BUILD_TESTS=OFF \
  -DGAPLAN_BUILD_BENCH=OFF -DGAPLAN_BUILD_PYTHON=OFF > /dev/null
targets=(gaplan_cli)
# gaplan_node and gaplan_sim_node exist when CMake found Debian's ROS packages.
for t in gaplan_node gaplan_sim_node; do
  if ninja -C build/odr -t targets all | grep "^$t:" > /dev/null; then targets+=("$t"); fi
done
cmake --build build/odr -j "$jobs" --target "${targets[@]}"
echo "check_odr: no ODR violation in ${targets[*]} (LTO, -Werror=odr)"
