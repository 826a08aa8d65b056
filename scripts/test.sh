#!/usr/bin/env bash
# The test command of the README: installs what is missing (Debian 12, as root), builds both
# builds (Open MPI, and the SMPI simulated Delta when SimGrid is present) and runs every CTest test.
# Extra arguments go to ctest (for example: scripts/test.sh -R nx. ).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
BUILD_DIR=${BUILD_DIR:-build}
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$BUILD_DIR" -j"$(nproc)"
ctest --test-dir "$BUILD_DIR" --output-on-failure -j"$(nproc)" "$@"
