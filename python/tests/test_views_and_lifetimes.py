"""Zero copy, read-only views, lifetimes, refresh / purge / unrequire, and the caching rule."""

import gc
import weakref

import numpy as np
import pytest
import scipy.sparse

import meshq
from conftest import GENERATED


def torus_geometry():
    return meshq.from_arrays(*GENERATED["torus"][0](), manifold=True)


def grid_geometry(manifold):
    return meshq.from_arrays(*GENERATED["grid"][0](), manifold=manifold)


def owner_of(array):
    base = array
    while isinstance(base, np.ndarray):
        base = base.base
    return base


def test_two_accesses_share_the_cache_memory_and_are_read_only():
    _, geometry = torus_geometry()
    for attribute in ["vertex_gaussian_curvatures", "face_normals", "halfedge_vectors_in_face", "face_tangent_basis",
                      "vertex_indices", "corner_angles"]:
        a, b = getattr(geometry, attribute), getattr(geometry, attribute)
        assert np.shares_memory(a, b), attribute
        assert not a.flags.writeable and not a.flags.owndata, attribute
        assert isinstance(owner_of(a), meshq._meshq._BufferOwner), attribute
        with pytest.raises(ValueError):
            a[0] = 0
    assert geometry.vertex_positions.base is geometry  # the input: the geometry itself keeps it


def test_sparse_matrices_view_the_assembled_operator():
    _, geometry = torus_geometry()
    for attribute in ["cotan_laplacian", "vertex_connection_laplacian", "hodge1", "polygon_d0"]:
        a, b = getattr(geometry, attribute), getattr(geometry, attribute)
        assert scipy.sparse.isspmatrix_csc(a)
        for part in ["data", "indices", "indptr"]:
            assert np.shares_memory(getattr(a, part), getattr(b, part)), (attribute, part)
            assert not getattr(a, part).flags.writeable
    assert geometry.vertex_connection_laplacian.dtype == np.complex128
    L = geometry.cotan_laplacian
    assert abs(L - L.T).max() == 0 and np.allclose(L @ np.ones(L.shape[0]), 0, atol=1e-12)


def test_corner_quantities_are_a_copy_only_on_a_manifold_mesh_with_boundary():
    _, closed = torus_geometry()
    assert np.shares_memory(closed.corner_angles, closed.corner_angles)
    mesh, with_boundary = grid_geometry(manifold=True)
    assert mesh.n_exterior_halfedges > 0
    a, b = with_boundary.corner_angles, with_boundary.corner_angles
    assert a.shape == (mesh.n_corners,) and a.flags.owndata and not np.shares_memory(a, b)
    # One row per corner in corner order: each face's angles sum to pi.
    face_of_corner = mesh.halfedge_face[mesh.corner_halfedge]
    sums = np.bincount(face_of_corner, weights=a)
    assert np.allclose(sums, np.pi, atol=1e-12)
    general_mesh, general = grid_geometry(manifold=False)
    assert np.shares_memory(general.corner_angles, general.corner_angles)

    def by_face_and_vertex(m, angles):  # the two meshes number corners differently
        h = m.corner_halfedge
        return angles[np.argsort(m.halfedge_face[h] * m.n_vertices + m.halfedge_tail[h])]

    assert by_face_and_vertex(general_mesh, general.corner_angles).tobytes() == by_face_and_vertex(mesh, a).tobytes()


def test_arrays_outlive_their_geometry_and_mesh():
    mesh, geometry = torus_geometry()
    K = geometry.vertex_gaussian_curvatures
    L = geometry.cotan_laplacian
    positions = geometry.vertex_positions
    saved = K.copy(), L.copy(), positions.copy()
    watch = weakref.ref(geometry)
    del mesh, geometry
    gc.collect()
    assert watch() is not None  # the views hold it
    garbage = [np.random.default_rng(0).random(len(K)) for _ in range(20)]  # reuse freed memory, if any
    assert np.array_equal(K, saved[0]) and (L != saved[1]).nnz == 0 and np.array_equal(positions, saved[2])
    del K, L, positions, garbage
    gc.collect()
    assert watch() is None  # and nothing else does


