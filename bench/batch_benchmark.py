#!/usr/bin/env python3
"""The meshq-batch benchmark (docs/BATCH.md, docs/BENCHMARKS.md): throughput with 1 and 2 Dask workers,
the batch's overhead over a plain serial Python loop doing the same work, and the cost per million
faces of each kind of work.

    PYTHONPATH=build/python /usr/bin/python3 bench/batch_benchmark.py [--meshes ../shared/meshes]
        [--count 300] [--spectrum 16] [--work DIR] [--json results.json]

The dataset is made at run time from the triangle OBJ meshes of --meshes: each is midpoint-subdivided
(../shared/tools/subdivide.py, or --subdivide) 0 to 3 times, smaller meshes more often, and each
(mesh, level) is written in several copies whose vertices are moved by seeded Gaussian noise of 5 % of
the mean edge length, alternately as OBJ and binary PLY, until there are --count files.

Every pass does the same work per mesh: read, vertexGaussianCurvatures and vertexMeanCurvatures,
cotanLaplacian and vertexLumpedMassMatrix, the first --spectrum eigenpairs (meshq.batch.eigenpairs)
and an .npz of all of it. The serial loop calls the library directly in this process on one thread
(meshq.set_num_threads(1), OpenBLAS on one thread, as the batch's workers are); the batch passes
call meshq.batch.run with 1 and 2 local workers, timed from the call to its return (cluster start
and stop included). Overhead per worker = (workers x batch time) / serial time - 1. CPU time (user +
system, of this process and of the workers it started) is reported beside each wall time: on a
machine shared with other programs the wall times include waiting for a core, the CPU times do not,
so their ratio (cpu_overhead) is the batch's own cost over the loop's. A run over an empty folder
measures the fixed cost of a run (starting and stopping the cluster); the *_after_start figures
leave it out.
"""

import argparse
import json
import os
import pathlib
import resource
import shutil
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
# (base mesh, the subdivision levels it is used at): a mix from a few hundred to ~80k faces.
BASES = {"cat_head.obj": [1, 2, 3], "moebius.obj": [1, 2, 3], "triple_vierbein.obj": [2, 3], "spot.obj": [0, 1],
         "cow.obj": [0, 1], "teapot.obj": [0, 1], "homer.obj": [0, 1], "fandisk.obj": [0], "rocker-arm.obj": [0],
         "stanford-bunny.obj": [0]}


def make_dataset(meshes, subdivide, folder, count):
    """count files under folder from the bases at their levels; returns [(path, faces)]."""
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
        files.append((path, mesh.n_faces))
    shutil.rmtree(folder / "bases")
    return files


def cpu_seconds():
    """CPU time (user + system) of this process and of its finished children (the batch's workers,
    which the local cluster's nannies start from this process and wait for when it closes)."""
    own, children = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime + children.ru_utime + children.ru_stime


def serial_loop(files, spectrum, out):
    """The plain loop; returns (wall seconds, CPU seconds, {stage: CPU seconds}) with each stage timed
    separately (process CPU time: the loop runs on one thread, so it is the stage's own work, which
    other programs on a shared machine do not inflate)."""
    meshq.set_num_threads(1)
    stages = dict.fromkeys(STAGES, 0.0)
    start, cpu = time.perf_counter(), cpu_seconds()
    spectra = []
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
        stages["spectrum"] += time.process_time() - t
        spectra.append((faces, time.process_time() - t))
        t = time.process_time()
        np.savez(out / (path.name + ".npz"), **arrays)
        stages["write"] += time.process_time() - t
    return time.perf_counter() - start, cpu_seconds() - cpu, stages, spectra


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


