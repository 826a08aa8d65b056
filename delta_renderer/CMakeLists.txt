# delta_renderer: one library per folder, linked in the direction of the includes
# (docs/ARCHITECTURE.md). Each library's include folders are its own and those of what it links,
# so a header included the wrong way (compose/ including a renderer header, say) fails to build.
#
#   pixel/     delta_pixel         the 8-byte pixel and its wire layouts (header only)
#   compose/   delta_compose       §4's schemes, their mechanics, the gather: pixel + nx only
#   render/    delta_render_core   §3.2's one-node pipeline; delta_accuracy_core, its trades
#   io/        delta_io            PNG, the view JSON, output files
#   sim/       delta_sim           the simulated Delta's i860 cost model
#   sortlast/  delta_sortlast_core §3.1's distribution, the N-node frame driver, the options
#   programs/  delta_render, delta_sortlast, delta_compose, delta_accuracy, imgdiff (built into this folder)
add_subdirectory(pixel)
add_subdirectory(compose)
add_subdirectory(render)
add_subdirectory(io)
add_subdirectory(sim)
add_subdirectory(sortlast)

set(PROGRAMS_DIR ${CMAKE_CURRENT_SOURCE_DIR}/programs)

# delta_render: one node, or the sort-last driver given N nodes or a sort-last option; with the
# accuracy options' configurable renderer (Makefile.legacy builds the same)
add_executable(delta_render${DELTA_SUFFIX} ${PROGRAMS_DIR}/main.cpp)
target_link_libraries(delta_render${DELTA_SUFFIX} PRIVATE delta_sortlast_core delta_accuracy_core)
target_compile_definitions(delta_render${DELTA_SUFFIX} PRIVATE DELTA_CONFIGURABLE_RENDERER=1)
if(DELTA_SMPI)
  target_compile_definitions(delta_render${DELTA_SUFFIX} PRIVATE DELTA_RENDER_SMPI=1)
endif()

add_executable(delta_sortlast${DELTA_SUFFIX} ${PROGRAMS_DIR}/sortlast_main.cpp)
target_link_libraries(delta_sortlast${DELTA_SUFFIX} PRIVATE delta_sortlast_core)

# delta_compose: the compositor on sub-image files (the library delta_compose, compose/delta_compose.h)
add_executable(delta_compose_program${DELTA_SUFFIX} ${PROGRAMS_DIR}/compose_main.cpp)
set_target_properties(delta_compose_program${DELTA_SUFFIX} PROPERTIES OUTPUT_NAME delta_compose${DELTA_SUFFIX})
target_link_libraries(delta_compose_program${DELTA_SUFFIX} PRIVATE delta_compose delta_io)

if(NOT DELTA_SMPI)
  add_executable(imgdiff ${PROGRAMS_DIR}/imgdiff.cpp)
  target_link_libraries(imgdiff PRIVATE delta_io)
  add_executable(delta_accuracy ${PROGRAMS_DIR}/accuracy_main.cpp)
  target_link_libraries(delta_accuracy PRIVATE delta_accuracy_core spd)
  # benchmarks: they print figures and never fail on speed
  add_executable(render_bench ${PROJECT_SOURCE_DIR}/bench/render_bench.cpp)
  target_link_libraries(render_bench PRIVATE delta_render_core spd)
  add_executable(compose_bench ${PROJECT_SOURCE_DIR}/bench/compose_bench.cpp)
  target_link_libraries(compose_bench PRIVATE compose_synth)
  add_executable(keys_bench ${PROJECT_SOURCE_DIR}/bench/keys_bench.cpp)
  target_link_libraries(keys_bench PRIVATE delta_compose)
endif()

# Synthetic sub-images for the composition tests and the benchmark: the compositor alone.
add_library(compose_synth STATIC ${PROJECT_SOURCE_DIR}/tests/compose/synth.cpp)
target_link_libraries(compose_synth PUBLIC delta_compose)
target_include_directories(compose_synth PUBLIC ${PROJECT_SOURCE_DIR}/tests/compose)

if(DELTA_SMPI AND NOT DELTA_BUILD_TESTS)
  # the SMPI twins of the composition's multi-rank test programs, run by the default build
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/compose ${PROJECT_BINARY_DIR}/tests/compose)
endif()
