"""Connectivity arrays: counts, index orders and the identities that tie them together."""

import numpy as np
import pytest

import meshq
from conftest import GENERATED, shared_mesh


@pytest.mark.parametrize("manifold", [False, True], ids=["general", "manifold"])
@pytest.mark.parametrize("name", ["torus", "grid", "quad_grid", "prism"])
def test_halfedge_arrays_are_consistent(name, manifold):
    vertices, faces = GENERATED[name][0]()
    mesh, geometry = meshq.from_arrays(vertices, faces, manifold=manifold)
    tail, tip, nxt, twin = mesh.halfedge_tail, mesh.halfedge_tip, mesh.halfedge_next, mesh.halfedge_twin
    face, edge, interior = mesh.halfedge_face, mesh.halfedge_edge, mesh.halfedge_is_interior
    assert len(tail) == mesh.n_halfedges
    assert np.array_equal(tip, tail[nxt])  # next starts where h ends
    assert np.array_equal(face[interior], face[nxt[interior]])
    assert np.all(face[~interior] == -1)
    assert interior.sum() == mesh.n_corners == mesh.n_interior_halfedges
    # edges (nE, 2) are e.halfedge()'s tail and tip; every halfedge's edge joins its two vertices.
    e = mesh.edges
    assert e.shape == (mesh.n_edges, 2)
    assert np.array_equal(np.sort(e[edge], axis=1), np.sort(np.stack([tail, tip], axis=1), axis=1))
    if manifold:
        assert np.array_equal(twin[twin], np.arange(mesh.n_halfedges))
        assert np.array_equal(tail[twin], tip)
        assert mesh.n_halfedges == 2 * mesh.n_edges
    # Faces, from f.halfedge(), are the input faces (the constructors keep the first corner).
    offsets, indices = mesh.face_offsets, mesh.face_vertex_indices
    listed = [list(indices[offsets[f]:offsets[f + 1]]) for f in range(mesh.n_faces)]
    assert listed == [list(map(int, f)) for f in faces]
    if mesh.is_triangular():
        assert np.array_equal(mesh.faces, np.asarray(faces))
    # Counts and the Euler characteristic (boundary loops counted as faces).
    assert mesh.euler_characteristic == mesh.n_vertices - mesh.n_edges + mesh.n_faces + mesh.n_boundary_loops
    # Quantities line up with the index order: vertex_indices is 0..n-1, halfedge vectors match tail/tip.
    assert np.array_equal(geometry.vertex_indices, np.arange(mesh.n_vertices))
    p = geometry.vertex_positions
    assert np.allclose(np.linalg.norm(p[e[:, 1]] - p[e[:, 0]], axis=1), geometry.edge_lengths, rtol=1e-15, atol=0)


def test_boundary_loops_of_a_grid():
    vertices, faces = GENERATED["grid"][0]()
    mesh, _ = meshq.from_arrays(vertices, faces, manifold=True)
    loops = mesh.boundary_loops
    assert mesh.n_boundary_loops == len(loops) == 1
    n = 7
    assert len(loops[0]) == 4 * (n - 1) == mesh.n_exterior_halfedges
    assert set(loops[0].tolist()) == set(np.flatnonzero(mesh.vertex_is_boundary).tolist())
    assert mesh.has_boundary() and mesh.is_manifold() and mesh.is_oriented() and mesh.genus == 0
    general, _ = meshq.from_arrays(vertices, faces)
    assert general.n_boundary_loops == 0 and general.boundary_loops == [] and general.has_boundary()


def test_torus_counts_and_predicates():
    mesh, _ = meshq.from_arrays(*GENERATED["torus"][0](), manifold=True)
    assert mesh.is_manifold_mesh and mesh.genus == 1 and mesh.euler_characteristic == 0
    assert not mesh.has_boundary() and mesh.n_connected_components == 1 and mesh.is_triangular()


def test_non_manifold_mesh_is_general_only():
    vertices, faces = GENERATED["fin"][0]()
    mesh, _ = meshq.from_arrays(vertices, faces)
    assert not mesh.is_manifold() and not mesh.is_edge_manifold() and not mesh.is_manifold_mesh
    with pytest.raises(ValueError):
        meshq.from_arrays(vertices, faces, manifold=True)


def test_mixed_polygons_have_offsets_not_a_dense_array():
    vertices, faces = GENERATED["prism"][0]()
    mesh, _ = meshq.from_arrays(vertices, faces)
    assert list(mesh.face_degrees) == [5, 5, 4, 4, 4, 4, 4]
    with pytest.raises(ValueError, match="face_offsets"):
        mesh.faces


def test_shared_mesh_counts():
    mesh, _ = meshq.read(shared_mesh("spot.obj"), manifold=True)
    assert (mesh.n_vertices, mesh.n_faces, mesh.genus) == (2930, 5856, 0)
    assert mesh.n_edges == 3 * mesh.n_faces // 2
