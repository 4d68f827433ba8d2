"""Every quantity read through Python equals the C++ value bit for bit: the reference is the `meshq`
command's export of the same file (NPY for per-element values and numbers, Matrix Market for
operators, which lists each operator's stored entries column by column, explicit zeros included).
Generated meshes and ../shared/meshes, as general and as manifold meshes.
"""

import numpy as np
import pytest

import meshq
from conftest import GENERATED, SHARED_MESH_DIR, read_mtx, run_cli, shared_mesh, write_obj

INVALID_IND = np.iinfo(np.uint64).max

# The real meshes small enough to compare every quantity (the largest, a bunny of 2.4 MB, is left out
# for time; the command and the module share every code path the sizes would exercise).
SHARED_MESHES = ["tet.obj", "fan3.obj", "sphere_small.ply", "bob_small.ply", "cat_head.obj", "cow.obj", "fox.ply",
                 "dodecahedron_poly.obj", "platonic_shelf.obj", "triple_vierbein.obj", "moebius.obj",
                 "hourglass_ico.obj", "stl_box_ascii.stl", "stl_box_binary.stl", "lego.ply", "spot.obj"]


def as_reference_layout(value, row):
    """The Python value in the layout of the command's NPY export (float64, NaN for INVALID_IND)."""
    if isinstance(value, float):
        return np.array(value)
    if value.dtype == np.uint64:
        out = value.astype(np.float64)
        out[value == INVALID_IND] = np.nan
        return out
    if value.dtype == np.complex128:
        return value.view(np.float64).reshape(value.shape[0], 2)
    return value


def check_matrix(matrix, path, name):
    shape, rows, cols, values = read_mtx(path)
    assert matrix.shape == shape, name
    assert matrix.format == "csc", name
    stored_cols = np.repeat(np.arange(matrix.shape[1]), np.diff(matrix.indptr))
    assert np.array_equal(matrix.indices, rows), f"{name}: row indices differ"
    assert np.array_equal(stored_cols, cols), f"{name}: column structure differs"
    assert matrix.data.dtype == values.dtype, name
    # Bit for bit, except that the text format writes every NaN as "nan" (losing its sign bit).
    got, expected = matrix.data.view(np.float64), values.view(np.float64)
    nan = np.isnan(expected)
    assert np.array_equal(np.isnan(got), nan), f"{name}: NaN entries differ"
    assert got[~nan].tobytes() == expected[~nan].tobytes(), f"{name}: values differ"


def compare_all(cli, path, manifold, tmp_path):
    """Reads `path` in Python and through the command; returns the names compared."""
    try:
        mesh, geometry = meshq.read(path, manifold=manifold)
    except ValueError as error:
        reference = run_cli(cli, path, "vertexIndices", tmp_path / "x.npy", manifold)
        assert reference.returncode != 0, f"Python refused {path} ({error}) but the command read it"
        assert manifold, f"general read of {path} failed: {error}"
        return []
    polygons = not mesh.is_triangular()
    compared = []
    for row in meshq.quantity_table():
        name = row["name"]
        matrix = row["python_type"].startswith("scipy")
        output = tmp_path / (name + (".mtx" if matrix else ".npy"))
        reference = run_cli(cli, path, name, output, manifold)
        if reference.returncode != 0:
            # The command refuses exactly what the library refuses: triangle-only quantities on polygons.
            assert row["triangles_only"] and polygons, f"{name} on {path}: {reference.stderr}"
            with pytest.raises(ValueError, match=name):
                getattr(geometry, row["attribute"])
            continue
        value = getattr(geometry, row["attribute"])
        if matrix:
            check_matrix(value, output, name)
        else:
            expected = np.load(output)
            got = as_reference_layout(value, row)
            assert got.shape == expected.shape, f"{name}: shape {got.shape} != {expected.shape}"
            assert got.tobytes() == expected.tobytes(), f"{name} differs on {path} (manifold={manifold})"
        compared.append(name)
    return compared


@pytest.mark.parametrize("manifold", [False, True], ids=["general", "manifold"])
@pytest.mark.parametrize("name", sorted(GENERATED))
def test_generated_mesh_every_quantity_equals_cpp(cli, tmp_path, name, manifold):
    make, is_manifold = GENERATED[name]
    vertices, faces = make()
    path = tmp_path / f"{name}.obj"
    write_obj(path, vertices, faces)
    compared = compare_all(cli, path, manifold, tmp_path)
    if manifold and not is_manifold:
        assert compared == []
    else:
        assert len(compared) >= 40, compared  # polygon meshes skip only the triangle-only rows


@pytest.mark.parametrize("manifold", [False, True], ids=["general", "manifold"])
@pytest.mark.parametrize("name", SHARED_MESHES)
def test_shared_mesh_every_quantity_equals_cpp(cli, tmp_path, name, manifold):
    compare_all(cli, shared_mesh(name), manifold, tmp_path)


def test_from_arrays_equals_reading_the_file(tmp_path):
    vertices, faces = GENERATED["torus"][0]()
    path = tmp_path / "torus.obj"
    write_obj(path, vertices, faces)
    _, from_file = meshq.read(path)
    mesh, built = meshq.from_arrays(vertices, faces)
    assert np.array_equal(mesh.faces, faces)
    for row in meshq.quantity_table():
        a, b = getattr(from_file, row["attribute"]), getattr(built, row["attribute"])
        if row["python_type"].startswith("scipy"):
            assert (a != b).nnz == 0, row["name"]
        else:
            assert np.asarray(a).tobytes() == np.asarray(b).tobytes(), row["name"]
