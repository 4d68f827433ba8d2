"""examples/laplace_eigenfunctions.py: the spectrum of a sphere matches l(l + 1) with multiplicities
2l + 1, the eigenvectors are M-orthonormal, and the picture is written."""

import importlib.util

import numpy as np
import pytest

import meshq
from conftest import REPO, shared_mesh


def load_example():
    path = REPO / "examples" / "laplace_eigenfunctions.py"
    spec = importlib.util.spec_from_file_location("laplace_eigenfunctions", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def uv_sphere(n_lat=30, n_lon=60):
    """Unit sphere: two poles and n_lat - 1 rings of n_lon vertices."""
    rings = []
    for i in range(1, n_lat):
        theta = np.pi * i / n_lat
        phi = 2 * np.pi * np.arange(n_lon) / n_lon
        rings.append(np.stack([np.sin(theta) * np.cos(phi), np.sin(theta) * np.sin(phi),
                               np.full(n_lon, np.cos(theta))], 1))
    vertices = np.concatenate([[[0, 0, 1]], *rings, [[0, 0, -1]]])
    ring = lambda i, j: 1 + i * n_lon + (j % n_lon)  # noqa: E731
    south = len(vertices) - 1
    faces = [[0, ring(0, j), ring(0, j + 1)] for j in range(n_lon)]
    for i in range(n_lat - 2):
        for j in range(n_lon):
            faces.append([ring(i, j), ring(i + 1, j), ring(i + 1, j + 1)])
            faces.append([ring(i, j), ring(i + 1, j + 1), ring(i, j + 1)])
    faces += [[south, ring(n_lat - 2, j + 1), ring(n_lat - 2, j)] for j in range(n_lon)]
    return vertices, np.array(faces)


def test_sphere_spectrum():
    example = load_example()
    _, geometry = meshq.from_arrays(*uv_sphere())
    values, vectors = example.eigenpairs(geometry, 16)
    exact = np.repeat([0, 2, 6, 12], [1, 3, 5, 7])
    assert abs(values[0]) < 1e-8
    assert np.allclose(values[1:], exact[1:], rtol=0.03)
    M = geometry.vertex_lumped_mass_matrix
    assert np.allclose(vectors.T @ (M @ vectors), np.eye(16), atol=1e-8)


def test_example_draws_spot(tmp_path):
    pytest.importorskip("matplotlib", reason="skipped: matplotlib (Debian python3-matplotlib) is not installed")
    example = load_example()
    output = tmp_path / "spot.png"
    arguments = [str(shared_mesh("spot.obj")), "--count", "50", "--draw", "10", "--output", str(output)]
    values, vectors = example.main(arguments)
    assert values.shape == (50,) and np.all(np.diff(values) >= -1e-9) and abs(values[0]) < 1e-8
    assert output.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and output.stat().st_size > 10000
