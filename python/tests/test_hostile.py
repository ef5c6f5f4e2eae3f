"""Hostile input to the Python module (issue 14, item 5): threads, NaN/inf, huge and tiny
numbers, NUL in paths. Each attack must raise ValueError or work, never crash or hang."""
import json
import math
import os
import subprocess
import sys
import textwrap
import threading

import numpy as np
import pytest

import gaplan

# One problem per index: the robot starts on a different row, obstacles cross ahead.
def problem(k):
    y = 20.0 + (k % 60)
    return dict(robot=(10.0, y), goal=(90.0, y),
                positions=np.array([[14.0, y], [20.0, y + 2.0]]),
                velocities=np.array([[0.0, 0.0], [-1.0, 0.0]]), radii=np.array([1.0, 2.0]))


def run_threads(n, target):
    errors = []

    def wrapped(t):
        try:
            target(t)
        except BaseException as e:  # reported by the test, not lost in the thread
            errors.append(e)

    threads = [threading.Thread(target=wrapped, args=(t,)) for t in range(n)]
    for th in threads:
        th.start()
    for th in threads:
        th.join(timeout=300)
    assert not any(th.is_alive() for th in threads), "a thread hung"
    assert not errors, errors


def check_path(out, robot, step=1.0):
    path = out["path"]
    assert path.shape[1] == 2 and tuple(path[0]) == tuple(robot)
    assert np.all(np.isfinite(path))
    if len(path) > 1:
        assert np.all(np.linalg.norm(np.diff(path, axis=0), axis=1) <= step + 1e-9)


def test_threads_sharing_a_deterministic_planner_get_the_serial_answers():
    planner = gaplan.Planner("astar")
    serial = [planner.plan(**problem(k)) for k in range(200)]
    results = [None] * 200

    def work(t):
        for i in range(50):
            k = t * 50 + i
            results[k] = planner.plan(**problem(k))
            if i % 10 == 0:
                planner.local_map()  # reads the map another thread may be rebuilding

    run_threads(4, work)
    for k in range(200):
        assert np.array_equal(results[k]["path"], serial[k]["path"]), k
        assert results[k]["cost"] == serial[k]["cost"] and results[k]["ok"] == serial[k]["ok"]


def test_threads_sharing_one_ga_planner_do_not_crash():
    # The GA keeps runners-up between cycles (warm start): it segfaulted shared by threads.
    planner = gaplan.Planner("ga", params={"generations": 5}, seed=2)

    def work(t):
        for i in range(50):
            pr = problem(t * 50 + i)
            out = planner.plan(**pr)
            check_path(out, pr["robot"])
            if i % 17 == 0:
                planner.reset(i)

    run_threads(4, work)


def test_threads_with_their_own_planners_match_serial_runs():
    def runs():
        p = gaplan.Planner("ga", params={"generations": 5}, seed=4)
        return [p.plan(**problem(k)) for k in range(30)]

    serial = runs()
    results = [None] * 4

    def work(t):
        results[t] = runs()

    run_threads(4, work)
    for r in results:
        for a, b in zip(r, serial):
            assert np.array_equal(a["path"], b["path"]) and a["cost"] == b["cost"]


# Run in a fresh interpreter that has not imported numpy: the lazy numpy import inside
# a function-local static deadlocked four planning threads. The timeout turns a
# deadlock into a failure instead of a hung test run.
FRESH = textwrap.dedent("""
    import sys, threading
    assert "numpy" not in sys.modules
    import gaplan
    done = []
    def work(t):
        p = gaplan.Planner("ga", params={"generations": 3}, seed=t)
        for i in range(20):
            y = 20.0 + t + i
            out = p.plan([10.0, y], [90.0, y], [[14.0, y], [20.0, y + 2.0]], [[0, 0], [-1, 0]], [1.0, 2.0])
            assert out["path"].shape[1] == 2
        done.append(t)
    threads = [threading.Thread(target=work, args=(t,)) for t in range(4)]
    for th in threads: th.start()
    for th in threads: th.join()
    assert sorted(done) == [0, 1, 2, 3], done
    print("ok")
""")


