"""meshq.batch (docs/BATCH.md) on a Dask LocalCluster of two worker processes: one manifest row per input
with the right status, outputs equal to the single-mesh Python results bit for bit, a worker killed by pid
while it works, a mesh that always crashes its worker, --resume after a killed and after a complete run,
and a hanging input (a FIFO that never delivers data) stopped by --timeout."""

import csv
import json
import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

pytest.importorskip("distributed", reason="skipped: Dask distributed is absent (scripts/setup.sh installs it)")
import scipy.linalg  # noqa: E402

import meshq  # noqa: E402
import meshq.batch as batch  # noqa: E402
from conftest import bumpy_grid, mixed_polygons, non_manifold_fin, torus, write_obj  # noqa: E402

QUANTITIES = ["vertexIndices", "faceAreas", "meshLengthScale", "vertexGaussianCurvatures", "faceGaussianCurvatures",
              "vertexNormals", "cotanLaplacian", "vertexLumpedMassMatrix", "vertexConnectionLaplacian"]
TRIANGLE_ONLY = ["faceGaussianCurvatures", "cotanLaplacian", "vertexConnectionLaplacian"]
K = 4
TIMEOUT = 8.0


def command(*args, env=None, **kwargs):
    """The meshq-batch command (python3 -m meshq.batch) as a subprocess of this interpreter."""
    return subprocess.Popen([sys.executable, "-m", "meshq.batch", "--no-progress", *map(str, args)],
                            env=dict(os.environ, **(env or {})), stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True, start_new_session=True, **kwargs)


def finish(process, timeout=180):
    """(exit status, stdout, stderr); on a timeout the command's whole process group is killed first."""
    try:
        out, err = process.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        os.killpg(process.pid, signal.SIGKILL)
        out, err = process.communicate()
        raise AssertionError(f"meshq-batch did not finish in {timeout} s:\n{err[-3000:]}") from None
    return process.returncode, out, err


def tetrahedron():
    return np.array([[1, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1]], float), np.array(
        [[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2]])


def good_meshes(root):
    """Valid meshes under root: {relative path: manifold?}."""
    meshes = {"a/torus.obj": torus(), "a/grid.obj": bumpy_grid(), "a/deep/tet.obj": tetrahedron(),
              "b/quads.obj": bumpy_grid(5, quads=True), "b/prism.obj": mixed_polygons(),
              "fin.obj": non_manifold_fin()}
    for relative, (vertices, faces) in meshes.items():
        (root / relative).parent.mkdir(parents=True, exist_ok=True)
        write_obj(root / relative, vertices, faces)
    return list(meshes)


def ply_text(vertices, faces):
    lines = ["ply", "format ascii 1.0", f"element vertex {len(vertices)}", "property double x",
             "property double y", "property double z", f"element face {len(faces)}",
             "property list uchar int vertex_indices", "end_header"]
    lines += ["%.17g %.17g %.17g" % tuple(p) for p in vertices]
    lines += [" ".join(str(i) for i in [len(f), *f]) for f in faces]
    return "\n".join(lines) + "\n"


