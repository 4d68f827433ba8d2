"""Threads (the GIL is released while meshq computes; set_num_threads) and pickling."""

import pickle
import threading
import time

import numpy as np

import meshq
from conftest import GENERATED

ATTRIBUTES = ["cotan_laplacian", "vertex_gaussian_curvatures", "vertex_mean_curvatures", "vertex_normals",
              "vertex_tangent_basis", "polygon_laplacian", "crouzeix_raviart_laplacian", "face_connection_laplacian",
              "transport_vectors_along_halfedge", "vertex_principal_curvature_directions", "hodge1", "polygon_hodge1"]


def as_bytes(value):
    if hasattr(value, "tocsc"):
        return value.data.tobytes() + value.indices.tobytes() + value.indptr.tobytes()
    return np.asarray(value).tobytes()


def reference_values():
    _, geometry = meshq.from_arrays(*GENERATED["torus"][0](40, 30))
    return {a: as_bytes(getattr(geometry, a)) for a in ATTRIBUTES}


def test_thread_count_does_not_change_results():
    meshq.set_num_threads(1)
    try:
        assert meshq.get_num_threads() == 1
        single = reference_values()
        meshq.set_num_threads(2)
        double = reference_values()
    finally:
        meshq.set_num_threads(0)
    assert meshq.get_num_threads() == 0
    assert single == double


def test_python_threads_requiring_on_one_geometry_agree():
    expected = reference_values()
    _, geometry = meshq.from_arrays(*GENERATED["torus"][0](40, 30))
    results, errors = {}, []
    barrier = threading.Barrier(4)

    def work(k):
        try:
            barrier.wait()
            order = ATTRIBUTES[k:] + ATTRIBUTES[:k]  # every thread requires every quantity, in another order
            results[k] = {a: as_bytes(getattr(geometry, a)) for a in order}
        except Exception as error:  # noqa: BLE001  (reported below)
            errors.append(error)

    threads = [threading.Thread(target=work, args=(k,)) for k in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert errors == []
    for k in range(4):
        assert results[k] == expected, k
    # Each quantity is required once however many threads raced for it.
    assert len(geometry.required_quantities) == len(set(geometry.required_quantities))


def test_gil_is_released_while_computing():
    """Another Python thread runs during the middle of a long compute (impossible if it held the GIL)."""
    _, geometry = meshq.from_arrays(*GENERATED["torus"][0](300, 200))
    ticks, span = [], []
    done = threading.Event()

    def compute():
        start = time.perf_counter()
        geometry.polygon_vertex_connection_laplacian
        geometry.vertex_tangent_basis
        span.extend([start, time.perf_counter()])
        done.set()

    def count():
        while not done.is_set():
            ticks.append(time.perf_counter())

    counter = threading.Thread(target=count)
    worker = threading.Thread(target=compute)
    counter.start()
    worker.start()
    worker.join()
    counter.join()
    start, end = span
    middle = [t for t in ticks if start + 0.2 * (end - start) < t < start + 0.8 * (end - start)]
    assert end - start > 0.01 and len(middle) > 0


def test_mesh_and_geometry_pickle():
    for manifold in (False, True):
        mesh, geometry = meshq.from_arrays(*GENERATED["grid"][0](), manifold=manifold)
        K = geometry.vertex_gaussian_curvatures.copy()
        copy = pickle.loads(pickle.dumps(geometry))
        assert type(copy) is meshq.VertexPositionGeometry
        assert copy.mesh.is_manifold_mesh == manifold
        assert np.array_equal(copy.mesh.face_vertex_indices, mesh.face_vertex_indices)
        assert copy.vertex_positions.tobytes() == geometry.vertex_positions.tobytes()
        assert copy.vertex_gaussian_curvatures.tobytes() == K.tobytes()  # recomputed, same bits
        mesh_copy = pickle.loads(pickle.dumps(mesh))
        assert np.array_equal(mesh_copy.halfedge_next, mesh.halfedge_next)
    mesh, geometry = meshq.from_arrays(*GENERATED["prism"][0]())
    intrinsic = meshq.EdgeLengthGeometry(mesh, geometry.edge_lengths)
    copy = pickle.loads(pickle.dumps(intrinsic))
    assert type(copy) is meshq.EdgeLengthGeometry
    assert copy.edge_lengths.tobytes() == intrinsic.edge_lengths.tobytes()
