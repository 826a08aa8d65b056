#!/usr/bin/env bash
# The main job of the README: builds where needed (installing what is missing on Debian 12),
# then runs the short zoom-in benchmark on this machine: the default scene (tetra, 262,144
# triangles), DPFSL against PP, on 1, 2 and 4 nodes via mpirun; prints the paper-style table and
# says where the CSV and the plot are. Extra arguments go to bench/zoomin.py (for example
# --scenes teapot,tree --schemes pp,ppb,dpf,dpfl,dpfs,dpfsl --nodes 1,2,4,8).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
BUILD_DIR=${BUILD_DIR:-build}
if [ ! -f "$BUILD_DIR/CMakeCache.txt" ]; then
  cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release >/dev/null || exit 1
fi
echo "building in $BUILD_DIR (the first build takes a few minutes; log: $BUILD_DIR/build.log)"
if ! cmake --build "$BUILD_DIR" -j"$(nproc)" >"$BUILD_DIR/build.log" 2>&1; then
  tail -40 "$BUILD_DIR/build.log" >&2
  echo "run.sh: the build failed; the whole log is $BUILD_DIR/build.log" >&2
  exit 1
fi
RENDERER="$BUILD_DIR/delta_renderer/delta_sortlast"
exec python3 bench/zoomin.py --renderer "$RENDERER" --scenes tetra --schemes pp,dpfsl \
  --nodes 1,2,4 --out out/bench "$@"
