"""pip install --no-build-isolation .  builds the Python package gaplan with CMake.

Offline, with Debian's python3-setuptools, python3-wheel and pybind11-dev: the extension
is the CMake target gaplan_python (python/CMakeLists.txt), built for the interpreter
that runs pip (a venv's too). GAPLAN_CMAKE_BUILD_DIR=<configured build tree> reuses a
build tree instead of configuring a new one (the packaging test does, to save a rebuild).
"""
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

HERE = Path(__file__).resolve().parent


def project_version():
    # One version, the CMake project's.
    text = (HERE / "CMakeLists.txt").read_text()
    return re.search(r"project\(gaplan VERSION ([0-9.]+)", text).group(1)


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build = os.environ.get("GAPLAN_CMAKE_BUILD_DIR")
        if build:
            build = Path(build).resolve()
        else:
            build = Path(self.build_temp).resolve() / "cmake"
            build.mkdir(parents=True, exist_ok=True)
            gen = ["-G", "Ninja"] if shutil.which("ninja") else []
            subprocess.run(["cmake", "-S", str(HERE), "-B", str(build), *gen, "-DCMAKE_BUILD_TYPE=Release",
                            "-DGAPLAN_BUILD_TESTS=OFF", "-DGAPLAN_BUILD_BENCH=OFF", "-DGAPLAN_BUILD_PYTHON=ON",
                            f"-DPython_EXECUTABLE={sys.executable}"], check=True)
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL", str(os.cpu_count() or 1))
        subprocess.run(["cmake", "--build", str(build), "--target", "gaplan_python", "-j", jobs], check=True)
        built = sorted((build / "python" / "gaplan").glob("_gaplan*.so"))
        if not built:
            raise RuntimeError(f"{build}/python/gaplan: no _gaplan*.so (was pybind11-dev found?)")
        dest = Path(self.get_ext_fullpath(ext.name))
        dest.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built[0], dest)


setup(
    name="gaplan",
    version=project_version(),
    description="A genetic-algorithm local path planner among moving obstacles",
    license="see the repository",
    python_requires=">=3.9",
    packages=["gaplan"],
    package_dir={"gaplan": "python/gaplan"},
    package_data={"gaplan": ["__init__.pyi", "py.typed"]},
    ext_modules=[Extension("gaplan._gaplan", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    zip_safe=False,
)
