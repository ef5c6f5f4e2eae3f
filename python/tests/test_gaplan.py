"""Tests of the Python module. Run by ctest (python_tests) as
GAPLAN_CLI=<build>/apps/gaplan PYTHONPATH=<build>/python /usr/bin/python3 -m pytest python/tests"""
import json
import math
import os
import subprocess

import numpy as np
import pytest

import gaplan

CLI = os.environ.get("GAPLAN_CLI")


def without_timing(result):
    # Wall-clock timings differ between any two runs; everything else is exact.
    return {k: v for k, v in result.items() if k != "plan_ms"}


@pytest.fixture(scope="module")
def scenario_file(tmp_path_factory):
    path = tmp_path_factory.mktemp("s") / "s.json"
    path.write_text(json.dumps(gaplan.gen(obstacles=20, seed=3, run=1)))
    return path


def test_run_matches_the_cli(scenario_file):
    if not CLI:
        pytest.skip("GAPLAN_CLI not set")
    for planner, seed in [(None, None), ("ga", 1), ("straight", 5)]:
        args = [CLI, "run", str(scenario_file), "--json", "--quiet"]
        if planner:
            args += ["--planner", planner, "--seed", str(seed)]
        cli = json.loads(subprocess.run(args, check=True, capture_output=True, text=True).stdout)
        py = gaplan.run(str(scenario_file), planner=planner, seed=seed)
        assert without_timing(py) == without_timing(cli)
        assert set(py["plan_ms"]) == {"median", "p99", "max", "prepare"}


def test_run_accepts_a_dict_and_a_path(scenario_file):
    as_dict = json.loads(scenario_file.read_text())
    assert without_timing(gaplan.run(as_dict, seed=7)) == without_timing(gaplan.run(scenario_file, seed=7))


def test_same_seed_same_run(scenario_file):
    a, b = gaplan.run(scenario_file, seed=11), gaplan.run(scenario_file, seed=11)
    assert without_timing(a) == without_timing(b)


def test_load_scenario_fills_defaults():
    s = gaplan.load_scenario({"format": "gaplan-scenario/1", "world": {"min": [0, 0], "max": [10, 10]},
                              "robot": {"start": [1, 1], "goal": [9, 9]}})
    assert s["max_steps"] == 1000 and s["time_step"] == 1.0
    assert s["robot"]["sensor_range"] == 15.0 and s["robot"]["goal_tolerance"] == 0.5
    assert s["planner"]["name"] == "ga" and s["obstacles"] == []


def test_bad_scenario_names_the_field():
    with pytest.raises(ValueError, match="/robot/start: missing"):
        gaplan.load_scenario({"format": "gaplan-scenario/1", "world": {"min": [0, 0], "max": [10, 10]},
                              "robot": {"goal": [9, 9]}})
    with pytest.raises(ValueError, match="no such file"):
        gaplan.run("/nonexistent/s.json")


def test_planner_one_cycle_with_numpy():
    p = gaplan.Planner("ga", params={"generations": 10}, seed=3)
    out = p.plan((10.0, 50.0), (90.0, 50.0), np.array([[14.0, 50.0], [20.0, 52.0]]),
                 np.array([[0.0, 0.0], [-1.0, 0.0]]), np.array([1.0, 2.0]))
    assert out["ok"]
    path = out["path"]
    assert path.shape[1] == 2 and path.shape[0] >= 2
    assert tuple(path[0]) == (10.0, 50.0)
    # Consecutive points are at most one step (max_speed x time_step = 1) apart.
    assert np.all(np.linalg.norm(np.diff(path, axis=0), axis=1) <= 1.0 + 1e-9)
    assert out["next"] == tuple(path[1])
    # The initial population, then one entry per generation; the min never rises.
    assert len(out["history"]) == 11
    mins = [g[0] for g in out["history"]]
    assert all(b <= a for a, b in zip(mins, mins[1:])) and math.isclose(mins[-1], out["cost"])
    m = p.local_map()
    assert m["cost"].shape == (31, 31)  # sensor 15 / step 1: 15 cells each side of the robot


