#!/usr/bin/env python3
"""Checks that each peer program computed the quantity meshq computes, from one run's JSON.

    check_peers.py DIR [--mesh spot_4] [--tolerance 1e-9]

DIR holds <mesh>.<tag>.json as bench/run_benchmarks.py writes them (DIR/default for its default
allocator): meshq-peer (meshq_peer_bench) and the peers (libigl, pmp, cgal, openmesh). Every case
records order-independent aggregates of its result as counters check_<what> (bench/peers/
peer_harness.h): sums and sums of squares of the values, sum of n . p for normals, squared
Frobenius norm and trace for matrices, vertex and face counts for loading. A peer's value must be
meshq's times the factor its convention implies (CONVENTIONS below), within the relative
tolerance; where the peer's quantity is a different discretisation (factor None) both values are
printed and not compared. Prints one Markdown table; exits 1 on any mismatch, or when nothing was
compared.
"""
import argparse
import json
import os
import sys

PEERS = ["libigl", "pmp", "cgal", "openmesh"]

# (peer, case) -> {check: factor or (factor, tolerance)}; a check not listed has factor 1 and the
# command line's tolerance. None: a different discretisation or weighting, not compared.
CONVENTIONS = {
    ("libigl", "quantity/faceAreas"): {"sum": 2, "sum_sq": 4},        # igl::doublearea: twice the area
    ("libigl", "quantity/edgeLengths"): {"sum": 2, "sum_sq": 2},      # per face side: each edge twice (closed mesh)
    ("libigl", "quantity/cotanLaplacian"): {"trace": -1},             # igl::cotmatrix is -L
    ("pmp", "quantity/cotanLaplacian"): {"trace": -1},                # pmp::laplace_matrix is -L
    ("pmp", "quantity/vertexLumpedMassMatrix"): {"frobenius2": None},  # mixed Voronoi areas: same total
    ("pmp", "quantity/vertexGaussianCurvatures"): {"sum": None, "sum_sq": None},  # pointwise, mixed area
    ("pmp", "quantity/vertexMeanCurvatures"): {"sum": None, "sum_sq": None},      # pointwise, cotan Laplacian
    ("pmp", "quantity/vertexMinPrincipalCurvatures"): {"sum": None, "sum_sq": None},
    ("pmp", "quantity/vertexMaxPrincipalCurvatures"): {"sum": None, "sum_sq": None},
    ("cgal", "quantity/vertexNormals"): {"dot_position": None},       # the "most visible" normal
    ("openmesh", "quantity/vertexNormals"): {"dot_position": None},   # plain sum of face normals
    # The same angles; OpenMesh takes the acos of the normals' dot product, about 1e-8 rad off on
    # nearly flat edges (meshq: atan2), which the plain sum shows and the sum of squares does not.
    ("openmesh", "quantity/edgeDihedralAngles"): {"sum": (1, 1e-6)},
}


def checks(path):
    """{case: {what: value}} of one program's JSON (the median when repeated)."""
    with open(path) as fh:
        data = json.load(fh)
    out = {}
    for b in data.get("benchmarks", []):
        if b.get("error_occurred") or (b.get("run_type") == "aggregate" and b.get("aggregate_name") != "median"):
            continue
        parts = [p for p in b["run_name"].split("/") if ":" not in p and p != "manual_time"]
        values = {k[len("check_"):]: v for k, v in b.items() if k.startswith("check_")}
        if values:
            out["/".join(parts[:-1])] = values
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("dir")
    parser.add_argument("--mesh", default="spot_4")
    parser.add_argument("--tolerance", type=float, default=1e-9)
    args = parser.parse_args()
    meshq_path = os.path.join(args.dir, "%s.meshq-peer.json" % args.mesh)
    if not os.path.exists(meshq_path):
        sys.exit("no %s (run bench/run_benchmarks.py with meshq_peer_bench built)" % meshq_path)
    meshq = checks(meshq_path)
    print("| peer | case | check | peer value | meshq value | factor | relative difference | verdict |")
    print("|---|---|---|--:|--:|--:|--:|---|")
    compared = failed = 0
    for peer in PEERS:
        path = os.path.join(args.dir, "%s.%s.json" % (args.mesh, peer))
        if not os.path.exists(path):
            continue
        for case, values in sorted(checks(path).items()):
            for what, value in sorted(values.items()):
                reference = meshq.get(case, {}).get(what)
                factor = CONVENTIONS.get((peer, case), {}).get(what, 1)
                tolerance = args.tolerance
                if isinstance(factor, tuple):
                    factor, tolerance = factor
                if reference is None:
                    print("| %s | %s | %s | %.12g | – | | | no meshq value |" % (peer, case, what, value))
                    failed += 1
                    continue
                expected = reference * factor if factor is not None else reference
                difference = abs(value - expected) / max(abs(expected), 1e-300)
                if factor is None:
                    verdict = "different convention, not compared"
                elif difference <= tolerance:
                    verdict = "same"
                    compared += 1
                else:
                    verdict = "**MISMATCH**"
                    failed += 1
                print("| %s | %s | %s | %.12g | %.12g | %s | %.2g | %s |" % (
                    peer, case, what, value, reference, "–" if factor is None else factor, difference, verdict))
    print("\n%d checks agree, %d do not" % (compared, failed))
    if failed or not compared:
        sys.exit(1)


if __name__ == "__main__":
    main()
