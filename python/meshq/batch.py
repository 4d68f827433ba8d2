"""meshq.batch: meshq's quantities over whole datasets, on Dask (docs/BATCH.md).

    meshq-batch DATA/ --quantities vertexGaussianCurvatures,cotanLaplacian --spectrum 64 --out results/
    python3 -m meshq.batch ...                      # the same command
    meshq.batch.run(["DATA/"], "results/", quantities=[...], spectrum=64)   # the same, from Python
    data = meshq.batch.load("results/a/spot.obj.npz")                       # arrays and SciPy matrices

Each input mesh becomes OUT/<its path relative to its root>.npz and one row of OUT/manifest.csv and
OUT/manifest.jsonl. The work runs on a Dask LocalCluster of worker processes (one per core, one
thread each) unless `scheduler` names an existing cluster, largest meshes first, small ones grouped
into one Dask task (_groups). Dask is imported only when a batch runs,
so `import meshq` does not need it.

Statuses: `ok` (the .npz is written; `missing` lists the requested outputs that do not exist for
this mesh, each named with its reason in `message`), `error` (the input could not be read or
failed a check; no .npz), `timeout` (stopped after `timeout` seconds; no .npz), `crashed` (the
worker process died on it more than `retries` times; no .npz).

Test-only hook: the environment variable MESHQ_BATCH_TEST_HOOK, when set, holds JSON
{"pid_dir": DIR, "hold": {"SUBSTRING": SECONDS}, "crash": ["SUBSTRING", ...]}: each mesh writes an
empty file DIR/<pid>.<input file name> when it starts; an input whose name contains a "hold"
substring sleeps that long on its first attempt (the first run to create its pid file), one whose
name contains a "crash" substring kills its own worker process on every attempt. The pytest suite
uses it to kill a worker by pid while it works and to simulate a mesh that always crashes.
"""

import argparse
import collections
import csv
import glob
import hashlib
import importlib
import io
import itertools
import json
import logging
import os
import re
import signal
import stat
import sys
import threading
import time
import uuid
import zipfile

import numpy as np

import meshq

__all__ = ["MESH_EXTENSIONS", "MANIFEST_COLUMNS", "discover", "eigenpairs", "load", "main", "process_mesh", "run",
           "summary"]

#: The extensions a folder or glob is searched for (the readers' formats), compared case-insensitively.
MESH_EXTENSIONS = (".obj", ".ply", ".off", ".stl")

#: Bumped when the content of a .npz for the same input and options changes (part of the options hash).
FORMAT_VERSION = 1

_SUMMARY_COLUMNS = [
    "n_vertices", "n_edges", "n_faces", "n_boundary_loops", "n_components", "euler_characteristic", "genus",
    "is_manifold", "is_oriented", "is_triangular", "area", "bbox_min_x", "bbox_min_y", "bbox_min_z", "bbox_max_x",
    "bbox_max_y", "bbox_max_z"]
_TIME_COLUMNS = ["time_hash", "time_read", "time_quantities", "time_spectrum", "time_write", "time_total"]

#: The manifest's columns, in order (docs/BATCH.md describes each).
MANIFEST_COLUMNS = (["input", "output", "status", "message", "missing", "resumed", "size_bytes", "sha256",
                     "options_hash", "output_sha256"] + _SUMMARY_COLUMNS + _TIME_COLUMNS + ["worker"])

_TIMEOUT_EXIT_CODE = 75  # the worker's exit status when the watchdog stops a mesh (EX_TEMPFAIL)


# ---- Inputs ---------------------------------------------------------------------------------------------------------

def _is_mesh_name(name):
    return name.lower().endswith(MESH_EXTENSIONS)


def _glob_root(pattern):
    """The directory part of a glob before its first wildcard (the root relative paths start from)."""
    parts = pattern.split(os.sep)
    fixed = []
    for part in parts[:-1]:
        if glob.has_magic(part):
            break
        fixed.append(part)
    return os.sep.join(fixed) if fixed else "."


def discover(inputs, list_files=()):
    """[(absolute input path, path relative to its root)] for files, folders (recursive), globs and list files.

    A folder contributes every non-directory entry below it whose name ends in a MESH_EXTENSIONS
    extension, relative to the folder; a glob its matches (folders among them searched the same way),
    relative to the glob's fixed leading directory; a file (any extension: a wrong one becomes an
    error row) its own name. A list file holds one input per line (blank lines and lines starting
    with '#' skipped), each relative to the list file's folder unless absolute, and each a file,
    folder or glob as above, except that a listed file under the list file's folder keeps its path
    relative to that folder (a dataset's file list next to its tree gives the tree's layout).
    Sorted by relative path; an input found twice (same absolute path) is kept once. ValueError when
    an input does not exist, or when two inputs would share an output.
    """
    found = {}

    def add(path, relative):
        path = os.path.abspath(path)
        relative = os.path.normpath(relative)
        found.setdefault(path, relative)

    def add_folder(folder):
        for directory, subdirectories, files in os.walk(folder):
            subdirectories.sort()
            for name in files:
                if _is_mesh_name(name):
                    full = os.path.join(directory, name)
                    add(full, os.path.relpath(full, folder))

    def add_one(item, base, listed=False):
        path = item if os.path.isabs(item) else os.path.join(base, item)
        if os.path.isdir(path):
            add_folder(path)
        elif os.path.lexists(path):
            relative = os.path.relpath(os.path.abspath(path), base) if listed else os.path.basename(path)
            add(path, os.path.basename(path) if relative.startswith(os.pardir) else relative)
        elif glob.has_magic(item):
            root = _glob_root(path)
            matches = sorted(glob.glob(path, recursive=True))
            for match in matches:
                if os.path.isdir(match):
                    add_folder(match)
                elif _is_mesh_name(match):
                    add(match, os.path.relpath(match, root))
            if not matches:
                raise ValueError(f"input {item!r}: the glob matches nothing")
        else:
            raise ValueError(f"input {item!r}: no such file or folder")

    for item in inputs:
        add_one(os.fspath(item), os.getcwd())
    for list_file in list_files:
        list_file = os.fspath(list_file)
        try:
            with open(list_file) as stream:
                lines = stream.read().splitlines()
        except OSError as error:
            raise ValueError(f"list file {list_file!r}: {error.strerror or error}") from None
        base = os.path.dirname(os.path.abspath(list_file))
        for number, line in enumerate(lines, 1):
            line = line.strip()
            if line and not line.startswith("#"):
                try:
                    add_one(line, base, listed=True)
                except ValueError as error:
                    raise ValueError(f"{list_file}:{number}: {error}") from None
    by_output = {}
    for path, relative in found.items():
        if relative in by_output:
            raise ValueError(f"inputs {by_output[relative]!r} and {path!r} would both be written to "
                             f"{relative}.npz; give them distinct relative paths (pass their common folder)")
        by_output[relative] = path
    return sorted(((path, relative) for relative, path in by_output.items()), key=lambda item: item[1])


