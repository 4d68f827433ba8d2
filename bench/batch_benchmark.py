#!/usr/bin/env python3
"""The meshq-batch benchmark (docs/BATCH.md, docs/BENCHMARKS.md "Datasets"): the batch with 1 and 2 Dask
workers against plain serial Python loops doing the same work, side by side in one run.

    PYTHONPATH=build/python /usr/bin/python3 bench/batch_benchmark.py [--meshes ../shared/meshes]
        [--count 300] [--spectrum 16] [--repeat 3] [--work DIR] [--json results.json]

The dataset is made at run time from the triangle OBJ meshes of --meshes: each is midpoint-subdivided
(../shared/tools/subdivide.py, or --subdivide) 0 to 3 times, smaller meshes more often, and each
(mesh, level) is written in several copies whose vertices are moved by seeded Gaussian noise of 5 % of
the mean edge length, alternately as OBJ and binary PLY, until there are --count files.

Every pass does the same work per mesh: read, vertexGaussianCurvatures and vertexMeanCurvatures,
cotanLaplacian and vertexLumpedMassMatrix, the first --spectrum eigenpairs (meshq.batch.eigenpairs)
and an .npz of all of it. Each pass is a fresh process of this script (meshq on one thread, OpenBLAS
on one thread, as in the batch's workers) that imports what it needs, then waits for a go from this
process, so imports are outside every time and the concurrent passes start together:
  (a) serial: one plain loop over all meshes;
  (b) 2 serial: two plain loops run at once over two halves of equal face count (the largest meshes
      dealt alternately), timed until both end: what the machine itself gives two processes;
  (c), (d) batch: meshq.batch.run with 1 and 2 local workers, timed from the call to its return
      (the cluster's start and stop included);
  empty: meshq.batch.run over an empty folder with 1 and 2 workers, the fixed cost of a run (start
      and stop of the cluster, the workers' preload); "after start" figures subtract it.
The passes run in rounds (a, b, c, d, empty 1, empty 2), --repeat rounds, so that a change of load
on a shared machine reaches all of them alike; each figure is the median over the rounds.
Overhead per worker against (a) = workers x time / time(a) - 1; for 2 workers against (b) =
time / time(b) - 1, the cost the batch adds beyond what the hardware loses with two processes.
CPU time (user + system of the pass's process and its children: the batch's scheduler, nannies and
workers) is reported beside each wall time: the wall times include waiting for a core when other
programs share the machine, the CPU times do not.
"""

import argparse
import json
import os
import pathlib
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")  # before NumPy loads OpenBLAS: one thread, as in the workers
os.environ.setdefault("OMP_NUM_THREADS", "1")

import numpy as np  # noqa: E402

import meshq  # noqa: E402
import meshq.batch as batch  # noqa: E402

REPO = pathlib.Path(__file__).resolve().parents[1]
QUANTITIES = ["vertexGaussianCurvatures", "vertexMeanCurvatures", "cotanLaplacian", "vertexLumpedMassMatrix"]
STAGES = {"read": [], "curvatures": QUANTITIES[:2], "operators": QUANTITIES[2:], "spectrum": [], "write": []}
# (base mesh, the subdivision levels it is used at): a mix from 992 to 48,000 faces.
BASES = {"cat_head.obj": [1, 2, 3], "moebius.obj": [1, 2, 3], "triple_vierbein.obj": [2, 3], "spot.obj": [0, 1],
         "cow.obj": [0, 1], "teapot.obj": [0, 1], "homer.obj": [0, 1], "fandisk.obj": [0], "rocker-arm.obj": [0]}


def make_dataset(meshes, subdivide, folder, count):
    """count files under folder/data from the bases at their levels; returns [(path, faces)]."""
    shapes = []
    for name, levels in BASES.items():
        source = meshes / name
        if not source.is_file():
            continue
        for level in levels:
            target = folder / "bases" / f"{source.stem}_L{level}.obj"
            target.parent.mkdir(parents=True, exist_ok=True)
            subprocess.check_call([sys.executable, str(subdivide), str(source), str(target), str(level)])
            shapes.append(target)
    if not shapes:
        raise SystemExit(f"no base meshes found in {meshes}")
    files = []
    for i in range(count):
        shape = shapes[i % len(shapes)]
        mesh, geometry = meshq.read(shape)
        positions = geometry.input_vertex_positions
        rng = np.random.default_rng(i)
        positions += rng.normal(scale=0.05 * geometry.mesh_length_scale, size=positions.shape)
        geometry.refresh()
        path = folder / "data" / shape.stem / f"{i:04d}{'.obj' if i % 2 == 0 else '.ply'}"
        path.parent.mkdir(parents=True, exist_ok=True)
        meshq.write(geometry, path)
        files.append((str(path), mesh.n_faces))
    shutil.rmtree(folder / "bases")
    return files


