#!/usr/bin/env python3
"""Turns run_benchmarks.py results into the Markdown tables of docs/BENCHMARKS.md.

    report.py DIR [--allocator default] [--target-mesh spot_4] [--plot OUT.png --plotter BIN]

Prints, for the target mesh: every case with the medians of meshq (1 and 2 threads), the
bare-array baseline and geometry-central, their ratios and the errors a run reported; the cases the
peers of bench/peers/ have, single-threaded side by side (when their results are there); the peak
memory; direct against triplet assembly; the scaling with mesh size of a few cases (and a CSV + PNG plot of it); and, when both
allocator settings were measured, the two side by side.
"""
import argparse
import glob
import json
import os
import re
import subprocess
from collections import defaultdict

OPERATORS = {"cotanLaplacian", "vertexLumpedMassMatrix", "vertexGalerkinMassMatrix", "vertexConnectionLaplacian",
             "faceGalerkinMassMatrix", "faceConnectionLaplacian", "crouzeixRaviartLaplacian",
             "crouzeixRaviartMassMatrix", "crouzeixRaviartConnectionLaplacian", "DECOperators",
             "simplePolygonLaplacian", "simplePolygonVertexGalerkinMassMatrix",
             "simplePolygonVertexLumpedMassMatrix", "polygonLaplacian", "polygonGradientMatrix",
             "polygonDivergenceMatrix", "polygonVertexLumpedMassMatrix", "polygonVertexConnectionLaplacian",
             "polygonDECOperators"}
FAMILIES = ["read", "parse", "construct", "everything", "quantity", "quantity-general"]
SCALING = [("everything/manifold", "require everything"), ("read/obj-manifold", "read OBJ"),
           ("construct/manifold", "construct manifold"), ("quantity/cotanLaplacian", "cotanLaplacian")]


def load(directory):
    """{(family/case, mesh): {tag: {"ms", "faces", "error", "relDiff"}}}"""
    results = defaultdict(dict)
    for path in glob.glob(os.path.join(directory, "*.json")):
        tag = path.rsplit(".", 2)[-2]
        with open(path) as fh:
            try:
                data = json.load(fh)
            except json.JSONDecodeError:
                continue
        for b in data.get("benchmarks", []):
            parts = [p for p in b["run_name"].split("/") if ":" not in p and p != "manual_time"]
            key = ("/".join(parts[:-1]), parts[-1])
            if b.get("error_occurred"):
                results[key][tag] = {"error": b.get("error_message", "error")}
            elif b.get("aggregate_name") == "median":
                results[key][tag] = {"ms": b["real_time"], "cpu_ms": b.get("cpu_ms"), "faces": b.get("faces"),
                                     "relDiff": b.get("relDiffToMeshq")}
    return results


METRIC = "ms"  # or "cpu_ms" (--metric cpu): the single-threaded columns in CPU time


def ms(entry, metric=None):
    return entry.get(metric or METRIC) if entry else None


def fmt(x, digits=3):
    if x is None:
        return "–"
    return "%.*g" % (digits, x) if x < 10 ** digits else "%.0f" % x


