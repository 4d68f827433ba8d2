#!/usr/bin/env python3
"""meshq from Python against what a Python user writes without it, and the Python layer's overhead.

1. Vectorised NumPy / SciPy baselines (below) of the cotan Laplacian, the lumped mass matrix, the
   angle-defect Gaussian curvature and angle-weighted vertex normals, timed against meshq's
   attributes on a fresh geometry, both single-threaded (meshq.set_num_threads(1); NumPy's own
   element-wise code is single-threaded), and checked to agree to 1e-10 (relative to each
   quantity's largest magnitude).
2. "Require everything": the time of the first access to every quantity (C++ computes plus the
   Python layer) against a second pass over the same attributes, which is the Python layer alone
   (the caches are warm: a lookup and a new NumPy view / csc_matrix per attribute).
3. With --memory-probe BUILD/bench/meshq_bench_memory: the memory every quantity adds, from Python
   against C++, each in a fresh process. Python: peak RSS after requiring every attribute minus the
   RSS once meshq.read has returned. C++ (bench/memory_probe.cpp): the peak added by the
   everything-general step minus that of construct-general (the mesh alone), i.e. the geometry and
   its quantities; the C++ side also holds one extra copy of the positions (VertexData, 24 bytes a
   vertex), which this difference does not remove.

Usage: PYTHONPATH=build/python /usr/bin/python3 bench/python_numpy_baseline.py [MESH] [--repeat N]
       [--memory-probe PROBE]
MESH defaults to ../shared/meshes/spot.obj; the targets are stated for spot x 4
(bench/generate_meshes.sh writes build-bench/tmp/bench-meshes/spot_4.obj). Triangle meshes only.
"""

import argparse
import json
import os
import pathlib
import subprocess
import sys
import time

import numpy as np
import scipy.sparse

import meshq


# ---- The baselines: plain vectorised NumPy over the (F, 3) face array.

def corner_angles(V, F):
    """(F, 3) interior angle at each corner, atan2(|a x b|, a . b) of the two sides leaving it."""
    angles = np.empty(F.shape, dtype=float)
    for k in range(3):
        a = V[F[:, (k + 1) % 3]] - V[F[:, k]]
        b = V[F[:, (k + 2) % 3]] - V[F[:, k]]
        angles[:, k] = np.arctan2(np.linalg.norm(np.cross(a, b), axis=1), np.einsum("ij,ij->i", a, b))
    return angles


def cotan_laplacian(V, F):
    """L_ij = -1/2 (cot alpha + cot beta) over the two corners opposite edge ij, L_ii = -sum_j L_ij."""
    n = len(V)
    rows, cols, weights = [], [], []
    for k in range(3):
        i, j, o = F[:, (k + 1) % 3], F[:, (k + 2) % 3], F[:, k]  # corner o is opposite edge (i, j)
        a, b = V[i] - V[o], V[j] - V[o]
        cot = np.einsum("ij,ij->i", a, b) / np.linalg.norm(np.cross(a, b), axis=1)
        rows += [i, j]
        cols += [j, i]
        weights += [-0.5 * cot, -0.5 * cot]
    off = scipy.sparse.coo_matrix((np.concatenate(weights), (np.concatenate(rows), np.concatenate(cols))),
                                  shape=(n, n)).tocsc()
    return off - scipy.sparse.diags(np.asarray(off.sum(axis=1)).ravel())


def face_areas(V, F):
    return 0.5 * np.linalg.norm(np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]]), axis=1)


def lumped_mass(V, F):
    """diag(A*_v), one third of each incident triangle's area."""
    dual = np.bincount(F.ravel(), weights=np.repeat(face_areas(V, F) / 3, 3), minlength=len(V))
    return scipy.sparse.diags(dual, format="csc")


def boundary_vertices(F, n):
    edges = np.sort(np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]]), axis=1)
    unique, counts = np.unique(edges, axis=0, return_counts=True)
    boundary = np.zeros(n, dtype=bool)
    boundary[unique[counts == 1].ravel()] = True
    return boundary


def angle_defect(V, F):
    """K_v = 2 pi - sum of corner angles at interior vertices, 0 at boundary vertices."""
    sums = np.bincount(F.ravel(), weights=corner_angles(V, F).ravel(), minlength=len(V))
    K = 2 * np.pi - sums
    K[boundary_vertices(F, len(V))] = 0.0
    return K


def vertex_normals(V, F):
    """N_v = unit(sum over v's corners of theta_c n_f)."""
    n = np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]])
    n /= np.linalg.norm(n, axis=1)[:, None]
    weighted = corner_angles(V, F)[:, :, None] * n[:, None, :]
    N = np.zeros_like(V)
    for axis in range(3):
        N[:, axis] = np.bincount(F.ravel(), weights=weighted[:, :, axis].ravel(), minlength=len(V))
    return N / np.linalg.norm(N, axis=1)[:, None]


