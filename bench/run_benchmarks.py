#!/usr/bin/env python3
"""Runs the benchmark suite side by side and stores the JSON results; see docs/BENCHMARKS.md.

    run_benchmarks.py --out DIR [--meshes spot_4] [--filter REGEX] [--repetitions 5]
                      [--iterations 1] [--min-time 0.05] [--threads 1,2] [--allocator default|retain|both]
                      [--memory-meshes spot_4,spot_5] [--memory-only] [--build-dir build-bench] [--no-gc]
                      [--no-peers]

For each allocator setting and each mesh, in this order so the runs interleave: meshq_bench with
each thread count (bare-array baselines only with 1 thread), then gc_bench, then the peer programs
of bench/peers/ that were built and meshq_peer_bench (meshq timed as they time the peers), all
single-threaded (OMP_NUM_THREADS=1). Then, in a fresh process per measurement, the peak memory of
the memory meshes. Results go to DIR/<allocator>/<mesh>.<tag>.json (tags meshq-1t, meshq-2t, gc,
libigl, pmp, cgal, openmesh, meshq-peer) and DIR/<allocator>/memory.jsonl; report.py turns them
into tables. 'retain' runs with
GLIBC_TUNABLES=glibc.malloc.mmap_max=0:glibc.malloc.trim_threshold=68719476736 (freed memory stays
in the heap, so a cold require does not page-fault fresh pages in).
"""
import argparse
import json
import os
import subprocess
import sys

RETAIN = "glibc.malloc.mmap_max=0:glibc.malloc.trim_threshold=68719476736"
PEERS = [("libigl", "libigl_bench"), ("pmp", "pmp_bench"), ("cgal", "cgal_bench"), ("openmesh", "openmesh_bench"),
         ("meshq-peer", "meshq_peer_bench")]
MEMORY_STEPS = ["construct-general", "construct-manifold", "read-manifold", "everything-manifold"]


def run(command, env, log):
    print("+", " ".join(command), file=sys.stderr, flush=True)
    result = subprocess.run(command, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    log.write(result.stderr)
    return result


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--out", required=True)
    parser.add_argument("--build-dir", default=os.path.join(os.path.dirname(here), "build-bench"))
    parser.add_argument("--meshes", default="spot_4")
    parser.add_argument("--filter", default=".")
    parser.add_argument("--repetitions", type=int, default=5)
    parser.add_argument("--iterations", default="1", help="per repetition; 0: as many as --min-time needs")
    parser.add_argument("--min-time", default="0.05")
    parser.add_argument("--threads", default="1,2")
    parser.add_argument("--allocator", choices=["default", "retain", "both"], default="default")
    parser.add_argument("--memory-meshes", default="")
    parser.add_argument("--no-gc", action="store_true")
    parser.add_argument("--no-peers", action="store_true", help="leave out the programs of bench/peers/")
    parser.add_argument("--memory-only", action="store_true", help="only the peak-memory probes (memory.jsonl is replaced)")
    args = parser.parse_args()

    bench_dir = os.path.join(args.build_dir, "bench")
    binaries = [("meshq-%st" % t, os.path.join(bench_dir, "meshq_bench"), ["--threads=%s" % t]) for t in args.threads.split(",")]
    gc_binary = os.path.join(bench_dir, "gc_bench")
    if not args.no_gc and os.path.exists(gc_binary):
        binaries.append(("gc", gc_binary, []))
    peers = [] if args.no_peers else [(tag, os.path.join(bench_dir, "peers", name)) for tag, name in PEERS
                                      if os.path.exists(os.path.join(bench_dir, "peers", name))]
    allocators = ["default", "retain"] if args.allocator == "both" else [args.allocator]

    for allocator in allocators:
        env = dict(os.environ)
        env.pop("GLIBC_TUNABLES", None)
        if allocator == "retain":
            env["GLIBC_TUNABLES"] = RETAIN
        out = os.path.join(args.out, allocator)
        os.makedirs(out, exist_ok=True)
        with open(os.path.join(out, "stderr.log"), "a") as log:
            for mesh in [] if args.memory_only else args.meshes.split(","):
                for tag, binary, extra in binaries:
                    if tag.startswith("meshq") and tag != "meshq-1t":
                        extra = extra + ["--no-bare"]  # the baselines are single-threaded
                    command = [binary, "--meshes=" + mesh, "--iterations=" + args.iterations,
                               "--min-time=" + args.min_time, *extra,
                               "--benchmark_filter=" + args.filter,
                               "--benchmark_repetitions=%d" % args.repetitions,
                               "--benchmark_report_aggregates_only=true",
                               "--benchmark_out_format=json",
                               "--benchmark_out=" + os.path.join(out, "%s.%s.json" % (mesh, tag))]
                    result = run(command, env, log)
                    if result.returncode != 0:
                        print(result.stderr[-2000:], file=sys.stderr)
                generated = os.path.join(args.build_dir, "tmp", "bench-meshes", mesh + ".obj")
                mesh_path = generated if os.path.exists(generated) else os.path.join(
                    os.path.dirname(here), "..", "shared", "meshes", mesh + ".obj")
                for tag, binary in peers:
                    iterations = args.iterations if args.iterations != "0" else "1"  # the peers' count is fixed
                    command = [binary, "--mesh=" + mesh_path, "--iterations=" + iterations,
                               "--benchmark_filter=" + args.filter,
                               "--benchmark_repetitions=%d" % args.repetitions,
                               "--benchmark_report_aggregates_only=true",
                               "--benchmark_out_format=json",
                               "--benchmark_out=" + os.path.join(out, "%s.%s.json" % (mesh, tag))]
                    result = run(command, dict(env, OMP_NUM_THREADS="1"), log)
                    if result.returncode != 0:
                        print(result.stderr[-2000:], file=sys.stderr)
            if args.memory_meshes:
                with open(os.path.join(out, "memory.jsonl"), "w" if args.memory_only else "a") as memory:
                    for mesh in args.memory_meshes.split(","):
                        path = os.path.join(args.build_dir, "tmp", "bench-meshes", mesh + ".obj")
                        for step in MEMORY_STEPS:
                            for probe in ["meshq_bench_memory", "gc_bench_memory"]:
                                binary = os.path.join(bench_dir, probe)
                                if not os.path.exists(binary) or (args.no_gc and probe.startswith("gc")):
                                    continue
                                result = run([binary, step, path], env, log)
                                line = result.stdout.strip().splitlines()[-1] if result.stdout.strip() else "{}"
                                try:
                                    record = json.loads(line)
                                except json.JSONDecodeError:
                                    record = {"error": line}
                                record.update({"probe": probe, "step": step, "mesh_name": mesh})
                                memory.write(json.dumps(record) + "\n")
                                memory.flush()


if __name__ == "__main__":
    main()
