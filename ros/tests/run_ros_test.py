#!/usr/bin/env python3
"""gaplan_node against a real ROS master (issue 13.2). Starts rosmaster on a free
port, checks that a bad parameter or a topic of the wrong type stops the node with one
error line (exit 2), then starts the node and drives it as a robot would be: this
script is the simulator (odometry and tf odom -> base_link at 50 Hz from the integrated
cmd_vel, tracked obstacles as a PointCloud2, a latched static map, a goal; everything
in odom, the node's global_frame here). It checks that the robot reaches the goal without
contact, that every message the node publishes is well-formed, and that nothing it
started is left running, also on failure (process groups, and PR_SET_PDEATHSIG so
the children die with this script even when it is killed).
Usage: run_ros_test.py GAPLAN_NODE. Exit 77 (skip) when ROS is not installed."""
import math
import os
import struct
import subprocess
import sys
import time

from rosproc import die_with_parent, finish, run_test, start, start_master

SKIP = 77
try:
    import rosgraph
    import rospy
    import tf2_ros
    from geometry_msgs.msg import PoseStamped, TransformStamped, Twist
    from nav_msgs.msg import OccupancyGrid, Odometry, Path
    from sensor_msgs.msg import PointCloud2, PointField
except ImportError as e:
    print(f"SKIP: ROS 1 Python packages missing ({e}); scripts/setup.sh installs them")
    sys.exit(SKIP)

NODE = sys.argv[1]
FRAME = "odom"
HZ, MAX_SPEED, ROBOT_R, SENSOR, TOL = 10.0, 1.0, 0.2, 3.0, 0.15
TIME_STEP = 1.0 / HZ
START, GOAL = (1.0, 4.0), (11.0, 4.0)
YAW = 0.7  # the robot faces off its course: cmd_vel is in its own frame, rotated
# Discs (x, y, vx, vy, r) at t = 0 (the first command): two cross the robot's line
# when it gets there, one comes head on.
DISCS = [(4.0, 5.2, 0.0, -0.4, 0.3), (7.0, 1.6, 0.0, 0.4, 0.3), (11.0, 4.0, -0.3, 0.0, 0.3)]
# Static map 12 x 8 m at 0.1 m: the bottom strip (y < 0.6) is a wall.
RES, W, H = 0.1, 120, 80
WALL_ROWS = 6
def fail(msg):
    raise AssertionError(msg)


def wall_distance(p):
    # The wall is the rectangle [0, 12] x [0, 0.6].
    return p[1] - WALL_ROWS * RES


