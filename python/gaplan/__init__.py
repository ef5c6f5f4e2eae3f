"""gaplan: a genetic-algorithm local planner among moving disc obstacles.

The compiled extension is gaplan._gaplan; this package re-exports it so that its type
stubs (__init__.pyi) and the py.typed marker install beside it (PEP 561).
"""
import os

from ._gaplan import LaserPerception, Planner, Robot, StaticMap, __version__, gen, load_scenario
from ._gaplan import planners, run
from ._gaplan import _crowd_window

__all__ = ["LaserPerception", "Planner", "Robot", "StaticMap", "crowd_window", "gen",
           "load_scenario", "planners", "run", "__version__"]
# Shown in reprs and errors as gaplan.Planner (and so on), where users find them.
for _cls in (LaserPerception, Planner, Robot, StaticMap):
    _cls.__module__ = "gaplan"
del _cls


def _data_dir(name, given=None):
    """The folder data/<name> ("pedestrians", "maps") gaplan ships, as the CLI finds it.

    In order: `given`; beside the installed package (`make install` puts data under
    PREFIX/share/gaplan, and writes where that is from the package into _where.py); then
    data/<name> in the package's folder or the first folder above it that holds one (the
    source tree, for the build tree's package). Never the current folder.
    """
    if given is not None:
        d = os.fspath(given)
        if not os.path.isdir(d):
            raise ValueError(f"data: {d}: not a folder")
        if name == "pedestrians" and os.path.isdir(os.path.join(d, "pedestrians")):
            return os.path.join(d, "pedestrians")
        return d
    here = os.path.dirname(os.path.realpath(__file__))
    sub = os.path.join("data", name)
    searched = []
    try:
        from ._where import SHARE
    except ImportError:  # the build tree's package (or pip's): nothing installed beside it
        SHARE = None
    if SHARE is not None:
        installed = os.path.normpath(os.path.join(here, SHARE, sub))
        if os.path.isdir(installed):
            return installed
        searched.append(f"{installed} (beside the installed package)")
    p = here
    while True:
        if os.path.isdir(os.path.join(p, sub)):
            return os.path.join(p, sub)
        if os.path.dirname(p) == p:
            break
        p = os.path.dirname(p)
    searched.append(f"{sub} in {here} and every folder above it (a source tree)")
    raise ValueError(f"no {sub}: searched " + ", then ".join(searched) + "; give data=DIR")


def crowd_window(recording, t0, t1, *, robot=None, frame_seconds=None, data=None):
    """A time window [t0, t1] (s) of a recorded pedestrian file as a scenario dict.

    What `gaplan import-tracks RECORDING --from T0 --to T1` writes. recording: a path, or a
    scene name (biwi_eth, biwi_hotel, crowds_zara01, crowds_zara02, students003) in the data
    folder: `data`, else the one installed beside the package, else the source tree's
    data/pedestrians. robot: ((sx, sy), (gx, gy)), default across the main flow, against it.
    frame_seconds: needed only for a file not of the ETH / UCY set. Raises ValueError.
    """
    f = os.fspath(recording)
    if isinstance(f, bytes):
        f = os.fsdecode(f)
    if "\0" in f:
        raise ValueError("recording: the path contains a NUL character")
    if not os.path.isfile(f) and os.path.dirname(f) == "" and (data is not None or not os.path.exists(f)):
        d = _data_dir("pedestrians", data)
        for name in (f, f + ".txt"):
            if os.path.isfile(os.path.join(d, name)):
                f = os.path.join(d, name)
                break
        else:
            raise ValueError(f"{f}: cannot read: no such file here or in {d}")
    return _crowd_window(f, t0, t1, robot, frame_seconds)
