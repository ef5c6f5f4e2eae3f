#!/usr/bin/env python3
"""gaplan_node as a navigation stack uses it (issue 26, item 2), against a real ROS
master: this script is the robot (fakebase.py: a kinematic base that integrates
cmd_vel and publishes odometry and tf, with map -> odom a static transform).
Cases (one a ctest, each its own master):
  frames  a holonomic robot, map -> odom offset by (1.5 m, -0.7 m, 0.4 rad), a goal in
          map on move_base_simple/goal: reached at the right place in map, along the
          straight line (a wrong frame turns every command); plans in map, each pose
          stamped one cycle after the one before.
  action  a unicycle through the move_base action, its goal in map under the same
          offset: a goal canceled is PREEMPTED and the robot stops (zeros, then
          silence); the next one ends SUCCEEDED at the right place, with feedback.
          Every cmd_vel has linear.y 0, angular.z used, within max_speed,
          max_angular_speed, max_accel and max_angular_accel.
  stale   nothing published without a goal; with odometry (and tf) stopped, cmd_vel
          goes to zero within input_timeout + one cycle, then falls silent; it drives
          again when odometry comes back.
  simtime use_sim_time with this script's /clock at half the wall's pace: the loop runs
          at controller_frequency of that clock (5 commands a wall second, not 10),
          and not at all while the clock stands still.
Usage: run_ros_nav_test.py CASE GAPLAN_NODE. Exit 77 (skip) without ROS."""
import math
import os
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from rosproc import run_test, start, start_master  # noqa: E402

SKIP = 77
try:
    import actionlib
    import rospy
    from actionlib_msgs.msg import GoalStatus
    from geometry_msgs.msg import PoseStamped
    from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal
    from nav_msgs.msg import Path

    from fakebase import FakeBase
except ImportError as e:
    print(f"SKIP: ROS 1 Python packages missing ({e}); scripts/setup.sh installs them")
    sys.exit(SKIP)

CASE, NODE = sys.argv[1], sys.argv[2]
HZ = 10.0
DT = 1.0 / HZ
OFFSET = (1.5, -0.7, 0.4)  # map -> odom
TIMEOUT = 0.5  # ~input_timeout
EPS = 1e-6


def fail(msg):
    raise AssertionError(msg)


def pose(frame, x, y):
    p = PoseStamped()
    p.header.frame_id = frame
    p.header.stamp = rospy.Time.now()
    p.pose.position.x, p.pose.position.y = x, y
    p.pose.orientation.w = 1.0
    return p


def setup(params, model, yaw=0.0, sim_time=False):
    env, master, tmp = start_master()
    if sim_time:
        master.setParam("/use_sim_time", True)
    base_params = {"controller_frequency": HZ, "input_timeout": TIMEOUT, "robot/radius": 0.2,
                   "robot/sensor_range": 3.0, "planner/name": "ga", "planner/seed": 3}
    for k, v in {**base_params, **params}.items():
        master.setParam("/gaplan_node/" + k, v)
    rospy.init_node("gaplan_test", disable_signals=True)
    base = FakeBase(model, yaw=yaw, map_to_odom=OFFSET)
    plans = []
    rospy.Subscriber("/plan", Path, lambda m: plans.append((rospy.get_time(), m)))
    log = open(os.path.join(tmp, "node.log"), "w+")
    node = start([NODE], env, stdout=log, stderr=subprocess.STDOUT)
    connected = lambda: base.odom_pub.get_num_connections() > 0 and base.cmd_sub.get_num_connections() > 0
    ok = wait_wall(15, connected) if sim_time else base.run(15, until=connected)
    if not ok:
        fail("gaplan_node did not connect to /odom and /cmd_vel")
    return base, plans, log, node


def wait_wall(seconds, until):
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        if until():
            return True
        time.sleep(0.05)
    return False


def node_log(log):
    log.flush()
    log.seek(0)
    return log.read()[-3000:]


