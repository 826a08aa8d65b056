# The SMPI sub-build: the same sources against SimGrid's SMPI, for the simulated Delta.
#
# In the default (Open MPI) build, when smpicxx and smpicc are found, <build>/smpi is
# configured with -DDELTA_SMPI=ON and built on every build (BUILD_ALWAYS); every program
# `name${DELTA_SUFFIX}` gets its twin `name_smpi` there. The parent build then sees:
#   DELTA_HAVE_SMPI     ON
#   DELTA_SMPI_BIN_DIR  the sub-build's top (programs sit in the same sub-folders as here)
#   DELTA_PLATFORM_DIR  the SMPI platform files (platforms/ in the source tree)
#   DELTA_SMPIRUN_DELTA nx_shim/smpirun-delta, smpirun with the Delta's flags
# In the SMPI build itself, MPI::MPI_C/MPI::MPI_CXX are empty targets (smpicc/smpicxx wrap
# compile and link), so targets may link them unconditionally.

set(DELTA_PLATFORM_DIR ${CMAKE_CURRENT_LIST_DIR}/../platforms)
get_filename_component(DELTA_PLATFORM_DIR ${DELTA_PLATFORM_DIR} ABSOLUTE)
get_filename_component(DELTA_SMPIRUN_DELTA ${CMAKE_CURRENT_LIST_DIR}/../nx_shim/smpirun-delta ABSOLUTE)

if(DELTA_SMPI)
  foreach(lang C CXX)
    if(NOT TARGET MPI::MPI_${lang})
      add_library(MPI::MPI_${lang} INTERFACE IMPORTED)
    endif()
  endforeach()
  set(MPI_FOUND TRUE)
  return()
endif()

option(DELTA_WITH_SMPI "also build the SMPI twins when SimGrid is present" ON)
find_program(DELTA_SMPICXX NAMES smpicxx)
find_program(DELTA_SMPICC NAMES smpicc)
if(NOT DELTA_WITH_SMPI OR NOT DELTA_SMPICXX OR NOT DELTA_SMPICC)
  set(DELTA_HAVE_SMPI OFF)
  message(STATUS "SMPI sub-build: off (smpicxx not found or DELTA_WITH_SMPI=OFF)")
  return()
endif()

include(ExternalProject)
set(DELTA_SMPI_BIN_DIR ${CMAKE_BINARY_DIR}/smpi)
ExternalProject_Add(delta_smpi
  SOURCE_DIR ${CMAKE_SOURCE_DIR}
  BINARY_DIR ${DELTA_SMPI_BIN_DIR}
  CMAKE_ARGS -DDELTA_SMPI=ON -DDELTA_BUILD_TESTS=OFF
             -DCMAKE_C_COMPILER=${DELTA_SMPICC} -DCMAKE_CXX_COMPILER=${DELTA_SMPICXX}
             -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE}
  BUILD_ALWAYS ON
  INSTALL_COMMAND ""
  USES_TERMINAL_BUILD ON)
set(DELTA_HAVE_SMPI ON)
message(STATUS "SMPI sub-build: ${DELTA_SMPI_BIN_DIR} (with ${DELTA_SMPICXX})")
