"""Builds meshq._meshq with the project's CMake for `pip install --no-build-isolation .` (see pyproject.toml).

The extension is the CMake target meshq_python (python/CMakeLists.txt), configured for the running
interpreter with MESHQ_BUILD_PYTHON=ON and without the C++ tests; its shared library is copied into the
wheel's meshq/ directory. CMAKE_BUILD_PARALLEL_LEVEL sets the build's job count (default 2);
MESHQ_CMAKE_BUILD_DIR reuses an existing build directory (e.g. `build`, configured for the same
interpreter) instead of configuring a fresh one, so only what is out of date is rebuilt.
"""

import os
import pathlib
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        source = pathlib.Path(__file__).resolve().parent
        existing = os.environ.get("MESHQ_CMAKE_BUILD_DIR")
        if existing:
            build = (source / existing).resolve()
        else:
            build = pathlib.Path(self.build_temp).resolve() / "cmake"
            build.mkdir(parents=True, exist_ok=True)
            subprocess.check_call(["cmake", "-S", str(source), "-B", str(build), "-DCMAKE_BUILD_TYPE=Release",
                                   "-DMESHQ_BUILD_TESTS=OFF", "-DMESHQ_BUILD_PYTHON=ON",
                                   f"-DPython_EXECUTABLE={sys.executable}"])
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL", "2")
        subprocess.check_call(["cmake", "--build", str(build), "--target", "meshq_python", "-j", jobs])
        built = next((build / "python" / "meshq").glob("_meshq*.so"))
        target = pathlib.Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(built, target)


setup(ext_modules=[Extension("meshq._meshq", sources=[])], cmdclass={"build_ext": CMakeBuild})