CASES = [
    ("cotan Laplacian", "cotan_laplacian", cotan_laplacian),
    ("lumped mass", "vertex_lumped_mass_matrix", lumped_mass),
    ("angle-defect K", "vertex_gaussian_curvatures", angle_defect),
    ("vertex normals", "vertex_normals", vertex_normals),
]


def difference(a, b):
    """max |a - b| / max |b| (dense or sparse)."""
    if scipy.sparse.issparse(a):
        d, scale = abs(a - b).max(), abs(b).max()
    else:
        d, scale = np.abs(np.asarray(a) - b).max(), np.abs(b).max()
    return float(d / scale) if scale > 0 else float(d)


def best_time(function, repeat):
    best = float("inf")
    for _ in range(repeat):
        start = time.perf_counter()
        function()
        best = min(best, time.perf_counter() - start)
    return best


def compare_baselines(path, repeat):
    """[(case, numpy seconds, meshq seconds, relative difference)]."""
    mesh, geometry = meshq.read(path)
    if not mesh.is_triangular():
        raise SystemExit(f"{path}: the baselines need a triangle mesh")
    V, F = np.array(geometry.vertex_positions), mesh.faces
    results = []
    meshq.set_num_threads(1)
    try:
        for label, attribute, baseline in CASES:
            reference = baseline(V, F)
            numpy_time = best_time(lambda: baseline(V, F), repeat)

            def fresh():
                _, g = meshq.from_arrays(V, F)
                return g

            def with_meshq():
                getattr(fresh_geometry[0], attribute)

            times = []
            for _ in range(repeat):  # a fresh geometry each time: nothing cached (mesh building not timed)
                fresh_geometry = [fresh()]
                times.append(best_time(with_meshq, 1))
            value = getattr(fresh_geometry[0], attribute)
            results.append((label, numpy_time, min(times), difference(value, reference)))
    finally:
        meshq.set_num_threads(0)
    return results


def everything_overhead(path):
    """(first pass seconds, best of 5 second passes in seconds, number of quantities) over every attribute."""
    mesh, geometry = meshq.read(path)
    rows = [r for r in meshq.quantity_table() if not (r["triangles_only"] and not mesh.is_triangular())]
    start = time.perf_counter()
    for row in rows:
        getattr(geometry, row["attribute"])
    first = time.perf_counter() - start
    second = best_time(lambda: [getattr(geometry, row["attribute"]) for row in rows], 5)
    return first, second, len(rows)


PYTHON_MEMORY = """
import json, resource, sys
import meshq

def resident_mb():
    with open("/proc/self/status") as status:
        for line in status:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024

mesh, geometry = meshq.read(sys.argv[1])
after_read = resident_mb()
rows = [r for r in meshq.quantity_table() if not (r["triangles_only"] and not mesh.is_triangular())]
for row in rows:
    getattr(geometry, row["attribute"])
peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
print(json.dumps({"after_read_mb": after_read, "peak_mb": peak, "added_peak_mb": peak - after_read}))
"""


def memory_comparison(path, probe):
    """(Python added MB, C++ added MB, C++ results MB) for every quantity, each in a fresh process."""
    def run(command):
        out = subprocess.run(command, check=True, capture_output=True, text=True, env=os.environ).stdout
        return json.loads(out.strip().splitlines()[-1])
    python = run([sys.executable, "-c", PYTHON_MEMORY, path])
    everything = run([probe, "everything-general", path])
    construct = run([probe, "construct-general", path])
    return python["added_peak_mb"], everything["added_peak_mb"] - construct["added_peak_mb"], everything["results_mb"]


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    default = pathlib.Path(__file__).resolve().parents[2] / "shared" / "meshes" / "spot.obj"
    parser.add_argument("mesh", nargs="?", default=str(default))
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--memory-probe", help="the meshq_bench_memory binary of a benchmark build")
    args = parser.parse_args(argv)
    print(f"mesh {args.mesh}")
    print(f"{'case':<18} {'NumPy [ms]':>11} {'meshq [ms]':>11} {'speed-up':>9} {'max rel. diff':>14}")
    results = compare_baselines(args.mesh, args.repeat)
    for label, numpy_time, meshq_time, diff in results:
        print(f"{label:<18} {1e3 * numpy_time:11.2f} {1e3 * meshq_time:11.2f} {numpy_time / meshq_time:8.1f}x "
              f"{diff:14.2e}")
    first, second, count = everything_overhead(args.mesh)
    print(f"require everything ({count} quantities, default threads): first access {1e3 * first:.1f} ms, "
          f"Python layer alone (second pass) {1e3 * second:.2f} ms = {100 * second / first:.2f} % "
          f"({1e6 * second / count:.1f} us per cached access)")
    if args.memory_probe:
        python_mb, cpp_mb, results_mb = memory_comparison(args.mesh, args.memory_probe)
        print(f"memory every quantity adds: Python {python_mb:.0f} MB, C++ {cpp_mb:.0f} MB "
              f"(Python / C++ = {python_mb / cpp_mb:.3f}); the results themselves {results_mb:.0f} MB")
    return results


if __name__ == "__main__":
    main(sys.argv[1:])