def main():
    env, master, tmp = start_master()

    # A bad value: one line, naming the parameter as the scenario format does, exit 2.
    master.setParam("/gaplan_node/robot/max_speed", -1.0)
    bad = subprocess.run([NODE], env=env, capture_output=True, text=True, timeout=30, preexec_fn=die_with_parent)
    want = "error: /gaplan_node/robot/max_speed: must be in (0, 1000000] (got -1)"
    if bad.returncode != 2 or bad.stderr.strip().splitlines() != [want]:
        fail(f"bad parameter: exit {bad.returncode}, stderr {bad.stderr!r}; wanted exit 2 and {want!r}")
    master.setParam("/gaplan_node/planner/params/population", 2)
    master.setParam("/gaplan_node/robot/max_speed", MAX_SPEED)
    bad = subprocess.run([NODE], env=env, capture_output=True, text=True, timeout=30, preexec_fn=die_with_parent)
    want = "error: /gaplan_node/planner/params/population: must be in [4, 1000] (got 2)"
    if bad.returncode != 2 or bad.stderr.strip().splitlines() != [want]:
        fail(f"bad planner parameter: exit {bad.returncode}, stderr {bad.stderr!r}; wanted {want!r}")
    master.deleteParam("/gaplan_node/planner/params")
    # A topic of another type than the node's (odometry published as a pose): one line, exit 2.
    fake = "http://127.0.0.1:9/"
    master.registerPublisher("/odom", "geometry_msgs/PoseStamped", fake)
    bad = subprocess.run([NODE], env=env, capture_output=True, text=True, timeout=30, preexec_fn=die_with_parent)
    master.unregisterPublisher("/odom", fake)
    want = "error: /odom: published as geometry_msgs/PoseStamped; gaplan_node uses nav_msgs/Odometry"
    if bad.returncode != 2 or bad.stderr.strip().splitlines() != [want]:
        fail(f"bad topic type: exit {bad.returncode}, stderr {bad.stderr!r}; wanted {want!r}")
    print("ok: bad parameters and a topic of another type stop the node with one error line, exit 2")

    # The node plans with the footprint padded by what the loop lags (odometry every 20 ms,
    # a command applied until the next): 0.05 m at 1 m/s, as a real robot's would be.
    for k, v in {"controller_frequency": HZ, "global_frame": FRAME, "robot/radius": ROBOT_R + 0.05, "robot/sensor_range": SENSOR,
                 "robot/goal_tolerance": TOL, "planner/name": "ga", "planner/seed": 3}.items():
        master.setParam("/gaplan_node/" + k, v)

    rospy.init_node("gaplan_sim", disable_signals=True)
    got = {"cmd": [], "plan": [], "costmap": []}
    state = {"p": list(START), "v": (0.0, 0.0), "t0": None}
    sent = set()  # every position sent as odometry: a plan must start at one of them
    rospy.Subscriber("/cmd_vel", Twist, lambda m: (got["cmd"].append(m), state.__setitem__("v", (m.linear.x, m.linear.y))))
    rospy.Subscriber("/plan", Path, lambda m: got["plan"].append(m))
    rospy.Subscriber("/local_costmap", OccupancyGrid, lambda m: got["costmap"].append(m))
    odom_pub = rospy.Publisher("/odom", Odometry, queue_size=10)
    tf_pub = tf2_ros.TransformBroadcaster()
    obs_pub = rospy.Publisher("/obstacles", PointCloud2, queue_size=10)
    map_pub = rospy.Publisher("/map", OccupancyGrid, queue_size=1, latch=True)
    goal_pub = rospy.Publisher("/move_base_simple/goal", PoseStamped, queue_size=1, latch=True)

    grid = OccupancyGrid()
    grid.header.frame_id = FRAME
    grid.info.resolution, grid.info.width, grid.info.height = RES, W, H
    grid.info.origin.orientation.w = 1.0
    grid.data = [100 if row < WALL_ROWS else 0 for row in range(H) for _ in range(W)]
    map_pub.publish(grid)

    node_log = open(os.path.join(tmp, "node.log"), "w")
    start([NODE], env, stdout=node_log, stderr=subprocess.STDOUT)
    deadline = time.time() + 15
    while time.time() < deadline and (odom_pub.get_num_connections() == 0 or goal_pub.get_num_connections() == 0
                                      or obs_pub.get_num_connections() == 0 or map_pub.get_num_connections() == 0):
        time.sleep(0.05)
    if odom_pub.get_num_connections() == 0:
        fail("gaplan_node did not subscribe to /odom")

    def odom_msg():
        m = Odometry()
        m.header.stamp = rospy.Time.now()
        m.header.frame_id, m.child_frame_id = FRAME, "base_link"
        m.pose.pose.position.x, m.pose.pose.position.y = state["p"]
        sent.add(tuple(state["p"]))
        m.pose.pose.orientation.z, m.pose.pose.orientation.w = math.sin(YAW / 2), math.cos(YAW / 2)
        m.twist.twist.linear.x, m.twist.twist.linear.y = state["v"]
        # The pose the node plans from: tf odom -> base_link, the same as the odometry's.
        t = TransformStamped()
        t.header = m.header
        t.child_frame_id = m.child_frame_id
        t.transform.translation.x, t.transform.translation.y = state["p"]
        t.transform.rotation = m.pose.pose.orientation
        tf_pub.sendTransform(t)
        return m

    def discs_at(t):
        return [(x + vx * t, y + vy * t, vx, vy, r) for x, y, vx, vy, r in DISCS]

    def cloud(t):
        c = PointCloud2()
        c.header.stamp = rospy.Time.now()
        c.header.frame_id = FRAME
        c.height, c.width = 1, len(DISCS)
        c.fields = [PointField(name=n, offset=4 * i, datatype=PointField.FLOAT32, count=1)
                    for i, n in enumerate(["x", "y", "vx", "vy", "radius"])]
        c.point_step, c.row_step = 20, 20 * len(DISCS)
        c.data = b"".join(struct.pack("<5f", *d) for d in discs_at(t))
        return c

    odom_pub.publish(odom_msg())
    goal = PoseStamped()
    goal.header.frame_id = FRAME
    goal.pose.position.x, goal.pose.position.y = GOAL
    goal.pose.orientation.w = 1.0
    goal_pub.publish(goal)

    dt, t, tick = 0.02, 0.0, 0
    min_clear = math.inf
    reached = False
    last = time.monotonic()
    wall_start = time.monotonic()
    while time.monotonic() - wall_start < 60:
        time.sleep(max(0.0, last + dt - time.monotonic()))
        now = time.monotonic()
        h, last = now - last, now
        vx, vy = state["v"]  # in the robot's frame: back into the world by its yaw
        c, s = math.cos(YAW), math.sin(YAW)
        state["p"][0] += (c * vx - s * vy) * h
        state["p"][1] += (s * vx + c * vy) * h
        if got["cmd"]:
            t += h  # obstacles start moving with the first command
        p = state["p"]
        for x, y, _, _, r in discs_at(t):
            min_clear = min(min_clear, math.hypot(p[0] - x, p[1] - y) - r - ROBOT_R)
        min_clear = min(min_clear, wall_distance(p) - ROBOT_R)
        odom_pub.publish(odom_msg())
        if tick % 5 == 0:
            obs_pub.publish(cloud(t))
        tick += 1
        if math.hypot(p[0] - GOAL[0], p[1] - GOAL[1]) <= TOL + 1e-9 and got["cmd"] and got["cmd"][-1].linear.x == 0 \
                and got["cmd"][-1].linear.y == 0:
            reached = True
            break
    print(f"robot at [{state['p'][0]:.3f}, {state['p'][1]:.3f}] after {t:.1f} s; min clearance {min_clear:.3f} m; "
          f"{len(got['cmd'])} cmd_vel, {len(got['plan'])} plan, {len(got['costmap'])} local_costmap messages")
    if not reached:
        fail("the robot did not reach the goal within 60 s")
    if not min_clear > 0:
        fail(f"contact: min clearance {min_clear:.3f} m")

    # Every message well-formed.
    step = MAX_SPEED * TIME_STEP
    if len(got["cmd"]) < 20 or len(got["plan"]) < 20 or len(got["costmap"]) < 20:
        fail("too few messages")
    for m in got["cmd"]:
        v = (m.linear.x, m.linear.y, m.linear.z, m.angular.x, m.angular.y, m.angular.z)
        if not all(math.isfinite(x) for x in v) or math.hypot(v[0], v[1]) > MAX_SPEED * (1 + 1e-9) or any(v[2:]):
            fail(f"bad cmd_vel {v}")
    prev = None
    for m in got["plan"]:
        pts = [(q.pose.position.x, q.pose.position.y) for q in m.poses]
        if m.header.frame_id != FRAME or not pts or not all(math.isfinite(x) for q in pts for x in q):
            fail(f"bad plan header or points: {m.header.frame_id!r}, {pts[:3]}")
        if any(math.dist(a, b) > step * (1 + 1e-6) for a, b in zip(pts, pts[1:])):
            fail("plan points more than one step apart")
        # Exactly where an odometry message put the robot (no timing in this check).
        if pts[0] not in sent:
            fail(f"plan starts at {pts[0]}, where no odometry put the robot")
        if prev is not None and m.header.stamp < prev:
            fail("plan stamps go back")
        prev = m.header.stamp
    for m in got["costmap"]:
        i = m.info
        if m.header.frame_id != FRAME or not i.resolution > 0 or len(m.data) != i.width * i.height or i.width == 0:
            fail(f"bad local_costmap: {m.header.frame_id!r} {i.width} x {i.height}, {len(m.data)} cells")
        if not all(0 <= v <= 100 for v in m.data):
            fail("local_costmap values outside 0..100")
    print("ok: reached the goal without contact; every cmd_vel, plan and local_costmap well-formed")


if __name__ == "__main__":
    run_test(main)
