#!/usr/bin/env bash
# Builds the libFuzzer targets with clang and runs each for a fixed time.
#   fuzz/run_fuzzers.sh [seconds per target, default 20]
# Environment: MESHQ_FUZZ_BUILD_DIR (default build-fuzz in the repository).
# Each target starts from a copy of fuzz/corpus/<format>; a crashing input is written to
# $MESHQ_FUZZ_BUILD_DIR/crash-<format>-* and the script exits non-zero.
set -euo pipefail

seconds="${1:-20}"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${MESHQ_FUZZ_BUILD_DIR:-$root/build-fuzz}"

CC=clang CXX=clang++ cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DMESHQ_BUILD_FUZZERS=ON -DMESHQ_BUILD_TESTS=OFF >/dev/null
cmake --build "$build" -j"$(nproc)" --target fuzz_obj fuzz_ply fuzz_off fuzz_stl

status=0
for format in obj ply off stl; do
  work="$(mktemp -d)"
  cp -r "$root/fuzz/corpus/$format/." "$work/"
  echo "== fuzz_$format for ${seconds}s"
  if ! "$build/fuzz/fuzz_$format" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
      -print_final_stats=1 -artifact_prefix="$build/crash-$format-" "$work" 2>"$build/fuzz_$format.log"; then
    echo "fuzz_$format FAILED; log: $build/fuzz_$format.log"
    tail -40 "$build/fuzz_$format.log"
    status=1
  else
    grep -E "stat::number_of_executed_units|Done" "$build/fuzz_$format.log" | tail -2
  fi
  rm -rf "$work"
done
exit "$status"