def check_plans(plans):
    if len(plans) < 10:
        fail(f"{len(plans)} plans")
    for _, m in plans:
        if m.header.frame_id != "map" or not m.poses:
            fail(f"plan in {m.header.frame_id!r} with {len(m.poses)} poses")
        t0 = m.poses[0].header.stamp
        for k, p in enumerate(m.poses):
            if p.header.frame_id != "map" or abs((p.header.stamp - t0).to_sec() - k * DT) > 1e-6:
                fail(f"plan pose {k} stamped {(p.header.stamp - t0).to_sec()} s after the first")


def case_frames():
    tol = 0.1
    base, plans, log, _ = setup({"robot/goal_tolerance": tol}, "holonomic", yaw=0.3)
    start_map = base.in_map()[:2]
    goal = (5.5, 1.8)
    goal_pub = rospy.Publisher("/move_base_simple/goal", PoseStamped, queue_size=1, latch=True)
    goal_pub.publish(pose("map", *goal))
    worst = [0.0]
    ux, uy = goal[0] - start_map[0], goal[1] - start_map[1]
    length = math.hypot(ux, uy)

    def arrived():
        x, y, _ = base.in_map()
        worst[0] = max(worst[0], abs((x - start_map[0]) * uy - (y - start_map[1]) * ux) / length)
        cmds = base.cmds
        return math.dist((x, y), goal) <= tol + EPS and cmds and cmds[-1][1].linear.x == 0 and \
            cmds[-1][1].linear.y == 0
    if not base.run(25, until=arrived):
        fail(f"not reached: robot at {base.in_map()[:2]} in map, goal {goal}\n{node_log(log)}")
    base.run(0.5)
    x, y, _ = base.in_map()
    print(f"robot at [{x:.3f}, {y:.3f}] in map (goal {list(goal)}, odom [{base.x:.3f}, {base.y:.3f}]); "
          f"off the straight line by {worst[0]:.3f} m at most; {len(base.cmds)} cmd_vel, {len(plans)} plans")
    if math.dist((x, y), goal) > tol + 0.05:
        fail("the robot came to rest away from the goal")
    if worst[0] > 0.3:
        fail("the robot left the straight line: its commands are turned")
    for _, m in base.cmds:
        if m.angular.z != 0 or math.hypot(m.linear.x, m.linear.y) > 1.0 + EPS:
            fail(f"bad holonomic cmd_vel {m}")
    check_plans(plans)
    print("ok: a goal in map reached at its place in map, through map -> odom (1.5, -0.7, 0.4 rad)")


