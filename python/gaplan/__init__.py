"""gaplan: a genetic-algorithm local planner among moving disc obstacles.

The compiled extension is gaplan._gaplan; this package re-exports it so that its type
stubs (__init__.pyi) and the py.typed marker install beside it (PEP 561).
"""
from ._gaplan import Planner, __version__, gen, load_scenario, planners, run

__all__ = ["Planner", "gen", "load_scenario", "planners", "run", "__version__"]
Planner.__module__ = "gaplan"  # shown in reprs and errors as gaplan.Planner, where users find it
