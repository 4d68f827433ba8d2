"""meshq: discrete differential geometry of surface meshes, from C++, as NumPy arrays and SciPy matrices.

    mesh, geometry = meshq.read("spot.obj")
    K = geometry.vertex_gaussian_curvatures      # float64 (nV,), a read-only view of the cache
    L = geometry.cotan_laplacian                 # scipy.sparse.csc_matrix (nV, nV)

Every quantity of the C++ geometry classes is an attribute named by its C++ member in snake_case
(and geometry.quantity("cppName")), computed on first access; see docs/PYTHON.md.
"""

import os as _os

import numpy as _np

from ._meshq import (  # noqa: F401  (re-exported)
    EdgeLengthGeometry,
    IntrinsicGeometry,
    Mesh,
    VertexPositionGeometry,
    get_num_threads,
    immediate_table,
    quantity_table,
    set_num_threads,
)
from . import _meshq

INVALID_IND = int(_np.iinfo(_np.uint64).max)  # index quantities hold it where C++ holds INVALID_IND

__all__ = [
    "INVALID_IND",
    "EdgeLengthGeometry",
    "IntrinsicGeometry",
    "Mesh",
    "VertexPositionGeometry",
    "from_arrays",
    "get_num_threads",
    "immediate_table",
    "quantity_names",
    "quantity_table",
    "read",
    "robust_laplacian",
    "set_num_threads",
    "write",
]


def _path_string(path, argument):
    try:
        return _os.fsdecode(_os.fspath(path))
    except TypeError:
        raise TypeError(f"{argument}: expected a str or os.PathLike path, got {type(path).__name__}") from None


def _type_string(type, argument):
    if type is None:
        return ""
    if not isinstance(type, str):
        raise TypeError(f"{argument}: expected a str such as 'obj', got {type.__class__.__name__}")
    return type


def read(path, manifold=False, type=None):
    """Reads a mesh file (OBJ, PLY, OFF, STL; the type from the extension unless given) -> (mesh, geometry).

    manifold=True builds a ManifoldSurfaceMesh and fails on non-manifold or non-orientable input.
    Errors: FileNotFoundError (no such file), OSError (cannot be opened), ValueError (bad contents,
    naming the file and line or byte offset), with the C++ readers' messages.
    """
    return _meshq._read(_path_string(path, "path"), bool(manifold), _type_string(type, "type"))


def write(geometry, path, type=None, texture_coordinates=None):
    """Writes geometry's mesh with its vertex positions (type from the extension unless given).

    Vertices in index order, faces in order from f.halfedge(); see docs/IO.md for the formats.
    texture_coordinates: optional (n_corners, 2) float array, one UV per corner in the mesh's corner
    index order (the order of corner quantities), written as the file's texture coordinates (OBJ `vt`
    with `f v/vt`), as C++'s writeSurfaceMesh(mesh, geometry, texCoords, ...) does.
    """
    if not isinstance(geometry, VertexPositionGeometry):
        raise TypeError(f"write: expected a VertexPositionGeometry, got {geometry.__class__.__name__}")
    uvs = None
    if texture_coordinates is not None:
        uvs = _np.asarray(texture_coordinates)
        if uvs.dtype == object or not (_np.issubdtype(uvs.dtype, _np.floating) or
                                       _np.issubdtype(uvs.dtype, _np.integer)):
            raise TypeError(f"texture_coordinates: expected a float array, got dtype {uvs.dtype}")
        n_corners = geometry.mesh.n_corners
        if uvs.shape != (n_corners, 2):
            raise ValueError(f"texture_coordinates: expected shape ({n_corners}, 2), one UV per corner, "
                             f"got {uvs.shape}")
        uvs = _np.ascontiguousarray(uvs, dtype=_np.float64)
        if not _np.all(_np.isfinite(uvs)):
            row = int(_np.argwhere(~_np.isfinite(uvs))[0][0])
            raise ValueError(f"texture_coordinates: corner {row} has a non-finite coordinate {uvs[row].tolist()}")
    _meshq._write(geometry, _path_string(path, "path"), _type_string(type, "type"), uvs)


def _integer_array(values, argument):
    array = _np.asarray(values)
    if array.dtype == object or not (_np.issubdtype(array.dtype, _np.integer) or array.dtype == bool):
        raise TypeError(f"{argument}: expected integer vertex indices, got dtype {array.dtype}")
    if array.dtype == bool:
        raise TypeError(f"{argument}: expected integer vertex indices, got dtype bool")
    return array.astype(_np.int64, copy=False)


def _face_lists(faces):
    """(offsets, indices) int64 from an (m, k) integer array or a sequence of index sequences."""
    if isinstance(faces, _np.ndarray):
        array = _integer_array(faces, "faces")
        if array.ndim != 2:
            raise ValueError(
                f"faces: expected an (m, k) integer array or a list of index lists, got shape {array.shape}")
        m, k = array.shape
        offsets = _np.arange(0, m * k + 1, k, dtype=_np.int64) if k > 0 else _np.zeros(m + 1, _np.int64)
        return offsets, _np.ascontiguousarray(array).reshape(-1)
    if isinstance(faces, (str, bytes)) or not hasattr(faces, "__len__"):
        raise TypeError(f"faces: expected an (m, k) integer array or a list of index lists, got {type(faces).__name__}")
    offsets = _np.zeros(len(faces) + 1, dtype=_np.int64)
    parts = []
    for f, face in enumerate(faces):
        if isinstance(face, (str, bytes)) or not hasattr(face, "__len__"):
            raise TypeError(f"faces: face {f} is a {type(face).__name__}, expected a list of vertex indices")
        part = _integer_array(face, f"faces: face {f}") if len(face) > 0 else _np.zeros(0, _np.int64)
        if part.ndim != 1:
            raise ValueError(f"faces: face {f} has shape {part.shape}, expected a flat list of vertex indices")
        parts.append(part)
        offsets[f + 1] = offsets[f] + len(part)
    indices = _np.concatenate(parts) if parts else _np.zeros(0, _np.int64)
    return offsets, indices