# ---- Per-mesh work --------------------------------------------------------------------------------------------------

def eigenpairs(L, M, k):
    """The k eigenpairs (λ, φ) of L φ = λ M φ of smallest λ: (eigenvalues (k,), eigenvectors (n, k)).

    L symmetric positive semi-definite, M symmetric positive definite (a Laplacian and a mass
    matrix). With n <= 2k + 1 vertices a dense generalized solve (scipy.linalg.eigh) gives all n
    pairs when n <= k and the first k otherwise; larger meshes use ARPACK's shift-invert mode
    (scipy.sparse.linalg.eigsh, sigma = −1e-8 · tr(L)/tr(M), just below the spectrum so that L − σM
    is positive definite, eigenvalues nearest σ first) from a fixed start vector, uniform on
    [0.5, 1.5] from numpy.random.default_rng(0), which makes the result a function of (L, M, k)
    alone. (Not the vector of ones: constants span the kernel of L, an invariant subspace, from
    which ARPACK would restart with its own generator, whose state depends on earlier calls.)
    Eigenvalues ascend; each eigenvector is M-normalized and its sign fixed so that its entry of
    largest magnitude (first such) is positive.
    Errors: RuntimeError naming the failure (e.g. ARPACK not converging).
    """
    import scipy.linalg
    import scipy.sparse.linalg

    n = L.shape[0]
    if n <= 2 * k + 1:
        values, vectors = scipy.linalg.eigh(L.toarray(), M.toarray())
        values, vectors = values[:k], vectors[:, :k]
    else:
        sigma = -1e-8 * float(L.diagonal().sum()) / float(M.diagonal().sum())
        try:
            start = np.random.default_rng(0).uniform(0.5, 1.5, n)
            values, vectors = scipy.sparse.linalg.eigsh(L, k=k, M=M, sigma=sigma, which="LM", v0=start)
        except scipy.sparse.linalg.ArpackNoConvergence as error:
            raise RuntimeError(f"the eigensolver (ARPACK shift-invert) did not converge: {error}") from None
        order = np.argsort(values, kind="stable")
        values, vectors = values[order], vectors[:, order]
    vectors = np.array(vectors, order="F")
    norms = np.sqrt(np.einsum("ij,ij->j", vectors, M @ vectors))
    vectors /= norms
    peaks = np.argmax(np.abs(vectors), axis=0)
    vectors *= np.where(vectors[peaks, np.arange(vectors.shape[1])] < 0, -1.0, 1.0)
    return np.ascontiguousarray(values), np.ascontiguousarray(vectors)


def _boundary_loop_count(mesh, manifold):
    """Boundary loops: the mesh's own count on a manifold mesh; on a general mesh that is manifold, the
    connected components of the graph of edges with one incident face (each boundary vertex of a
    manifold mesh has two boundary edges, so each component is one loop); -1 on a non-manifold mesh."""
    if mesh.is_manifold_mesh:
        return mesh.n_boundary_loops
    if not manifold:
        return -1
    if not mesh.has_boundary():
        return 0
    interior = mesh.halfedge_is_interior
    edge_faces = np.bincount(mesh.halfedge_edge[interior], minlength=mesh.n_edges)
    boundary = mesh.edges[edge_faces == 1]
    if boundary.size == 0:
        return 0
    import scipy.sparse
    import scipy.sparse.csgraph
    vertices, local = np.unique(boundary, return_inverse=True)
    local = local.reshape(-1, 2)
    graph = scipy.sparse.coo_matrix((np.ones(len(local)), (local[:, 0], local[:, 1])),
                                    shape=(len(vertices), len(vertices)))
    return int(scipy.sparse.csgraph.connected_components(graph, directed=False)[0])


