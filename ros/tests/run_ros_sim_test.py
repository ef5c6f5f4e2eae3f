#!/usr/bin/env python3
"""gaplan_sim_node and gaplan_node end to end (issue 26, items 1 and 3), against a real ROS
master, under simulated time: the simulator plays a scenario made by `gaplan gen` as a
unicycle with a laser; gaplan_node sees only the laser (no obstacle cloud), the static map
and tf, and gets its goal through the move_base action, in map, with map -> odom offset
by (1.5 m, -0.7 m, 0.4 rad).
Cases (one a ctest, each its own master):
  clutter  a BARN-like clutter world (suite clutter, fill15): 0 contacts
  crowd    an ETH crowd window (suite crowds, biwi_eth): at most one contact more than
           `gaplan run` gets on the same file (its sensing: the laser)
  rooms    rooms with 12 moving discs (suite rooms, row 12): 0 contacts
  frames   an empty world, the goal 4 m off at an angle: the robot comes to rest at the
           goal in map, and its odometry, through the offset, says the same
Each: the action ends SUCCEEDED, the simulator's result JSON says reached, every cmd_vel
has linear.y 0 and angular.z is used.
Usage: run_ros_sim_test.py CASE GAPLAN_SIM_NODE GAPLAN_NODE GAPLAN. Exit 77 (skip) without ROS."""
import json
import math
import os
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from rosproc import run_test, start, start_master, temp_dir  # noqa: E402

SKIP = 77
try:
    import actionlib
    import rospy
    from actionlib_msgs.msg import GoalStatus
    from geometry_msgs.msg import PoseStamped, Twist
    from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal
    from nav_msgs.msg import Odometry
except ImportError as e:
    print(f"SKIP: ROS 1 Python packages missing ({e}); scripts/setup.sh installs them")
    sys.exit(SKIP)

CASE, SIM, NODE, GAPLAN = sys.argv[1:5]
OFFSET = (1.5, -0.7, 0.4)  # map -> odom
# Simulated seconds per wall second: the 2 shared cores keep up with the planner's cycle
# budget (wall time) at this pace. The rooms' GA replans take up to 400 ms in gaplan run
# (no deadline); cut to 0.3 of a 50 ms cycle at 1.5x, 1 run in 5 touched a disc and 1 in 5
# got stuck, so there it gets 0.8 of the cycle; at the wall's pace it then failed in one
# of three full ctest runs (4 of 4 alone passed), so it runs at 0.7x. Since 0945f29 (an escape
# arc no longer scored through a wall) gaplan run arrives there in 326 steps, its replans
# under 20 ms; the pace and budget are kept.
RATE = {"clutter": 1.5, "crowd": 3.0, "rooms": 0.7, "frames": 2.0}[CASE]


def fail(msg):
    raise AssertionError(msg)


def make_scenario(tmp):
    """The case's scenario file (made by gaplan gen, as a suite makes it)."""
    path = os.path.join(tmp, f"{CASE}.json")
    gen = {"clutter": ["--suite", "clutter", "--row", "fill15", "--max-steps", "400"],
           "crowd": ["--suite", "crowds", "--scene", "biwi_eth"],
           "rooms": ["--suite", "rooms", "--row", "12", "--max-steps", "500"],
           "frames": ["--suite", "clutter", "--row", "fill15", "--max-steps", "300"]}[CASE]
    subprocess.run([GAPLAN, "gen", *gen, "--robot", "unicycle", "--sensing", "laser", "-o", path],
                   check=True, stdout=subprocess.DEVNULL)
    if CASE == "frames":
        # The clutter world's robot in an empty one: the map and the obstacles go.
        with open(path) as f:
            s = json.load(f)
        s.pop("static_map", None)
        s["obstacles"] = []
        s["world"]["min"], s["world"]["max"] = [-5.0, -5.0], [10.0, 10.0]
        s["robot"]["start"], s["robot"]["goal"] = [0.0, 0.0], [3.2, 2.4]
        s["robot"]["goal_tolerance"] = 0.1
        with open(path, "w") as f:
            json.dump(s, f)
    with open(path) as f:
        return path, json.load(f)


def node_params(s):
    """gaplan_node's parameters from the scenario: its robot, cycle and planner."""
    r = s["robot"]
    budget = 0.8 if CASE == "rooms" else 0.3
    p = {"controller_frequency": 1.0 / s["time_step"], "input_timeout": 0.5, "cycle_budget": budget,
         "global_frame": "map", "planner/name": s["planner"]["name"],
         "planner/seed": str(s["planner"]["seed"]), "scan/range_noise": s["sensing"]["range_noise"]}
    for k in ("model", "max_speed", "radius", "sensor_range", "goal_tolerance", "max_angular_speed",
              "max_accel", "max_angular_accel"):
        if k in r:
            p["robot/" + k] = r[k]
    return p


