# tests/compose (issue 5): the composition contract, the region maps, the distribution, the gather.
set(COMPOSE_TEST_DIR ${CMAKE_CURRENT_SOURCE_DIR})

add_executable(compose_units compose_units.cpp)
target_link_libraries(compose_units PRIVATE delta_compose)
add_test(NAME compose.units COMMAND compose_units)

add_executable(compose_contract compose_contract.cpp)
target_link_libraries(compose_contract PRIVATE compose_synth)
foreach(np 1 2 3 4 6 8)
  delta_add_mpi_test(NAME compose.contract.np${np} NP ${np} TIMEOUT 150 COMMAND $<TARGET_FILE:compose_contract>)
endforeach()
delta_add_mpi_test(NAME compose.contract.big.np4 NP 4 TIMEOUT 150 COMMAND $<TARGET_FILE:compose_contract> --big)

add_executable(compose_distribute_test distribute_test.cpp)
target_link_libraries(compose_distribute_test PRIVATE delta_compose spd)
foreach(np 1 3 4)
  delta_add_mpi_test(NAME compose.distribute.np${np} NP ${np} TIMEOUT 90
                     COMMAND $<TARGET_FILE:compose_distribute_test> ${CMAKE_CURRENT_BINARY_DIR})
endforeach()