def summary(mesh, geometry):
    """The mesh's summary as a dict of the manifest's summary columns (counts, Euler characteristic,
    genus, boundary loops, manifoldness, orientability, total area, bounding box)."""
    positions = geometry.quantity("vertexPositions")
    low = positions.min(axis=0) if len(positions) else np.full(3, np.nan)
    high = positions.max(axis=0) if len(positions) else np.full(3, np.nan)
    manifold = mesh.is_manifold_mesh or mesh.is_manifold()
    row = {
        "n_vertices": mesh.n_vertices, "n_edges": mesh.n_edges, "n_faces": mesh.n_faces,
        "n_boundary_loops": _boundary_loop_count(mesh, manifold), "n_components": mesh.n_connected_components,
        "euler_characteristic": mesh.euler_characteristic, "genus": mesh.genus, "is_manifold": manifold,
        "is_oriented": mesh.is_oriented(), "is_triangular": mesh.is_triangular(),
        "area": float(np.sum(geometry.quantity("faceAreas"))),
    }
    for axis, (a, b) in zip("xyz", zip(low, high)):
        row[f"bbox_min_{axis}"] = float(a)
        row[f"bbox_max_{axis}"] = float(b)
    return row


def _spectrum_operators(mesh, geometry):
    """(L, M): the cotan Laplacian and lumped mass on triangle meshes, the polygon Laplacian and its
    lumped mass (de Goes et al. 2020) on meshes with other faces."""
    if mesh.is_triangular():
        return geometry.quantity("cotanLaplacian"), geometry.quantity("vertexLumpedMassMatrix")
    return geometry.quantity("polygonLaplacian"), geometry.quantity("polygonVertexLumpedMassMatrix")


def _npz_items(name, value):
    """[(key, array)] of one quantity: itself (floats become 0-d arrays), or a sparse matrix's CSC parts."""
    if hasattr(value, "tocsc"):
        matrix = value if value.format == "csc" else value.tocsc()
        return [(f"{name}.data", matrix.data), (f"{name}.indices", matrix.indices), (f"{name}.indptr", matrix.indptr),
                (f"{name}.shape", np.array(matrix.shape, dtype=np.int64))]
    return [(name, np.asarray(value))]


def _write_npz(path, items, temp_tag):
    """Writes items [(key, array)] as an uncompressed .npz, atomically, with no time stamp inside.

    np.savez stamps each zip entry with the current time; here every entry has the zip format's
    earliest date (1980-01-01) and fixed attributes, so equal arrays in equal order give equal bytes.
    The zip goes to a temporary file beside path (named with temp_tag, so that a run can remove what
    its dead workers left), then is renamed over path (os.replace), so after a process crash path is
    either absent, the old file or the complete new one. There is no fsync: after a machine crash
    the file may hold less than was written, which --resume detects from the returned sha256 of the
    bytes (the manifest's output_sha256).
    """
    directory = os.path.dirname(path)
    os.makedirs(directory, exist_ok=True)
    temp = os.path.join(directory, f".{os.path.basename(path)}.{temp_tag}.{os.getpid()}.tmp")
    buffer = io.BytesIO()
    with zipfile.ZipFile(buffer, "w", zipfile.ZIP_STORED, allowZip64=True) as archive:
        for key, array in items:
            info = zipfile.ZipInfo(key + ".npy", date_time=(1980, 1, 1, 0, 0, 0))
            info.compress_type = zipfile.ZIP_STORED
            info.external_attr = 0o644 << 16
            with archive.open(info, "w", force_zip64=True) as entry:
                array = np.asarray(array)
                np.lib.format.write_array(entry, np.ascontiguousarray(array) if array.ndim else array,
                                          allow_pickle=False)
    data = buffer.getbuffer()
    try:
        with open(temp, "wb") as stream:
            stream.write(data)
        os.replace(temp, path)
    except BaseException:
        if os.path.exists(temp):
            os.unlink(temp)
        raise
    return hashlib.sha256(data).hexdigest()