def main():
    tmp = temp_dir("ros-sim-")
    path, s = make_scenario(tmp)
    ref = None
    if CASE == "crowd":
        out = subprocess.run([GAPLAN, "run", path, "--json", "--quiet"], check=True, capture_output=True, text=True)
        ref = json.loads(out.stdout)
        print(f"gaplan run --json (laser sensing): reached {ref['reached']}, {ref['collisions']} contacts, "
              f"{ref['steps']} steps")
    result = os.path.join(tmp, "result.json")
    env, master, _ = start_master()
    master.setParam("/use_sim_time", True)
    for k, v in node_params(s).items():
        master.setParam("/gaplan_node/" + k, v)
    for k, v in {"scenario": path, "result": result, "map_to_odom/x": OFFSET[0], "map_to_odom/y": OFFSET[1],
                 "map_to_odom/yaw": OFFSET[2], "rate": RATE}.items():
        master.setParam("/gaplan_sim_node/" + k, v)
    if CASE == "frames":
        # A bad parameter: one error line naming it, exit 2, before anything is published.
        bad = subprocess.run([SIM, "__name:=bad_sim", "_rate:=-1"], env=env, capture_output=True, text=True, timeout=20)
        lines = [line for line in (bad.stdout + bad.stderr).splitlines() if line.strip()]
        if bad.returncode != 2 or lines != ["error: /bad_sim/rate: must be in (0, 100] (got -1)"]:
            fail(f"gaplan_sim_node _rate:=-1: exit {bad.returncode}, output {lines}")
        print("ok: a bad parameter is one error line and exit 2")
    sim_log = open(os.path.join(tmp, "sim.log"), "w+")
    node_log = open(os.path.join(tmp, "node.log"), "w+")
    sim = start([SIM], env, stdout=sim_log, stderr=subprocess.STDOUT)
    start([NODE], env, stdout=node_log, stderr=subprocess.STDOUT)

    def logs():
        out = ""
        for name, f in (("sim", sim_log), ("node", node_log)):
            f.flush()
            f.seek(0)
            out += f"--- {name}\n" + f.read()[-2500:]
        return out

    rospy.init_node("gaplan_test", disable_signals=True)  # on /clock (use_sim_time)
    cmds, odoms = [], []
    rospy.Subscriber("/cmd_vel", Twist, cmds.append)
    rospy.Subscriber("/odom", Odometry, odoms.append)
    client = actionlib.SimpleActionClient("move_base", MoveBaseAction)
    wall0 = time.monotonic()
    if not client.wait_for_server(rospy.Duration(20)):
        fail(f"no move_base action server\n{logs()}")
    goal = s["robot"]["goal"]
    g = PoseStamped()
    g.header.frame_id = "map"
    g.header.stamp = rospy.Time.now()
    g.pose.position.x, g.pose.position.y = goal
    g.pose.orientation.w = 1.0
    client.send_goal(MoveBaseGoal(target_pose=g))
    budget = s["max_steps"] * s["time_step"] / RATE + 20  # wall s
    end = time.monotonic() + budget
    while time.monotonic() < end and client.get_state() in (GoalStatus.PENDING, GoalStatus.ACTIVE):
        time.sleep(0.05)
    state = client.get_state()
    try:
        code = sim.wait(timeout=20)
    except subprocess.TimeoutExpired:
        fail(f"gaplan_sim_node did not exit after the episode\n{logs()}")
    if code != 0 or not os.path.exists(result):
        fail(f"gaplan_sim_node exit {code}, result written: {os.path.exists(result)}\n{logs()}")
    with open(result) as f:
        r = json.load(f)
    turns = max((abs(c.angular.z) for c in cmds), default=0.0)
    lateral = sum(1 for c in cmds if c.linear.y != 0)
    fx, fy = r["final_position"]
    print(f"{CASE}: action state {state}; result: reached {r['reached']} in {r['steps']} steps "
          f"({r['steps'] * s['time_step']:.2f} s simulated, {time.monotonic() - wall0:.1f} s wall), "
          f"{r['collisions']} contacts ({r['collisions_moving']} moving, {r['collisions_static']} static), "
          f"min clearance {r['min_clearance']}, at [{fx:.3f}, {fy:.3f}] (goal {goal}); {len(cmds)} cmd_vel, "
          f"largest |angular.z| {turns:.2f}, {lateral} with linear.y != 0")
    if state != GoalStatus.SUCCEEDED:
        fail(f"action state {state}, not SUCCEEDED ({client.get_goal_status_text()})\n{logs()}")
    if not r["reached"]:
        fail(f"the simulator says the goal was not reached\n{logs()}")
    if lateral or turns < 0.1:
        fail("a unicycle's commands must be (v, 0, w) with w used")
    if CASE in ("clutter", "rooms") and r["collisions"] != 0:
        fail(f"{r['collisions']} contacts, want 0")
    if CASE == "crowd" and r["collisions"] > ref["collisions"] + 1:
        fail(f"{r['collisions']} contacts; gaplan run on the same file has {ref['collisions']}")
    # Frames: where odometry says the robot is, through map -> odom, is where the simulator
    # has it in map, at the goal.
    o = odoms[-1].pose.pose
    yaw = OFFSET[2]
    mx = OFFSET[0] + math.cos(yaw) * o.position.x - math.sin(yaw) * o.position.y
    my = OFFSET[1] + math.sin(yaw) * o.position.x + math.cos(yaw) * o.position.y
    if math.dist((mx, my), (fx, fy)) > 1e-6:
        fail(f"odometry [{o.position.x}, {o.position.y}] is [{mx}, {my}] in map; the simulator has [{fx}, {fy}]")
    tol = s["robot"].get("goal_tolerance", 0.5 * s["robot"]["max_speed"] * s["time_step"])
    if math.dist((fx, fy), goal) > tol + 1e-9:
        fail(f"at rest {math.dist((fx, fy), goal):.3f} m from the goal, tolerance {tol}")
    print(f"ok: {CASE}")


if __name__ == "__main__":
    run_test(main)
