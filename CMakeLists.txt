cmake_minimum_required(VERSION 3.16)
project(delta_sortlast C CXX)

# Two builds of the same sources:
#  - the default build, against Open MPI (mpicxx), for real runs via mpirun;
#  - DELTA_SMPI=ON, against SimGrid's SMPI (smpicxx), for the simulated Touchstone Delta.
#    The default build configures that one itself as a sub-build when SimGrid is present
#    (see nx_shim/CMakeLists.txt); its programs carry the suffix _smpi.
option(DELTA_SMPI "build against SimGrid SMPI (the simulated Delta)" OFF)
option(DELTA_BUILD_TESTS "build the CTest tests" ON)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_C_STANDARD 11)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")
add_compile_options(-Wall -Wextra)

if(DELTA_SMPI)
  set(DELTA_SUFFIX "_smpi")
else()
  set(DELTA_SUFFIX "")
  find_package(MPI REQUIRED COMPONENTS C CXX)
endif()

find_package(PNG REQUIRED)
find_path(GLM_INCLUDE_DIR glm/glm.hpp REQUIRED)

enable_testing()
include(cmake/delta_testing.cmake)
# DELTA_SANITIZE=ON: ASan + UBSan on every target (tests/hardening/sanitize_pass.sh).
include(cmake/sanitizers.cmake)

# The SMPI sub-build (the simulated Delta), configured from the default build when SimGrid is present.
include(cmake/smpi_subbuild.cmake OPTIONAL)

add_subdirectory(nx_shim)
add_subdirectory(spd_tools)
add_subdirectory(delta_renderer)
if(DELTA_BUILD_TESTS)
  add_subdirectory(tests)
endif()