def case_action():
    lim = {"robot/max_speed": 0.8, "robot/max_angular_speed": 1.5, "robot/max_accel": 1.0,
           "robot/max_angular_accel": 3.0}
    tol = 0.15
    base, plans, log, _ = setup({**lim, "robot/model": "unicycle", "robot/goal_tolerance": tol}, "unicycle")
    client = actionlib.SimpleActionClient("move_base", MoveBaseAction)
    if not client.wait_for_server(rospy.Duration(10)):
        fail("no move_base action server")
    # A goal behind, canceled after 1.5 s: PREEMPTED, and the robot stops.
    client.send_goal(MoveBaseGoal(target_pose=pose("map", -4.0, -0.7)))
    base.run(1.5)
    moving = [c for _, c in base.cmds if c.linear.x != 0 or c.angular.z != 0]
    if not moving:
        fail(f"no motion towards the first goal\n{node_log(log)}")
    client.cancel_goal()
    t_cancel = rospy.get_time()
    base.run(2.0)
    if client.get_state() != GoalStatus.PREEMPTED:
        fail(f"canceled goal in state {client.get_state()}, not PREEMPTED")
    after = [(t, c) for t, c in base.cmds if t > t_cancel]
    zeros = [t for t, c in after if c.linear.x == 0 and c.angular.z == 0]
    # The cancel is taken at the next cycle: a motion command may still come before it.
    if not zeros or zeros[0] > t_cancel + DT + 0.1 or any(
            c.linear.x != 0 or c.angular.z != 0 for t, c in after if t > zeros[0]):
        fail(f"not stopped within a cycle of the cancel: {[(round(t - t_cancel, 3), c.linear.x) for t, c in after]}")
    if after[-1][0] > rospy.get_time() - 1.0:
        fail("cmd_vel still sent 1 s after the cancel: no silence")
    print(f"ok: a canceled goal is PREEMPTED; the robot stops ({len(zeros)} zero commands, the first "
          f"{zeros[0] - t_cancel:.3f} s after the cancel), then silence")

    feedback = []
    goal = (2.5, 2.3)
    client.send_goal(MoveBaseGoal(target_pose=pose("map", *goal)), feedback_cb=feedback.append)
    t_goal = rospy.get_time()
    if not base.run(25, until=lambda: client.get_state() not in (GoalStatus.PENDING, GoalStatus.ACTIVE)):
        fail(f"the action did not end: robot at {base.in_map()}\n{node_log(log)}")
    state = client.get_state()
    base.run(0.5)
    x, y, yaw = base.in_map()
    print(f"action state {state} after {rospy.get_time() - t_goal:.1f} s, robot at [{x:.3f}, {y:.3f}] in map "
          f"(goal {list(goal)}), {len(feedback)} feedback, {len(base.cmds)} cmd_vel")
    if state != GoalStatus.SUCCEEDED:
        fail(f"action state {state}, not SUCCEEDED ({client.get_goal_status_text()})\n{node_log(log)}")
    if math.dist((x, y), goal) > tol + 0.05:
        fail("SUCCEEDED away from the goal")
    if not feedback or feedback[-1].base_position.header.frame_id != "map":
        fail("no feedback in map")
    fb = feedback[-1].base_position.pose.position
    if math.dist((fb.x, fb.y), goal) > tol + 0.2:
        fail(f"the last feedback [{fb.x}, {fb.y}] is not near the goal")

    # The unicycle's command: (v, w), within its limits.
    cmds = base.cmds
    wmax = max(abs(c.angular.z) for _, c in cmds)
    for _, c in cmds:
        if c.linear.y != 0 or c.linear.z != 0 or c.angular.x != 0 or c.angular.y != 0:
            fail(f"cmd_vel with more than (v, w): {c}")
        if abs(c.linear.x) > lim["robot/max_speed"] + EPS or abs(c.angular.z) > lim["robot/max_angular_speed"] + EPS:
            fail(f"cmd_vel beyond the speed limits: {c}")
    # From the velocity the base reports (the last command, held): within the accelerations.
    # A stop (all zero) is not limited.
    for (t0, a), (t1, b) in zip(cmds, cmds[1:]):
        if t1 - t0 > 1.5 * DT or all(v == 0 for v in (b.linear.x, b.angular.z)):
            continue
        if abs(b.linear.x - a.linear.x) > lim["robot/max_accel"] * DT + EPS or \
                abs(b.angular.z - a.angular.z) > lim["robot/max_angular_accel"] * DT + EPS:
            fail(f"acceleration beyond the limits: ({a.linear.x}, {a.angular.z}) -> ({b.linear.x}, {b.angular.z})")
    if wmax < 0.3:
        fail(f"angular.z at most {wmax}: the unicycle did not turn")
    check_plans(plans)
    print(f"ok: SUCCEEDED at the goal in map; every cmd_vel (v, 0, w) within the limits, |w| up to {wmax:.2f}")