def batch_pass(folder, spectrum, out, workers):
    """(wall seconds, CPU seconds of client, scheduler and workers, rows) of one meshq.batch.run."""
    start, cpu = time.perf_counter(), cpu_seconds()
    rows = batch.run([folder], out, quantities=QUANTITIES, spectrum=spectrum, workers=workers, progress=False)
    seconds = time.perf_counter() - start
    bad = [row for row in rows if row["status"] != "ok" or row["missing"]]
    if bad:
        raise SystemExit(f"batch rows not ok: {bad[:3]}")
    return seconds, cpu_seconds() - cpu, rows


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--meshes", type=pathlib.Path, default=REPO.parent / "shared" / "meshes")
    parser.add_argument("--subdivide", type=pathlib.Path, default=REPO.parent / "shared" / "tools" / "subdivide.py")
    parser.add_argument("--count", type=int, default=300)
    parser.add_argument("--spectrum", type=int, default=16)
    parser.add_argument("--work", type=pathlib.Path, help="working folder (default: a temporary one, removed)")
    parser.add_argument("--json", type=pathlib.Path, help="also write the figures here")
    parser.add_argument("--serial-only", action="store_true", help="only the serial loop's per-stage costs")
    args = parser.parse_args()
    work = args.work or pathlib.Path(tempfile.mkdtemp(prefix="meshq-batch-bench-"))
    try:
        files = make_dataset(args.meshes, args.subdivide, work, args.count)
        faces = sum(f for _, f in files)
        print(f"{len(files)} meshes, {faces:,} faces ({min(f for _, f in files):,} to {max(f for _, f in files):,}"
              f" per mesh), spectrum k = {args.spectrum}", flush=True)
        serial_out = work / "serial"
        serial_out.mkdir()
        serial, serial_cpu, stages, spectra = serial_loop(files, args.spectrum, serial_out)
        print(f"serial loop: {serial:.1f} s ({serial_cpu:.1f} s CPU)", flush=True)
        if args.serial_only:
            print(json.dumps({"meshes": len(files), "faces": faces, "spectrum": args.spectrum,
                              "serial_cpu_seconds": serial_cpu, "seconds_per_million_faces": {
                                  stage: seconds / faces * 1e6 for stage, seconds in stages.items()},
                              "spectrum_seconds_per_million_faces_by_size": spectrum_by_size(spectra)}, indent=2))
            return
        passes, cpu, fixed, fixed_cpu = {}, {}, {}, {}
        (work / "empty").mkdir()
        for workers in [1, 2]:
            # The fixed cost of a run: starting and stopping the cluster, measured on an empty folder.
            fixed[workers], fixed_cpu[workers], _ = batch_pass(work / "empty", args.spectrum, work / "out-empty",
                                                               workers)
            passes[workers], cpu[workers], rows = batch_pass(work / "data", args.spectrum, work / f"out{workers}",
                                                             workers)
            print(f"batch, {workers} worker(s): {passes[workers]:.1f} s ({cpu[workers]:.1f} s CPU); empty run "
                  f"{fixed[workers]:.1f} s ({fixed_cpu[workers]:.1f} s CPU)", flush=True)
        per_million = {stage: seconds / faces * 1e6 for stage, seconds in stages.items()}
        figures = {
            "meshes": len(files), "faces": faces, "spectrum": args.spectrum, "serial_seconds": serial,
            "serial_cpu_seconds": serial_cpu, "batch_seconds": passes, "batch_cpu_seconds": cpu,
            "throughput_meshes_per_second": {w: len(files) / s for w, s in passes.items()},
            "speedup_2_over_1": passes[1] / passes[2],
            "overhead_per_worker": {w: w * s / serial - 1 for w, s in passes.items()},
            "cpu_overhead": {w: c / serial_cpu - 1 for w, c in cpu.items()},
            "empty_run_seconds": fixed, "empty_run_cpu_seconds": fixed_cpu,
            "overhead_per_worker_after_start": {w: w * (s - fixed[w]) / serial - 1 for w, s in passes.items()},
            "cpu_overhead_after_start": {w: (c - fixed_cpu[w]) / serial_cpu - 1 for w, c in cpu.items()},
            "load_average_1min_at_end": os.getloadavg()[0],
            "seconds_per_million_faces": per_million,
            "spectrum_seconds_per_million_faces_by_size": spectrum_by_size(spectra),
            "batch_step_seconds_per_million_faces": {
                column: sum(row[column] for row in rows) / faces * 1e6 for column in batch._TIME_COLUMNS},
        }
        print(json.dumps(figures, indent=2))
        if args.json:
            args.json.write_text(json.dumps(figures, indent=2) + "\n")
    finally:
        if args.work is None:
            shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
