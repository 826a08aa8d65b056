# nx_shim: Intel NX on MPI (the library `nx`, linkable from C and C++) and the logical mesh.
if(DELTA_SMPI)
  set(NX_ENGINE nx_engine_smpi.cpp)
else()
  set(NX_ENGINE nx_engine_mpi.cpp)
endif()
add_library(nx STATIC nx_state.cpp nx_core.cpp ${NX_ENGINE} nx_collective.cpp logical_mesh.cpp nx_sim.cpp)
target_include_directories(nx PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                              $<INSTALL_INTERFACE:include/delta_compose>)
# C-like C++: no exceptions or RTTI, so C programs link it without the C++ runtime
target_compile_options(nx PRIVATE -fno-exceptions -fno-rtti)
if(DELTA_SMPI)
  # smpicc/smpicxx wrap compile and link; the shim needs to know it runs simulated.
  target_compile_definitions(nx PRIVATE NX_SMPI=1)
else()
  # the C API only, so C programs (and another project's, docs/examples) link it without MPI's
  # C++ bindings; a C++ program that includes mpi.h itself links MPI::MPI_CXX too
  target_link_libraries(nx PUBLIC MPI::MPI_C)
  target_compile_definitions(nx PRIVATE OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
endif()

# the ping-pong benchmark (bench/): shim against raw MPI, or the simulated Delta against alpha + beta L
add_executable(nx_pingpong${DELTA_SUFFIX} ${PROJECT_SOURCE_DIR}/bench/nx_pingpong.cpp)
target_link_libraries(nx_pingpong${DELTA_SUFFIX} nx MPI::MPI_CXX) # it calls MPI too, from C++
# host time per message (bench/): on the simulated Delta, the simulator's own cost per message
add_executable(nx_hostcost${DELTA_SUFFIX} ${PROJECT_SOURCE_DIR}/bench/nx_hostcost.cpp)
target_link_libraries(nx_hostcost${DELTA_SUFFIX} nx)
if(DELTA_SMPI)
  target_compile_definitions(nx_hostcost${DELTA_SUFFIX} PRIVATE NX_SMPI=1)
endif()

if(DELTA_SMPI AND NOT DELTA_BUILD_TESTS)
  # the SMPI twins of the NX test programs, run by the default build's smpirun tests
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/nx ${PROJECT_BINARY_DIR}/tests/nx)
endif()
