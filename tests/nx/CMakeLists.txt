# tests/nx: the NX shim under mpirun (2, 3, 4 ranks) and under smpirun on the simulated Delta.
# The programs are built in both builds (the SMPI build adds this folder from nx_shim/); the
# tests are registered by the default build only.
foreach(prog nx_smoke nx_conformance)
  add_executable(${prog}${DELTA_SUFFIX} ${prog}.c)
  target_link_libraries(${prog}${DELTA_SUFFIX} nx)
endforeach()
if(DELTA_SMPI)
  return()
endif()

foreach(np 2 3 4)
  delta_add_mpi_test(NAME nx.smoke.np${np} NP ${np} TIMEOUT 60 COMMAND $<TARGET_FILE:nx_smoke>)
  delta_add_mpi_test(NAME nx.conformance.np${np} NP ${np} TIMEOUT 120
                     COMMAND $<TARGET_FILE:nx_conformance>)
  set_tests_properties(nx.conformance.np${np} PROPERTIES
                       PASS_REGULAR_EXPRESSION "nx_conformance: ${np} nodes, MPI, 0 failures")
endforeach()
# one node: a job of one is a valid NX machine too
delta_add_mpi_test(NAME nx.conformance.np1 NP 1 TIMEOUT 60 COMMAND $<TARGET_FILE:nx_conformance>)
