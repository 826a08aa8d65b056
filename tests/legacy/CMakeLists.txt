# Makefile.legacy must keep building the same programs as CMake, giving the same pictures.
find_program(DELTA_MAKE NAMES make gmake)
if(DELTA_MAKE AND NOT DELTA_SMPI)
  add_test(NAME legacy.make_build_and_render
           COMMAND ${CMAKE_COMMAND} -DMAKE=${DELTA_MAKE} -DSRC=${PROJECT_SOURCE_DIR}
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/legacy-build -DIMGDIFF=$<TARGET_FILE:imgdiff>
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/legacy_build.cmake)
  set_tests_properties(legacy.make_build_and_render PROPERTIES TIMEOUT 900 LABELS legacy)
endif()