def _check_faces(offsets, indices, n_vertices, allow_unused=False):
    degrees = _np.diff(offsets)
    short = _np.flatnonzero(degrees < 3)
    if short.size:
        f = int(short[0])
        raise ValueError(f"faces: face {f} has {int(degrees[f])} vertices; a face needs at least 3")
    bad = _np.flatnonzero((indices < 0) | (indices >= n_vertices))
    if bad.size:
        k = int(bad[0])
        f = int(_np.searchsorted(offsets, k, side="right") - 1)
        value = int(indices[k])
        problem = "is negative" if value < 0 else f"is out of range (vertices has {n_vertices} rows)"
        raise ValueError(f"faces: face {f} corner {k - int(offsets[f])} has vertex index {value}, which {problem}")
    if allow_unused:
        return
    used = _np.zeros(n_vertices, dtype=bool)
    used[indices] = True
    unused = _np.flatnonzero(~used)
    if unused.size:
        raise ValueError(f"vertices: vertex {int(unused[0])} is used by no face (every vertex must be in a face)")


def _vertex_array(vertices):
    array = _np.asarray(vertices)
    real = _np.issubdtype(array.dtype, _np.floating) or _np.issubdtype(array.dtype, _np.integer)
    if array.dtype == object or not real:
        raise TypeError(f"vertices: expected real coordinates, got dtype {array.dtype}")
    if array.ndim != 2 or array.shape[1] != 3:
        raise ValueError(f"vertices: expected shape (n, 3), got {array.shape}")
    array = _np.ascontiguousarray(array, dtype=_np.float64)
    finite = _np.isfinite(array).all(axis=1)
    if not finite.all():
        v = int(_np.flatnonzero(~finite)[0])
        raise ValueError(f"vertices: vertex {v} has a non-finite coordinate {array[v].tolist()}")
    return array


def from_arrays(vertices, faces, manifold=False):
    """Builds (mesh, geometry) from vertices (n, 3) and faces: an (m, k) integer array or a list of
    index lists (polygons of any degree >= 3, counter-clockwise).

    manifold=True builds a ManifoldSurfaceMesh (ValueError naming the edge or vertex if the faces are
    not manifold and oriented). Every vertex must be used by a face. Errors: TypeError for a wrong
    dtype or type, ValueError for a wrong shape, a non-finite coordinate, a negative or out-of-range
    index, a face of fewer than three vertices, naming the row / face.
    """
    positions = _vertex_array(vertices)
    offsets, indices = _face_lists(faces)
    _check_faces(offsets, indices, positions.shape[0])
    mesh = _meshq._build_mesh(offsets, indices, bool(manifold))
    return mesh, VertexPositionGeometry(mesh, positions)


def quantity_names():
    """The C++ names of every quantity, in the list's order (include/meshq/quantity_list.h)."""
    return [row["name"] for row in quantity_table()]


def robust_laplacian(vertices, faces, mollify_factor=1e-5):
    """The tufted Laplacian of a triangle (or polygon) soup -> (L, M), scipy.sparse.csc_matrix (n, n).

    Sharp & Crane, "A Laplacian for Nonmanifold Triangle Meshes" (SGP 2020), as C++'s
    buildTuftedLaplacian (geometrycentral/surface/tufted_laplacian.h): L is positive semidefinite with
    L_ij <= 0 off the diagonal and rows summing to 0, M is the diagonal lumped mass summing to the
    (mollified) area, for any input: non-manifold, with boundary, degenerate faces, several pieces.
    The positional arguments, the mollify_factor keyword and its default are those of the
    robust_laplacian package's mesh_laplacian: vertices (n, 3), faces an (m, k) integer array or a list of index lists
    (polygons are fan-triangulated from their first vertex; the robust_laplacian package takes
    triangles only). mollify_factor (>= 0; 0 turns it off) is relative to the mean edge length.
    Vertices used by no face get a zero row and column in L and zero mass. Errors as from_arrays,
    and ValueError for a negative or non-finite mollify_factor.
    """
    positions = _vertex_array(vertices)
    offsets, indices = _face_lists(faces)
    n = positions.shape[0]
    try:
        factor = float(mollify_factor)
    except (TypeError, ValueError):
        raise TypeError(f"mollify_factor: expected a number, got {type(mollify_factor).__name__}") from None
    if not _np.isfinite(factor) or factor < 0:
        raise ValueError(f"mollify_factor: {factor} must be finite and non-negative")
    _check_faces(offsets, indices, n, allow_unused=True)
    used = _np.zeros(n, dtype=bool)
    used[indices] = True
    kept = _np.flatnonzero(used)
    if kept.size == n:
        mesh = _meshq._build_mesh(offsets, indices, False)
        return _meshq._tufted_laplacian(VertexPositionGeometry(mesh, positions), factor)
    # Vertices in no face: compute on the used ones, then place the rows back (zero rows elsewhere).
    renumber = _np.full(n, -1, dtype=_np.int64)
    renumber[kept] = _np.arange(kept.size)
    mesh = _meshq._build_mesh(offsets, renumber[indices], False)
    L, M = _meshq._tufted_laplacian(VertexPositionGeometry(mesh, positions[kept]), factor)
    import scipy.sparse as _sparse

    def expand(matrix):
        coo = matrix.tocoo()
        return _sparse.csc_matrix((coo.data, (kept[coo.row], kept[coo.col])), shape=(n, n))

    return expand(L), expand(M)

