#!/bin/sh
# compose_scenes.sh: per scheme and scene, delta_sortlast's Rend, Comp, Total, gather and bytes
# per frame (averaged over the 20-frame zoom-in) and the rendering rate, on this machine.
# Prints figures; never fails on speed.
#   bench/compose_scenes.sh BUILD_DIR RANKS [SCENES] [extra mpirun args]
# e.g. bench/compose_scenes.sh /tmp/build 2 "teapot tree"
#      bench/compose_scenes.sh /tmp/build 8 teapot "--mca mpi_yield_when_idle 1"
set -u
build=${1:?build directory}
ranks=${2:?rank count}
scenes=${3:-"teapot lattice tetra tree mountain"}
extra=${4:-}
prog="$build/delta_renderer/delta_sortlast"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/compose_scenes.XXXXXX")
trap 'rm -rf "$tmp"' EXIT INT TERM
printf "%-9s %-6s %9s %9s %9s %9s %12s %10s\n" scene scheme "rend ms" "comp ms" "total ms" "gather ms" "bytes/node" "Mtri/s"
for scene in $scenes; do
  for scheme in bs pp ppb dpf dpfl dpfs dpfsl; do
    if [ "$scheme" = bs ] && [ $((ranks & (ranks - 1))) -ne 0 ]; then continue; fi
    # shellcheck disable=SC2086
    mpirun --allow-run-as-root --oversubscribe --mca btl self,vader --bind-to none $extra -np "$ranks" \
      "$prog" --scene "$scene" --scheme "$scheme" --quiet --report "$tmp/r.json" > "$tmp/out" 2>&1 || {
        echo "$scene $scheme: failed"; cat "$tmp/out"; continue; }
    python3 - "$tmp/r.json" "$scene" "$scheme" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
a = d["average"]
nodes = d["nodes"]
b = [sum(n["bytes_sent"]) for f in d["frames"] for n in f["nodes"]]
print("%-9s %-6s %9.3f %9.3f %9.3f %9.3f %12.0f %10.3f" % (sys.argv[2], sys.argv[3], a["rend_s"] * 1e3,
      a["comp_s"] * 1e3, a["total_s"] * 1e3, a["gather_s"] * 1e3, sum(b) / len(b),
      d["rendering_rate_triangles_per_s"] / 1e6))
PY
  done
done
