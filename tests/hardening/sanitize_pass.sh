#!/usr/bin/env bash
# The sanitizer pass (issue 8, item 3): configure, build and test everything with ASan + UBSan.
#   tests/hardening/sanitize_pass.sh [BUILD_DIR] [ctest arguments...]   (default /tmp/build-asan)
# The SMPI sub-build is left out (DELTA_WITH_SMPI=OFF; see docs/HARDENING.md). Open MPI's own
# leaks at exit are suppressed by lsan_mpi.supp; every other leak, every memory error and every
# undefined behaviour fails the test it happens in.
set -euo pipefail
cd "$(dirname "$0")/../.."
BUILD=${1:-/tmp/build-asan}
shift || true
JOBS=${JOBS:-2}
cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=Release -DDELTA_SANITIZE=ON -DDELTA_WITH_SMPI=OFF \
      -DCMAKE_PROJECT_INCLUDE="$PWD/cmake/sanitizers.cmake" >/dev/null
cmake --build "$BUILD" -j"$JOBS"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:check_initialization_order=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1}
# fast_unwind_on_malloc=0: full stacks, so that leaks from Open MPI's unloaded components are
# recognised by the still-loaded libraries they were called from
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/tests/hardening/lsan_mpi.supp:print_suppressions=0:fast_unwind_on_malloc=0}
ctest --test-dir "$BUILD" --output-on-failure -j"$JOBS" "$@"
