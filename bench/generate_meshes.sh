#!/usr/bin/env bash
# Generates the large benchmark meshes (never committed) with ../shared/tools/subdivide.py:
#   spot_L.obj for L = 0..5 (5,856 → 5,996,544 faces; the scaling series; spot_4 is the 1.5M-face
#   mesh of the targets), stanford-bunny_2.obj (1.1M faces), and a binary PLY beside each.
# Usage: bench/generate_meshes.sh [OUT_DIR]   (default: build-bench/tmp/bench-meshes)
# Existing outputs are kept; delete OUT_DIR to regenerate. spot_5 needs about 4 GB of RAM and a
# few minutes of Python.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
repo="$(dirname "$here")"
shared="${MESHQ_SHARED_DIR:-$repo/../shared}"
out="${1:-$repo/build-bench/tmp/bench-meshes}"
mkdir -p "$out"

make_mesh() { # source-mesh levels
  local name="$1" levels="$2"
  local obj="$out/${name}_${levels}.obj" ply="$out/${name}_${levels}.ply"
  if [ ! -s "$obj" ]; then
    echo "subdividing $name x $levels -> $obj"
    python3 "$shared/tools/subdivide.py" "$shared/meshes/$name.obj" "$obj.part" "$levels"
    mv "$obj.part" "$obj"
  fi
  if [ ! -s "$ply" ]; then
    echo "converting -> $ply"
    python3 "$here/obj_to_binary_ply.py" "$obj" "$ply.part"
    mv "$ply.part" "$ply"
  fi
}

for levels in 0 1 2 3 4; do make_mesh spot "$levels"; done
make_mesh stanford-bunny 2
make_mesh spot 5
ls -l "$out"
