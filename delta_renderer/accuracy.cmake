# accuracy.cmake: speed against accuracy (issue 7, docs/ACCURACY.md): the accurate reference
# render and the switchable trades (library delta_accuracy_core), the program delta_accuracy.
add_library(delta_accuracy_core STATIC
  ${CMAKE_CURRENT_LIST_DIR}/accuracy_render.cpp
  ${CMAKE_CURRENT_LIST_DIR}/accuracy_extremes.cpp)
target_include_directories(delta_accuracy_core PUBLIC ${CMAKE_CURRENT_LIST_DIR} ${GLM_INCLUDE_DIR})
target_link_libraries(delta_accuracy_core PUBLIC delta_render_core spd m)
# IEEE semantics kept (no -ffast-math): the trades' errors are measured to the last bit.
target_compile_options(delta_accuracy_core PRIVATE -fno-math-errno)

if(NOT DELTA_SMPI)
  add_executable(delta_accuracy ${CMAKE_CURRENT_LIST_DIR}/accuracy_main.cpp)
  target_link_libraries(delta_accuracy PRIVATE delta_accuracy_core spd)
endif()
