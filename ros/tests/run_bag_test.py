#!/usr/bin/env python3
"""`gaplan run --bag` (issue 13.3), read back with the rosbag API and played with
`rosbag play` against a real rosmaster: one message per topic per step, the robot's
poses exactly the trace's, well-formed plans, markers and cost maps, the same bytes
for the same seed, bad paths refused with one error line, and the static map (from
gaplan_ros_tests, a scenario built in code) once and latched.
Usage: run_bag_test.py GAPLAN GAPLAN_ROS_TESTS. Exit 77 (skip) without rosbag."""
import json
import math
import os
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from rosproc import finish, run_test, start, start_master, temp_dir  # noqa: E402

GAPLAN, ROS_TESTS = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
tmp = temp_dir("ros-bag-")


def run(*args, **kw):
    return subprocess.run([GAPLAN, *args], capture_output=True, text=True, cwd=tmp, **kw)


def check(what, ok):
    if not ok:
        raise AssertionError(what)
    print("ok:", what)


s = os.path.join(tmp, "s.json")
with open(s, "w") as f:
    f.write(run("gen", "--obstacles", "30", "--seed", "4").stdout)
try:
    import rosbag
    import rospy
except ImportError as e:
    r = run("run", s, "--bag", "run.bag")
    print(f"SKIP: ROS 1 Python packages missing ({e}); gaplan run --bag said: {r.stderr.strip()}")
    sys.exit(finish(77))
probe = run("run", s, "--bag", "probe.bag")
if probe.returncode == 2 and "built without ROS bag support" in probe.stderr:
    print("SKIP: this gaplan was built without rosbag:", probe.stderr.strip())
    sys.exit(finish(77))