def test_planner_is_deterministic_and_accepts_lists():
    a = gaplan.Planner("ga", seed=9).plan([10, 50], [90, 50], [[14, 50]], [[0, 0]], [1.0])
    b = gaplan.Planner("ga", seed=9).plan([10, 50], [90, 50], np.array([[14, 50]]), np.array([[0, 0]]), 1.0)
    assert np.array_equal(a["path"], b["path"]) and a["cost"] == b["cost"]


def test_planner_without_obstacles_heads_for_the_goal():
    out = gaplan.Planner("straight").plan((0, 0), (5, 0), bounds=((-10, -10), (10, 10)))
    assert out["ok"] and out["next"] == (1.0, 0.0)
    assert gaplan.Planner("straight").local_map() is None


def test_planner_rejects_mismatched_arrays():
    p = gaplan.Planner()
    with pytest.raises(ValueError, match="velocities"):
        p.plan((0, 0), (5, 0), [[1, 1], [2, 2]], [[0, 0]], [1, 1])
    with pytest.raises(ValueError, match="shape"):
        p.plan((0, 0), (5, 0), [1, 2, 3], [1, 2, 3], [1])
    with pytest.raises(ValueError, match="unknown"):
        gaplan.Planner("nosuch")


def test_crowd_window_is_what_import_tracks_writes():
    # The build tree's package finds the source tree's data/pedestrians, as the CLI does.
    if not CLI:
        pytest.skip("GAPLAN_CLI not set")
    for args, kwargs in [(["--from", "100", "--to", "130"], {}),
                         (["--from", "100", "--to", "130", "--robot", "1,2,3,4"], {"robot": ((1, 2), (3, 4))})]:
        cli = subprocess.run([CLI, "import-tracks", "students003", *args], check=True, capture_output=True,
                             text=True).stdout
        assert gaplan.crowd_window("students003", 100, 130, **kwargs) == json.loads(cli)
    s = gaplan.crowd_window("biwi_eth.txt", 100, 120)
    assert s["obstacles"] and all("track" in o for o in s["obstacles"])
    assert gaplan.run(s)["steps"] > 0


def test_crowd_window_data_folder_and_bad_input(tmp_path):
    src = gaplan._data_dir("pedestrians")
    assert os.path.isfile(os.path.join(src, "students003.txt"))
    (tmp_path / "pedestrians").mkdir()
    (tmp_path / "pedestrians" / "mine.txt").write_text(open(os.path.join(src, "biwi_hotel.txt")).read())
    # data= names the folder, or one holding pedestrians/; a file not of the ETH / UCY set needs its clock.
    with pytest.raises(ValueError, match="mine.txt: unknown recording; give frame_seconds"):
        gaplan.crowd_window("mine", 100, 120, data=tmp_path)
    mine = gaplan.crowd_window("mine", 100, 120, data=tmp_path / "pedestrians", frame_seconds=0.4)
    assert mine["obstacles"] == gaplan.crowd_window("biwi_hotel", 100, 120)["obstacles"]
    with pytest.raises(ValueError, match=r"^students003: cannot read: no such file here or in .*pedestrians$"):
        gaplan.crowd_window("students003", 100, 120, data=tmp_path)
    with pytest.raises(ValueError, match="^data: .*nope: not a folder$"):
        gaplan.crowd_window("students003", 100, 120, data=tmp_path / "nope")
    with pytest.raises(ValueError, match="the window must end after it starts"):
        gaplan.crowd_window("students003", 130, 100)
    with pytest.raises(ValueError, match=r"^robot: must be \(\(sx, sy\), \(gx, gy\)\)$"):
        gaplan.crowd_window("students003", 100, 130, robot=(1, 2, 3, 4))