def main_table(results, mesh):
    versus = "meshq 2T" if METRIC == "ms" else "meshq 1T"
    header = ("| case | meshq 1T ms | meshq 2T ms | bare ms | gc ms | gc / %s | meshq 1T / bare | gc / bare | "
              "2T speed-up | errors |" % versus)
    lines = [header, "|" + "---|" * 10]
    def order(key):
        family = key[0].split("/")[0]
        return (FAMILIES.index(family) if family in FAMILIES else len(FAMILIES), key[0])

    keys = sorted((k for k in results if k[1] == mesh and not k[0].startswith("bare-")), key=order)
    for key in keys:
        name = key[0]
        family, case = name.split("/", 1)
        row = results[key]
        bare = results.get(("bare-" + name, mesh), {}).get("meshq-1t")
        if family == "read":
            bare = bare or results.get(("bare-read/" + case.split("-")[0] + "-manifold", mesh), {}).get("meshq-1t")
        m1, m2, b, g = ms(row.get("meshq-1t")), ms(row.get("meshq-2t"), "ms"), ms(bare), ms(row.get("gc"))
        fast = m2 if m2 is not None and METRIC == "ms" else m1
        versus_gc = g / fast if g and fast else None
        versus_bare = m1 / b if m1 and b else None
        gc_over_bare = g / b if g and b else None
        wall1 = ms(row.get("meshq-1t"), "ms")
        speedup = wall1 / m2 if wall1 and m2 else None
        errors = [t + ": " + e["error"][:60] for t, e in row.items() if "error" in e]
        lines.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            name, fmt(m1), fmt(m2), fmt(b), fmt(g), fmt(versus_gc), fmt(versus_bare), fmt(gc_over_bare),
            fmt(speedup), "; ".join(errors)))
    extras = [k for k in results if k[1] == mesh and k[0] in ("bare-parse/ply-bytes",)]
    for key in extras:
        lines.append("| %s (file read alone) | | | %s | | | | | | |" % (key[0], fmt(ms(results[key].get("meshq-1t")))))
    return "\n".join(lines)


PEERS = [("libigl", "libigl"), ("pmp", "pmp-library"), ("cgal", "CGAL"), ("openmesh", "OpenMesh")]


def peer_table(results, mesh):
    """The cases any peer program ran, all from positions and single-threaded: meshq_peer_bench
    against each peer; each cell is the peer's median and, in parentheses, its time over meshq's."""
    peer_tags = [tag for tag, _ in PEERS]
    keys = sorted((k for k in results if k[1] == mesh and any(t in results[k] for t in peer_tags)),
                  key=lambda k: (FAMILIES.index(k[0].split("/")[0]) if k[0].split("/")[0] in FAMILIES else 99, k[0]))
    if not keys:
        return ""
    lines = ["| case | meshq ms | " + " | ".join(label + " ms (its time / meshq's)" for _, label in PEERS) + " |",
             "|---|--:|" + "--:|" * len(PEERS)]
    for key in keys:
        row = results[key]
        meshq = ms(row.get("meshq-peer"))
        cells = []
        for tag, _ in PEERS:
            entry = row.get(tag)
            if entry is None:
                cells.append("—")
            elif "error" in entry:
                cells.append("error: " + entry["error"][:40])
            else:
                t = ms(entry)
                cells.append("%s (%s×)" % (fmt(t), fmt(t / meshq)) if t and meshq else fmt(t))
        lines.append("| %s | %s | %s |" % (key[0], fmt(meshq), " | ".join(cells)))
    return "\n".join(lines)


def memory_table(directory):
    path = os.path.join(directory, "memory.jsonl")
    if not os.path.exists(path):
        return ""
    records = defaultdict(dict)
    with open(path) as fh:
        for line in fh:
            r = json.loads(line)
            records[(r["mesh_name"], r["step"])]["gc" if r["probe"].startswith("gc") else "meshq"] = r
    # "added" = peak − the input held throughout; "beyond results" also subtracts the bytes of the
    # results themselves (the same for both: the API fixes their types).
    lines = ["| mesh | step | meshq peak MB | meshq added MB | gc peak MB | gc added MB | meshq / gc (added) | "
             "errors | results MB | meshq / gc (added beyond results) |",
             "|" + "---|" * 10]
    for (mesh, step), pair in sorted(records.items()):
        q, g = pair.get("meshq", {}), pair.get("gc", {})
        ratio = q["added_peak_mb"] / g["added_peak_mb"] if "added_peak_mb" in q and "added_peak_mb" in g else None
        results = q.get("results_mb") or 0
        beyond = None
        if results and ratio is not None:
            beyond = (q["added_peak_mb"] - results) / (g["added_peak_mb"] - results)
        lines.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            mesh, step, fmt(q.get("peak_mb"), 4), fmt(q.get("added_peak_mb"), 4), fmt(g.get("peak_mb"), 4),
            fmt(g.get("added_peak_mb"), 4), fmt(ratio, 2), q.get("error") or g.get("error") or "", fmt(results, 4) if results else "", fmt(beyond, 2)))
    return "\n".join(lines)