def halves(files):
    """Two lists of about equal face count: the meshes from the largest down, each to the lighter list."""
    parts, loads = ([], []), [0, 0]
    for path, faces in sorted(files, key=lambda item: -item[1]):
        lighter = 0 if loads[0] <= loads[1] else 1
        parts[lighter].append((path, faces))
        loads[lighter] += faces
    return parts


def cpu_seconds():
    """CPU time (user + system) of this process and of its finished children (the batch's nannies and
    workers, which the local cluster starts from this process and waits for when it closes)."""
    own, children = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime + children.ru_utime + children.ru_stime


# ---- The passes (each runs in a child process: --pass JSON) --------------------------------------------------------

def serial_loop(files, spectrum, out):
    """The plain loop; returns its figures, each stage's process CPU time separately (one thread: the
    stage's own work, which other programs on a shared machine do not inflate)."""
    stages = dict.fromkeys(STAGES, 0.0)
    spectra = []
    start, cpu = time.perf_counter(), cpu_seconds()
    for path, faces in files:
        t = time.process_time()
        mesh, geometry = meshq.read(path)
        stages["read"] += time.process_time() - t
        arrays = {}
        for stage in ["curvatures", "operators"]:
            t = time.process_time()
            for name in STAGES[stage]:
                value = geometry.quantity(name)
                if hasattr(value, "tocsc"):
                    arrays.update({f"{name}.data": value.data, f"{name}.indices": value.indices,
                                   f"{name}.indptr": value.indptr, f"{name}.shape": np.array(value.shape)})
                else:
                    arrays[name] = value
            stages[stage] += time.process_time() - t
        t = time.process_time()
        arrays["eigenvalues"], arrays["eigenvectors"] = batch.eigenpairs(
            geometry.cotan_laplacian, geometry.vertex_lumped_mass_matrix, spectrum)
        spectra.append((faces, time.process_time() - t))
        stages["spectrum"] += spectra[-1][1]
        t = time.process_time()
        np.savez(os.path.join(out, os.path.basename(path) + ".npz"), **arrays)
        stages["write"] += time.process_time() - t
    return {"seconds": time.perf_counter() - start, "cpu": cpu_seconds() - cpu, "stages": stages, "spectra": spectra}


def batch_pass(folder, spectrum, out, workers):
    """meshq.batch.run over folder with `workers` local workers; its figures and the summed step times."""
    start, cpu = time.perf_counter(), cpu_seconds()
    rows = batch.run([folder], out, quantities=QUANTITIES, spectrum=spectrum, workers=workers, progress=False)
    seconds, cpu = time.perf_counter() - start, cpu_seconds() - cpu
    bad = [row for row in rows if row["status"] != "ok" or row["missing"]]
    if bad:
        raise SystemExit(f"batch rows not ok: {bad[:3]}")
    return {"seconds": seconds, "cpu": cpu, "steps": {column: sum(row[column] for row in rows)
                                                      for column in batch._TIME_COLUMNS}}


def child(spec):
    """A pass in this (child) process: imports are done, tell the parent, wait for its go, run, report."""
    meshq.set_num_threads(1)
    for name in ["scipy.linalg", "scipy.sparse.linalg"] + ["distributed"] * (spec["kind"] == "batch"):
        __import__(name)  # before the go: every pass's imports stay outside its time
    print("ready", flush=True)
    sys.stdin.readline()
    if spec["kind"] == "serial":
        result = serial_loop(spec["files"], spec["spectrum"], spec["out"])
    else:
        result = batch_pass(spec["folder"], spec["spectrum"], spec["out"], spec["workers"])
    print(json.dumps(result), flush=True)