def test_four_threads_without_numpy_imported_first_do_not_deadlock():
    # Before the fix the first attempt hung; a few make a rarer hang likelier to show.
    for attempt in range(3):
        try:
            r = subprocess.run([sys.executable, "-c", FRESH], capture_output=True, text=True, timeout=60)
        except subprocess.TimeoutExpired:
            pytest.fail(f"deadlock: four planning threads did not finish in 60 s (attempt {attempt})")
        assert r.returncode == 0, r.stderr
        assert r.stdout.strip() == "ok"


NAN, INF = float("nan"), float("inf")
BASE = dict(robot=(10.0, 50.0), goal=(90.0, 50.0), positions=[[20.0, 50.0]], velocities=[[0.0, 0.0]],
            radii=[1.0])


def with_(**changes):
    kw = dict(BASE)
    kw.update(changes)
    return kw


BAD = [
    # (what, keyword changes, the start of the message)
    ("robot nan", dict(robot=(NAN, 50.0)), "robot: must be finite"),
    ("robot inf", dict(robot=(10.0, INF)), "robot: must be finite"),
    ("robot 1e300", dict(robot=(1e300, 50.0)), "robot: |x| and |y| must be <= 1000000000"),
    ("robot outside", dict(robot=(-5.0, 50.0)), "robot: must be inside the bounds"),
    ("goal nan", dict(goal=(NAN, 50.0)), "goal: must be finite"),
    ("goal -inf", dict(goal=(90.0, -INF)), "goal: must be finite"),
    ("position nan", dict(positions=[[NAN, 50.0]]), "positions[0]: must be finite"),
    ("position 1e300", dict(positions=[[1e300, 50.0]]), "positions[0]: |x| and |y|"),
    ("velocity inf", dict(velocities=[[INF, 0.0]]), "velocities[0]: must be finite with a speed <= 1000000"),
    ("speed 2e6", dict(velocities=[[2e6, 0.0]]), "velocities[0]: must be finite with a speed <= 1000000"),
    ("radius nan", dict(radii=[NAN]), "radii[0]: must be finite"),
    ("radius inf", dict(radii=[INF]), "radii[0]: must be finite"),
    ("radius 0", dict(radii=[0.0]), "radii[0]: must be > 0"),
    ("max_speed nan", dict(max_speed=NAN), "max_speed: must be finite"),
    ("max_speed inf", dict(max_speed=INF), "max_speed: must be finite"),
    ("max_speed 1e-300", dict(max_speed=1e-300), "sensor_range: sensor_range / (max_speed x time_step)"),
    ("max_speed 2e6", dict(max_speed=2e6), "max_speed: must be > 0 and <= 1000000"),
    ("time_step nan", dict(time_step=NAN), "time_step: must be finite"),
    ("time_step inf", dict(time_step=INF), "time_step: must be finite"),
    ("time_step 0", dict(time_step=0.0), "time_step: must be > 0"),
    ("sensor_range nan", dict(sensor_range=NAN), "sensor_range: must be finite"),
    ("sensor_range inf", dict(sensor_range=INF), "sensor_range: must be finite"),
    ("sensor_range / step 501", dict(sensor_range=501.0), "sensor_range: sensor_range / (max_speed x time_step)"),
    ("robot_radius nan", dict(robot_radius=NAN), "robot_radius: must be finite"),
    ("robot_radius -1", dict(robot_radius=-1.0), "robot_radius: must be >= 0"),
    ("time nan", dict(time=NAN), "time: must be finite"),
    ("bounds nan", dict(bounds=((0.0, NAN), (100.0, 100.0))), "bounds: must be finite"),
    ("bounds inf", dict(bounds=((0.0, 0.0), (INF, 100.0))), "bounds: must be finite"),
    ("bounds inverted", dict(bounds=((100.0, 0.0), (0.0, 100.0))), "bounds: min must be below max"),
]


@pytest.mark.parametrize("planner", ["ga", "astar", "straight", "dwa", "vo"])
@pytest.mark.parametrize("what,changes,message", BAD, ids=[b[0] for b in BAD])
def test_bad_numbers_raise_value_error(planner, what, changes, message):
    p = gaplan.Planner(planner)
    with pytest.raises(ValueError) as e:
        p.plan(**with_(**changes))
    assert str(e.value).startswith(message), str(e.value)
    assert "\n" not in str(e.value)
    # The planner is still usable after a refused call.
    assert p.plan(**BASE)["path"].shape[1] == 2


