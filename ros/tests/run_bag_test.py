#!/usr/bin/env python3
"""`gaplan run --bag` (issue 13.3, 26.5), read back with the rosbag API and played with
`rosbag play` against a real rosmaster: one message per topic per step, the robot's
poses and headings exactly the trace's, /cmd_vel the trace's command as a base gets it
(holonomic: in the robot's frame; unicycle: v, w), /odom and /tf the same robot with
the velocity of the step before, /tf_static map -> odom once and latched, well-formed
plans, markers and cost maps, the same bytes for the same seed, bad paths refused
with one error line, and the static map (from gaplan_ros_tests, a scenario built in
code) once and latched.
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



def yaw_of(q):
    return math.atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z))


def body_twist(x, prev):
    """The trace's command (of this step, or of the one before: the odometry's) as a Twist
    in the robot's frame: (vx, vy, w)."""
    c = prev["command"] if prev else None
    if c is None:
        return 0.0, 0.0, 0.0
    if "v" in c:
        return c["v"], 0.0, c["w"]
    h = x["heading"]  # the world velocity turned by -heading
    return math.cos(h) * c["vx"] + math.sin(h) * c["vy"], -math.sin(h) * c["vx"] + math.cos(h) * c["vy"], 0.0


def check_robot_topics(msgs, trace):
    def close(a, b):
        return all(abs(p - q) < 1e-9 for p, q in zip(a, b))
    for (c, _), (o, _), (tf, _), k in zip(msgs["/cmd_vel"], msgs["/odom"], msgs["/tf"], range(len(trace))):
        x = trace[k]
        if not close((c.linear.x, c.linear.y, c.angular.z), body_twist(x, x)) or c.linear.z or c.angular.x or c.angular.y:
            raise AssertionError(f"/cmd_vel at step {k}: {c} for {x['command']}")
        p = o.pose.pose
        if (o.header.frame_id, o.child_frame_id) != ("odom", "base_link") or \
                (p.position.x, p.position.y) != tuple(x["robot"]) or abs(yaw_of(p.orientation) - x["heading"]) > 1e-12:
            raise AssertionError(f"/odom at step {k}: not the trace's robot")
        t = o.twist.twist
        if not close((t.linear.x, t.linear.y, t.angular.z), body_twist(x, trace[k - 1] if k else None)):
            raise AssertionError(f"/odom at step {k}: its twist is not the command of the step before")
        (tr,) = tf.transforms
        if (tr.header.frame_id, tr.child_frame_id) != ("odom", "base_link") or \
                (tr.transform.translation.x, tr.transform.translation.y) != tuple(x["robot"]) or \
                abs(yaw_of(tr.transform.rotation) - x["heading"]) > 1e-12:
            raise AssertionError(f"/tf at step {k}: not odom -> base_link at the robot")
    check(f"/cmd_vel the trace's commands in the robot's frame, /odom and /tf the robot "
          f"(its twist the command before), {len(trace)} steps", len(msgs["/cmd_vel"]) == len(trace))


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
            "/gaplan/obstacles": "visualization_msgs/MarkerArray", "/gaplan/costmap": "nav_msgs/OccupancyGrid",
            "/cmd_vel": "geometry_msgs/Twist", "/odom": "nav_msgs/Odometry", "/tf": "tf2_msgs/TFMessage"}
    check(f"topics and types {sorted(want)} and /tf_static",
          {t: i.msg_type for t, i in info.items()} == dict(want, **{"/tf_static": "tf2_msgs/TFMessage"}))
    check(f"every topic holds one message per step ({steps}), /tf_static one",
          all(i.message_count == (1 if t == "/tf_static" else steps) for t, i in info.items()))
    msgs = {t: [] for t in info}
    for topic, m, t in bag.read_messages():
        msgs[topic].append((m, t))
    stamps = [t.to_sec() for _, t in msgs["/gaplan/robot"]]
    check("stamps: 1 s + the step's time", stamps == [1.0 + x["t"] for x in trace])
    robot = [(m.pose.position.x, m.pose.position.y) for m, _ in msgs["/gaplan/robot"]]
    check("robot poses are the trace's, exactly", robot == [tuple(x["robot"]) for x in trace])
    check("robot headings are the trace's", all(abs(yaw_of(m.pose.orientation) - x["heading"]) < 1e-12
                                                for (m, _), x in zip(msgs["/gaplan/robot"], trace)))
    check_robot_topics(msgs, trace)
    (tf_static, _), = msgs["/tf_static"]
    conn = [c for c in bag._get_connections(topics=["/tf_static"])][0]
    (st,) = tf_static.transforms
    check("/tf_static: map -> odom, the identity, latched",
          (st.header.frame_id, st.child_frame_id) == ("map", "odom") and st.transform.translation.x == 0
          and st.transform.rotation.w == 1 and conn.header.get("latching") in ("1", b"1"))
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
    # A unicycle (v, w) on cmd_vel, turning: the same robot topics, its headings and commands.
    scenario["robot"].update(model="unicycle", max_angular_speed=1.0, heading=1.2)
    with open(os.path.join(tmp, "u.json"), "w") as f:
        json.dump(scenario, f)
    r = run("run", "u.json", "--bag", "u.bag", "--trace", "u.jsonl")
    check("gaplan run --bag with a unicycle: exit 0", r.returncode == 0)
    utrace = [json.loads(line) for line in open(os.path.join(tmp, "u.jsonl"))]
    ubag = rosbag.Bag(os.path.join(tmp, "u.bag"))
    umsgs = {t: [] for t in ["/gaplan/robot", "/cmd_vel", "/odom", "/tf"]}
    for topic, m, t in ubag.read_messages(topics=list(umsgs)):
        umsgs[topic].append((m, t))
    ubag.close()
    check_robot_topics(umsgs, utrace)
    check("the unicycle turns: angular.z used, linear.y 0",
          max(abs(m.angular.z) for m, _ in umsgs["/cmd_vel"]) > 0.5 and all(m.linear.y == 0 for m, _ in umsgs["/cmd_vel"]))
    # A laser (90 beams): /scan each step, in base_link, the scan the planner's perception read.
    scenario["sensing"] = {"model": "laser", "beams": 90, "max_range": scenario["robot"]["sensor_range"]}
    with open(os.path.join(tmp, "l.json"), "w") as f:
        json.dump(scenario, f)
    r = run("run", "l.json", "--bag", "l.bag", "--json")
    check("gaplan run --bag with a laser: exit 0", r.returncode == 0)
    lsteps = json.loads(r.stdout)["steps"]
    lbag = rosbag.Bag(os.path.join(tmp, "l.bag"))
    linfo = lbag.get_type_and_topic_info().topics
    scans = [m for _, m, _ in lbag.read_messages(topics=["/scan"])]
    lbag.close()
    check(f"/scan: sensor_msgs/LaserScan, one per step ({lsteps}), 90 beams in base_link to the sensor range",
          linfo["/scan"].msg_type == "sensor_msgs/LaserScan" and len(scans) == lsteps
          and all(len(m.ranges) == 90 and m.header.frame_id == "base_link"
                  and abs(m.range_max - scenario["robot"]["sensor_range"]) < 1e-6 for m in scans)
          and any(math.isfinite(x) for m in scans for x in m.ranges))
    for path in ["/dev/null", os.path.join(tmp, "missing", "x.bag"), tmp]:
        r = run("run", s, "--bag", path)
        check(f"--bag {path}: exit 2, one error line", r.returncode == 2 and r.stderr.count("\n") == 1
              and r.stderr.startswith(f"error: --bag {path}: "))
    check("no temporary file left", not [f for f in os.listdir(tmp) if ".tmp." in f])
    # Killed mid-run (a slow GA: 10000 generations a cycle): neither the bag nor its temporary file stays.
    p = subprocess.Popen([GAPLAN, "run", s, "--bag", "killed.bag", "--param", "generations=10000", "--param", "stall_generations=0"], cwd=tmp,
                         stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    # Up to 30 s for the bag to be opened: on a loaded machine the start took over 5 s.
    for _ in range(600):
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
          counts == {"/map": 1, "/tf_static": 1, "/gaplan/robot": 3, "/gaplan/plan": 3, "/gaplan/obstacles": 3,
                     "/cmd_vel": 3, "/odom": 3, "/tf": 3})
    (_, m, _), = list(sb.read_messages(topics=["/map"]))
    conn = [c for c in sb._get_connections(topics=["/map"])][0]
    check("/map: the grid cell for cell, latched", list(m.data) == [0, 100, 100, 0, 100, 0]
          and (m.info.width, m.info.height) == (3, 2) and abs(m.info.resolution - 0.5) < 1e-7
          and (m.info.origin.position.x, m.info.origin.position.y) == (10, 20) and conn.header.get("latching") in ("1", b"1"))
    sb.close()

    # rosbag play against a real master: every message of every topic arrives.
    env, _, _ = start_master()
    rospy.init_node("gaplan_bag_listener", disable_signals=True)
    want["/tf_static"] = "tf2_msgs/TFMessage"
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
    counts = {t: 1 if t == "/tf_static" else steps for t in want}
    for _ in range(50):
        if got == counts:
            break
        time.sleep(0.1)
    check(f"rosbag play: exit 0, {steps} messages on every topic, /tf_static one ({got})",
          play.returncode == 0 and got == counts)


if __name__ == "__main__":
    run_test(main)
