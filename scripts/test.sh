#!/usr/bin/env bash
# The test command of the README: installs what is missing (Debian 12, as root), builds both
# builds (Open MPI, and the SMPI simulated Delta when SimGrid is present), runs every CTest test,
# then the sanitizer pass: the whole suite again built with ASan + UBSan
# (tests/hardening/sanitize_pass.sh; DELTA_NO_SANITIZE=1 skips it).
# Extra arguments go to ctest in both passes (for example: scripts/test.sh -R '^nx\.').
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
BUILD_DIR=${BUILD_DIR:-build}
JOBS=${JOBS:-$(nproc)}
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$BUILD_DIR" -j"$JOBS"
echo "== tests (Open MPI and SMPI builds) =="
ctest --test-dir "$BUILD_DIR" --output-on-failure -j"$JOBS" "$@"
if [ "${DELTA_NO_SANITIZE:-0}" != 1 ]; then
  echo "== sanitizer pass (ASan + UBSan, the Open MPI build) =="
  JOBS=$JOBS bash tests/hardening/sanitize_pass.sh "$BUILD_DIR-asan" "$@"
fi
