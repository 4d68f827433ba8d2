"""The immediate methods (geometry.edge_length(e), ...): one value per element index, equal to the
cached quantity's entry for that element (to rounding), on general and manifold meshes (a manifold mesh with
boundary has its corner slots interleaved with the exterior halfedges': index k is still the k-th
corner); the bad indices raise the stated exceptions; and meshq.write's texture coordinates."""

import re

import numpy as np
import pytest

import meshq
from conftest import GENERATED, bumpy_grid, shared_mesh, torus

# (method, the cached quantity it computes one entry of, the element kind it takes). Written out
# here, independently of meshq.immediate_table(), so that a method missing from the module fails.
POSITION_IMMEDIATES = [
    ("edge_length", "edge_lengths", "edges"),
    ("face_area", "face_areas", "faces"),
    ("vertex_dual_area", "vertex_dual_areas", "vertices"),
    ("corner_angle", "corner_angles", "corners"),
    ("halfedge_cotan_weight", "halfedge_cotan_weights", "halfedges"),
    ("edge_cotan_weight", "edge_cotan_weights", "edges"),
    ("face_normal", "face_normals", "faces"),
    ("edge_dihedral_angle", "edge_dihedral_angles", "edges"),
    ("vertex_mean_curvature", "vertex_mean_curvatures", "vertices"),
    ("vertex_gaussian_curvature", "vertex_gaussian_curvatures", "vertices"),
    ("vertex_min_principal_curvature", "vertex_min_principal_curvatures", "vertices"),
    ("vertex_max_principal_curvature", "vertex_max_principal_curvatures", "vertices"),
    ("vertex_dual_mean_curvature_normal", "vertex_dual_mean_curvature_normals", "vertices"),
]
LENGTH_IMMEDIATES = [
    ("face_area", "face_areas", "faces"),
    ("vertex_dual_area", "vertex_dual_areas", "vertices"),
    ("corner_angle", "corner_angles", "corners"),
    ("halfedge_cotan_weight", "halfedge_cotan_weights", "halfedges"),
    ("edge_cotan_weight", "edge_cotan_weights", "edges"),
    ("vertex_gaussian_curvature", "vertex_gaussian_curvatures", "vertices"),
]


def count(mesh, kind):
    return {"vertices": mesh.n_vertices, "edges": mesh.n_edges, "faces": mesh.n_faces,
            "halfedges": mesh.n_halfedges, "corners": mesh.n_corners}[kind]


def meshes():
    out = []
    for manifold in (False, True):
        for name in ("torus", "grid"):
            make, _ = GENERATED[name]
            vertices, faces = make()
            out.append((f"{name}-{'manifold' if manifold else 'general'}",
                        meshq.from_arrays(vertices, faces, manifold=manifold)))
    return out


