# Tests of spd_tools (issue 3). Plain programs (no MPI); data in tests/data.
set(SPD_TEST_DATA ${PROJECT_SOURCE_DIR}/tests/data)

function(spd_add_test name)
  add_executable(test_spd_${name} test_spd_${name}.cpp)
  target_link_libraries(test_spd_${name} PRIVATE spd)
  target_include_directories(test_spd_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  add_test(NAME spd.${name} COMMAND test_spd_${name} ${ARGN})
  set_tests_properties(spd.${name} PROPERTIES TIMEOUT 120 LABELS spd)
endfunction()

spd_add_test(counts)
spd_add_test(reference ${SPD_TEST_DATA})
spd_add_test(winding)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/tmp)
spd_add_test(roundtrip ${CMAKE_CURRENT_BINARY_DIR}/tmp)
