#!/usr/bin/env bash
# Installs the Debian packages gaplan builds and tests with, only those missing.
# Usage: scripts/setup.sh [--no-browser]   (by default also chromium, node and playwright-core
# for the replay-page test in tests/browser; --no-browser skips them)
set -euo pipefail
pkgs=(cmake ninja-build g++ make nlohmann-json3-dev libcli11-dev libfmt-dev libgtest-dev
      libgmock-dev libbenchmark-dev pybind11-dev python3-dev python3-numpy python3-pytest
      libyaml-cpp-dev libstb-dev)
# pip install --no-build-isolation . and its test (python/tests/test_install_paths.py).
pkgs+=(python3-pip python3-setuptools python3-wheel python3-venv)
# Sanitizer builds, libFuzzer (clang 14) and peak-RSS checks (/usr/bin/time): make check-sanitize, fuzz-smoke.
pkgs+=(clang-14 libclang-rt-14-dev time)
# The style checks of .ci/run: scripts/check_format.sh (and clang-tidy, .clang-tidy).
pkgs+=(clang-format-14 clang-tidy-14)
# ROS 1 (Debian's Noetic-era packages): gaplan_node, `gaplan run --bag` and their tests
# (docs/ros.md); a one-node Slurm and GNU parallel for the sweep test (docs/cluster.md).
pkgs+=(libroscpp-dev libgeometry-msgs-dev libnav-msgs-dev libsensor-msgs-dev libvisualization-msgs-dev
       libstd-msgs-dev librosbag-dev python3-rosbag python3-rosmaster python3-rospy python3-rosgraph
       python3-geometry-msgs python3-nav-msgs python3-sensor-msgs python3-visualization-msgs python3-std-msgs
       pluginlib-dev libclass-loader-dev librcutils-dev librcpputils-dev libament-index-cpp-dev
       pkg-config munge slurmctld slurmd slurm-client parallel)
# gaplan_node as a navigation stack's local planner: tf2, the move_base action (actionlib,
# move_base_msgs), and for its tests the same from Python, roslaunch and rospack.
pkgs+=(libtf2-ros-dev libtf2-msgs-dev libtf2-geometry-msgs-dev libactionlib-dev libmove-base-msgs-dev
       python3-tf2-ros python3-actionlib python3-move-base-msgs python3-roslaunch
       rospack-tools)
# gaplan_sim_node publishes /clock (rosgraph_msgs; roscpp's dependency, named for the node).
pkgs+=(libros-rosgraph-msgs-dev)
browser=1
for a in "$@"; do if [ "$a" = "--no-browser" ]; then browser=0; fi; done
if [ "$browser" -eq 1 ]; then
  pkgs+=(chromium)
  command -v node >/dev/null 2>&1 || pkgs+=(nodejs npm)
fi
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ "${#missing[@]}" -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=""
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo > /dev/null || { echo "setup: error: need root or sudo to install: ${missing[*]}" >&2; exit 2; }
    sudo_cmd="sudo"
  fi
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
# playwright-core for the browser test, from the lock file (node_modules is not committed).
here="$(cd "$(dirname "$0")/.." && pwd)"
if [ "$browser" -eq 1 ] && [ ! -e "$here/tests/browser/node_modules/playwright-core/package.json" ]; then
  echo "setup: npm ci in tests/browser"
  (cd "$here/tests/browser" && npm ci --no-audit --no-fund --loglevel=error)
fi
