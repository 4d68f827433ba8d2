#!/usr/bin/env python3
"""The cold pass as a user meets it, meshq against geometry-central and against the floor; see
docs/BENCHMARKS.md ("The cold pass").

    cold_pass.py [--mesh spot_4 | --mesh PATH.obj] [--runs 5] [--threads 0] [--build-dir build-bench]
                 [--out runs.jsonl] [--markdown] [--report runs.jsonl]

Each run is a fresh process: meshq_cold_pass, then gc_cold_pass, then meshq_cold_pass_floor with
the result sizes meshq's run printed, alternating in that order --runs times, so load that comes
and goes hits all three alike. Prints the medians over the runs of the wall-clock and process CPU
times (user + sys, all threads) of the load, of the whole pass and of every single cold require,
their ratios (geometry-central's time over meshq's), meshq's pass as a multiple of the floor, the
floor of each require (its result bytes alone, allocated and written on fresh pages) and the peak
resident sizes. --threads is meshq's and the floor's thread count (0: the library's
default, all cores); geometry-central is single-threaded. --out keeps every run's JSON, one a line;
--report prints the tables of such a file without running anything.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys


def run(command):
    print("+", " ".join(command[:3]) + (" ..." if len(command) > 3 else ""), file=sys.stderr, flush=True)
    result = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    lines = result.stdout.strip()
    record = json.loads(lines) if lines.startswith("{") else {"error": result.stderr[-2000:]}
    if result.returncode != 0 or "error" in record:
        raise SystemExit("%s failed: %s" % (command[0], record.get("error", result.stderr[-2000:])))
    return record


def median(values):
    return statistics.median(values) if values else None


def ratio(a, b):
    return a / b if a is not None and b else None


def fmt(x, digits=3):
    if x is None:
        return "–"
    return "%.*g" % (digits, x) if x < 10 ** digits - 0.5 else "{:,.0f}".format(x)


def summarise(runs, metric):
    """{"load", "pass", <quantity>...: median of metric} and the peak RSS, per implementation."""
    out = {}
    for impl, records in runs.items():
        table = {"peak_rss_mb": median([r["peak_rss_mb"] for r in records])}
        for step in ("load", "pass"):
            if step in records[0]:
                table[step] = median([r[step][metric] for r in records])
        for i, q in enumerate(records[0].get("quantities", [])):
            table[q["name"]] = median([r["quantities"][i][metric] for r in records])
        out[impl] = table
    return out


def measure(args):
    """Runs meshq, geometry-central and the floor alternately; {implementation: [run records]}."""
    mesh = args.mesh if args.mesh.endswith(".obj") else os.path.join(args.build_dir, "tmp", "bench-meshes",
                                                                       args.mesh + ".obj")
    if not os.path.exists(mesh):
        raise SystemExit("no mesh file %s (bench/generate_meshes.sh makes the spot_N meshes)" % mesh)
    binary = lambda name: os.path.join(args.build_dir, "bench", name)
    threads = ["--threads=%d" % args.threads] if args.threads > 0 else []
    has_gc = os.path.exists(binary("gc_cold_pass"))

    runs = {"meshq": [], "geometry-central": [], "floor": []}
    for _ in range(args.runs):
        meshq = run([binary("meshq_cold_pass"), mesh] + threads)
        runs["meshq"].append(meshq)
        if has_gc:
            runs["geometry-central"].append(run([binary("gc_cold_pass"), mesh]))
        sizes = [str(q["result_bytes"]) for q in meshq["quantities"]]
        runs["floor"].append(run([binary("meshq_cold_pass_floor")] + threads + sizes))
        if args.out:
            with open(args.out, "a") as out:
                for impl in runs:
                    if runs[impl]:
                        out.write(json.dumps(runs[impl][-1]) + "\n")
    return {impl: records for impl, records in runs.items() if records}


def load_runs(path):
    """The run records saved with --out, by implementation."""
    runs = {}
    with open(path) as fh:
        for line in fh:
            record = json.loads(line)
            runs.setdefault(record["implementation"], []).append(record)
    return runs


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--mesh", default="spot_4")
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument("--threads", type=int, default=0)
    parser.add_argument("--build-dir", default=os.path.join(os.path.dirname(here), "build-bench"))
    parser.add_argument("--out", help="append every run's JSON here, one a line")
    parser.add_argument("--markdown", action="store_true", help="print the tables as Markdown")
    parser.add_argument("--report", metavar="RUNS.jsonl", help="only print the tables of runs saved with --out")
    args = parser.parse_args()

    runs = load_runs(args.report) if args.report else measure(args)
    wall, cpu = summarise(runs, "wall_ms"), summarise(runs, "cpu_ms")
    gc = "geometry-central"
    def row(*cells):
        text = [str(c) for c in cells]
        print("| " + " | ".join(text) + " |" if args.markdown else "  ".join(text))

    first = runs["meshq"][0]
    print("%s: %d faces, %d runs of each, meshq threads: %s; medians, ms (CPU: user + sys, all threads)\n" %
          (os.path.basename(first["mesh"]), first["faces"], len(runs["meshq"]), first["threads"] or "default"))
    row("step", "meshq wall", "gc wall", "ratio", "meshq CPU", "gc CPU", "CPU ratio", "floor wall", "floor CPU",
        "meshq / floor (wall, CPU)")
    if args.markdown:
        row(*["---"] + ["--:"] * 9)
    for step in ["load", "pass"]:
        floor_wall = wall["floor"].get(step) if step == "pass" else None
        floor_cpu = cpu["floor"].get(step) if step == "pass" else None
        multiple = "–" if floor_wall is None else "%s, %s" % (fmt(ratio(wall["meshq"][step], floor_wall)),
                                                             fmt(ratio(cpu["meshq"][step], floor_cpu)))
        row(step, fmt(wall["meshq"][step]), fmt(wall.get(gc, {}).get(step)),
            fmt(ratio(wall.get(gc, {}).get(step), wall["meshq"][step])), fmt(cpu["meshq"][step]),
            fmt(cpu.get(gc, {}).get(step)), fmt(ratio(cpu.get(gc, {}).get(step), cpu["meshq"][step])),
            fmt(floor_wall), fmt(floor_cpu), multiple)
    row("peak RSS MB", fmt(wall["meshq"]["peak_rss_mb"]), fmt(wall.get(gc, {}).get("peak_rss_mb")),
        fmt(ratio(wall["meshq"]["peak_rss_mb"], wall.get(gc, {}).get("peak_rss_mb"))) + " (meshq / gc)", "", "", "",
        fmt(wall["floor"]["peak_rss_mb"]), "", "")
    print()
    # The floor of a require: allocating and writing its result bytes on fresh pages, nothing else.
    # gc / floor is the largest ratio a require whose results land on fresh pages can reach.
    row("cold require", "meshq wall", "gc wall", "ratio", "meshq CPU", "gc CPU", "CPU ratio", "result MB",
        "floor wall", "floor CPU", "gc / floor CPU")
    if args.markdown:
        row(*["---"] + ["--:"] * 10)
    for i, q in enumerate(first["quantities"]):
        name, buffer = q["name"], "buffer %d" % i
        floor_cpu = cpu["floor"].get(buffer)
        row(name, fmt(wall["meshq"][name]), fmt(wall.get(gc, {}).get(name)),
            fmt(ratio(wall.get(gc, {}).get(name), wall["meshq"][name])), fmt(cpu["meshq"][name]),
            fmt(cpu.get(gc, {}).get(name)), fmt(ratio(cpu.get(gc, {}).get(name), cpu["meshq"][name])),
            fmt(q["result_bytes"] / 2 ** 20), fmt(wall["floor"].get(buffer)), fmt(floor_cpu),
            fmt(ratio(cpu.get(gc, {}).get(name), floor_cpu)))


if __name__ == "__main__":
    main()