@pytest.fixture(scope="module")
def dataset(tmp_path_factory):
    """A folder of generated meshes mixed with broken files and a FIFO that never delivers data."""
    root = tmp_path_factory.mktemp("data")
    good = good_meshes(root)
    (root / "broken").mkdir()
    text = ply_text(*torus(6, 4))
    (root / "broken/truncated.ply").write_text(text[: len(text) * 2 // 3])
    (root / "broken/empty.obj").write_text("")
    (root / "broken/nan.obj").write_text("v 0 0 0\nv 1 0 0\nv nan 1 0\nf 1 2 3\n")
    (root / "broken/notamesh.off").write_bytes(bytes(range(256)) * 4)
    (root / "broken/readme.txt").write_text("not an input: no mesh extension\n")
    os.mkfifo(root / "broken/hang.obj")
    broken = {"broken/truncated.ply": ("error", "truncated.ply"), "broken/empty.obj": ("error", "empty.obj"),
              "broken/nan.obj": ("error", "nan.obj, line 3"), "broken/notamesh.off": ("error", "notamesh.off"),
              "broken/hang.obj": ("timeout", "stopped after")}
    return root, good, broken


@pytest.fixture(scope="module")
def complete_run(dataset, tmp_path_factory):
    """The command over the dataset with --manifold, two local workers, --timeout."""
    root, _, _ = dataset
    out = tmp_path_factory.mktemp("out")
    started = time.monotonic()
    status, _, err = finish(command(root, "--out", out, "--quantities", ",".join(QUANTITIES), "--spectrum", K,
                                    "--manifold", "--workers", 2, "--timeout", TIMEOUT))
    print(f"batch over the dataset: {time.monotonic() - started:.1f} s")
    return out, status, err


def relative_rows(out, root):
    with open(out / "manifest.jsonl") as stream:
        rows = [json.loads(line) for line in stream]
    by_relative = {os.path.relpath(row["input"], root): row for row in rows}
    assert len(by_relative) == len(rows), "an input is counted twice"
    return by_relative


def as_bytes(value):
    return np.ascontiguousarray(value).tobytes()


def check_output_matches_single_mesh(npz_path, mesh_path, manifold, expect_missing):
    """Each array of the .npz equals the quantity of meshq.read in this process, dtype and bytes, and
    the eigenpairs are those of meshq.batch.eigenpairs and solve L φ = λ M φ (checked against a dense solve)."""
    mesh, geometry = meshq.read(mesh_path, manifold=manifold)
    data = np.load(npz_path)
    loaded = batch.load(npz_path)
    expected_keys = []
    for name in [n for n in meshq.quantity_names() if n in QUANTITIES]:  # the .npz's order: the list's
        if name in expect_missing:
            assert name not in loaded
            continue
        value = geometry.quantity(name)
        if hasattr(value, "tocsc"):
            parts = {"data": value.data, "indices": value.indices, "indptr": value.indptr,
                     "shape": np.array(value.shape, np.int64)}
            for part, array in parts.items():
                stored = data[f"{name}.{part}"]
                assert stored.dtype == array.dtype and as_bytes(stored) == as_bytes(array), f"{name}.{part}"
                expected_keys.append(f"{name}.{part}")
            assert loaded[name].format == "csc" and (loaded[name] != value).nnz == 0
        else:
            array = np.asarray(value)
            assert data[name].dtype == array.dtype and data[name].shape == array.shape, name
            assert as_bytes(data[name]) == as_bytes(array), name
            expected_keys.append(name)
    if mesh.is_triangular():
        L, M = geometry.cotan_laplacian, geometry.vertex_lumped_mass_matrix
    else:
        L, M = geometry.polygon_laplacian, geometry.polygon_vertex_lumped_mass_matrix
    values, vectors = batch.eigenpairs(L, M, K)
    assert as_bytes(data["eigenvalues"]) == as_bytes(values) and as_bytes(data["eigenvectors"]) == as_bytes(vectors)
    expected_keys += ["eigenvalues", "eigenvectors"]
    assert data.files == expected_keys  # the list's order, then the eigenpairs
    n = mesh.n_vertices
    dense = scipy.linalg.eigh(L.toarray(), M.toarray(), eigvals_only=True)
    assert values.shape == (min(n, K),) and vectors.shape == (n, min(n, K))
    np.testing.assert_allclose(values, dense[:K], rtol=1e-9, atol=1e-9 * abs(dense).max())
    np.testing.assert_allclose(vectors.T @ (M @ vectors), np.eye(len(values)), atol=1e-9)
    np.testing.assert_allclose(L @ vectors, (M @ vectors) * values, atol=1e-8 * abs(dense).max())
    assert abs(values[0]) < 1e-9 * abs(dense).max()  # constants: the kernel of a closed or bounded Laplacian


def test_one_row_per_input_with_its_status_and_message(dataset, complete_run):
    root, good, broken = dataset
    out, status, err = complete_run
    assert status == 1, err  # some rows are not ok
    rows = relative_rows(out, root)
    assert sorted(rows) == sorted(good + list(broken)), "readme.txt (no mesh extension) is no input"
    for relative, (expected_status, text) in broken.items():
        assert rows[relative]["status"] == expected_status, rows[relative]
        assert text in rows[relative]["message"], rows[relative]
        assert not (out / (relative + ".npz")).exists()
    assert "NaN" in rows["broken/nan.obj"]["message"]
    assert rows["fin.obj"]["status"] == "error" and "manifold" in rows["fin.obj"]["message"]
    for relative in good:
        if relative != "fin.obj":
            assert rows[relative]["status"] == "ok", rows[relative]
            assert rows[relative]["sha256"] == batch._file_sha256(root / relative)
            assert rows[relative]["size_bytes"] == (root / relative).stat().st_size
    # Polygon meshes: the triangle-only quantities are named as missing, the rest (and the spectrum) written.
    for relative in ["b/quads.obj", "b/prism.obj"]:
        assert rows[relative]["missing"].split(";") == TRIANGLE_ONLY
        for name in TRIANGLE_ONLY:
            assert f"{name}: " in rows[relative]["message"] and "face 0" in rows[relative]["message"]
    torus_row = rows["a/torus.obj"]
    assert (torus_row["n_vertices"], torus_row["n_faces"], torus_row["euler_characteristic"], torus_row["genus"],
            torus_row["n_boundary_loops"], torus_row["is_manifold"]) == (96, 192, 0, 1, 0, True)
    grid_row = rows["a/grid.obj"]
    assert (grid_row["n_boundary_loops"], grid_row["genus"], grid_row["bbox_min_x"], grid_row["bbox_max_y"]) == (
        1, 0, 0.0, 1.0)
    assert grid_row["missing"] == "" and grid_row["message"] == ""
    assert not list(out.rglob("*.tmp")) and not (out / ".manifest-journal.jsonl").exists()
    with open(out / "manifest.csv", newline="") as stream:
        table = list(csv.DictReader(stream))
    assert list(table[0]) == batch.MANIFEST_COLUMNS
    assert [os.path.relpath(r["input"], root) for r in table] == sorted(rows, key=lambda r: rows[r]["output"])
    assert table[[r["output"] for r in table].index("a/torus.obj.npz")]["genus"] == "1"


def test_the_manifest_loads_with_pandas(dataset, complete_run):
    pandas = pytest.importorskip("pandas", reason="skipped: pandas is absent (python3-pandas)")
    out, _, _ = complete_run
    table, lines = pandas.read_csv(out / "manifest.csv"), pandas.read_json(out / "manifest.jsonl", lines=True)
    assert list(table.columns) == list(lines.columns) == batch.MANIFEST_COLUMNS
    assert list(table["input"]) == list(lines["input"]) and len(table) == len(dataset[1]) + len(dataset[2])
    assert table.set_index("output").loc["a/torus.obj.npz", "n_faces"] == 192


def test_outputs_equal_the_single_mesh_results_bit_for_bit(dataset, complete_run):
    root, good, _ = dataset
    out, _, _ = complete_run
    for relative in good:
        if relative == "fin.obj":
            continue
        missing = TRIANGLE_ONLY if relative.startswith("b/") else []
        check_output_matches_single_mesh(out / (relative + ".npz"), root / relative, True, missing)


def test_general_meshes_and_the_python_function_on_an_existing_cluster(dataset, tmp_path):
    """Without --manifold the fin is a general mesh; run() as a function sending the work to an existing
    Dask scheduler (a separate one-worker cluster), with a list file and a glob."""
    from distributed import LocalCluster

    root, _, _ = dataset
    listing = tmp_path / "inputs.txt"
    listing.write_text(f"# one input per line\n{root / 'fin.obj'}\n\n")
    with LocalCluster(n_workers=1, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        rows = batch.run([str(root / "a" / "*.obj")], tmp_path / "out", quantities=["vertexGaussianCurvatures"],
                         list_files=[listing], scheduler=cluster.scheduler_address, progress=False)
        assert {row["worker"] for row in rows} == {f"{os.uname().nodename}:{w.process.pid}"
                                                   for w in cluster.workers.values()}
    assert [row["output"] for row in rows] == ["fin.obj.npz", "grid.obj.npz", "torus.obj.npz"]
    assert all(row["status"] == "ok" for row in rows), rows
    fin = rows[0]
    assert (fin["is_manifold"], fin["n_boundary_loops"], fin["n_faces"]) == (False, -1, 3)
    mesh, geometry = meshq.read(root / "fin.obj")
    stored = batch.load(tmp_path / "out" / "fin.obj.npz")
    assert list(stored) == ["vertexGaussianCurvatures"]
    assert as_bytes(stored["vertexGaussianCurvatures"]) == as_bytes(geometry.vertex_gaussian_curvatures)
    with pytest.raises(ValueError, match="unknown quantity 'vertexGaussCurvatures'"):
        batch.run([root], tmp_path / "bad", quantities=["vertexGaussCurvatures"], progress=False)
    with pytest.raises(ValueError, match="no such file or folder"):
        batch.run([root / "absent.obj"], tmp_path / "bad", progress=False)
    with pytest.raises(ValueError, match="workers and memory_limit set up the local cluster"):
        batch.run([root], tmp_path / "bad", scheduler="tcp://localhost:1", workers=2, progress=False)


def test_resume_after_a_complete_run_does_nothing(dataset, complete_run):
    root, good, broken = dataset
    out, _, _ = complete_run
    before = {p: (p.stat().st_ino, p.stat().st_mtime_ns) for p in out.rglob("*.npz")}
    old = relative_rows(out, root)
    # The FIFO would block its reader until the timeout again: a list file beside the tree names the rest.
    listing = root / "list.txt"
    listing.write_text("".join(r + "\n" for r in good + list(broken) if r != "broken/hang.obj"))
    import dask

    allowed = dask.config.get("distributed.scheduler.allowed-failures")
    rows = batch.run([], out, list_files=[listing], quantities=QUANTITIES, spectrum=K, manifold=True, workers=2,
                     resume=True, progress=False)
    assert dask.config.get("distributed.scheduler.allowed-failures") == allowed  # the local settings do not leak
    assert len(rows) == len(old) - 1
    after = {p: (p.stat().st_ino, p.stat().st_mtime_ns) for p in out.rglob("*.npz")}
    assert after == before, "a resumed complete run rewrote an output"
    for row in rows:
        relative = os.path.relpath(row["input"], root)
        assert row["resumed"] is (old[relative]["status"] == "ok"), row
        assert row["status"] == old[relative]["status"]


@pytest.fixture
def slow_dataset(tmp_path):
    """Sixteen tori of a few thousand faces (each takes a visible time with its spectrum) plus a held mesh."""
    root = tmp_path / "data"
    root.mkdir()
    for i in range(16):
        vertices, faces = torus(40 + i, 20)
        write_obj(root / f"t{i:02d}.obj", vertices, faces)
    write_obj(root / "held.obj", *torus(30, 12))
    pid_dir = tmp_path / "pids"
    pid_dir.mkdir()
    return root, pid_dir


def wait_for(predicate, seconds, what):
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        value = predicate()
        if value:
            return value
        time.sleep(0.05)
    raise AssertionError(f"timed out waiting for {what}")


def test_a_worker_killed_by_pid_is_replaced_and_its_mesh_retried(slow_dataset, tmp_path):
    root, pid_dir = slow_dataset
    write_obj(root / "crash.obj", *torus())
    out = tmp_path / "out"
    hook = {"pid_dir": str(pid_dir), "hold": {"held": 120}, "crash": ["crash"]}
    process = command(root, "--out", out, "--quantities", "cotanLaplacian,vertexNormals", "--spectrum", K,
                      "--workers", 2, "--retries", 1, env={"MESHQ_BATCH_TEST_HOOK": json.dumps(hook)})
    held = wait_for(lambda: [p for p in os.listdir(pid_dir) if p.endswith(".held.obj")], 120, "the held mesh")
    pid = int(held[0].split(".")[0])
    os.kill(pid, signal.SIGKILL)  # the worker is inside the held mesh's task
    status, _, err = finish(process)
    assert status == 1, err
    rows = relative_rows(out, root)
    assert sorted(rows) == sorted(os.listdir(root))
    assert rows["crash.obj"]["status"] == "crashed" and "died 2 times" in rows["crash.obj"]["message"]
    for name, row in rows.items():
        if name != "crash.obj":
            assert row["status"] == "ok", row
    assert rows["held.obj"]["worker"].split(":")[1] != str(pid)  # written by the retry, in another process
    assert len([p for p in os.listdir(pid_dir) if p.endswith(".held.obj")]) == 2  # the killed attempt and the retry
    assert len([p for p in os.listdir(pid_dir) if p.endswith(".crash.obj")]) == 2  # first try and one retry
    assert not list(out.rglob("*.tmp")) and not (out / "crash.obj.npz").exists()
    mesh, geometry = meshq.read(root / "held.obj")
    stored = batch.load(out / "held.obj.npz")
    assert as_bytes(stored["vertexNormals"]) == as_bytes(geometry.vertex_normals)
    assert (stored["cotanLaplacian"] != geometry.cotan_laplacian).nnz == 0


def test_resume_after_a_killed_run_does_only_what_was_missing(slow_dataset, tmp_path):
    root, pid_dir = slow_dataset
    out = tmp_path / "out"
    hook = {"pid_dir": str(pid_dir), "hold": {"held": 120}}
    options = ["--quantities", "vertexMeanCurvatures,vertexLumpedMassMatrix", "--spectrum", K]
    process = command(root, "--out", out, *options, "--workers", 2, env={"MESHQ_BATCH_TEST_HOOK": json.dumps(hook)})
    journal = out / ".manifest-journal.jsonl"
    wait_for(lambda: journal.exists() and len(journal.read_text().splitlines()) >= 6, 120, "six finished meshes")
    os.killpg(process.pid, signal.SIGKILL)  # the client, its scheduler and its workers
    process.communicate()
    done = set(batch._read_rows(journal))  # the last line may be cut short by the kill
    assert 6 <= len(done) < 17 and str(root / "held.obj") not in done
    before = {p: (p.stat().st_ino, p.stat().st_mtime_ns) for p in out.rglob("*.npz")}
    assert not (out / "manifest.csv").exists()

    status, _, err = finish(command(root, "--out", out, *options, "--workers", 1, "--resume"))
    assert status == 0, err
    rows = relative_rows(out, root)
    assert sorted(rows) == sorted(os.listdir(root))
    for name, row in rows.items():
        assert row["status"] == "ok"
        assert row["resumed"] is (str(root / name) in done), row
    for path, stamp in before.items():
        if str(root / path.relative_to(out))[:-4] in done:
            assert (path.stat().st_ino, path.stat().st_mtime_ns) == stamp, f"{path} was redone"
    assert not list(out.rglob("*.tmp"))
    # Outputs do not depend on which run or how many workers made them.
    for i in range(16):
        _, geometry = meshq.read(root / f"t{i:02d}.obj")
        stored = batch.load(out / f"t{i:02d}.obj.npz")
        assert as_bytes(stored["vertexMeanCurvatures"]) == as_bytes(geometry.vertex_mean_curvatures)


def binary_ply(vertices, faces):
    header = (f"ply\nformat binary_little_endian 1.0\nelement vertex {len(vertices)}\nproperty double x\n"
              f"property double y\nproperty double z\nelement face {len(faces)}\n"
              "property list uchar int vertex_indices\nend_header\n").encode()
    body = np.asarray(vertices, "<f8").tobytes() + b"".join(
        np.uint8(len(f)).tobytes() + np.asarray(f, "<i4").tobytes() for f in faces)
    return header + body


def test_cost_estimates_from_headers_and_sizes(tmp_path):
    """Face counts from a PLY header and a binary STL's count, sizes / bytes per face otherwise, 0 for what
    is not a regular file (a FIFO is not opened: this would hang)."""
    vertices, faces = torus(20, 10)
    (tmp_path / "t.ply").write_bytes(binary_ply(vertices, faces))
    assert batch._cost_estimate(str(tmp_path / "t.ply")) == len(faces)
    triangles = np.asarray(vertices, "<f4")[np.asarray(faces)]
    stl = bytes(80) + np.uint32(len(faces)).tobytes() + b"".join(
        bytes(12) + t.tobytes() + bytes(2) for t in triangles)
    (tmp_path / "t.stl").write_bytes(stl)
    assert batch._cost_estimate(str(tmp_path / "t.stl")) == len(faces)
    write_obj(tmp_path / "t.obj", vertices, faces)
    estimate = batch._cost_estimate(str(tmp_path / "t.obj"))
    assert estimate == (tmp_path / "t.obj").stat().st_size / 48.0
    assert 0.7 * len(faces) < estimate < 1.5 * len(faces)  # a %.17g OBJ of a closed mesh: ~48 bytes per face
    os.mkfifo(tmp_path / "fifo.obj")
    assert batch._cost_estimate(str(tmp_path / "fifo.obj")) == 0.0
    assert batch._cost_estimate(str(tmp_path / "absent.obj")) == 0.0


def test_groups_run_longest_first_and_shrink_towards_the_end():
    """Every task in exactly one group; groups in decreasing cost of their first mesh (longest first), ties in
    input order; a mesh at least as costly as the target alone; each group within its bounds; the last groups
    small (the work left when the last group starts is at most its cost times _GROUP_SPLIT x threads)."""
    rng = np.random.default_rng(3)
    costs = np.concatenate([rng.integers(50_000, 90_000, 40), rng.integers(500, 5_000, 400), [3000] * 20])
    tasks = [{"index": i, "cost": float(c)} for i, c in enumerate(costs)]
    threads = 2
    groups = batch._groups(tasks, threads)
    flat = [task for group in groups for task in group]
    assert sorted(task["index"] for task in flat) == list(range(len(tasks)))
    assert flat == sorted(tasks, key=lambda task: (-task["cost"], task["index"]))
    left = float(costs.sum())
    for group in groups:
        target = min(batch._GROUP_MAX_COST, left / (batch._GROUP_SPLIT * threads))
        cost = sum(task["cost"] for task in group)
        assert len(group) <= batch._GROUP_MAX_MESHES
        assert len(group) == 1 or cost - group[-1]["cost"] < target  # closed by the mesh that reached the target
        assert cost >= target or len(group) == batch._GROUP_MAX_MESHES or group is groups[-1]
        left -= cost
    assert all(len(group) == 1 for group in groups[:40])  # the meshes above _GROUP_MAX_COST alone
    assert 40 < len(groups) < 120
    assert sum(task["cost"] for task in groups[-1]) <= 3 * 5_000
    assert batch._groups([], 2) == []


def test_a_group_whose_worker_dies_reruns_its_finished_meshes(tmp_path, monkeypatch):
    """All meshes in one group (monkeypatched bounds) on one worker; the group's third mesh kills its worker
    every time: the two before it (finished, their rows lost with the worker) and the ones after it (never
    started) run again, the culprit alone until it is `crashed`; every input has exactly one row."""
    root, pid_dir = tmp_path / "data", tmp_path / "pids"
    root.mkdir()
    pid_dir.mkdir()
    for i in range(6):
        write_obj(root / (f"m{i}.obj" if i != 2 else "m2crash.obj"), *torus(30 - 2 * i, 10))
    monkeypatch.setattr(batch, "_GROUP_SPLIT", 1)
    monkeypatch.setattr(batch, "_GROUP_MAX_COST", float("inf"))
    monkeypatch.setenv("MESHQ_BATCH_TEST_HOOK", json.dumps({"pid_dir": str(pid_dir), "crash": ["crash"]}))
    rows = batch.run([root], tmp_path / "out", quantities=["vertexNormals"], workers=1, retries=1, progress=False)
    by_name = {os.path.basename(row["input"]): row for row in rows}
    assert sorted(by_name) == sorted(os.listdir(root))
    assert by_name["m2crash.obj"]["status"] == "crashed" and "died 2 times" in by_name["m2crash.obj"]["message"]
    runs = {name: len([p for p in os.listdir(pid_dir) if p.endswith("." + name)]) for name in by_name}
    # The culprit ran once per attempt; the two meshes finished before it in the group ran again (more
    # often when a finished retry's result was still on the worker the culprit killed next: Dask loses it).
    assert runs["m2crash.obj"] == 2 and runs["m0.obj"] >= 2 and runs["m1.obj"] >= 2
    assert all(runs[f"m{i}.obj"] >= 1 for i in (3, 4, 5))
    for name, row in by_name.items():
        if name != "m2crash.obj":
            assert row["status"] == "ok", row
            _, geometry = meshq.read(root / name)
            assert as_bytes(batch.load(tmp_path / "out" / (name + ".npz"))["vertexNormals"]) == as_bytes(
                geometry.vertex_normals)
    assert not list((tmp_path / "out").rglob("*.tmp")) and not (tmp_path / "out" / ".meshq-batch").exists()
