"""bench/python_numpy_baseline.py's NumPy baselines agree with meshq to 1e-10 (the benchmark's claim of
equal results; its timings are not judged here), on a closed torus and a grid with boundary."""

import importlib.util

import numpy as np

import meshq
from conftest import GENERATED, REPO


def load_baseline():
    spec = importlib.util.spec_from_file_location("python_numpy_baseline", REPO / "bench" / "python_numpy_baseline.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_baselines_agree_with_meshq():
    baseline = load_baseline()
    for name in ["torus", "grid"]:
        V, F = GENERATED[name][0]()
        _, geometry = meshq.from_arrays(V, F)
        for label, attribute, function in baseline.CASES:
            assert baseline.difference(getattr(geometry, attribute), function(V, F)) <= 1e-10, (name, label)