def _file_sha256(path):
    digest = hashlib.sha256()
    with open(path, "rb") as stream:
        for block in iter(lambda: stream.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def _canonical_quantities(quantities):
    """The requested names in the quantity list's order, each once; ValueError naming an unknown name."""
    known = meshq.quantity_names()
    requested = set()
    for name in quantities:
        if name not in known:
            raise ValueError(f"unknown quantity {name!r}; meshq.quantity_names() lists the C++ names")
        requested.add(name)
    return [name for name in known if name in requested]


def options_hash(options):
    """sha256 of what determines a .npz besides the input's bytes (quantities, spectrum, manifold, format)."""
    key = {"format": FORMAT_VERSION, "quantities": list(options["quantities"]), "spectrum": int(options["spectrum"]),
           "manifold": bool(options["manifold"])}
    return hashlib.sha256(json.dumps(key, sort_keys=True).encode()).hexdigest()


def _test_hook(path, run_dir):
    """The test-only hook of the module docstring (MESHQ_BATCH_TEST_HOOK); does nothing when unset."""
    text = os.environ.get("MESHQ_BATCH_TEST_HOOK")
    if not text:
        return
    hook = json.loads(text)
    name = os.path.basename(path)
    pid_dir = hook.get("pid_dir")
    first = True
    if pid_dir:
        first = not any(entry.endswith("." + name) for entry in os.listdir(pid_dir))
        open(os.path.join(pid_dir, f"{os.getpid()}.{name}"), "w").close()
    if any(part in name for part in hook.get("crash", [])):
        os.kill(os.getpid(), signal.SIGKILL)
    for part, seconds in hook.get("hold", {}).items():
        if part in name and first:
            time.sleep(seconds)


def compute(path, options):
    """Everything of one mesh: (items [(key, array)] in .npz order, summary dict, missing, messages, times).

    Reads path (options["manifold"] builds a ManifoldSurfaceMesh) and computes options["quantities"]
    (C++ names, in the list's order) and, when options["spectrum"] = k > 0, the first k eigenpairs
    (eigenpairs()). A quantity that does not exist for this mesh (a triangle-only operator on a
    polygon mesh), or a spectrum that fails, is listed in `missing` with its message and the rest is
    still computed. Raises (OSError, ValueError) when the file cannot be read as a mesh.
    """
    times = {}
    start = time.perf_counter()
    mesh, geometry = meshq.read(path, manifold=options["manifold"])
    positions = geometry.quantity("vertexPositions")
    finite = np.isfinite(positions).all(axis=1)
    if not finite.all():
        v = int(np.flatnonzero(~finite)[0])
        raise ValueError(f"{path}: vertex {v} has a non-finite coordinate {positions[v].tolist()}")
    row = summary(mesh, geometry)
    times["time_read"] = time.perf_counter() - start
    items, missing, messages = [], [], []
    start = time.perf_counter()
    for name in options["quantities"]:
        try:
            items.extend(_npz_items(name, geometry.quantity(name)))
        except ValueError as error:
            missing.append(name)
            messages.append(str(error) if str(error).startswith(name) else f"{name}: {error}")
    times["time_quantities"] = time.perf_counter() - start
    start = time.perf_counter()
    k = int(options["spectrum"])
    if k > 0:
        try:
            L, M = _spectrum_operators(mesh, geometry)
            values, vectors = eigenpairs(L, M, k)
            if not (np.isfinite(values).all() and np.isfinite(vectors).all()):
                raise RuntimeError("the eigenpairs are not finite")
            items += [("eigenvalues", values), ("eigenvectors", vectors)]
        except (ValueError, RuntimeError, np.linalg.LinAlgError) as error:
            missing.append("spectrum")
            messages.append(f"spectrum: {error}")
    times["time_spectrum"] = time.perf_counter() - start
    return items, row, missing, messages, times


def process_mesh(task):
    """One task of the batch (runs on a Dask worker): hashes, resumes or computes, writes; returns the row.

    task: {"input", "output" (absolute .npz path), "relative_output", "options", "options_hash",
    "run_dir", "run_id", "timeout", "previous" (the manifest row of an earlier run, or None), "index",
    "attempt"}. Never raises for a bad input: the row's status and message say what happened. A
    start marker in run_dir exists while the mesh runs (created first, removed when the row is
    made): one left behind tells run() that a worker died running this mesh, its absence that the
    worker died before or after it. A mesh running past task["timeout"] seconds makes the worker
    write a timeout marker in run_dir and exit; run() (or process_mesh itself, when a scheduler
    retries the task) reports `timeout` from the marker.
    """
    path = task["input"]
    row = dict.fromkeys(MANIFEST_COLUMNS, "")
    row.update(input=path, output=task["relative_output"], status="error", resumed=False,
               options_hash=task["options_hash"], worker=f"{os.uname().nodename}:{os.getpid()}")
    marker = os.path.join(task["run_dir"], f"{task['index']}.timeout")
    if os.path.exists(marker):  # a retry (by the scheduler) of a mesh the watchdog stopped
        row.update(status="timeout", message=f"stopped after {task['timeout']:g} s (--timeout)")
        return row
    started = os.path.join(task["run_dir"], f"{task['index']}.{task['attempt']}.started.{os.getpid()}")
    open(started, "w").close()
    meshq.set_num_threads(1)
    watchdog = None
    if task["timeout"]:
        def expire():
            with open(marker, "w"):
                pass
            os._exit(_TIMEOUT_EXIT_CODE)
        watchdog = threading.Timer(task["timeout"], expire)
        watchdog.daemon = True
        watchdog.start()
    start = time.perf_counter()
    try:
        row = _process(task, row)
    finally:
        if watchdog is not None:
            watchdog.cancel()
        os.unlink(started)
    if not row["resumed"]:
        row["time_total"] = time.perf_counter() - start
    return row


def process_group(tasks):
    """One Dask task of the batch: process_mesh of each task in turn; returns their rows in that order.

    run() sends small meshes in groups (_groups) so that Dask's fixed cost per task (a few ms of
    scheduler, worker and client time) is paid once per group. An exception that escapes
    process_mesh (an internal error, not a bad input) becomes that mesh's `error` row, so the
    group's other meshes keep theirs.
    """
    rows = []
    for task in tasks:
        try:
            rows.append(process_mesh(task))
        except Exception as error:  # noqa: BLE001 (a bug must cost one row, not the group's)
            rows.append(_lost_row(task, "error", f"internal error: {type(error).__name__}: {error}"))
    return rows


def _preimport():
    """Imports the SciPy modules the tasks use (run() has each local worker do it while the cluster starts,
    instead of in its first task)."""
    for name in ("scipy.linalg", "scipy.sparse.csgraph", "scipy.sparse.linalg"):
        importlib.import_module(name)


def dask_setup(worker):
    """Dask's preload hook, for workers started by hand (`dask worker --preload meshq.batch`): meshq,
    NumPy and SciPy are imported while the worker starts, instead of in its first task."""
    _preimport()


def _process(task, row):
    path, output = task["input"], task["output"]
    try:
        start = time.perf_counter()
        row["size_bytes"] = os.stat(path).st_size
        _test_hook(path, task["run_dir"])
        row["sha256"] = _file_sha256(path)
        row["time_hash"] = time.perf_counter() - start
    except OSError as error:
        row["message"] = f"{path}: {error.strerror or error}"
        return row
    previous = task.get("previous")
    if (previous and previous.get("status") == "ok" and previous.get("sha256") == row["sha256"]
            and previous.get("options_hash") == row["options_hash"] and os.path.isfile(output)
            and previous.get("output_sha256") == _file_sha256(output)):
        resumed = dict(previous)
        resumed.update(resumed=True, input=path, output=row["output"], worker=row["worker"])
        return {column: resumed.get(column, "") for column in MANIFEST_COLUMNS}
    try:
        items, summary_row, missing, messages, times = compute(path, task["options"])
    except (OSError, ValueError, RuntimeError) as error:
        row["message"] = str(error)
        return row
    row.update(summary_row)
    row.update(times)
    start = time.perf_counter()
    try:
        row["output_sha256"] = _write_npz(output, items, task["run_id"])
    except OSError as error:
        row["message"] = f"cannot write {output}: {error.strerror or error}"
        return row
    row["time_write"] = time.perf_counter() - start
    row.update(status="ok", missing=";".join(missing), message="; ".join(messages))
    return row


# ---- Loading --------------------------------------------------------------------------------------------------------

def load(path):
    """The contents of one output .npz: {name: array}, each sparse matrix (NAME.data / .indices / .indptr /
    .shape) put back together as a scipy.sparse.csc_matrix under NAME, 0-d arrays as Python floats."""
    import scipy.sparse

    with np.load(path, allow_pickle=False) as archive:
        arrays = {key: archive[key] for key in archive.files}
    result = {}
    for key, array in arrays.items():
        if key.endswith(".shape") and key[:-6] + ".indptr" in arrays:
            name = key[:-6]
            result[name] = scipy.sparse.csc_matrix(
                (arrays[name + ".data"], arrays[name + ".indices"], arrays[name + ".indptr"]), shape=tuple(array))
        elif not key.endswith((".data", ".indices", ".indptr")) or key.rsplit(".", 1)[0] + ".shape" not in arrays:
            result[key] = array.item() if array.ndim == 0 else array
    return result


# ---- The manifest ---------------------------------------------------------------------------------------------------

def _read_rows(path):
    """Rows of a manifest.jsonl or journal, by input (later lines win); unreadable lines (a killed writer's
    last line) are ignored."""
    rows = {}
    try:
        with open(path) as stream:
            for line in stream:
                try:
                    row = json.loads(line)
                except ValueError:
                    continue
                if isinstance(row, dict) and "input" in row:
                    rows[row["input"]] = row
    except FileNotFoundError:
        pass
    return rows


def _atomic_text(path, text):
    temp = f"{path}.{os.getpid()}.tmp"
    with open(temp, "w", newline="") as stream:
        stream.write(text)
        stream.flush()
        os.fsync(stream.fileno())
    os.replace(temp, path)


def _write_manifest(out, rows):
    lines = "".join(json.dumps({column: row.get(column, "") for column in MANIFEST_COLUMNS}) + "\n" for row in rows)
    _atomic_text(os.path.join(out, "manifest.jsonl"), lines)
    text = io.StringIO()
    writer = csv.DictWriter(text, fieldnames=MANIFEST_COLUMNS, extrasaction="ignore", lineterminator="\n")
    writer.writeheader()
    writer.writerows(rows)
    _atomic_text(os.path.join(out, "manifest.csv"), text.getvalue())


# ---- Progress -------------------------------------------------------------------------------------------------------

class _Progress:
    """A text progress line on a stream (default: sys.stderr): done / failed (a status other than ok) /
    remaining, the time so far and an estimate of the time left: the time so far times the estimated
    cost left over the cost done (costs: _cost_estimate, summed; the meshes run largest first, so a
    count of meshes would promise too much too early). Redrawn in place (carriage return) on a
    terminal, at most once per 0.2 s; elsewhere one line per `every` seconds, and a last one when
    all are done."""

    def __init__(self, total, total_cost, stream=None, every=10.0):
        stream = sys.stderr if stream is None else stream
        self.total, self.stream, self.done, self.failed = total, stream, 0, 0
        self.total_cost, self.done_cost = total_cost, 0.0
        self.start = self.last = time.monotonic()
        self.tty = hasattr(stream, "isatty") and stream.isatty()
        self.every = 0.2 if self.tty else every

    def update(self, status, cost):
        self.done += 1
        self.done_cost += cost
        self.failed += status != "ok"
        now = time.monotonic()
        if now - self.last >= self.every or self.done == self.total:
            self.last = now
            self.draw(final=self.done == self.total)

    def draw(self, final=False):
        elapsed = time.monotonic() - self.start
        left = self.total - self.done
        if self.done_cost > 0:
            eta = _duration(elapsed * max(self.total_cost - self.done_cost, 0.0) / self.done_cost)
        else:
            eta = "?" if self.done < self.total else _duration(0)
        width = 30
        filled = width * self.done // max(self.total, 1)
        line = (f"[{'#' * filled}{'.' * (width - filled)}] {self.done}/{self.total} done, {self.failed} failed, "
                f"{left} left, {_duration(elapsed)} elapsed, ~{eta} left")
        self.stream.write(("\r" + line + ("\n" if final else "")) if self.tty else line + "\n")
        self.stream.flush()


def _duration(seconds):
    seconds = int(round(seconds))
    return f"{seconds // 3600}h{seconds // 60 % 60:02d}m" if seconds >= 3600 else f"{seconds // 60}m{seconds % 60:02d}s"


# ---- Scheduling -----------------------------------------------------------------------------------------------------

#: Bytes per face of the text formats whose header does not give the face count (OBJ, OFF, ASCII
#: STL): measured on closed triangle meshes written with full double precision (an OBJ face line
#: plus its half of a vertex line is 45-52 bytes; an ASCII STL facet about 260).
_BYTES_PER_FACE = {".obj": 48.0, ".off": 48.0, ".stl": 260.0}
_GROUP_MAX_COST = 50_000  # estimated faces: the largest group of small meshes (~0.5 s with a k = 16 spectrum)
_GROUP_MAX_MESHES = 64    # and its most meshes (what a worker's death makes run again)
_GROUP_SPLIT = 4          # a group holds at most 1 / (_GROUP_SPLIT x threads) of the estimated work left


def _cost_estimate(path):
    """The estimated face count of the mesh file at path (the scheduling order's and the groups' unit; 0
    for what is not a regular file, e.g. a FIFO, which is never opened here).

    PLY: the face element's count in the header (the first 4 KiB); binary STL: the facet count at
    byte 80 when the file's size is 84 + 50 x that count; otherwise the file size divided by
    _BYTES_PER_FACE of its extension (48 bytes for an unknown one). An unreadable file costs its
    size / 48: the worker reports it. The work per mesh grows with its faces (the spectrum a little
    faster, the fill of its sparse factor), so the order by this estimate is the order by cost.
    """
    try:
        info = os.stat(path)
    except OSError:
        return 0.0
    if not stat.S_ISREG(info.st_mode):
        return 0.0
    extension = os.path.splitext(path)[1].lower()
    try:
        if extension == ".ply":
            with open(path, "rb") as stream:
                header = stream.read(4096)
            match = re.search(rb"^element\s+face\s+(\d+)", header, re.MULTILINE)
            if match:
                return float(match.group(1))
        elif extension == ".stl" and info.st_size >= 84:
            with open(path, "rb") as stream:
                stream.seek(80)
                count = int.from_bytes(stream.read(4), "little")
            if info.st_size == 84 + 50 * count:
                return float(count)
    except OSError:
        pass
    return info.st_size / _BYTES_PER_FACE.get(extension, 48.0)


def _groups(tasks, threads):
    """The Dask tasks (lists of mesh tasks) of tasks, each with its task["cost"]: longest first.

    Longest-processing-time-first order (Graham 1969): the meshes sorted by decreasing estimated
    cost (ties by input order), so that the last meshes to run, while other workers may already
    be idle, are the smallest. Consecutive meshes are grouped, guided self-scheduling style
    (Polychronopoulos & Kuck 1987): a group closes once its cost reaches the estimated work left
    (from its first mesh on) / (_GROUP_SPLIT x threads), at most _GROUP_MAX_COST, or once it holds
    _GROUP_MAX_MESHES meshes; so large meshes travel alone, small ones in groups whose size
    shrinks towards the end. The grouping changes only which process computes what, never a
    result (each .npz depends on its input and the options alone).
    """
    ordered = sorted(tasks, key=lambda task: (-task["cost"], task["index"]))
    left = sum(task["cost"] for task in ordered)
    groups, group, cost, target = [], [], 0.0, 0.0
    for task in ordered:
        if not group:
            target = min(_GROUP_MAX_COST, left / (_GROUP_SPLIT * max(threads, 1)))
        group.append(task)
        cost += task["cost"]
        left -= task["cost"]
        if cost >= target or len(group) >= _GROUP_MAX_MESHES:
            groups.append(group)
            group, cost = [], 0.0
    if group:
        groups.append(group)
    return groups


# ---- The batch ------------------------------------------------------------------------------------------------------

def _local_cluster_config():
    """The Dask settings of the local cluster, in force while run() runs it (dask.config.set)."""
    import dask

    # Every task on a worker that dies fails at once (KilledWorker); run() decides what to retry. The
    # workers' statistical profiler (a stack sample every 10 ms, taking the GIL) is off: it slows the
    # Python-driven eigensolver loop and nobody reads its profiles here.
    # Dask's nanny sets MALLOC_TRIM_THRESHOLD_=65536 in its workers by default, which turns off glibc's
    # dynamic mmap threshold: every large array then comes from fresh pages, which doubles the time of
    # reading a mesh and of the eigensolver. The workers get the same one-thread settings without it.
    # The event loops' periodic checks (tick, system and memory monitors) run every 20-500 ms by
    # default, for the dashboard; once per second is enough for a batch and costs less.
    environ = dict(dask.config.get("distributed.nanny.pre-spawn-environ", {}))
    environ.pop("MALLOC_TRIM_THRESHOLD_", None)
    return {"distributed.scheduler.allowed-failures": 0, "distributed.worker.profile.enabled": False,
            "distributed.nanny.pre-spawn-environ": environ, "distributed.admin.tick.interval": "1s",
            "distributed.admin.system-monitor.interval": "5s", "distributed.worker.memory.monitor-interval": "1s"}


def _local_cluster(workers, memory_limit):
    from distributed import LocalCluster

    return LocalCluster(n_workers=workers or os.cpu_count() or 1, threads_per_worker=1, processes=True,
                        memory_limit=memory_limit if memory_limit is not None else "auto", dashboard_address=None,
                        silence_logs=logging.ERROR)


def run(inputs, out, quantities=(), spectrum=0, manifold=False, list_files=(), scheduler=None, workers=None,
        memory_limit=None, timeout=None, resume=False, retries=2, progress=True):
    """Runs the batch (the meshq-batch command; docs/BATCH.md) and returns the manifest's rows (dicts).

    inputs: files, folders, globs (discover()); list_files: files listing more inputs. quantities: C++
    names (meshq.quantity_names()); spectrum: k eigenpairs (0: none); manifold: read as
    ManifoldSurfaceMesh (non-manifold inputs become errors). scheduler: the address of an existing
    Dask scheduler (None: a LocalCluster of `workers` processes, default one per core, with
    memory_limit per worker, e.g. "2GB"). retries: how often an input whose worker died while
    running it is run again before its row says `crashed`. timeout: seconds per mesh (None: no
    limit). resume: skip inputs whose output exists and whose content hash and options match the
    earlier manifest, and remove what killed earlier runs left (temporary files, markers).
    progress: the progress line on stderr. Raises ValueError for bad arguments (unknown quantity,
    missing input) before any work.
    """
    import dask
    from distributed import Client, as_completed
    from distributed.scheduler import KilledWorker

    names = _canonical_quantities(quantities)
    if spectrum < 0:
        raise ValueError(f"spectrum: expected k >= 0 eigenpairs, got {spectrum}")
    if timeout is not None and timeout <= 0:
        raise ValueError(f"timeout: expected a positive number of seconds, got {timeout}")
    if retries < 0:
        raise ValueError(f"retries: expected a count >= 0, got {retries}")
    if scheduler is not None and (workers is not None or memory_limit is not None):
        raise ValueError("workers and memory_limit set up the local cluster; with a scheduler, give them to "
                         "`dask worker` (--nworkers, --memory-limit)")
    if workers is not None and workers < 1:
        raise ValueError(f"workers: expected at least 1, got {workers}")
    options = {"quantities": names, "spectrum": int(spectrum), "manifold": bool(manifold)}
    digest = options_hash(options)
    out = os.path.abspath(os.fspath(out))
    found = discover(inputs, list_files)
    os.makedirs(out, exist_ok=True)
    journal_path = os.path.join(out, ".manifest-journal.jsonl")
    previous = {}
    if resume:
        previous = _read_rows(os.path.join(out, "manifest.jsonl"))
        previous.update(_read_rows(journal_path))
        _remove_temporaries(out, None)
    run_id = uuid.uuid4().hex[:12]
    run_dir = os.path.join(out, ".meshq-batch", run_id)
    os.makedirs(run_dir)
    tasks = []
    for index, (path, relative) in enumerate(found):
        tasks.append({"input": path, "relative_output": relative + ".npz",
                      "output": os.path.join(out, relative + ".npz"),
                      "options": options, "options_hash": digest, "run_dir": run_dir, "run_id": run_id,
                      "timeout": timeout, "previous": previous.get(path), "index": index, "attempt": 0,
                      "cost": _cost_estimate(path)})
    costs = {task["input"]: task["cost"] for task in tasks}
    rows = {}
    bar = _Progress(len(tasks), sum(task["cost"] for task in tasks)) if progress else None
    cluster = None
    journal = open(journal_path, "a" if resume else "w")
    with dask.config.set(_local_cluster_config() if scheduler is None else {}):  # for this run only
        try:
            if scheduler is None:
                cluster = _local_cluster(workers, memory_limit)
                client = Client(cluster)
            else:
                client = Client(scheduler)
            with client:
                if cluster is not None:
                    client.run(_preimport)
                threads = max(1, sum(client.nthreads().values()))
                pending = list(reversed(_groups(tasks, threads)))
                # Groups in flight: two per worker thread (the next one already queued on its worker), with
                # the thread count asked again every 5 s (workers may join or leave an existing cluster).
                window, counted = 2 * threads, time.monotonic()
                by_key = {}
                completed = as_completed()
                submissions = itertools.count()

                def submit(group):
                    key = f"meshq-batch-{run_id}-{next(submissions)}"
                    future = client.submit(process_group, group, key=key, pure=False)
                    by_key[future.key] = group
                    completed.add(future)

                def refill():
                    nonlocal window, counted
                    if pending and time.monotonic() - counted > 5.0:
                        window, counted = 2 * max(1, sum(client.nthreads().values())), time.monotonic()
                    while pending and len(by_key) < window:
                        submit(pending.pop())

                refill()
                for future in completed:
                    group = by_key.pop(future.key)
                    try:
                        finished = future.result()
                    except KilledWorker:
                        finished = _after_a_death(group, retries, submit)
                    except Exception as error:  # a failure outside process_mesh's handling: the inputs keep rows
                        finished = [_lost_row(task, "error", f"internal error: {type(error).__name__}: {error}")
                                    for task in group]
                    future.release()
                    for row in finished:
                        rows[row["input"]] = row
                        journal.write(json.dumps(row) + "\n")
                        if bar:
                            bar.update(row["status"], costs[row["input"]])
                    journal.flush()
                    refill()
        finally:
            journal.close()
            if cluster is not None:
                cluster.close()
            _remove_temporaries(out, run_id)
    ordered = [rows[task["input"]] for task in tasks]
    _write_manifest(out, ordered)
    os.unlink(journal_path)
    return ordered


def _after_a_death(group, retries, submit):
    """The rows of a group whose worker died (KilledWorker), after submitting again what is retried.

    A mesh with a timeout marker is `timeout`; one that has been running when its worker died (the
    start markers process_mesh left behind, one per attempt and process) more than `retries` times
    is `crashed`. The others are run
    again: each mesh with a death on its record alone (so that a mesh that kills its worker takes
    no other mesh with it), the rest (not started, or finished before the death: their rows died
    with the worker) together, every one with its attempt counted up.
    """
    markers = os.listdir(group[0]["run_dir"])  # once for the group: a large run's folder holds many
    deaths_of = collections.Counter(name.split(".", 1)[0] for name in markers if ".started." in name)
    timed_out = {name.split(".", 1)[0] for name in markers if name.endswith(".timeout")}
    rows, alone, together = [], [], []
    for task in group:
        deaths = deaths_of[str(task["index"])]
        if str(task["index"]) in timed_out:
            rows.append(_lost_row(task, "timeout", f"stopped after {task['timeout']:g} s (--timeout)"))
        elif deaths > retries:
            rows.append(_lost_row(task, "crashed", f"the worker process died {deaths} times while processing "
                                                   "this mesh (a crash or an out-of-memory kill)"))
        else:
            (alone if deaths else together).append(dict(task, attempt=task["attempt"] + 1))
    for task in alone:
        submit([task])
    if together:
        submit(together)
    return rows


def _lost_row(task, status, message):
    """The row of an input that has no row from process_mesh (its worker died, or the task failed outside it)."""
    row = dict.fromkeys(MANIFEST_COLUMNS, "")
    row.update(input=task["input"], output=task["relative_output"], resumed=False, options_hash=task["options_hash"],
               status=status, message=message)
    return row


def _remove_temporaries(out, run_id):
    """Removes the temporary files that dead workers of run run_id (of any run: None) left beside the
    outputs, and that run's marker folder (every run's: None)."""
    for directory, subdirectories, files in os.walk(out):
        if os.path.basename(directory) == ".meshq-batch":
            subdirectories.clear()
            continue
        for name in files:
            if name.startswith(".") and name.endswith(".tmp") and (run_id is None or f".{run_id}." in name):
                os.unlink(os.path.join(directory, name))
    markers = os.path.join(out, ".meshq-batch")
    for run in os.listdir(markers) if os.path.isdir(markers) else []:
        if run_id is None or run == run_id:
            for name in os.listdir(os.path.join(markers, run)):
                os.unlink(os.path.join(markers, run, name))
            os.rmdir(os.path.join(markers, run))
    if os.path.isdir(markers) and not os.listdir(markers):
        os.rmdir(markers)


# ---- The command ----------------------------------------------------------------------------------------------------

def _parser():
    parser = argparse.ArgumentParser(
        prog="meshq-batch", description="Computes meshq quantities over many meshes on Dask (docs/BATCH.md).")
    parser.add_argument("inputs", nargs="*", help="mesh files, folders (searched recursively) or quoted globs")
    parser.add_argument("--list", dest="list_files", action="append", default=[], metavar="FILE",
                        help="a file listing inputs, one per line (repeatable)")
    parser.add_argument("--out", required=True, help="the output folder (the .npz files and the manifest)")
    parser.add_argument("--quantities", default="", help="comma-separated C++ quantity names (meshq.quantity_names())")
    parser.add_argument("--spectrum", type=int, default=0, metavar="K", help="the first K eigenpairs of (L, M)")
    parser.add_argument("--manifold", action="store_true", help="read as manifold meshes (others are errors)")
    parser.add_argument("--scheduler", metavar="ADDRESS", help="an existing Dask scheduler (default: a local cluster)")
    parser.add_argument("--workers", type=int, help="local worker processes (default: one per core)")
    parser.add_argument("--memory-limit", help="memory per local worker, e.g. 4GB (default: the machine's share)")
    parser.add_argument("--timeout", type=float, help="seconds per mesh before it is stopped and reported")
    parser.add_argument("--retries", type=int, default=2,
                        help="runs more of a mesh whose worker died running it (default 2)")
    parser.add_argument("--resume", action="store_true", help="skip inputs already done with the same hash and options")
    parser.add_argument("--no-progress", action="store_true", help="no progress line on stderr")
    return parser


def main(argv=None):
    """The meshq-batch command; returns its exit status: 0 when every row is ok, 1 when some are not,
    2 for bad arguments."""
    parser = _parser()
    args = parser.parse_args(argv)
    if not args.inputs and not args.list_files:
        parser.error("give at least one input (a file, folder or glob) or --list FILE")
    quantities = [name.strip() for name in args.quantities.split(",") if name.strip()]
    try:
        rows = run(args.inputs, args.out, quantities=quantities, spectrum=args.spectrum, manifold=args.manifold,
                   list_files=args.list_files, scheduler=args.scheduler, workers=args.workers,
                   memory_limit=args.memory_limit, timeout=args.timeout, resume=args.resume, retries=args.retries,
                   progress=not args.no_progress)
    except ValueError as error:
        print(f"meshq-batch: {error}", file=sys.stderr)
        return 2
    counts = {}
    for row in rows:
        counts[row["status"]] = counts.get(row["status"], 0) + 1
    if not rows:
        print("meshq-batch: no inputs (no file with a mesh extension under the folders and globs given)",
              file=sys.stderr)
    resumed = sum(1 for row in rows if row["resumed"] is True)
    print(f"meshq-batch: {len(rows)} inputs: " + ", ".join(f"{n} {s}" for s, n in sorted(counts.items()))
          + (f" ({resumed} resumed)" if args.resume else "") + f"; manifest: {os.path.join(args.out, 'manifest.csv')}",
          file=sys.stderr)
    return 0 if all(row["status"] == "ok" for row in rows) else 1


if __name__ == "__main__":
    # python3 -m meshq.batch runs this file as __main__: call the imported module's main, so that the
    # tasks sent to the workers name meshq.batch.process_mesh (importable there), not __main__'s copy.
    from meshq.batch import main as _main

    sys.exit(_main())
