"""A unicycle driven through a recorded crowd by Planner.plan from a user's own simulator
(issue 26, item 7): this file integrates (v, w), ray-casts the laser with numpy, and
counts contacts itself; the library sees only the Robot, the scan and the goal."""
import math

import numpy as np
import pytest

import gaplan

# The crowds suite's unicycle (a TurtleBot-like base: 2 rad/s, 1 m/s^2, 5 rad/s^2) and the
# bench's laser (720 beams round, 1 cm noise, to the sensor range): src/suite/crowds.cpp,
# src/suite/bench.cpp.
LIMITS = dict(max_angular_speed=2.0, max_accel=1.0, max_angular_accel=5.0)
BEAMS, RANGE_NOISE = 720, 0.01
SUBSTEPS = 32  # contact checks per cycle, along the arc and the walkers' lines


class Crowd:
    """The window's walkers: each exists between its first and last track point (one point:
    at that instant) and walks straight between them (the scenario format's interpolation)."""

    def __init__(self, obstacles):
        self.tracks = [np.asarray(o["track"], dtype=float) for o in obstacles]
        self.radii = np.array([o["radius"] for o in obstacles])

    def at(self, t):
        """(centres (m, 2), radii (m,), indices (m,)) of the walkers present at t."""
        idx = [i for i, tr in enumerate(self.tracks) if tr[0, 0] <= t <= tr[-1, 0]]
        c = np.array([[np.interp(t, self.tracks[i][:, 0], self.tracks[i][:, 1]),
                       np.interp(t, self.tracks[i][:, 0], self.tracks[i][:, 2])] for i in idx])
        return c.reshape(-1, 2), self.radii[idx], np.array(idx, dtype=int)


def cast(origin, heading, centres, radii, max_range, rng):
    """The ranges of BEAMS beams round from the robot's heading against discs, inf where
    nothing lies within max_range, with Gaussian noise on every return."""
    angles = heading - math.pi + np.arange(BEAMS) * (2 * math.pi / BEAMS)
    u = np.stack([np.cos(angles), np.sin(angles)], axis=1)  # (B, 2)
    r = np.full(BEAMS, np.inf)
    if len(centres):
        m = origin - centres  # (N, 2)
        b = u @ m.T  # (B, N): m . u
        c = np.einsum("ij,ij->i", m, m) - radii ** 2  # (N,)
        disc = b * b - c
        ahead = (disc >= 0) & (b < 0)
        t = np.where(ahead, -b - np.sqrt(np.where(ahead, disc, 0.0)), np.inf)
        t = np.where(c <= 0, 0.0, t)  # inside a disc: met at once
        r = np.maximum(t.min(axis=1), 0.0)
    hit = r <= max_range
    r[hit] = np.maximum(r[hit] + rng.normal(0.0, RANGE_NOISE, hit.sum()), 0.0)
    r[~hit] = np.inf
    return r


def arc(x, y, h, v, w, s):
    """The unicycle's pose after s seconds of (v, w): the exact arc."""
    if abs(w) < 1e-9:
        return x + v * s * math.cos(h), y + v * s * math.sin(h), h
    return (x + v / w * (math.sin(h + w * s) - math.sin(h)),
            y - v / w * (math.cos(h + w * s) - math.cos(h)), h + w * s)


