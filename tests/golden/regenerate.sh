#!/bin/sh
# Regenerate the golden pictures of the renderer (tests/golden/*.png) -- only on purpose, after a
# change that is meant to change pictures; look at every one before committing (README.md here).
#   tests/golden/regenerate.sh BUILD_DIR      (BUILD_DIR holds delta_renderer/delta_render)
set -eu
build=${1:?usage: regenerate.sh BUILD_DIR}
render="$build/delta_renderer/delta_render"
here=$(cd "$(dirname "$0")" && pwd)
[ -x "$render" ] || { echo "regenerate.sh: no $render" >&2; exit 1; }
for scene in tetra mountain tree lattice teapot; do
  for frame in 1 10 20; do
    name=$(printf '%s-%02d.png' "$scene" "$frame")
    "$render" --scene "$scene" --res 256 --frames 20 --frame "$frame" --png "$here/$name" --quiet > /dev/null
    echo "wrote $here/$name"
  done
done
"$render" --scene tetra --res 512 --frames 20 --frame 20 --png "$here/tetra-20-512.png" --quiet > /dev/null
echo "wrote $here/tetra-20-512.png"
