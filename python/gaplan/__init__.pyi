# Type stubs of the package (python/gaplan_py.cpp, python/gaplan/__init__.py); docs/python.md says
# what each returns.
import os
from typing import Any, Sequence, TypedDict, Union

import numpy as np
import numpy.typing as npt

__version__: str

ParamValue = Union[bool, int, float, str]
Params = dict[str, ParamValue]
Point = Union[Sequence[float], npt.NDArray[np.float64]]
# (n, 2) rows: an array, or a list/tuple of [x, y] (numpy is not needed for lists).
Points = Union[Sequence[Sequence[float]], npt.NDArray[np.float64]]
Scenario = Union[str, bytes, os.PathLike[str], dict[str, Any]]

class PlanMs(TypedDict):
    median: float
    p99: float
    max: float

class RunResult(TypedDict, total=False):
    # What `gaplan run --json` prints (docs/cli.md#run); total=False: keys added by later versions.
    scenario: str
    planner: str
    seed: int
    reached: bool
    steps: int
    path_length: float
    collisions: int
    collision_steps: int
    min_clearance: float | None
    final_position: list[float]
    plan_ms: PlanMs

class PlanResult(TypedDict):
    ok: bool
    # (k, 2) float64 array when numpy is installed, else a list of (x, y) tuples.
    path: Union[npt.NDArray[np.float64], list[tuple[float, float]]]
    next: tuple[float, float]
    cost: float
    history: list[tuple[float, float]]

class LocalMap(TypedDict):
    # (S, S) float32 array indexed [y, x] when numpy is installed, else S lists of S floats.
    cost: Union[npt.NDArray[np.float32], list[list[float]]]
    origin: tuple[float, float]
    resolution: float

def run(scenario: Scenario, planner: str | None = None, seed: int | None = None,
        params: Params | None = None) -> RunResult: ...
def load_scenario(scenario: Scenario) -> dict[str, Any]: ...
def gen(obstacles: int = 80, seed: int = 1, run: int = 0) -> dict[str, Any]: ...
def planners() -> list[str]: ...
def crowd_window(recording: Union[str, bytes, os.PathLike[str]], t0: float, t1: float, *,
                 robot: tuple[Point, Point] | Sequence[Point] | None = None,
                 frame_seconds: float | None = None,
                 data: Union[str, os.PathLike[str], None] = None) -> dict[str, Any]: ...

class Planner:
    def __init__(self, name: str = "ga", params: Params | None = None, seed: int = 1,
                 scenario: Scenario | None = None) -> None: ...
    @property
    def name(self) -> str: ...
    def reset(self, seed: int) -> None: ...
    def plan(self, robot: Point, goal: Point, positions: Points | None = None,
             velocities: Points | None = None, radii: Union[float, Sequence[float], npt.NDArray[np.float64], None] = None,
             *, robot_radius: float = 0.0, max_speed: float = 1.0, time_step: float = 1.0,
             sensor_range: float = 15.0,
             bounds: tuple[Point, Point] | Sequence[Point] | None = None, time: float = 0.0,
             ids: Sequence[int] | None = None) -> PlanResult: ...
    def local_map(self) -> LocalMap | None: ...