def drive(scene, t0, t1, seed):
    """One episode; returns what a user would report of it."""
    s = gaplan.crowd_window(scene, t0, t1)
    rs, dt = s["robot"], s["time_step"]
    start, goal = np.array(rs["start"]), np.array(rs["goal"])
    heading = math.atan2(goal[1] - start[1], goal[0] - start[0])  # as a scenario's default
    robot = gaplan.Robot("unicycle", radius=rs["radius"], max_speed=rs["max_speed"],
                         sensor_range=rs["sensor_range"], goal_tolerance=rs["goal_tolerance"],
                         position=start, heading=heading, **LIMITS)
    laser = gaplan.LaserPerception(robot, dt, beams=BEAMS, angle_min=-math.pi,
                                   angle_increment=2 * math.pi / BEAMS, range_max=rs["sensor_range"],
                                   range_noise=RANGE_NOISE)
    planner = gaplan.Planner("ga", seed=seed)
    crowd = Crowd(s["obstacles"])
    rng = np.random.default_rng(seed)
    bounds = (tuple(s["world"]["min"]), tuple(s["world"]["max"]))
    x, y, h = float(start[0]), float(start[1]), heading
    touching = set()
    out = dict(reached=False, steps=0, contacts=0, min_clearance=math.inf, path=[(x, y)],
               commands=[], tracked=0)
    for k in range(s["max_steps"]):
        if math.hypot(x - goal[0], y - goal[1]) <= rs["goal_tolerance"]:
            out["reached"] = True
            break
        t = k * dt
        centres, radii, _ = crowd.at(t)
        laser.update(cast(np.array([x, y]), h, centres, radii, rs["sensor_range"], rng), robot, t)
        out["tracked"] = max(out["tracked"], len(laser.obstacles()["ids"]))
        plan = planner.plan(robot, goal, time_step=dt, bounds=bounds, perception=laser)
        v, w = plan["command"]
        assert abs(v) <= rs["max_speed"] + 1e-12 and abs(w) <= LIMITS["max_angular_speed"] + 1e-12
        out["commands"].append((v, w))
        for j in range(1, SUBSTEPS + 1):  # contacts along the step, as the walkers move on
            px, py, _ = arc(x, y, h, v, w, dt * j / SUBSTEPS)
            c, rad, idx = crowd.at(t + dt * j / SUBSTEPS)
            gap = np.hypot(c[:, 0] - px, c[:, 1] - py) - rad - rs["radius"] if len(c) else np.array([])
            if len(gap):
                out["min_clearance"] = min(out["min_clearance"], float(gap.min()))
            now = set(idx[gap < 0].tolist()) if len(gap) else set()
            out["contacts"] += len(now - touching)  # a contact counts once, when it begins
            touching = now
        x, y, h = arc(x, y, h, v, w, dt)
        assert bounds[0][0] <= x <= bounds[1][0] and bounds[0][1] <= y <= bounds[1][1]
        robot.position, robot.heading, robot.velocity = (x, y), h, (v, w)
        out["path"].append((x, y))
        out["steps"] = k + 1
    else:
        out["reached"] = math.hypot(x - goal[0], y - goal[1]) <= rs["goal_tolerance"]
    return out


# Windows where the library's own simulator (gaplan.run, the same robot and laser) reaches
# the goal without contact; see test_the_library_simulator_agrees.
WINDOWS = [("crowds_zara01", 100, 130), ("biwi_eth", 100, 130)]


@pytest.mark.parametrize("scene,t0,t1", WINDOWS)
def test_a_unicycle_crosses_the_crowd_from_its_own_loop(scene, t0, t1):
    a = drive(scene, t0, t1, seed=5)
    assert a["reached"], a["steps"]
    assert a["contacts"] == 0, a["min_clearance"]
    # The robot saw walkers and tracked them (the laser was used, not ignored).
    assert a["tracked"] >= 1
    # It turned: a unicycle's command uses w.
    assert any(abs(w) > 0.05 for _, w in a["commands"])
    # Same seed, same run: the planner's and the simulator's generators are seeded.
    b = drive(scene, t0, t1, seed=5)
    assert a["path"] == b["path"] and a["commands"] == b["commands"]


def test_the_library_simulator_agrees():
    # The same windows through gaplan.run with the same robot and laser: the reference a
    # Python loop is measured against.
    for scene, t0, t1 in WINDOWS:
        s = gaplan.crowd_window(scene, t0, t1)
        s["robot"].update(model="unicycle", **LIMITS)
        s["sensing"] = {"model": "laser", "beams": BEAMS, "range_noise": RANGE_NOISE,
                        "max_range": s["robot"]["sensor_range"], "seed": 5}
        r = gaplan.run(s, seed=5)
        assert r["reached"] and r["collisions"] == 0, (scene, r)


# A dense window (students003, 200-230 s: up to 18 walkers tracked at once) in which the
# library's own run touches walkers too, some of them walking into the robot. The two
# simulators ray-cast and integrate in different arithmetic, so one run's count is chaotic
# (single seeds differ by up to 3 either way); the bound is the end-to-end test's of the
# ROS node (issue 26), one contact more than gaplan.run with the same robot, laser and seed,
# on average over eight seeds. Measured (seeds 1 to 8): this loop 1, 3, 5, 4, 3, 4, 3, 3
# (26); gaplan.run 1, 1, 4, 1, 3, 4, 3, 2 (19).
def test_a_dense_crowd_costs_at_most_one_contact_more_than_the_library_simulator():
    scene, t0, t1 = "students003", 200, 230
    ours = theirs = 0
    for seed in range(1, 9):
        a = drive(scene, t0, t1, seed=seed)
        s = gaplan.crowd_window(scene, t0, t1)
        s["robot"].update(model="unicycle", **LIMITS)
        s["sensing"] = {"model": "laser", "beams": BEAMS, "range_noise": RANGE_NOISE,
                        "max_range": s["robot"]["sensor_range"], "seed": seed}
        r = gaplan.run(s, seed=seed)
        assert a["reached"] and r["reached"], seed
        ours += a["contacts"]
        theirs += r["collisions"]
    assert ours <= theirs + 8, (ours, theirs)
