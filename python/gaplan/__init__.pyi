# Type stubs of the package (python/gaplan_py.cpp, python/gaplan/__init__.py); docs/python.md says
# what each returns.
import os
from typing import Any, Literal, Sequence, TypedDict, Union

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
    # What to drive this cycle, within the robot's limits from its velocity: (v, w) (m/s,
    # rad/s) for a unicycle, (vx, vy) (world frame) for a holonomic robot.
    command: tuple[float, float]
    # (k, 2) float64 array when numpy is installed, else a list of (x, y) tuples.
    path: Union[npt.NDArray[np.float64], list[tuple[float, float]]]
    next: tuple[float, float]
    cost: float
    history: list[tuple[float, float]]

class SeenObstacles(TypedDict):
    # Arrays with numpy, else lists: ids (n,) int64, positions and velocities (n, 2), radii (n,).
    ids: Union[npt.NDArray[np.int64], list[int]]
    positions: Union[npt.NDArray[np.float64], list[tuple[float, float]]]
    velocities: Union[npt.NDArray[np.float64], list[tuple[float, float]]]
    radii: Union[npt.NDArray[np.float64], list[float]]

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

Model = Literal["holonomic", "unicycle"]
Numbers = Union[Sequence[float], npt.NDArray[np.float64]]

class Robot:
    # A robot: its model and limits (read-only) and its pose and velocity (set each cycle;
    # a refused value raises ValueError and leaves the robot as it was).
    def __init__(self, model: Model = "holonomic", *, radius: float = 0.0, max_speed: float = 1.0,
                 sensor_range: float = 15.0, goal_tolerance: float | None = None,
                 max_angular_speed: float = ..., max_accel: float = ...,
                 max_angular_accel: float = ..., position: Point = (0.0, 0.0),
                 heading: float = 0.0, velocity: Point = (0.0, 0.0)) -> None: ...
    @property
    def model(self) -> Model: ...
    @property
    def radius(self) -> float: ...
    @property
    def max_speed(self) -> float: ...
    @property
    def sensor_range(self) -> float: ...
    @property
    def goal_tolerance(self) -> float | None: ...  # None: half a step (max_speed x time_step / 2)
    @property
    def max_angular_speed(self) -> float: ...  # inf: no limit
    @property
    def max_accel(self) -> float: ...
    @property
    def max_angular_accel(self) -> float: ...
    position: tuple[float, float]
    heading: float
    # (v, w) for a unicycle, (vx, vy) for a holonomic robot: what it drove over the last cycle.
    velocity: tuple[float, float]

class StaticMap:
    # occupied: [y, x], row 0 at origin's y (the bottom); any non-zero value is occupied
    # (ROS's -1 unknown and 100 both).
    def __init__(self, occupied: Union[Sequence[Sequence[float]], npt.NDArray[Any]],
                 resolution: float, origin: Point = (0.0, 0.0)) -> None: ...
    @staticmethod
    def load(path: Union[str, bytes, os.PathLike[str]]) -> StaticMap: ...  # a map_server YAML
    @property
    def width(self) -> int: ...
    @property
    def height(self) -> int: ...
    @property
    def resolution(self) -> float: ...
    @property
    def origin(self) -> tuple[float, float]: ...
    @property
    def occupied(self) -> Union[npt.NDArray[np.uint8], list[list[int]]]: ...  # (height, width), [y, x]
    def cell(self, point: Point) -> tuple[int, int] | None: ...  # (x, y), None off the grid
    def occupied_at(self, point: Point) -> bool: ...
    # To the nearest occupied cell; with limit, at most limit; without, inf when none is.
    def distance(self, point: Point, limit: float | None = None) -> float: ...

class LaserPerception:
    # A laser at the robot's centre, its angles from the robot's heading (the robot's frame).
    def __init__(self, robot: Robot, time_step: float, *, beams: int, angle_min: float,
                 angle_increment: float, range_max: float, range_min: float = 0.0,
                 range_noise: float = 0.01) -> None: ...
    # One scan taken at time (s, never going back) from robot's pose; readings outside
    # [range_min, range_max] or not finite are no return.
    def update(self, ranges: Numbers, robot: Robot, time: float,
               static_map: StaticMap | None = None) -> None: ...
    def reset(self) -> None: ...
    @property
    def time(self) -> float | None: ...  # the last scan's, None before the first
    @property
    def beams(self) -> int: ...
    def obstacles(self) -> SeenObstacles: ...  # the confirmed moving tracks
    def static_points(self) -> Union[npt.NDArray[np.float64], list[tuple[float, float]]]: ...

class Planner:
    def __init__(self, name: str = "ga", params: Params | None = None, seed: int = 1,
                 scenario: Scenario | None = None) -> None: ...
    @property
    def name(self) -> str: ...
    def reset(self, seed: int) -> None: ...
    # robot: a Robot, or [x, y] of a holonomic robot without limits (then robot_radius,
    # max_speed and sensor_range default to 0, 1 and 15; with a Robot they must be left out).
    # Obstacles from positions/velocities/radii/ids or from perception, not both. time
    # defaults to the perception's last scan, else 0. bounds default to the static map's
    # extent, else ((0, 0), (100, 100)).
    def plan(self, robot: Union[Robot, Point], goal: Point, positions: Points | None = None,
             velocities: Points | None = None, radii: Union[float, Sequence[float], npt.NDArray[np.float64], None] = None,
             *, robot_radius: float | None = None, max_speed: float | None = None,
             time_step: float = 1.0, sensor_range: float | None = None,
             bounds: tuple[Point, Point] | Sequence[Point] | None = None, time: float | None = None,
             ids: Sequence[int] | None = None, static_map: StaticMap | None = None,
             perception: LaserPerception | None = None) -> PlanResult: ...
    def local_map(self) -> LocalMap | None: ...