def case_stale():
    base, plans, log, _ = setup({"robot/goal_tolerance": 0.1}, "holonomic")
    base.run(1.5)
    if base.cmds or plans:
        fail(f"published without a goal: {len(base.cmds)} cmd_vel, {len(plans)} plans")
    print("ok: nothing published without a goal (1.5 s)")
    goal_pub = rospy.Publisher("/move_base_simple/goal", PoseStamped, queue_size=1, latch=True)
    goal_pub.publish(pose("map", 30.0, -0.7))
    if not base.run(10, until=lambda: sum(1 for _, c in base.cmds if c.linear.x != 0) >= 5):
        fail(f"not moving\n{node_log(log)}")
    base.publishing = False  # odometry and tf stop; the base still drives what it is told
    last = base.last_stamp
    n_before = len(base.cmds)
    base.run(2.5)
    after = base.cmds[n_before:]
    zeros = [t for t, c in after if c.linear.x == 0 and c.linear.y == 0]
    if not zeros:
        fail(f"no zero command after odometry stopped\n{node_log(log)}")
    first = zeros[0] - last
    print(f"first zero command {first:.3f} s after the last odometry (input_timeout {TIMEOUT} s, cycle {DT} s); "
          f"{len(zeros)} zeros, the last {rospy.get_time() - after[-1][0]:.2f} s before the end")
    # A cycle at most after the input turned stale, and what the transport takes (0.1 s).
    if first > TIMEOUT + DT + 0.1:
        fail("the stop came later than input_timeout + one cycle")
    if any(c.linear.x != 0 or c.linear.y != 0 for t, c in after if t >= zeros[0]):
        fail("a motion command after the first zero")
    if any(t > last + TIMEOUT + DT + 0.1 for t, c in after if c.linear.x != 0 or c.linear.y != 0):
        fail("motion commands after input_timeout + one cycle")
    if rospy.get_time() - after[-1][0] < 1.5:
        fail("cmd_vel not silent 1.5 s after the stop")
    print("ok: stale odometry stops the robot within input_timeout + one cycle, then silence")
    base.publishing = True
    n_before = len(base.cmds)
    if not base.run(5, until=lambda: any(c.linear.x != 0 for _, c in base.cmds[n_before:])):
        fail("not driving again once odometry is back")
    print("ok: it drives again when odometry is back")


def case_simtime():
    from rosgraph_msgs.msg import Clock
    clock_pub = rospy.Publisher("/clock", Clock, queue_size=10)
    sim = [100.0]  # s of simulated time

    def tick():
        clock_pub.publish(Clock(clock=rospy.Time.from_sec(sim[0])))

    # The master's /use_sim_time is set before this process and the node start: both
    # then read time from /clock, which this loop publishes (paced by the wall clock).
    base, _, log, _ = setup({"robot/goal_tolerance": 0.1}, "holonomic", sim_time=True)

    def drive(wall_seconds, pace):
        end = time.monotonic() + wall_seconds
        last = time.monotonic()
        while time.monotonic() < end:
            time.sleep(0.02)
            now = time.monotonic()
            h = (now - last) * pace
            last = now
            sim[0] += h
            tick()
            base.step(h, sim[0], stamp=rospy.Time.from_sec(sim[0]))

    drive(1.0, 0.5)
    goal_pub = rospy.Publisher("/move_base_simple/goal", PoseStamped, queue_size=1, latch=True)
    goal = pose("map", 30.0, -0.7)
    goal.header.stamp = rospy.Time.from_sec(sim[0])
    goal_pub.publish(goal)
    drive(1.0, 0.5)
    if not base.cmds:
        fail(f"no cmd_vel under simulated time\n{node_log(log)}")
    n0, s0 = len(base.cmds), sim[0]
    drive(4.0, 0.5)
    n = len(base.cmds) - n0
    print(f"{n} cmd_vel in 4 s of wall time, {sim[0] - s0:.2f} s of /clock (controller_frequency {HZ} Hz)")
    if not 0.7 * HZ * (sim[0] - s0) <= n <= 1.3 * HZ * (sim[0] - s0):
        fail(f"{n} commands: the loop does not follow /clock")
    n0 = len(base.cmds)
    drive(1.5, 0.0)  # the clock stands still (still published)
    n = len(base.cmds) - n0
    print(f"{n} cmd_vel in 1.5 s of wall time while /clock stood still")
    if n > 1:
        fail("the loop runs without the clock")
    print("ok: the loop runs on ROS time: use_sim_time and /clock are followed")


def main():
    {"frames": case_frames, "action": case_action, "stale": case_stale, "simtime": case_simtime}[CASE]()


if __name__ == "__main__":
    run_test(main)
