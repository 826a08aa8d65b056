# AddressSanitizer + UndefinedBehaviorSanitizer for every target (issue 8, item 3).
#
#   cmake -S . -B build-asan -DDELTA_SANITIZE=ON -DDELTA_WITH_SMPI=OFF
#
# Include this file from the top-level CMakeLists.txt before the add_subdirectory lines (or pass
# -DCMAKE_PROJECT_INCLUDE=<this file>); the flags are directory-wide, so every library, program
# and test below it is instrumented. The SMPI sub-build is not (it gets its own flags from
# smpicxx; SMPI switches between the ranks' stacks itself, which ASan does not follow), so the
# sanitizer pass configures with DELTA_WITH_SMPI=OFF.
# The run-time options for the tests (Open MPI's leaks at exit are not ours) are set by
# tests/hardening/sanitize_pass.sh, which configures, builds and runs the whole suite this way;
# docs/HARDENING.md has the commands.
include_guard(GLOBAL)
option(DELTA_SANITIZE "build everything with -fsanitize=address,undefined" OFF)
if(DELTA_SANITIZE)
  set(DELTA_SANITIZE_FLAGS -fsanitize=address,undefined -fno-omit-frame-pointer
      -fno-sanitize-recover=undefined)
  add_compile_options(${DELTA_SANITIZE_FLAGS})
  add_link_options(${DELTA_SANITIZE_FLAGS})
  message(STATUS "Sanitizers: ${DELTA_SANITIZE_FLAGS}")
endif()
