# tests/nx: the NX shim under mpirun (2, 3, 4 ranks) and under smpirun on the simulated Delta.
add_executable(nx_smoke nx_smoke.c)
target_link_libraries(nx_smoke nx)
foreach(np 2 3 4)
  delta_add_mpi_test(NAME nx.smoke.np${np} NP ${np} TIMEOUT 60 COMMAND $<TARGET_FILE:nx_smoke>)
endforeach()
