#!/bin/bash
# Runs the tufted-operator dumper over all shared meshes (README.md beside this file).
# Usage: GCTUFTED=<gctufted binary> [MESHES=<mesh dir>] run_tufted.sh [outdir]
set -u
HERE=$(cd "$(dirname "$0")" && pwd)
OUT=${1:-$HERE/../../tests/data/reference}
BIN=${GCTUFTED:?set GCTUFTED to the gctufted binary (see README.md)}
M=${MESHES:-$HERE/../../../shared/meshes}
mkdir -p "$OUT"
for f in $M/*.obj $M/*.ply $M/*.stl; do
  b=$(basename "$f"); n=${b%.*}; ext=${b##*.}
  type=""; [ "$ext" = stl ] && type=stl
  /usr/bin/time -f "$n tufted %es %MKB" timeout 1800 $BIN "$f" "$OUT/$n.tufted.txt" $type || echo "FAIL $n tufted rc=$?"
done
