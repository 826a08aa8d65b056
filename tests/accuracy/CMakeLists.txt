# Tests of issue 7, speed against accuracy (docs/ACCURACY.md): depth precision at each extreme
# with the remedy, the probe's own sensitivity, degenerate triangles, the accurate flag.
if(NOT TARGET delta_accuracy_core)
  return()
endif()
add_executable(accuracy_tests accuracy_tests.cpp)
target_link_libraries(accuracy_tests PRIVATE delta_accuracy_core spd)

foreach(c ratio_1.1 ratio_1e1 ratio_1e3 ratio_1e5 ratio_1e7 translate_1e4 translate_1e4_ratio_1e7
          translate_1e6 translate_1e6_ratio_1e7 tiny_1e-6 tiny_1e-6_ratio_1e7 huge_1e6 huge_1e6_ratio_1e7)
  add_test(NAME accuracy.extreme.${c} COMMAND accuracy_tests extreme ${c})
  set_tests_properties(accuracy.extreme.${c} PROPERTIES TIMEOUT 60 LABELS accuracy)
endforeach()
foreach(t detects degenerate counters reference)
  add_test(NAME accuracy.${t} COMMAND accuracy_tests ${t})
  set_tests_properties(accuracy.${t} PROPERTIES TIMEOUT 120 LABELS accuracy)
endforeach()
# the program: the extremes table, and a bad option
add_test(NAME accuracy.cli.extremes COMMAND delta_accuracy --extremes --res 128)
add_test(NAME accuracy.cli.bad_option COMMAND delta_accuracy --res 10)
set_tests_properties(accuracy.cli.extremes PROPERTIES TIMEOUT 60 LABELS accuracy
                     PASS_REGULAR_EXPRESSION "1e\\+07 +1e\\+06 +10000 .*%")
set_tests_properties(accuracy.cli.bad_option PROPERTIES TIMEOUT 60 LABELS accuracy WILL_FAIL TRUE)
