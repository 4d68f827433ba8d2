"""Every bad input raises the stated built-in exception with a message naming the problem."""

import os

import numpy as np
import pytest

import meshq
from conftest import GENERATED


def test_missing_file_is_file_not_found(tmp_path):
    path = tmp_path / "nope.obj"
    with pytest.raises(FileNotFoundError, match="nope.obj: file not found"):
        meshq.read(path)


@pytest.mark.skipif(os.geteuid() == 0, reason="skipped: root reads files without read permission")
def test_unreadable_file_is_os_error(tmp_path):
    path = tmp_path / "locked.obj"
    path.write_text("v 0 0 0\n")
    path.chmod(0)
    with pytest.raises(OSError, match="locked.obj: cannot open file"):
        meshq.read(path)


def test_directory_is_os_error_not_file_not_found(tmp_path):
    directory = tmp_path / "dir.obj"
    directory.mkdir()
    with pytest.raises(IsADirectoryError, match="dir.obj: is a directory"):
        meshq.read(directory)


def test_malformed_file_is_value_error_naming_file_and_line(tmp_path):
    path = tmp_path / "bad.obj"
    path.write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n")
    with pytest.raises(ValueError, match=r"bad\.obj, line 4"):
        meshq.read(path)


def test_unknown_extension_is_value_error(tmp_path):
    path = tmp_path / "mesh.xyz"
    path.write_text("")
    with pytest.raises(ValueError, match="mesh.xyz"):
        meshq.read(path)


def test_non_manifold_file_as_manifold_is_value_error(tmp_path):
    path = tmp_path / "fin.obj"
    vertices, faces = GENERATED["fin"][0]()
    meshq.write(meshq.from_arrays(vertices, faces)[1], path)
    meshq.read(path)  # fine as a general mesh
    with pytest.raises(ValueError, match="fin.obj"):
        meshq.read(path, manifold=True)


def test_path_and_type_arguments_are_type_checked():
    with pytest.raises(TypeError, match="path"):
        meshq.read(3)
    with pytest.raises(TypeError, match="type"):
        meshq.read("x.obj", type=3)


TRIANGLE = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0]])


@pytest.mark.parametrize("vertices, faces, error, message", [
    (TRIANGLE.astype(str), [[0, 1, 2]], TypeError, "vertices: expected real coordinates"),
    (TRIANGLE.astype(complex), [[0, 1, 2]], TypeError, "vertices: expected real coordinates"),
    (TRIANGLE[:, :2], [[0, 1, 2]], ValueError, r"vertices: expected shape \(n, 3\), got \(3, 2\)"),
    (np.where(np.eye(3, dtype=bool), np.nan, TRIANGLE)[[0, 1, 2]], [[0, 1, 2]], ValueError,
     "vertices: vertex 0 has a non-finite coordinate"),
    (np.vstack([TRIANGLE, [np.inf, 0, 0]]), [[0, 1, 2]], ValueError, "vertex 3 has a non-finite coordinate"),
    (TRIANGLE, np.array([[0.0, 1, 2]]), TypeError, "faces: expected integer vertex indices, got dtype float64"),
    (TRIANGLE, [[0, 1.5, 2]], TypeError, "faces: face 0: expected integer vertex indices"),
    (TRIANGLE, "012", TypeError, "faces: expected an .* got str"),
    (TRIANGLE, [[0, 1, 2], 7], TypeError, "faces: face 1 is a int"),
    (TRIANGLE, [[0, 1, -2]], ValueError, "face 0 corner 2 has vertex index -2, which is negative"),
    (TRIANGLE, [[0, 1, 3]], ValueError, r"face 0 corner 2 has vertex index 3, which is out of range \(vertices has 3"),
    (TRIANGLE, [[0, 1, 2], [0, 1]], ValueError, "faces: face 1 has 2 vertices; a face needs at least 3"),
    (TRIANGLE, np.array([0, 1, 2]), ValueError, r"faces: expected an \(m, k\) integer array"),
    (np.vstack([TRIANGLE, [5, 5, 5]]), [[0, 1, 2]], ValueError, "vertices: vertex 3 is used by no face"),
    (TRIANGLE, [[0, 1, 2, 1]], ValueError, "face 0.*repeat"),
])
def test_bad_arrays(vertices, faces, error, message):
    with pytest.raises(error, match=message):
        meshq.from_arrays(vertices, faces)


def test_non_manifold_arrays_as_manifold_is_value_error_naming_the_problem():
    vertices, faces = GENERATED["fin"][0]()
    with pytest.raises(ValueError, match="edge|manifold"):
        meshq.from_arrays(vertices, faces, manifold=True)


def test_triangle_only_quantity_on_polygons_is_value_error_naming_it():
    _, geometry = meshq.from_arrays(*GENERATED["prism"][0]())
    with pytest.raises(ValueError, match="cotanLaplacian.*face 0"):
        geometry.cotan_laplacian
    with pytest.raises(ValueError, match="^hodge1: DECOperators: faces must be triangular"):
        geometry.hodge1
    # The failed require left no count behind, and polygon quantities still work.
    assert "CotanLaplacian" not in geometry.required_quantities
    assert geometry.polygon_laplacian.shape == (10, 10)
    with pytest.raises(ValueError, match="cotanLaplacian"):
        geometry.quantity("cotanLaplacian")


def test_edge_length_geometry_bad_lengths():
    mesh, embedded = meshq.from_arrays(*GENERATED["torus"][0]())
    lengths = embedded.edge_lengths.copy()
    with pytest.raises(ValueError, match=r"edge_lengths: expected shape \(%d,\)" % mesh.n_edges):
        meshq.EdgeLengthGeometry(mesh, lengths[:-1])
    lengths[5] = -1.0
    with pytest.raises(ValueError, match="edge 5 has length -1.0"):
        meshq.EdgeLengthGeometry(mesh, lengths)
    lengths[5] = np.nan
    with pytest.raises(ValueError, match="edge 5 has length nan"):
        meshq.EdgeLengthGeometry(mesh, lengths)
    with pytest.raises(ValueError, match="needs vertex positions"):
        meshq.EdgeLengthGeometry(mesh, embedded.edge_lengths).quantity("vertexNormals")


def test_wrong_argument_types():
    mesh, geometry = meshq.from_arrays(*GENERATED["torus"][0]())
    with pytest.raises(TypeError):
        meshq.VertexPositionGeometry("not a mesh", geometry.vertex_positions)
    with pytest.raises(TypeError, match="VertexPositionGeometry"):
        meshq.write(meshq.EdgeLengthGeometry(mesh, geometry.edge_lengths), "x.obj")
    with pytest.raises(ValueError, match=r"vertices: expected shape \(96, 3\)"):
        meshq.VertexPositionGeometry(mesh, geometry.vertex_positions[:-1])


def test_write_to_a_missing_directory_is_os_error(tmp_path):
    _, geometry = meshq.from_arrays(*GENERATED["torus"][0]())
    with pytest.raises(OSError, match="cannot open"):
        meshq.write(geometry, tmp_path / "missing" / "out.obj")
