#!/usr/bin/env python3
"""The first eigenpairs of the Laplace-Beltrami operator of a mesh, and a picture of one eigenfunction.

Solves L u = lambda M u for the cotan Laplacian L and the lumped mass matrix M (both straight from
meshq's caches, as SciPy sparse matrices) with scipy.sparse.linalg.eigsh in shift-invert mode, and
draws eigenfunction K on the surface with matplotlib (Debian: python3-matplotlib).

    PYTHONPATH=build/python /usr/bin/python3 examples/laplace_eigenfunctions.py ../shared/meshes/spot.obj \
        --count 50 --draw 10 --output spot_eigenfunction_10.png
"""

import argparse
import sys

import numpy as np
import scipy.sparse.linalg

import meshq


def eigenpairs(geometry, count):
    """(eigenvalues ascending, eigenvectors M-orthonormal as columns) of L u = lambda M u."""
    L = geometry.cotan_laplacian
    M = geometry.vertex_lumped_mass_matrix
    # Shift-invert about a small negative sigma: L is positive semidefinite with a zero eigenvalue per
    # closed component, so L - sigma M is positive definite and the eigenvalues nearest sigma come first.
    values, vectors = scipy.sparse.linalg.eigsh(L, k=count, M=M, sigma=-1e-8, which="LM")
    order = np.argsort(values)
    return values[order], vectors[:, order]


def draw(mesh, geometry, function, path, title, up="y"):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    # A rotation taking the mesh's up axis to matplotlib's z.
    rotate = {"x": lambda q: q[:, [1, 2, 0]], "y": lambda q: np.stack([q[:, 0], -q[:, 2], q[:, 1]], 1),
              "z": lambda q: q}[up]
    p = rotate(np.asarray(geometry.vertex_positions))
    offsets, indices = mesh.face_offsets, mesh.face_vertex_indices
    polygons = [p[indices[offsets[f]:offsets[f + 1]]] for f in range(mesh.n_faces)]
    face_values = np.array([function[indices[offsets[f]:offsets[f + 1]]].mean() for f in range(mesh.n_faces)])
    limit = np.abs(face_values).max() or 1.0
    colours = plt.get_cmap("coolwarm")((face_values / limit + 1) / 2)
    # Light the faces by their normals so the shape reads.
    light = np.array([0.3, 0.5, 0.8]) / np.linalg.norm([0.3, 0.5, 0.8])
    shade = 0.55 + 0.45 * np.clip(rotate(geometry.face_normals) @ light, 0, 1)
    colours[:, :3] *= shade[:, None]
    figure = plt.figure(figsize=(6, 6))
    axes = figure.add_subplot(projection="3d")
    axes.add_collection3d(Poly3DCollection(polygons, facecolors=colours, edgecolors="none"))
    centre, radius = (p.max(axis=0) + p.min(axis=0)) / 2, (p.max(axis=0) - p.min(axis=0)).max() / 2
    for set_limits, c in zip((axes.set_xlim, axes.set_ylim, axes.set_zlim), centre):
        set_limits(c - radius, c + radius)
    axes.set_axis_off()
    axes.view_init(elev=20, azim=-60)
    axes.set_title(title)
    figure.savefig(path, dpi=120, bbox_inches="tight")
    plt.close(figure)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("mesh", help="mesh file (obj, ply, off, stl)")
    parser.add_argument("--count", type=int, default=50, help="number of eigenpairs (default 50)")
    parser.add_argument("--draw", type=int, default=10, help="index of the eigenfunction to draw (default 10)")
    parser.add_argument("--output", default="eigenfunction.png", help="picture file (default eigenfunction.png)")
    parser.add_argument("--up", choices="xyz", default="y", help="the mesh's up axis (default y, as spot's)")
    args = parser.parse_args(argv)
    if not 0 <= args.draw < args.count:
        parser.error(f"--draw must be in [0, {args.count})")
    mesh, geometry = meshq.read(args.mesh)
    values, vectors = eigenpairs(geometry, args.count)
    print(f"{args.mesh}: {mesh.n_vertices} vertices; first eigenvalues " +
          ", ".join(f"{v:.6g}" for v in values[:8]) + ", ...")
    title = f"eigenfunction {args.draw}, lambda = {values[args.draw]:.4g}"
    draw(mesh, geometry, vectors[:, args.draw], args.output, title, args.up)
    print(f"wrote {args.output}")
    return values, vectors


if __name__ == "__main__":
    main(sys.argv[1:])