def test_geometry_keeps_its_mesh():
    mesh, geometry = torus_geometry()
    n = mesh.n_vertices
    del mesh
    gc.collect()
    assert geometry.mesh.n_vertices == n
    assert geometry.vertex_dual_areas.shape == (n,)


def test_edit_positions_and_refresh_old_views_keep_old_values():
    vertices, faces = GENERATED["torus"][0]()
    _, geometry = meshq.from_arrays(vertices, faces)
    areas_before = geometry.face_areas
    saved = areas_before.copy()
    L_before = geometry.cotan_laplacian
    saved_L = L_before.copy()
    geometry.input_vertex_positions[:] *= 2.0  # writable view of the input
    geometry.refresh()
    assert np.array_equal(areas_before, saved) and (L_before != saved_L).nnz == 0
    _, scaled = meshq.from_arrays(vertices * 2.0, faces)
    assert geometry.face_areas.tobytes() == scaled.face_areas.tobytes()
    assert np.allclose(geometry.face_areas, 4 * saved, rtol=1e-14)
    assert (geometry.cotan_laplacian != scaled.cotan_laplacian).nnz == 0


def test_unrequire_and_purge_leave_old_views_valid():
    _, geometry = torus_geometry()
    H = geometry.vertex_mean_curvatures
    saved = H.copy()
    assert "VertexMeanCurvatures" in geometry.required_quantities
    geometry.unrequire("vertexMeanCurvatures")
    assert "VertexMeanCurvatures" not in geometry.required_quantities
    geometry.purge_quantities()
    gc.collect()
    assert np.array_equal(H, saved)
    again = geometry.vertex_mean_curvatures  # required and computed again
    assert again.tobytes() == saved.tobytes() and not np.shares_memory(again, H)


def test_dec_operators_are_required_as_their_group():
    _, geometry = torus_geometry()
    d0, d1 = geometry.d0, geometry.d1
    assert geometry.required_quantities.count("DECOperators") == 1
    assert abs(d1 @ d0).max() == 0  # d∘d = 0 exactly (integer entries)
    assert geometry.quantity("hodge0").nnz == geometry.mesh.n_vertices


def test_quantity_by_cpp_name_is_the_attribute():
    _, geometry = torus_geometry()
    assert np.shares_memory(geometry.quantity("vertexGaussianCurvatures"), geometry.vertex_gaussian_curvatures)
    assert geometry.quantity("shapeLengthScale") == geometry.shape_length_scale
    with pytest.raises(ValueError, match="unknown quantity 'vertexGausianCurvatures'"):
        geometry.quantity("vertexGausianCurvatures")


def test_every_row_is_an_attribute_with_its_definition_as_docstring():
    table = meshq.quantity_table()
    assert len(table) == len({row["name"] for row in table})
    for row in table:
        cls = getattr(meshq, row["geometry_class"])
        prop = getattr(cls, row["attribute"])
        assert prop.__doc__.startswith(row["definition"]), row["name"]
        if row["geometry_class"] == "IntrinsicGeometry":
            assert hasattr(meshq.EdgeLengthGeometry, row["attribute"])
        else:
            assert not hasattr(meshq.EdgeLengthGeometry, row["attribute"])
    names = {row["attribute"] for row in table}
    assert {"vertex_gaussian_curvatures", "hodge0_inverse", "polygon_d0", "crouzeix_raviart_laplacian"} <= names


def test_edge_length_geometry_equals_the_embedded_intrinsic_quantities():
    mesh, embedded = torus_geometry()
    intrinsic = meshq.EdgeLengthGeometry(mesh, embedded.edge_lengths)
    assert np.shares_memory(intrinsic.edge_lengths, intrinsic.input_edge_lengths)
    for attribute in ["face_areas", "corner_angles", "vertex_gaussian_curvatures", "edge_cotan_weights"]:
        a, b = getattr(intrinsic, attribute), getattr(embedded, attribute)
        assert np.allclose(a, b, rtol=1e-9, atol=1e-12), attribute
    assert abs(intrinsic.cotan_laplacian - embedded.cotan_laplacian).max() < 1e-9
    # Gauss-Bonnet on the torus: total curvature 2 pi chi = 0.
    assert abs(intrinsic.vertex_gaussian_curvatures.sum()) < 1e-10
