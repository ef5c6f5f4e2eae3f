#!/usr/bin/env python3
"""The package gaplan_ros as installed (issue 26, item 4): `cmake --install` of the
component gaplan_ros into a temporary prefix, then, with ROS_PACKAGE_PATH naming only
PREFIX/share, rospack finds the package, roslaunch finds the launch file and the node,
and `roslaunch gaplan_ros gaplan.launch` against a real master starts the installed
node with config/params.yaml loaded; it stops with the launch (SIGINT, exit 0).
Usage: run_install_test.py CMAKE BUILD_DIR. Exit 77 (skip) without ROS."""
import os
import shutil
import signal
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from rosproc import run_test, start, start_master, temp_dir  # noqa: E402

SKIP = 77
CMAKE, BUILD = sys.argv[1], sys.argv[2]
if not shutil.which("roslaunch") or not shutil.which("rospack"):
    print("SKIP: roslaunch or rospack missing (python3-roslaunch, rospack-tools: scripts/setup.sh)")
    sys.exit(SKIP)


def fail(msg):
    raise AssertionError(msg)


def main():
    prefix = temp_dir("gaplan-ros-prefix-")
    r = subprocess.run([CMAKE, "--install", BUILD, "--prefix", prefix, "--component", "gaplan_ros"],
                       capture_output=True, text=True)
    if r.returncode != 0:
        fail(f"cmake --install: {r.stdout}{r.stderr}")
    share = os.path.join(prefix, "share", "gaplan_ros")
    for f in ["package.xml", "launch/gaplan.launch", "launch/sim.launch", "config/params.yaml",
              "nodes/gaplan_node", "nodes/gaplan_sim_node"]:
        if not os.path.isfile(os.path.join(share, f)):
            fail(f"not installed: share/gaplan_ros/{f}")
    node_bin = os.path.realpath(os.path.join(prefix, "bin", "gaplan_node"))
    for n in ("gaplan_node", "gaplan_sim_node"):
        if os.path.realpath(os.path.join(share, "nodes", n)) != os.path.realpath(os.path.join(prefix, "bin", n)):
            fail(f"share/gaplan_ros/nodes/{n} is not a link to bin/{n}")
    print(f"ok: installed into {prefix}: bin/gaplan_node, bin/gaplan_sim_node, "
          f"share/gaplan_ros/{{package.xml, launch, config, nodes}}")

    env, master, tmp = start_master()
    env = dict(env, ROS_PACKAGE_PATH=os.path.join(prefix, "share"))
    found = subprocess.run(["rospack", "find", "gaplan_ros"], env=env, capture_output=True, text=True)
    if found.stdout.strip() != share:
        fail(f"rospack find gaplan_ros: {found.stdout!r} {found.stderr!r}")
    files = subprocess.run(["roslaunch", "--files", "gaplan_ros", "gaplan.launch"], env=env, capture_output=True,
                           text=True)
    if files.stdout.split() != [os.path.join(share, "launch", "gaplan.launch")]:
        fail(f"roslaunch --files: {files.stdout!r} {files.stderr!r}")
    args = subprocess.run(["roslaunch", "--args", "gaplan_node", "gaplan_ros", "gaplan.launch"], env=env,
                          capture_output=True, text=True)
    if os.path.join(share, "nodes", "gaplan_node") not in args.stdout:
        fail(f"roslaunch --args: {args.stdout!r} {args.stderr!r}")
    args = subprocess.run(["roslaunch", "--args", "gaplan_sim_node", "gaplan_ros", "sim.launch", "scenario:=s.json"],
                          env=env, capture_output=True, text=True)
    if os.path.join(share, "nodes", "gaplan_sim_node") not in args.stdout:
        fail(f"roslaunch --args gaplan_sim_node (sim.launch): {args.stdout!r} {args.stderr!r}")
    print(f"ok: rospack find gaplan_ros -> {share}; roslaunch finds the launch files and the nodes")

    log = open(os.path.join(tmp, "launch.log"), "w+")
    launch = start(["roslaunch", "gaplan_ros", "gaplan.launch"], env, stdout=log, stderr=subprocess.STDOUT)
    deadline = time.monotonic() + 20
    pid = None
    while time.monotonic() < deadline and pid is None:
        try:
            import xmlrpc.client
            uri = master.lookupNode("/gaplan_node")
            pid = xmlrpc.client.ServerProxy(uri).getPid("/test")[2]
        except Exception:
            time.sleep(0.1)
    if pid is None:
        log.seek(0)
        fail(f"/gaplan_node did not come up\n{log.read()[-3000:]}")
    exe = os.path.realpath(f"/proc/{pid}/exe")
    if exe != node_bin:
        fail(f"the node runs {exe}, not the installed {node_bin}")
    params = {k: master.getParam("/gaplan_node/" + k) for k in ["controller_frequency", "robot/model",
                                                                 "robot/max_speed", "planner/name"]}
    if params != {"controller_frequency": 10.0, "robot/model": "holonomic", "robot/max_speed": 1.0,
                  "planner/name": "ga"}:
        fail(f"params.yaml not loaded: {params}")
    time.sleep(1.0)  # the node reads its parameters and starts its loop
    if launch.poll() is not None:
        log.seek(0)
        fail(f"roslaunch ended: {log.read()[-3000:]}")
    print(f"ok: roslaunch gaplan_ros gaplan.launch runs the installed node (pid {pid}) with params.yaml")
    os.killpg(launch.pid, signal.SIGINT)
    try:
        code = launch.wait(timeout=15)
    except subprocess.TimeoutExpired:
        fail("roslaunch did not stop within 15 s of SIGINT")
    if code != 0:
        fail(f"roslaunch exited {code}")
    print("ok: SIGINT stops the launch, exit 0")


if __name__ == "__main__":
    run_test(main)