def run_together(specs):
    """Runs the passes of specs in child processes started together; (wall seconds until the last one
    ends, their summed CPU seconds, their results)."""
    processes = []
    for spec in specs:
        pathlib.Path(spec["out"]).mkdir(parents=True, exist_ok=True)
        processes.append(subprocess.Popen([sys.executable, __file__, "--pass", json.dumps(spec)],
                                          stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True))
    for process in processes:
        if process.stdout.readline().strip() != "ready":
            raise SystemExit("a benchmark pass failed to start")
    for process in processes:
        process.stdin.write("go\n")
        process.stdin.flush()
    results = []
    for process in processes:
        results.append(json.loads(process.stdout.readline()))
        if process.wait() != 0:
            raise SystemExit("a benchmark pass failed")
    for spec in specs:
        shutil.rmtree(spec["out"])
    return max(r["seconds"] for r in results), sum(r["cpu"] for r in results), results


# ---- The report ----------------------------------------------------------------------------------------------------

def spectrum_by_size(spectra):
    """The spectrum's CPU seconds per million faces by mesh size: it grows faster than the face count
    (the sparse LU factor of a surface Laplacian fills in about as n^1.5)."""
    bins = {}
    for low, high in [(0, 5000), (5000, 20000), (20000, 10**9)]:
        chosen = [(f, t) for f, t in spectra if low <= f < high]
        if chosen:
            label = f"{low}-{high if high < 10**9 else 'more'} faces"
            bins[label] = sum(t for _, t in chosen) / sum(f for f, _ in chosen) * 1e6
    return bins