def test_far_robot_and_tiny_speed_raise_instead_of_eating_memory():
    # Both grew memory without end in resampleAtSteps (length / step points).
    p = gaplan.Planner("ga")
    with pytest.raises(ValueError, match="robot"):
        p.plan((1e300, 1e300), (1e300, 1e300), bounds=((-1e300, -1e300), (1e300, 1e300)))
    with pytest.raises(ValueError, match="sensor_range"):
        p.plan((10, 50), (90, 50), max_speed=1e-300)
    with pytest.raises(ValueError, match="max_speed"):  # a map of 15 cells, each below the precision
        p.plan((1e9, 1e9), (1e9 - 1, 1e9), max_speed=1e-12, sensor_range=1e-11,
               bounds=((0, 0), (1e9, 1e9)))


def test_limits_are_inclusive():
    p = gaplan.Planner("straight")
    # |x| = 1e9 and sensor_range / step = 500 are allowed, as in files.
    out = p.plan((1e9, 50), (1e9 - 5, 50), bounds=((0, 0), (1e9, 100)), max_speed=2.0, sensor_range=1000.0)
    assert out["ok"] and out["next"] == (1e9 - 2, 50.0)


def test_nan_in_params_raises():
    with pytest.raises(ValueError, match="params: generations must be finite"):
        gaplan.Planner("ga", params={"generations": NAN})
    with pytest.raises(ValueError, match="params: resolution must be finite"):
        gaplan.run(gaplan.gen(obstacles=2), params={"resolution": INF})


@pytest.fixture
def scenario_file(tmp_path):
    path = tmp_path / "s.json"
    path.write_text(json.dumps(gaplan.gen(obstacles=2, seed=1)))
    return path


def test_a_nul_in_a_path_raises_instead_of_cutting_it(scenario_file):
    # The path up to the NUL names a file that exists: a silent cut would load it.
    cut = str(scenario_file) + "\0.other"
    for call in (gaplan.load_scenario, gaplan.run, lambda s: gaplan.Planner("ga", scenario=s)):
        with pytest.raises(ValueError, match="NUL"):
            call(cut)
    with pytest.raises(ValueError, match="NUL"):
        gaplan.load_scenario(os.fsencode(cut))


def test_bytes_and_pathlike_paths_load(scenario_file):
    a = gaplan.load_scenario(scenario_file)
    assert gaplan.load_scenario(os.fsencode(str(scenario_file))) == a
    assert gaplan.load_scenario(str(scenario_file)) == a


@pytest.mark.parametrize("seed,error", [(-1, ValueError), (2**63, ValueError), (2**64, ValueError),
                                        (1.5, TypeError), ("1", TypeError), (True, TypeError)])
def test_run_refuses_a_seed_a_file_refuses(seed, error):
    with pytest.raises(error, match="seed: must be"):
        gaplan.run(gaplan.gen(obstacles=2), seed=seed)


def test_gen_refuses_a_negative_count():
    with pytest.raises(ValueError, match="obstacles: must be >= 0"):
        gaplan.gen(obstacles=-1)


# ---- The robot, its map and its laser (issue 26, item 7) ----

def robot(**kw):
    return gaplan.Robot("unicycle", radius=0.2, sensor_range=4.0, **kw)


BAD_ROBOTS = [
    (dict(model="tank"), 'model: must be "holonomic" or "unicycle" (got "tank")'),
    (dict(radius=NAN), "radius: must be finite"),
    (dict(radius=-1.0), "radius: must be >= 0"),
    (dict(max_speed=0.0), "max_speed: must be > 0"),
    (dict(max_speed=INF), "max_speed: must be finite"),
    (dict(sensor_range=-1.0), "sensor_range: must be > 0"),
    (dict(goal_tolerance=-1.0), "goal_tolerance: must be finite and >= 0, or None"),
    (dict(goal_tolerance=NAN), "goal_tolerance: must be finite and >= 0, or None"),
    (dict(max_angular_speed=0.0), "max_angular_speed: must be > 0"),
    (dict(max_accel=NAN), "max_accel: must be > 0"),
    (dict(max_angular_accel=-5.0), "max_angular_accel: must be > 0"),
    (dict(position=(1e300, 0.0)), "position: |x| and |y| must be <= 1000000000"),
    (dict(position=(1.0, 2.0, 3.0)), "position: must be [x, y]"),
    (dict(heading=NAN), "heading: must be finite"),
    (dict(heading=1e300), "heading: must be >= -1000 and <= 1000"),
    (dict(velocity=(INF, 0.0)), "velocity: must be finite"),
]