def check_against_cache(geometry, table):
    for method, quantity, kind in table:
        n = count(geometry.mesh, kind)
        values = getattr(geometry, method)(np.arange(n))
        cached = getattr(geometry, quantity)
        # The same formulas, summed in another order where a value is a sum over neighbours: equal
        # to rounding.
        scale = np.max(np.abs(cached))
        np.testing.assert_allclose(values, cached, rtol=1e-12, atol=1e-12 * scale, err_msg=method)
        # One index at a time, as Python ints and as NumPy integers: the array's values exactly.
        for k in (0, n // 2, n - 1):
            np.testing.assert_array_equal(np.asarray(getattr(geometry, method)(k)), values[k], err_msg=method)
            np.testing.assert_array_equal(np.asarray(getattr(geometry, method)(np.int32(k))), values[k])


@pytest.mark.parametrize("name,built", meshes(), ids=lambda x: x if isinstance(x, str) else "")
def test_immediates_equal_the_cached_quantities(name, built):
    mesh, geometry = built
    check_against_cache(geometry, POSITION_IMMEDIATES)
    lengths = meshq.EdgeLengthGeometry(mesh, np.array(geometry.edge_lengths))
    check_against_cache(lengths, LENGTH_IMMEDIATES)


def test_halfedge_vector_and_circumradius_from_their_formulas():
    mesh, geometry = meshq.from_arrays(*torus(), manifold=True)
    positions = np.asarray(geometry.vertex_positions)
    vectors = geometry.halfedge_vector(np.arange(mesh.n_halfedges))
    np.testing.assert_array_equal(vectors, positions[mesh.halfedge_tip] - positions[mesh.halfedge_tail])
    lengths = meshq.EdgeLengthGeometry(mesh, np.array(geometry.edge_lengths))
    radii = lengths.face_circumradius(np.arange(mesh.n_faces))
    fv = mesh.faces
    a = np.linalg.norm(positions[fv[:, 1]] - positions[fv[:, 0]], axis=1)
    b = np.linalg.norm(positions[fv[:, 2]] - positions[fv[:, 1]], axis=1)
    c = np.linalg.norm(positions[fv[:, 0]] - positions[fv[:, 2]], axis=1)
    s = (a + b + c) / 2
    area = np.sqrt(s * (s - a) * (s - b) * (s - c))
    np.testing.assert_allclose(radii, a * b * c / (4 * area), rtol=1e-12)


def test_immediates_on_a_real_manifold_mesh_with_boundary():
    mesh, geometry = meshq.read(shared_mesh("cat_head.obj"), manifold=True)
    assert mesh.has_boundary()
    check_against_cache(geometry, POSITION_IMMEDIATES)


def test_bad_indices_raise_the_stated_exceptions():
    mesh, geometry = meshq.from_arrays(*torus())
    with pytest.raises(IndexError, match=r"edge_length: edge index 9999 is out of range \(the mesh has 288 edges\)"):
        geometry.edge_length(9999)
    with pytest.raises(IndexError, match="vertex index -1 is out of range"):
        geometry.vertex_dual_area(-1)
    with pytest.raises(IndexError, match="face index 192 is out of range"):
        geometry.face_normal(np.array([0, 192]))
    with pytest.raises(TypeError, match="expected an integer index or an integer array, got dtype float64"):
        geometry.edge_length(1.5)
    with pytest.raises(TypeError, match="got bool"):
        geometry.edge_length(True)
    with pytest.raises(ValueError, match="expected a 1-D array of indices, got 2 dimensions"):
        geometry.edge_length(np.zeros((2, 2), dtype=int))
    quads = meshq.from_arrays(*bumpy_grid(5, quads=True))[1]
    with pytest.raises(ValueError, match="triangular"):
        quads.corner_angle(0)
    assert quads.edge_length(np.array([], dtype=np.int64)).shape == (0,)


def test_write_texture_coordinates_round_trip(tmp_path):
    mesh, geometry = meshq.from_arrays(*bumpy_grid(5), manifold=True)
    uv = np.random.default_rng(7).random((mesh.n_corners, 2))
    path = tmp_path / "uv.obj"
    meshq.write(geometry, path, texture_coordinates=uv)
    texture, faces = [], []
    for line in path.read_text().splitlines():
        if line.startswith("vt "):
            texture.append([float(x) for x in line.split()[1:3]])
        elif line.startswith("f "):
            faces.append([tuple(int(i) - 1 for i in re.split("/", token)[:2]) for token in line.split()[1:]])
    texture = np.array(texture)
    # Corner k is at vertex tail(corner_halfedge[k]) of face face(corner_halfedge[k]).
    written = {(f, v): texture[t] for f, face in enumerate(faces) for v, t in face}
    halfedges = mesh.corner_halfedge
    for k in range(mesh.n_corners):
        key = (int(mesh.halfedge_face[halfedges[k]]), int(mesh.halfedge_tail[halfedges[k]]))
        np.testing.assert_allclose(written[key], uv[k], rtol=1e-15)
    with pytest.raises(ValueError, match=r"texture_coordinates: expected shape \(%d, 2\)" % mesh.n_corners):
        meshq.write(geometry, path, texture_coordinates=uv[:-1])
    bad = uv.copy()
    bad[3, 1] = np.nan
    with pytest.raises(ValueError, match="corner 3 has a non-finite coordinate"):
        meshq.write(geometry, path, texture_coordinates=bad)
    with pytest.raises(TypeError, match="expected a float array"):
        meshq.write(geometry, path, texture_coordinates=np.full((mesh.n_corners, 2), "a"))
