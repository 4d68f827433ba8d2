"""The memory every quantity adds, from Python against C++: the Python layer hands out views of the
library's own buffers, so requiring every quantity through the attributes must add what the same
requires add in a C++ program (tests/tools/memory_probe.cpp), within a few percent.

Both sides run in a fresh process on the same generated mesh: read it, note the resident size, require
every quantity that applies, and report the peak resident size (getrusage) minus the size after the read.
"""

import json
import os
import subprocess
import sys

import pytest

from conftest import torus, write_obj

PYTHON_SIDE = """
import json, resource, sys
import meshq
import scipy.sparse  # imported before the measurement: loading SciPy is not memory the quantities add

def resident_mb():
    with open("/proc/self/status") as status:
        for line in status:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024

mesh, geometry = meshq.read(sys.argv[1])
after_read = resident_mb()
for row in meshq.quantity_table():
    if mesh.is_triangular() or not row["triangles_only"]:
        getattr(geometry, row["attribute"])
peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
print(json.dumps({"after_read_mb": after_read, "peak_mb": peak, "added_peak_mb": peak - after_read}))
"""


def run_json(command):
    done = subprocess.run(command, capture_output=True, text=True, timeout=600, env=dict(os.environ))
    assert done.returncode == 0, f"{command[0]} failed: {done.stderr}"
    return json.loads(done.stdout.strip().splitlines()[-1])


def test_every_quantity_adds_the_same_memory_from_python_as_in_cpp(tmp_path):
    probe = os.environ.get("MESHQ_MEMORY_PROBE")
    if not probe or not os.access(probe, os.X_OK):
        pytest.skip("skipped: the C++ memory probe is not built (ctest sets MESHQ_MEMORY_PROBE)")
    path = tmp_path / "torus.obj"
    write_obj(path, *torus(n_around=500, n_tube=250))  # 125,000 vertices, 250,000 faces
    python = run_json([sys.executable, "-c", PYTHON_SIDE, str(path)])
    cpp = run_json([probe, str(path)])
    # Guard: the quantities must dominate what is measured (several hundred MB for this mesh), or
    # the comparison would say nothing.
    assert cpp["added_peak_mb"] > 200, cpp
    ratio = python["added_peak_mb"] / cpp["added_peak_mb"]
    assert 0.97 <= ratio <= 1.03, f"Python {python} against C++ {cpp}: ratio {ratio:.4f}"