@pytest.mark.parametrize("kw,message", BAD_ROBOTS, ids=[m for _, m in BAD_ROBOTS])
def test_a_bad_robot_raises_value_error_naming_the_argument(kw, message):
    args = dict(model="unicycle", radius=0.2)
    args.update(kw)
    with pytest.raises(ValueError) as e:
        gaplan.Robot(args.pop("model"), **args)
    assert str(e.value).startswith(message), str(e.value)
    assert "\n" not in str(e.value)


def test_wrong_types_for_the_robot_raise_type_error():
    for kw in (dict(position="ab"), dict(position=None), dict(velocity=[1, "x"]), dict(goal_tolerance="0.1")):
        with pytest.raises(TypeError):
            gaplan.Robot("unicycle", **kw)


BAD_MAPS = [
    (dict(occupied=[[0, 1]], resolution=0.0), "resolution: must be finite, > 0"),
    (dict(occupied=[[0, 1]], resolution=NAN), "resolution: must be finite, > 0"),
    (dict(occupied=[[0, 1]], resolution=1.0, origin=(NAN, 0)), "origin: |x| and |y| must be finite"),
    (dict(occupied=[[0, 1]], resolution=1e9), "resolution: the map's far corner lies beyond"),
    (dict(occupied=[], resolution=1.0), "occupied: must have at least one cell"),
    (dict(occupied=[[0, 1], [0]], resolution=1.0), "occupied: every row must have as many cells"),
    (dict(occupied=[[], [0, 1, 2]], resolution=1.0), "occupied: every row must have as many cells"),
    (dict(occupied=[[], []], resolution=1.0), "occupied: must have at least one cell"),
    (dict(occupied=[[0, 1], "ab"], resolution=1.0), "occupied: must be 2-D"),
    (dict(occupied=[0, 1], resolution=1.0), "occupied: must be 2-D"),
    (dict(occupied=np.zeros(4), resolution=1.0), "occupied: must be 2-D"),
    (dict(occupied=np.zeros((2, 2, 2)), resolution=1.0), "occupied: must be 2-D"),
    (dict(occupied=np.zeros((0, 5)), resolution=1.0), "occupied: must have at least one cell"),
    (dict(occupied=np.array([[0.0, NAN]]), resolution=1.0), "occupied[0][1]: must be finite (got nan)"),
    (dict(occupied=[[0, INF]], resolution=1.0), "occupied[0][1]: must be finite (got inf)"),
    (dict(occupied=[[0, 0], [0, NAN]], resolution=1.0), "occupied[1][1]: must be finite (got nan)"),
]


@pytest.mark.parametrize("kw,message", BAD_MAPS, ids=[m for _, m in BAD_MAPS])
def test_a_bad_map_array_raises_value_error(kw, message):
    with pytest.raises(ValueError) as e:
        gaplan.StaticMap(**kw)
    assert str(e.value).startswith(message), str(e.value)


def test_a_map_of_other_things_than_numbers_raises_type_error():
    for cells in (np.array([["a", "b"]]), [[0, "x"]], [[0, None]]):
        with pytest.raises(TypeError, match="occupied"):
            gaplan.StaticMap(cells, 1.0)
    for cells in ("0101", 3):  # numpy reads them as 0-D arrays
        with pytest.raises(ValueError, match="occupied: must be 2-D"):
            gaplan.StaticMap(cells, 1.0)


