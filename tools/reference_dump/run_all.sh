#!/bin/bash
# Runs the geometry-central dumper over all shared meshes (README.md beside this file).
# Usage: GCDUMP=<gcdump binary> [MESHES=<mesh dir>] run_all.sh [outdir]
set -u
HERE=$(cd "$(dirname "$0")" && pwd)
OUT=${1:-$HERE/../../tests/data/reference}
BIN=${GCDUMP:?set GCDUMP to the gcdump binary (see README.md)}
M=${MESHES:-$HERE/../../../shared/meshes}
# full dumps in both modes; FULL_MANIFOLD_ONLY get a full dump only in manifold mode (size budget)
FULL="tet cat_head dodecahedron_poly platonic_shelf moebius hourglass_ico triple_vierbein fan3 stl_box_ascii stl_box_binary"
FULL_MANIFOLD_ONLY="bob_small sphere_small"
FULL=${FULL_LIST:-$FULL}
mkdir -p "$OUT"
for f in $M/*.obj $M/*.ply $M/*.stl; do
  b=$(basename "$f"); n=${b%.*}; ext=${b##*.}
  type=""; [ "$ext" = stl ] && type=stl
  for mode in general manifold; do
    /usr/bin/time -f "$n $mode summary %es %MKB" timeout 1800 $BIN "$f" $mode summary "$OUT/$n.$mode.summary.txt" $type || echo "FAIL $n $mode summary rc=$?"
    if [[ " $FULL " == *" $n "* ]] || { [ $mode = manifold ] && [[ " $FULL_MANIFOLD_ONLY " == *" $n "* ]]; }; then
      /usr/bin/time -f "$n $mode full %es %MKB" timeout 1800 $BIN "$f" $mode full "$OUT/$n.$mode.full.txt" $type || echo "FAIL $n $mode full rc=$?"
    fi
  done
done
