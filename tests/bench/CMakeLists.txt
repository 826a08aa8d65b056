# The benchmark's table printer (bench/zoomin.py) on fixed reports: the averages over frames, the
# rate and the DPFSL/PP ratio must come out as computed by hand from tests/bench/data.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND AND NOT DELTA_SMPI)
  add_test(NAME bench.zoomin_tables
           COMMAND ${CMAKE_COMMAND} -DPYTHON=${Python3_EXECUTABLE} -DSRC=${PROJECT_SOURCE_DIR}
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/zoomin -P ${CMAKE_CURRENT_SOURCE_DIR}/zoomin_tables.cmake)
  set_tests_properties(bench.zoomin_tables PROPERTIES TIMEOUT 60 LABELS bench)
endif()