def test_a_huge_map_is_refused_before_it_is_read():
    # 2^25 cells is the limit (as for files); a broadcast view of 2^26 takes no memory here.
    huge = np.broadcast_to(np.zeros(1, dtype=np.uint8), (1 << 13, 1 << 13))
    with pytest.raises(ValueError, match="occupied: 8192 x 8192 cells, more than the limit 33554432"):
        gaplan.StaticMap(huge, 0.05)


def test_bad_map_files_raise_value_error_naming_the_file(tmp_path):
    with pytest.raises(ValueError, match="nosuch.yaml"):
        gaplan.StaticMap.load(tmp_path / "nosuch.yaml")
    (tmp_path / "bad.yaml").write_text("image: none.pgm\nresolution: -1\norigin: [0, 0, 0]\n")
    with pytest.raises(ValueError, match=r"bad.yaml: resolution"):
        gaplan.StaticMap.load(tmp_path / "bad.yaml")
    with pytest.raises(ValueError, match="NUL"):
        gaplan.StaticMap.load(str(tmp_path / "bad.yaml") + "\0x")
    m = gaplan.StaticMap([[0, 1]], 1.0)
    for call in (lambda: m.cell((NAN, 0)), lambda: m.occupied_at((0, INF)), lambda: m.distance((1e300, 0)),
                 lambda: m.distance((0, 0), limit=0.0), lambda: m.distance((0, 0), limit=NAN)):
        with pytest.raises(ValueError):
            call()


def laser(**kw):
    args = dict(beams=8, angle_min=-math.pi, angle_increment=math.pi / 4, range_max=4.0)
    args.update(kw)
    return gaplan.LaserPerception(robot(), 0.25, **args)


BAD_LASERS = [
    (dict(beams=0), "beams: must be in [1, 36000]"),
    (dict(beams=36001), "beams: must be in [1, 36000]"),
    (dict(angle_min=NAN), "angle_min: must be finite"),
    (dict(angle_min=100.0), "angle_min: must be finite and within [-2 pi, 2 pi]"),
    (dict(angle_increment=0.0), "angle_increment: must be finite and non-zero"),
    (dict(angle_increment=INF), "angle_increment: must be finite and non-zero"),
    (dict(angle_increment=1.0), "angle_increment: must be finite and non-zero, the beams spanning at most 2 pi"),
    (dict(range_max=NAN), "max_range: must be finite and > 0"),
    (dict(range_max=0.0), "max_range: must be finite and > 0"),
    (dict(range_min=-1.0), "range_min: must be finite and >= 0"),
    (dict(range_min=5.0), "range_max: must be finite, > range_min"),
    (dict(range_noise=-0.1), "range_noise: must be finite and >= 0"),
]


@pytest.mark.parametrize("kw,message", BAD_LASERS, ids=[m for _, m in BAD_LASERS])
def test_a_bad_laser_raises_value_error(kw, message):
    with pytest.raises(ValueError) as e:
        laser(**kw)
    assert str(e.value).startswith(message), str(e.value)


def test_a_bad_time_step_for_the_laser_raises():
    for dt in (0.0, -1.0, NAN, INF):
        with pytest.raises(ValueError, match="^time_step: must be finite, > 0"):
            gaplan.LaserPerception(robot(), dt, beams=8, angle_min=0.0, angle_increment=0.1, range_max=4.0)


def test_bad_scans_raise_and_the_perception_stays_usable():
    p, r = laser(), robot()
    with pytest.raises(ValueError, match=r"^ranges: must have 8 values, one a beam \(got 3\)$"):
        p.update([1.0, 2.0, 3.0], r, 0.0)
    with pytest.raises(ValueError, match="^ranges: must be one-dimensional$"):
        p.update(np.ones((2, 4)), r, 0.0)
    with pytest.raises(TypeError, match="ranges"):
        p.update("12345678", r, 0.0)
    with pytest.raises(TypeError, match=r"ranges\[2\]: must be a number"):
        p.update([1, 1, "x", 1, 1, 1, 1, 1], r, 0.0)
    for t in (NAN, -1.0, INF):
        with pytest.raises(ValueError, match="^time: must be finite"):
            p.update(np.ones(8), r, t)
    with pytest.raises(TypeError, match="static_map"):
        p.update(np.ones(8), r, 0.0, static_map="map.yaml")
    # NaN, inf, negative and out-of-range readings are no return (REP 117), not an error.
    p.update([NAN, INF, -INF, -1.0, 1e300, 0.0, 4.0, 2.0], r, 1.0)
    assert p.time == 1.0
    with pytest.raises(ValueError, match=r"^time: must not go back \(got 0.5, the last scan was at 1\)$"):
        p.update(np.ones(8), r, 0.5)
    p.update(np.ones(8), r, 1.0)  # the same time again is fine


