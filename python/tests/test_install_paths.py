"""The two ways to install the package (docs/python.md#install), each into a temporary
directory removed afterwards: pip (a venv with --system-site-packages, and the user site)
and cmake --install --prefix P. Needs GAPLAN_BUILD_DIR (ctest sets it): pip reuses that
configured tree through setup.py's GAPLAN_CMAKE_BUILD_DIR instead of building anew."""
import os
import shutil
import subprocess
import sys
import sysconfig
from pathlib import Path

import pytest

SOURCE = Path(__file__).resolve().parents[2]
BUILD = os.environ.get("GAPLAN_BUILD_DIR")
SYSTEM_PYTHON = "/usr/bin/python3"

# Driven outside the tree: a whole run, and a planning cycle from plain lists.
SMOKE = """
import gaplan, json, sys
r = gaplan.run(gaplan.gen(obstacles=20, seed=3), planner="straight")
out = gaplan.Planner("ga", seed=1).plan([5, 50], [45, 50], [[20, 56]], [[0, -0.6]], [2.0])
print(json.dumps({"file": gaplan.__file__, "steps": r["steps"], "ok": out["ok"]}))
"""

needs_build = pytest.mark.skipif(not BUILD, reason="GAPLAN_BUILD_DIR not set (ctest sets it)")


def clean_env(**extra):
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PYTHONUSERBASE", "PIP_FIND_LINKS")}
    env.update(extra)
    return env


def smoke(python, cwd, env):
    import json
    out = subprocess.run([python, "-c", SMOKE], cwd=cwd, env=env, check=True, capture_output=True, text=True)
    return json.loads(out.stdout)


@pytest.fixture()
def source_copy(tmp_path):
    # pip builds in the tree it is given (build/, *.egg-info): a copy keeps the checkout clean.
    dst = tmp_path / "src"
    shutil.copytree(SOURCE, dst, ignore=shutil.ignore_patterns("build", "out", ".git", "node_modules",
                                                               "*.egg-info", "__pycache__"))
    return dst


def pip_install(python, src, env, *args):
    subprocess.run([python, "-m", "pip", "install", "--no-build-isolation", "--no-index", "--no-deps", "-q",
                    *args, str(src)], env=env, check=True, capture_output=True, text=True)


@needs_build
def test_pip_into_a_venv(tmp_path, source_copy):
    venv = tmp_path / "venv"
    subprocess.run([SYSTEM_PYTHON, "-m", "venv", "--system-site-packages", str(venv)], check=True)
    python = str(venv / "bin" / "python")
    env = clean_env(GAPLAN_CMAKE_BUILD_DIR=BUILD)
    pip_install(python, source_copy, env)
    got = smoke(python, tmp_path, clean_env())
    assert Path(got["file"]).is_relative_to(venv)
    # Driving straight crosses every table1 world from (5.5, 50) to (94.5, 50) in 89 steps.
    assert got["steps"] == 89 and got["ok"] is True
    site = Path(got["file"]).parent
    assert (site / "__init__.pyi").is_file() and (site / "py.typed").is_file()


@needs_build
def test_pip_into_the_user_site(tmp_path, source_copy):
    base = tmp_path / "userbase"
    env = clean_env(GAPLAN_CMAKE_BUILD_DIR=BUILD, PYTHONUSERBASE=str(base))
    # Debian marks its python "externally managed" (PEP 668): --user needs the flag.
    pip_install(SYSTEM_PYTHON, source_copy, env, "--user", "--break-system-packages")
    got = smoke(SYSTEM_PYTHON, tmp_path, clean_env(PYTHONUSERBASE=str(base)))
    assert Path(got["file"]).is_relative_to(base)


@needs_build
def test_cmake_install_goes_where_python_looks(tmp_path):
    prefix = tmp_path / "prefix"
    subprocess.run(["cmake", "--install", BUILD, "--prefix", str(prefix)], check=True, capture_output=True)
    found = sorted(prefix.glob("lib/python3*/*-packages/gaplan/__init__.py"))
    assert len(found) == 1, found
    rel = found[0].parent.parent.relative_to(prefix)
    # The same directory under /usr/local and under /usr is on Debian python3's own path,
    # so cmake --install --prefix /usr/local needs no PYTHONPATH.
    path = subprocess.run([SYSTEM_PYTHON, "-c", "import sys; print('\\n'.join(sys.path))"], check=True,
                          capture_output=True, text=True, env=clean_env()).stdout.split()
    for p in ("/usr/local", "/usr"):
        assert str(Path(p) / rel) in path, (p, rel, path)
    got = smoke(SYSTEM_PYTHON, tmp_path, clean_env(PYTHONPATH=str(prefix / rel)))
    assert Path(got["file"]).is_relative_to(prefix)
    assert (prefix / rel / "gaplan" / "__init__.pyi").is_file()


NO_NUMPY = """
import sys
sys.modules["numpy"] = None  # import numpy now raises ImportError
import gaplan, json
p = gaplan.Planner("ga", seed=7)
out = p.plan([5.0, 50.0], [45.0, 50.0], [[20.0, 56.0], [30.0, 42.0]], [[0.0, -0.6], (0.0, 0.5)], [2.0, 2.5],
             robot_radius=0.5, bounds=((0, 0), (50, 100)))
m = p.local_map()
print(json.dumps({"path": out["path"], "type": type(out["path"]).__name__, "next": out["next"],
                  "map": [len(m["cost"]), len(m["cost"][0])]}))
"""


def test_lists_work_without_numpy():
    import json
    env = dict(os.environ)
    got = json.loads(subprocess.run([sys.executable, "-c", NO_NUMPY], check=True, capture_output=True,
                                    text=True, env=env).stdout)
    assert got["type"] == "list"
    # The same plan as with numpy arrays: lists are read into the same numbers.
    import numpy as np
    import gaplan
    p = gaplan.Planner("ga", seed=7)
    want = p.plan(np.array([5.0, 50.0]), np.array([45.0, 50.0]), np.array([[20.0, 56.0], [30.0, 42.0]]),
                  np.array([[0.0, -0.6], [0.0, 0.5]]), np.array([2.0, 2.5]), robot_radius=0.5,
                  bounds=((0, 0), (50, 100)))
    assert got["path"] == want["path"].tolist()
    assert tuple(got["next"]) == want["next"]
    assert got["map"] == list(p.local_map()["cost"].shape)


def test_the_stubs_name_every_public_function():
    import gaplan
    stub = (Path(gaplan.__file__).parent / "__init__.pyi").read_text()
    for name in gaplan.__all__:
        assert f"def {name}(" in stub or f"class {name}" in stub or f"{name}:" in stub, name
    for method in ("plan", "reset", "local_map"):
        assert f"def {method}(self" in stub
    assert "-> object" not in stub and ": object" not in stub
