"""meshq.robust_laplacian: the tufted Laplacian (Sharp & Crane 2020) from arrays. Checked against the
C++ reference through the `meshq` command (bit for bit), against the plain cotan Laplacian where the
mesh is already Delaunay, and for the properties the paper proves on non-manifold and degenerate
input: symmetric, rows summing to 0, non-positive off-diagonals, PSD, positive mass summing to the area.
"""

import subprocess

import numpy as np
import pytest

import meshq
from conftest import non_manifold_fin, read_mtx, torus, write_obj


def icosahedron():
    t = (1 + 5 ** 0.5) / 2
    v = np.array([[-1, t, 0], [1, t, 0], [-1, -t, 0], [1, -t, 0], [0, -1, t], [0, 1, t], [0, -1, -t], [0, 1, -t],
                  [t, 0, -1], [t, 0, 1], [-t, 0, -1], [-t, 0, 1]], dtype=float)
    f = np.array([[0, 11, 5], [0, 5, 1], [0, 1, 7], [0, 7, 10], [0, 10, 11], [1, 5, 9], [5, 11, 4], [11, 10, 2],
                  [10, 7, 6], [7, 1, 8], [3, 9, 4], [3, 4, 2], [3, 2, 6], [3, 6, 8], [3, 8, 9], [4, 9, 5],
                  [2, 4, 11], [6, 2, 10], [8, 6, 7], [9, 8, 1]])
    return v / np.linalg.norm(v, axis=1)[:, None], f


def soup():
    """A fin soup: the non-manifold fin, a duplicated face, a zero-area face and a needle."""
    v, f = non_manifold_fin()
    v = np.vstack([v, [[0.25, 0, 0], [3, 0.001, 0]]])          # 5: on edge 0-1; 6: far along x
    f = np.vstack([f, [[0, 1, 2], [0, 5, 2], [1, 6, 2]]])     # duplicate, (0, 5, 2) next to a zero-area one
    f = np.vstack([f, [[0, 5, 1]]])                           # zero area: 5 lies on 0-1
    return v, f


def area(vertices, faces, factor=0.0):
    """The total area after intrinsic mollification: every length + eps, eps = max(0, max over corners of
    l_C - l_A - l_B + delta), delta = factor x the mean edge length (each edge once); Heron's formula."""
    sides = np.stack([np.linalg.norm(vertices[faces[:, (k + 1) % 3]] - vertices[faces[:, k]], axis=1)
                      for k in range(3)], axis=1)
    edges = {tuple(sorted((int(face[k]), int(face[(k + 1) % 3])))) for face in faces for k in range(3)}
    mean = np.mean([np.linalg.norm(vertices[a] - vertices[b]) for a, b in edges])
    eps = 0.0
    if factor > 0:
        for k in range(3):
            eps = max(eps, float((sides[:, k] - sides[:, (k + 1) % 3] - sides[:, (k + 2) % 3]).max() + factor * mean))
    a, b, c = (sides + eps).T
    s = (a + b + c) / 2
    return np.sqrt(np.maximum(0, s * (s - a) * (s - b) * (s - c))).sum()


def check_properties(L, M, total_area, used):
    dense = L.toarray()
    scale = np.abs(dense).max()
    assert np.array_equal(dense, dense.T)
    np.testing.assert_allclose(dense.sum(axis=1), 0, atol=1e-12 * scale)
    off = dense - np.diag(np.diag(dense))
    assert off.max() <= 1e-5 * max(1, scale)
    assert np.linalg.eigvalsh(dense).min() >= -1e-10 * scale
    mass = M.diagonal()
    assert M.nnz == M.shape[0]
    assert (mass[used] > 0).all()
    np.testing.assert_allclose(mass.sum(), total_area, rtol=1e-10)


def test_equals_cotan_laplacian_on_a_delaunay_mesh():
    v, f = icosahedron()
    L, M = meshq.robust_laplacian(v, f)
    mesh, geometry = meshq.from_arrays(v, f)
    scale = abs(geometry.cotan_laplacian).max()
    assert abs(L - geometry.cotan_laplacian).max() <= 1e-13 * scale
    assert abs(M - geometry.vertex_lumped_mass_matrix).max() <= 1e-15 * M.max()


def test_properties_on_a_non_manifold_degenerate_soup():
    v, f = soup()
    for factor in (1e-5, 1e-3):
        L, M = meshq.robust_laplacian(v, f, mollify_factor=factor)
        assert L.shape == (len(v), len(v))
        check_properties(L, M, area(v, f, factor), np.ones(len(v), bool))


def test_isolated_vertices_get_zero_rows():
    v, f = torus(10, 6)
    extra = np.vstack([v, [[9.0, 9.0, 9.0]]])
    L, M = meshq.robust_laplacian(extra, f)
    L0, M0 = meshq.robust_laplacian(v, f)
    n = len(v)
    assert L[n].nnz == 0 and L[:, n].nnz == 0 and M[n, n] == 0
    assert abs(L[:n, :n] - L0).max() == 0 and abs(M[:n, :n] - M0).max() == 0
    check_properties(L0, M0, area(v, f), np.ones(n, bool))


def test_matches_the_command_line_tool(cli, tmp_path):
    v, f = soup()
    path = tmp_path / "soup.obj"
    write_obj(path, v, f)
    for factor in (1e-5, 0.01):
        L, M = meshq.robust_laplacian(v, f, mollify_factor=factor)
        for name, matrix in (("tuftedLaplacian", L), ("tuftedLumpedMassMatrix", M)):
            out = tmp_path / (name + ".mtx")
            result = subprocess.run([cli, "--quiet", "compute", str(path), "--quantity", name, "--output", str(out),
                                     "--mollify-factor", repr(factor)], capture_output=True, text=True, timeout=600)
            assert result.returncode == 0, result.stderr
            shape, rows, cols, values = read_mtx(out)
            coo = matrix.tocoo()
            assert shape == matrix.shape
            assert sorted(zip(rows, cols, values)) == sorted(zip(coo.row, coo.col, coo.data))


def test_bad_arguments():
    v, f = icosahedron()
    with pytest.raises(ValueError, match="mollify_factor"):
        meshq.robust_laplacian(v, f, mollify_factor=-1)
    with pytest.raises(ValueError, match="mollify_factor"):
        meshq.robust_laplacian(v, f, mollify_factor=float("nan"))
    with pytest.raises(TypeError, match="mollify_factor"):
        meshq.robust_laplacian(v, f, mollify_factor="small")
    with pytest.raises(ValueError, match="face 0 corner 0"):
        meshq.robust_laplacian(v, np.array([[12, 1, 2]]))
    bad = v.copy()
    bad[3, 1] = np.inf
    with pytest.raises(ValueError, match="vertex 3"):
        meshq.robust_laplacian(bad, f)