def test_plan_with_a_perception_refuses_what_does_not_fit():
    p, r = laser(), robot(position=(1.0, 1.0))
    planner = gaplan.Planner("straight")
    with pytest.raises(ValueError, match="^perception: it has no scan yet"):
        planner.plan(r, (3, 3), perception=p)
    p.update(np.full(8, INF), r, 2.0)
    with pytest.raises(ValueError, match="^positions: the perception gives the obstacles"):
        planner.plan(r, (3, 3), [[2, 2]], [[0, 0]], [1.0], perception=p)
    with pytest.raises(ValueError, match="^time: must not be before the perception's last scan"):
        planner.plan(r, (3, 3), perception=p, time=1.0)
    with pytest.raises(TypeError, match="perception"):
        planner.plan(r, (3, 3), perception="laser")
    with pytest.raises(TypeError, match="static_map"):
        planner.plan(r, (3, 3), static_map=np.zeros((4, 4)))
    assert planner.plan(r, (3, 3), perception=p)["ok"]  # time defaults to the scan's, 2.0


@pytest.mark.parametrize("planner", ["ga", "astar", "straight", "dwa", "vo"])
def test_every_planner_gives_a_finite_command_within_the_limits(planner):
    # A unicycle beside a wall of the map, a walker coming, from a moving start.
    cells = np.zeros((20, 20), dtype=np.uint8)
    cells[:, 12] = 1
    m = gaplan.StaticMap(cells, 0.5)
    r = gaplan.Robot("unicycle", radius=0.2, max_speed=1.0, sensor_range=4.0, max_angular_speed=1.5,
                     max_accel=1.0, max_angular_accel=3.0, position=(2.0, 5.0), heading=0.3, velocity=(0.5, 0.2))
    out = gaplan.Planner(planner).plan(r, (5.0, 8.0), [[4.0, 6.0]], [[-0.5, 0.0]], 0.3, time_step=0.25,
                                       static_map=m)
    v, w = out["command"]
    assert math.isfinite(v) and math.isfinite(w)
    # From (0.5, 0.2): v within 0.5 +- 1 x 0.25 and [-1, 1]; w within 0.2 +- 3 x 0.25 and [-1.5, 1.5].
    assert 0.25 - 1e-12 <= v <= 0.75 + 1e-12 and -0.55 - 1e-12 <= w <= 0.95 + 1e-12
    check_path(out, (2.0, 5.0), step=0.25 + 1e-9)


def test_threads_planning_from_one_perception_while_it_is_updated_do_not_crash():
    # plan() copies the perception's tracks and points before it releases the GIL, and
    # update() runs with the GIL held, so one never reads what the other is rewriting.
    cells = np.zeros((20, 20), dtype=np.uint8)
    cells[:, 15] = 1
    m = gaplan.StaticMap(cells, 0.5)
    r = gaplan.Robot("unicycle", radius=0.2, sensor_range=4.0, max_angular_speed=2.0, position=(2.0, 5.0))
    p = gaplan.LaserPerception(r, 0.25, beams=90, angle_min=-math.pi, angle_increment=2 * math.pi / 90,
                               range_max=4.0)
    rng = np.random.default_rng(3)
    p.update(rng.uniform(0.5, 4.5, 90), r, 0.0, static_map=m)

    def work(t):
        if t == 0:
            for k in range(1, 200):
                p.update(rng.uniform(0.5, 4.5, 90), r, 0.01 * k, static_map=m)
            return
        planner = gaplan.Planner("ga", params={"generations": 3}, seed=t)
        for _ in range(60):
            out = planner.plan(r, (6.0, 8.0), time_step=0.25, static_map=m, perception=p, time=10.0)
            assert all(math.isfinite(c) for c in out["command"])

    run_threads(4, work)