def percent(x):
    return f"{100 * x:+.1f} %"


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--meshes", type=pathlib.Path, default=REPO.parent / "shared" / "meshes")
    parser.add_argument("--subdivide", type=pathlib.Path, default=REPO.parent / "shared" / "tools" / "subdivide.py")
    parser.add_argument("--count", type=int, default=300)
    parser.add_argument("--spectrum", type=int, default=16)
    parser.add_argument("--repeat", type=int, default=3, help="rounds of all passes (the medians are reported)")
    parser.add_argument("--work", type=pathlib.Path, help="working folder (default: a temporary one, removed)")
    parser.add_argument("--json", type=pathlib.Path, help="also write the figures here")
    parser.add_argument("--serial-only", action="store_true", help="only one serial loop's per-stage costs")
    parser.add_argument("--pass", dest="child", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.child:
        return child(json.loads(args.child))
    work = args.work or pathlib.Path(tempfile.mkdtemp(prefix="meshq-batch-bench-"))
    try:
        started = time.perf_counter()
        files = make_dataset(args.meshes, args.subdivide, work, args.count)
        faces = sum(f for _, f in files)
        load_start = os.getloadavg()[0]
        print(f"{len(files)} meshes, {faces:,} faces ({min(f for _, f in files):,} to {max(f for _, f in files):,}"
              f" per mesh), spectrum k = {args.spectrum}; made in {time.perf_counter() - started:.0f} s; "
              f"load average {load_start:.2f}", flush=True)
        common = {"spectrum": args.spectrum}
        serial = dict(common, kind="serial", files=files)
        if args.serial_only:
            _, _, (result,) = run_together([dict(serial, out=str(work / "serial"))])
            print(json.dumps({"meshes": len(files), "faces": faces, "spectrum": args.spectrum,
                              "serial_cpu_seconds": result["cpu"], "seconds_per_million_faces": {
                                  stage: seconds / faces * 1e6 for stage, seconds in result["stages"].items()},
                              "spectrum_seconds_per_million_faces_by_size": spectrum_by_size(result["spectra"])},
                             indent=2))
            return
        (work / "empty").mkdir(exist_ok=True)
        passes = {
            "serial": lambda: [dict(serial, out=str(work / "serial"))],
            "2 serial": lambda: [dict(serial, files=half, out=str(work / f"serial{i}"))
                                 for i, half in enumerate(halves(files))],
            "batch 1": lambda: [dict(common, kind="batch", folder=str(work / "data"), out=str(work / "b1"), workers=1)],
            "batch 2": lambda: [dict(common, kind="batch", folder=str(work / "data"), out=str(work / "b2"), workers=2)],
            "empty 1": lambda: [dict(common, kind="batch", folder=str(work / "empty"), out=str(work / "e1"), workers=1)],
            "empty 2": lambda: [dict(common, kind="batch", folder=str(work / "empty"), out=str(work / "e2"), workers=2)],
        }
        wall, cpu, first = {name: [] for name in passes}, {name: [] for name in passes}, {}
        for round_ in range(args.repeat):
            for name, specs in passes.items():
                seconds, cpu_seconds_, results = run_together(specs())
                wall[name].append(seconds)
                cpu[name].append(cpu_seconds_)
                first.setdefault(name, results)
            print(f"round {round_ + 1}: " + ", ".join(f"{name} {wall[name][-1]:.1f} s" for name in passes)
                  + f"; load average {os.getloadavg()[0]:.2f}", flush=True)
        T = {name: statistics.median(values) for name, values in wall.items()}
        C = {name: statistics.median(values) for name, values in cpu.items()}
        after = {1: T["batch 1"] - T["empty 1"], 2: T["batch 2"] - T["empty 2"]}
        figures = {
            "meshes": len(files), "faces": faces, "spectrum": args.spectrum, "repeat": args.repeat,
            "wall_seconds": wall, "cpu_seconds": cpu, "median_wall_seconds": T, "median_cpu_seconds": C,
            "throughput_2w_over_1w": T["batch 1"] / T["batch 2"],
            "throughput_2w_over_1w_after_start": after[1] / after[2],
            "ceiling_2_serial_over_serial": T["serial"] / T["2 serial"],
            "overhead_per_worker_vs_serial": {1: T["batch 1"] / T["serial"] - 1, 2: 2 * T["batch 2"] / T["serial"] - 1},
            "overhead_per_worker_vs_serial_after_start": {1: after[1] / T["serial"] - 1,
                                                          2: 2 * after[2] / T["serial"] - 1},
            "overhead_2w_vs_2_serial": T["batch 2"] / T["2 serial"] - 1,
            "overhead_2w_vs_2_serial_after_start": after[2] / T["2 serial"] - 1,
            "cpu_overhead_vs_serial": {1: C["batch 1"] / C["serial"] - 1, 2: C["batch 2"] / C["serial"] - 1},
            "cpu_overhead_2w_vs_2_serial": C["batch 2"] / C["2 serial"] - 1,
            "load_average_1min": {"start": load_start, "end": os.getloadavg()[0]},
            "seconds_per_million_faces": {stage: seconds / faces * 1e6
                                          for stage, seconds in first["serial"][0]["stages"].items()},
            "spectrum_seconds_per_million_faces_by_size": spectrum_by_size(first["serial"][0]["spectra"]),
            "batch_step_seconds_per_million_faces": {column: seconds / faces * 1e6
                                                     for column, seconds in first["batch 1"][0]["steps"].items()},
        }
        rows = [("(a) serial loop", "serial", 1), ("(b) 2 serial loops, halves at once", "2 serial", 2),
                ("(c) batch, 1 worker", "batch 1", 1), ("(d) batch, 2 workers", "batch 2", 2),
                ("empty run, 1 worker (start + stop)", "empty 1", 1), ("empty run, 2 workers", "empty 2", 2)]
        print(f"\nmedians of {args.repeat} rounds; {len(files)} meshes, {faces:,} faces, k = {args.spectrum}")
        print(f"{'pass':<38}{'wall [s]':>9}{'CPU [s]':>9}{'meshes/s':>10}")
        for label, name, _ in rows:
            rate = f"{len(files) / T[name]:10.2f}" if not name.startswith("empty") else f"{'':>10}"
            print(f"{label:<38}{T[name]:9.2f}{C[name]:9.2f}{rate}")
        o, oa = figures["overhead_per_worker_vs_serial"], figures["overhead_per_worker_vs_serial_after_start"]
        print(f"\nthroughput 2 workers / 1 worker: {figures['throughput_2w_over_1w']:.3f} "
              f"(after start {figures['throughput_2w_over_1w_after_start']:.3f}); "
              f"the machine's ceiling, (a) / (b): {figures['ceiling_2_serial_over_serial']:.3f}")
        print(f"overhead per worker against (a): 1 worker {percent(o[1])} (after start {percent(oa[1])}), "
              f"2 workers {percent(o[2])} (after start {percent(oa[2])})")
        print(f"overhead of 2 workers against (b): {percent(figures['overhead_2w_vs_2_serial'])} "
              f"(after start {percent(figures['overhead_2w_vs_2_serial_after_start'])})")
        print(f"CPU overhead: 1 worker against (a) {percent(figures['cpu_overhead_vs_serial'][1])}, "
              f"2 workers against (b) {percent(figures['cpu_overhead_2w_vs_2_serial'])}")
        print(f"load average (1 min): {load_start:.2f} at the start, {os.getloadavg()[0]:.2f} at the end; "
              f"total {time.perf_counter() - started:.0f} s")
        if args.json:
            args.json.write_text(json.dumps(figures, indent=2) + "\n")
    finally:
        if args.work is None:
            shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
