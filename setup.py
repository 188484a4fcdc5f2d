"""Builds the Python package salto with CMake (pyproject.toml names setuptools as the backend).

    python3 -m venv --system-site-packages V && V/bin/pip install --no-build-isolation .

The extension salto._salto is the CMake target _salto (python/CMakeLists.txt), configured
with the library only (no command, tests, benchmarks or 3D view) for the interpreter that runs
this file; the pure-Python package is python/salto/. Offline: everything comes from Debian
(setuptools, wheel, pybind11-dev, the C++ libraries; docs/install.md).

Environment:
  SALTO_CMAKE_BUILD_DIR  the CMake build folder (default build-python/cmake here; kept between
                         builds, so a second install only rebuilds what changed)
  SALTO_CMAKE_ARGS       more configure arguments, e.g. "-DSALTO_NATIVE=ON"
  CMAKE_BUILD_PARALLEL_LEVEL  compile jobs (default: the processor count)
"""

import os
import re
import shlex
import shutil
import subprocess
import sys
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = Path(__file__).resolve().parent


def cmake_version():
    """The version of project(salto VERSION ...) in CMakeLists.txt, the one place it is written."""
    text = (ROOT / "CMakeLists.txt").read_text()
    m = re.search(r"project\(\s*salto\s+VERSION\s+([0-9]+\.[0-9]+\.[0-9]+)", text)
    if not m:
        sys.exit("setup.py: no project(salto VERSION x.y.z) in CMakeLists.txt")
    return m.group(1)


class CMakeBuild(build_ext):
    """Configures and builds the CMake target _salto, then copies the module where setuptools
    expects the extension."""

    def build_extension(self, ext):
        build_dir = Path(os.environ.get("SALTO_CMAKE_BUILD_DIR", ROOT / "build-python" / "cmake"))
        configure = [
            "cmake", "-S", str(ROOT), "-B", str(build_dir),
            "-DCMAKE_BUILD_TYPE=Release",
            f"-DPython_EXECUTABLE={sys.executable}",
            "-DSALTO_BUILD_PYTHON=ON",
            "-DSALTO_BUILD_CLI=OFF",
            "-DSALTO_BUILD_TESTS=OFF",
            "-DSALTO_BUILD_BENCH=OFF",
            "-DSALTO_BUILD_VIEWER=OFF",
            "-DSALTO_INSTALL=OFF",
        ] + shlex.split(os.environ.get("SALTO_CMAKE_ARGS", ""))
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL", str(os.cpu_count() or 1))
        subprocess.run(configure, check=True)
        subprocess.run(["cmake", "--build", str(build_dir), "--target", "_salto", "-j", jobs],
                       check=True)
        built = sorted((build_dir / "python" / "salto").glob("_salto*.so"))
        if len(built) != 1:
            sys.exit(f"setup.py: expected one _salto module in {build_dir}/python/salto, found {built}")
        target = Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built[0], target)


# setuptools' own files (build/, python/salto.egg-info/ by default) go to build-python/, out of
# the source folders and of build/, the Makefile's CMake build
(ROOT / "build-python").mkdir(exist_ok=True)
setup(
    version=cmake_version(),
    ext_modules=[Extension("salto._salto", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    options={"build": {"build_base": "build-python"}, "egg_info": {"egg_base": "build-python"}},
)
