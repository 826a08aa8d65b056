#!/usr/bin/env bash
# Heap peak of spdgen per scene (default size factors) against the size of what it writes,
# measured with valgrind's massif (docs/HARDENING.md, Resource use). Prints a table; never fails
# on the figures.   tests/hardening/spd_heap_peak.sh [BUILD_DIR] [FORMAT]   (FORMAT tri or nff)
set -euo pipefail
BUILD=${1:-/tmp/build-h5}
FORMAT=${2:-tri}
SPDGEN=$BUILD/spd_tools/spdgen
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
printf "%-9s %10s %14s %14s %8s\n" scene triangles "output bytes" "heap peak" "peak/out"
for scene in teapot lattice tetra tree mountain; do
  out=$WORK/$scene.$FORMAT
  valgrind --tool=massif --massif-out-file="$WORK/massif.$scene" "$SPDGEN" "$scene" -f "$FORMAT" \
    -o "$out" 2>/dev/null
  peak=$(grep -E '^mem_heap_B=' "$WORK/massif.$scene" | cut -d= -f2 | sort -n | tail -1)
  extra=$(grep -E '^mem_heap_extra_B=' "$WORK/massif.$scene" | cut -d= -f2 | sort -n | tail -1)
  size=$(stat -c %s "$out")
  tris=$("$SPDGEN" "$scene" --count)
  awk -v s="$scene" -v t="$tris" -v o="$size" -v p="$peak" -v e="$extra" \
    'BEGIN { printf "%-9s %10d %14d %14d %8.2f   (allocator overhead %d)\n", s, t, o, p, p / o, e }'
done
