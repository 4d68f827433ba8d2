"""Shared helpers of the meshq pytest suite: generated meshes, the real meshes of ../shared/meshes and
the `meshq` command (its NPY / Matrix Market export is the C++ reference the Python values must equal).

ctest sets MESHQ_CLI (the built command) and MESHQ_SHARED_MESH_DIR; tests that need what is absent
skip with a visible reason (pytest -rs prints them).
"""

import os
import pathlib
import subprocess

# The BLAS on one thread, as in meshq-batch's Dask workers (their default environment): a
# multithreaded OpenBLAS changes the last bits of LAPACK / ARPACK results (the eigenpairs) with its
# thread count, and the batch tests compare the workers' .npz files with results computed here bit
# for bit. Set before NumPy loads the BLAS.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402
import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]
SHARED_MESH_DIR = pathlib.Path(os.environ.get("MESHQ_SHARED_MESH_DIR", REPO.parent / "shared" / "meshes"))


def cli_path():
    path = os.environ.get("MESHQ_CLI", str(REPO / "build" / "meshq"))
    return path if os.path.isfile(path) and os.access(path, os.X_OK) else None


@pytest.fixture(scope="session")
def cli():
    path = cli_path()
    if path is None:
        pytest.skip("skipped: the meshq command is not built (set MESHQ_CLI)")
    return path


def shared_mesh(name):
    path = SHARED_MESH_DIR / name
    if not path.is_file():
        pytest.skip(f"skipped: {path} is absent (../shared/meshes)")
    return path


# ---- Generated meshes (vertices (n, 3) float64, faces (m, k) int or a list of lists).

def torus(n_around=12, n_tube=8, major=2.0, minor=0.7):
    """A closed triangulated torus (genus 1), counter-clockwise from outside."""
    i, j = np.meshgrid(np.arange(n_around), np.arange(n_tube), indexing="ij")
    u = 2 * np.pi * i.ravel() / n_around
    v = 2 * np.pi * j.ravel() / n_tube
    vertices = np.stack([(major + minor * np.cos(v)) * np.cos(u), (major + minor * np.cos(v)) * np.sin(u),
                         minor * np.sin(v)], axis=1)
    index = lambda a, b: (a % n_around) * n_tube + (b % n_tube)  # noqa: E731
    faces = []
    for a in range(n_around):
        for b in range(n_tube):
            faces.append([index(a, b), index(a + 1, b), index(a + 1, b + 1)])
            faces.append([index(a, b), index(a + 1, b + 1), index(a, b + 1)])
    return vertices, np.array(faces, dtype=np.int64)


def bumpy_grid(n=7, quads=False):
    """A disk-like grid z = small bump over [0, 1]^2 (boundary), triangles or quads."""
    x, y = np.meshgrid(np.linspace(0, 1, n), np.linspace(0, 1, n), indexing="ij")
    z = 0.2 * np.sin(3 * x) * np.cos(2 * y)
    vertices = np.stack([x.ravel(), y.ravel(), z.ravel()], axis=1)
    index = lambda a, b: a * n + b  # noqa: E731
    faces = []
    for a in range(n - 1):
        for b in range(n - 1):
            if quads:
                faces.append([index(a, b), index(a + 1, b), index(a + 1, b + 1), index(a, b + 1)])
            else:
                faces.append([index(a, b), index(a + 1, b), index(a + 1, b + 1)])
                faces.append([index(a, b), index(a + 1, b + 1), index(a, b + 1)])
    return vertices, np.array(faces, dtype=np.int64)


def mixed_polygons():
    """A closed polygon mesh of mixed degrees: a slanted prism over a pentagon (two pentagons, five quads)."""
    angles = 2 * np.pi * np.arange(5) / 5
    bottom = np.stack([np.cos(angles), np.sin(angles), np.zeros(5)], axis=1)
    top = bottom + np.array([0.1, 0.0, 1.3])
    vertices = np.concatenate([bottom, top])
    faces = [[4, 3, 2, 1, 0], [5, 6, 7, 8, 9]]
    for k in range(5):
        faces.append([k, (k + 1) % 5, 5 + (k + 1) % 5, 5 + k])
    return vertices, faces


def non_manifold_fin():
    """Three triangles on one edge (an edge of three faces): a general mesh, not manifold."""
    vertices = np.array([[0, 0, 0], [1, 0, 0], [0.5, 1, 0], [0.5, -1, 0], [0.5, 0, 1]], dtype=float)
    faces = np.array([[0, 1, 2], [1, 0, 3], [0, 1, 4]])
    return vertices, faces


GENERATED = {
    "torus": (torus, True),
    "grid": (bumpy_grid, True),
    "quad_grid": (lambda: bumpy_grid(6, quads=True), True),
    "prism": (mixed_polygons, True),
    "fin": (non_manifold_fin, False),
}


def write_obj(path, vertices, faces):
    """OBJ with %.17g coordinates (round-trips every double)."""
    with open(path, "w") as out:
        for p in vertices:
            out.write("v %.17g %.17g %.17g\n" % tuple(p))
        for face in faces:
            out.write("f " + " ".join(str(int(i) + 1) for i in face) + "\n")


# ---- The C++ reference: `meshq compute MESH --quantity NAME --output FILE`.

def run_cli(cli, mesh_path, name, output, manifold):
    command = [cli, "--quiet", "compute", str(mesh_path), "--quantity", name, "--output", str(output)]
    if manifold:
        command.append("--manifold")
    return subprocess.run(command, capture_output=True, text=True, timeout=600)


def read_mtx(path):
    """(shape, rows, cols, values) of a Matrix Market coordinate file, in file order (0-based)."""
    with open(path) as stream:
        header = stream.readline()
        complex_field = " complex " in header
        line = stream.readline()
        while line.startswith("%"):
            line = stream.readline()
        n_rows, n_cols, nnz = (int(t) for t in line.split())
        rows = np.empty(nnz, np.int64)
        cols = np.empty(nnz, np.int64)
        values = np.empty(nnz, np.complex128 if complex_field else np.float64)
        for k in range(nnz):
            tokens = stream.readline().split()
            rows[k] = int(tokens[0]) - 1
            cols[k] = int(tokens[1]) - 1
            values[k] = complex(float(tokens[2]), float(tokens[3])) if complex_field else float(tokens[2])
    return (n_rows, n_cols), rows, cols, values
