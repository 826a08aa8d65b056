# tests/arch: the layout's rules (docs/ARCHITECTURE.md).
add_test(NAME arch.include_direction
         COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/include_direction.cmake)