def scaling(results, csv_path):
    meshes = sorted({m for (_, m) in results if re.match(r"spot_\d$", m)})
    lines = ["| case | impl | " + " | ".join("%s (%s faces)" % (m, fmt(faces_of(results, m), 3)) for m in meshes) + " |",
             "|" + "---|" * (2 + len(meshes))]
    rows = []
    for name, label in SCALING:
        for tag, impl in [("meshq-1t", "meshq 1T"), ("meshq-2t", "meshq 2T"), ("gc", "geometry-central")]:
            values = [ms(results.get((name, m), {}).get(tag)) for m in meshes]
            if not any(values):
                continue
            lines.append("| %s | %s | " % (label, impl) + " | ".join(fmt(v) for v in values) + " |")
            for m, v in zip(meshes, values):
                if v and tag != "meshq-1t":  # the plot: meshq as users run it (all threads) vs geometry-central
                    rows.append("%s %s,%d,%g" % (label, impl, faces_of(results, m), v))
    with open(csv_path, "w") as fh:
        fh.write("series,faces,ms\n" + "\n".join(rows) + "\n")
    return "\n".join(lines)


def assembly_table(results, mesh):
    """Direct compressed-column assembly (meshq and the bare loop) against triplets + setFromTriplets."""
    lines = ["| operator | meshq 1T ms | bare direct ms | bare triplets ms | triplets / meshq | triplets / bare direct |",
             "|---|---|---|---|---|---|"]
    for (name, m), row in sorted(results.items()):
        if m != mesh or not name.startswith("bare-triplets/"):
            continue
        case = name.split("/", 1)[1]
        triplets = ms(row.get("meshq-1t"))
        meshq = ms(results.get(("quantity/" + case, mesh), {}).get("meshq-1t"))
        direct = ms(results.get(("bare-quantity/" + case, mesh), {}).get("meshq-1t"))
        ratio = lambda a, b: a / b if a and b else None
        lines.append("| %s | %s | %s | %s | %s | %s |" % (case, fmt(meshq), fmt(direct), fmt(triplets),
                                                          fmt(ratio(triplets, meshq)), fmt(ratio(triplets, direct))))
    return "\n".join(lines) if len(lines) > 2 else ""


def faces_of(results, mesh):
    for (name, m), row in results.items():
        if m == mesh:
            for entry in row.values():
                if entry.get("faces"):
                    return int(entry["faces"])
    return 0


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("dir")
    parser.add_argument("--allocator", default="default")
    parser.add_argument("--target-mesh", default="spot_4")
    parser.add_argument("--metric", choices=["wall", "cpu"], default="wall")
    parser.add_argument("--plot")
    parser.add_argument("--plotter", default="build-bench/bench/meshq_bench_plot")
    args = parser.parse_args()
    global METRIC
    METRIC = "cpu_ms" if args.metric == "cpu" else "ms"
    directory = os.path.join(args.dir, args.allocator)
    results = load(directory)
    print("## %s, allocator: %s, single-threaded columns in %s time\n"
          % (args.target_mesh, args.allocator, "wall-clock" if args.metric == "wall" else "CPU"))
    print(main_table(results, args.target_mesh) + "\n")
    peers = peer_table(results, args.target_mesh)
    if peers:
        print("## Peers, from positions, single-threaded\n\n" + peers + "\n")
    assembly = assembly_table(results, args.target_mesh)
    if assembly:
        print("## Direct against triplet assembly\n\n" + assembly + "\n")
    memory = memory_table(directory)
    if memory:
        print("## Peak memory\n\n" + memory + "\n")
    csv_path = os.path.join(directory, "scaling.csv")
    table = scaling(results, csv_path)
    print("## Scaling (median ms)\n\n" + table + "\n")
    if args.plot:
        subprocess.run([args.plotter, csv_path, args.plot, "meshq vs geometry-central: time per call against mesh size"],
                       check=True)


if __name__ == "__main__":
    main()
