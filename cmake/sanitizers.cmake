# AddressSanitizer + UndefinedBehaviorSanitizer for every target (issue 8, item 3).
#
#   cmake -S . -B build-asan -DDELTA_SANITIZE=ON -DDELTA_WITH_SMPI=OFF
#
# Include this file from the top-level CMakeLists.txt before the add_subdirectory lines (or pass
# -DCMAKE_PROJECT_INCLUDE=<this file>); the flags are directory-wide, so every library, program
# and test below it is instrumented. The SMPI sub-build is not: SimGrid's smpicxx runs ranks as
# threads of one process, which ASan's stack handling does not follow (see docs/HARDENING.md).
# The run-time options for the tests (Open MPI's leaks at exit are not ours) are in
# tests/hardening/asan.env; docs/HARDENING.md has the commands.
option(DELTA_SANITIZE "build everything with -fsanitize=address,undefined" OFF)
if(DELTA_SANITIZE)
  set(DELTA_SANITIZE_FLAGS -fsanitize=address,undefined -fno-omit-frame-pointer
      -fno-sanitize-recover=undefined)
  add_compile_options(${DELTA_SANITIZE_FLAGS})
  add_link_options(${DELTA_SANITIZE_FLAGS})
  message(STATUS "Sanitizers: ${DELTA_SANITIZE_FLAGS}")
endif()