def main():
    r = run("run", s, "--bag", "run.bag", "--json", "--trace", "t.jsonl")
    check("gaplan run --bag: exit 0", r.returncode == 0)
    steps = json.loads(r.stdout)["steps"]
    trace = [json.loads(line) for line in open(os.path.join(tmp, "t.jsonl"))]
    scenario = json.load(open(s))
    dt = scenario["time_step"]
    step_len = scenario["robot"]["max_speed"] * dt
    bag = rosbag.Bag(os.path.join(tmp, "run.bag"))
    info = bag.get_type_and_topic_info().topics
    want = {"/gaplan/robot": "geometry_msgs/PoseStamped", "/gaplan/plan": "nav_msgs/Path",
            "/gaplan/obstacles": "visualization_msgs/MarkerArray", "/gaplan/costmap": "nav_msgs/OccupancyGrid"}
    check(f"topics and types {sorted(want)}", {t: i.msg_type for t, i in info.items()} == want)
    check(f"every topic holds one message per step ({steps})", all(i.message_count == steps for i in info.values()))
    msgs = {t: [] for t in want}
    for topic, m, t in bag.read_messages():
        msgs[topic].append((m, t))
    stamps = [t.to_sec() for _, t in msgs["/gaplan/robot"]]
    check("stamps: 1 s + the step's time", stamps == [1.0 + x["t"] for x in trace])
    robot = [(m.pose.position.x, m.pose.position.y) for m, _ in msgs["/gaplan/robot"]]
    check("robot poses are the trace's, exactly", robot == [tuple(x["robot"]) for x in trace])
    for (m, _), x in zip(msgs["/gaplan/plan"], trace):
        pts = [(p.pose.position.x, p.pose.position.y) for p in m.poses]
        if m.header.frame_id != "map" or pts[0] != tuple(x["robot"]) or \
                any(math.dist(a, b) > step_len * (1 + 1e-9) for a, b in zip(pts, pts[1:])):
            raise AssertionError(f"bad plan at step {x['step']}")
    check("plans: frame map, from the robot, one step apart at most", True)
    for (m, _), x in zip(msgs["/gaplan/obstacles"], trace):
        discs = m.markers[1:]
        if m.markers[0].action != 3 or len(discs) != len(x["obstacles"]) or any(
                (d.pose.position.x, d.pose.position.y, d.scale.x) != (o["p"][0], o["p"][1], 2 * o["r"])
                for d, o in zip(discs, x["obstacles"])):
            raise AssertionError(f"bad markers at step {x['step']}")
    check("markers: DELETEALL, then one disc per obstacle seen, where the trace has it", True)
    for m, _ in msgs["/gaplan/costmap"]:
        i = m.info
        if not (i.resolution > 0 and i.width > 0 and len(m.data) == i.width * i.height
                and all(0 <= v <= 100 for v in m.data) and m.header.frame_id == "map"):
            raise AssertionError("bad cost map")
    check("cost maps: sized as they say, values 0..100", True)
    bag.close()
    run("run", s, "--bag", "again.bag")
    check("same seed, same bytes", open(os.path.join(tmp, "run.bag"), "rb").read()
          == open(os.path.join(tmp, "again.bag"), "rb").read())
    for path in ["/dev/null", os.path.join(tmp, "missing", "x.bag"), tmp]:
        r = run("run", s, "--bag", path)
        check(f"--bag {path}: exit 2, one error line", r.returncode == 2 and r.stderr.count("\n") == 1
              and r.stderr.startswith(f"error: --bag {path}: "))
    check("no temporary file left", not [f for f in os.listdir(tmp) if ".tmp." in f])
    # Killed mid-run (a slow GA: 10000 generations a cycle): neither the bag nor its temporary file stays.
    p = subprocess.Popen([GAPLAN, "run", s, "--bag", "killed.bag", "--param", "generations=10000", "--param", "stall_generations=0"], cwd=tmp,
                         stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    for _ in range(100):
        if [f for f in os.listdir(tmp) if f.startswith(".killed.bag.tmp.")]:
            break
        time.sleep(0.05)
    started = bool([f for f in os.listdir(tmp) if f.startswith(".killed.bag.tmp.")])
    p.terminate()
    p.wait(timeout=30)
    check("SIGTERM mid-run: the temporary bag was there, then neither it nor killed.bag",
          started and p.returncode == -15 and not [f for f in os.listdir(tmp) if "killed" in f])

    # The static map, once and latched, and the steps of gaplan_ros_tests's scenario.
    r = subprocess.run([ROS_TESTS, "--gtest_filter=RosRunBag.*"], env=dict(os.environ, GAPLAN_BAG_DIR=tmp),
                       capture_output=True, text=True)
    check("gaplan_ros_tests RosRunBag wrote static.bag", r.returncode == 0 and os.path.exists(os.path.join(tmp, "static.bag")))
    sb = rosbag.Bag(os.path.join(tmp, "static.bag"))
    counts = {t: i.message_count for t, i in sb.get_type_and_topic_info().topics.items()}
    check(f"static.bag: /map once, the step topics 3 times ({counts})",
          counts == {"/map": 1, "/gaplan/robot": 3, "/gaplan/plan": 3, "/gaplan/obstacles": 3})
    (_, m, _), = list(sb.read_messages(topics=["/map"]))
    conn = [c for c in sb._get_connections(topics=["/map"])][0]
    check("/map: the grid cell for cell, latched", list(m.data) == [0, 100, 100, 0, 100, 0]
          and (m.info.width, m.info.height) == (3, 2) and abs(m.info.resolution - 0.5) < 1e-7
          and (m.info.origin.position.x, m.info.origin.position.y) == (10, 20) and conn.header.get("latching") in ("1", b"1"))
    sb.close()

    # rosbag play against a real master: every message of every topic arrives.
    env, _, _ = start_master()
    rospy.init_node("gaplan_bag_listener", disable_signals=True)
    got = {t: 0 for t in want}

    def counter(topic):
        def cb(_):
            got[topic] += 1
        return cb
    for t in want:
        rospy.Subscriber(t, rospy.AnyMsg, counter(t), queue_size=10000)
    # --wait-for-subscribers sees a subscriber registered before its connection carries
    # messages: on a loaded machine every topic lost its first one (88 of 89). -d 1
    # sleeps a second after each advertise, so the connections are up when play starts.
    play = start(["rosbag", "play", "-q", "-r", "40", "-d", "1", "--wait-for-subscribers", os.path.join(tmp, "run.bag")], env,
                 stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    play.wait(timeout=90)
    for _ in range(50):
        if all(v == steps for v in got.values()):
            break
        time.sleep(0.1)
    check(f"rosbag play: exit 0, {steps} messages on every topic ({got})",
          play.returncode == 0 and all(v == steps for v in got.values()))


if __name__ == "__main__":
    run_test(main)
