# compose.cmake (issue 5): sort-last on N nodes -- the data distribution (§3.1), the seven
# composition schemes (§4), the gather (§5) and the N-node frame driver, as the static library
# delta_compose. Included from delta_renderer/CMakeLists.txt.
set(DELTA_COMPOSE_DIR ${CMAKE_CURRENT_LIST_DIR})

add_library(delta_compose STATIC
  ${DELTA_COMPOSE_DIR}/compose.cpp
  ${DELTA_COMPOSE_DIR}/region_map.cpp
  ${DELTA_COMPOSE_DIR}/bbox.cpp
  ${DELTA_COMPOSE_DIR}/pixel_queue.cpp
  ${DELTA_COMPOSE_DIR}/sparse_buffer.cpp
  ${DELTA_COMPOSE_DIR}/compose_bs.cpp
  ${DELTA_COMPOSE_DIR}/compose_pp.cpp
  ${DELTA_COMPOSE_DIR}/compose_ppb.cpp
  ${DELTA_COMPOSE_DIR}/compose_dpf.cpp
  ${DELTA_COMPOSE_DIR}/compose_dpfs.cpp
  ${DELTA_COMPOSE_DIR}/gather.cpp
  ${DELTA_COMPOSE_DIR}/distribute.cpp
  ${DELTA_COMPOSE_DIR}/sim_cost.cpp)
target_include_directories(delta_compose PUBLIC ${DELTA_COMPOSE_DIR})
target_link_libraries(delta_compose PUBLIC nx spd)

# Synthetic sub-images for the composition tests and the benchmark.
add_library(compose_synth STATIC ${PROJECT_SOURCE_DIR}/tests/compose/synth.cpp)
target_link_libraries(compose_synth PUBLIC delta_compose)
target_include_directories(compose_synth PUBLIC ${PROJECT_SOURCE_DIR}/tests/compose)

if(NOT DELTA_SMPI)
  # prints figures, never fails on speed
  add_executable(compose_bench ${PROJECT_SOURCE_DIR}/bench/compose_bench.cpp)
  target_link_libraries(compose_bench PRIVATE compose_synth)
endif()

# The N-node driver needs the renderer (render.cmake's delta_render_core).
if(TARGET delta_render_core)
  add_library(delta_sortlast_core STATIC ${DELTA_COMPOSE_DIR}/sortlast.cpp)
  target_link_libraries(delta_sortlast_core PUBLIC delta_compose delta_render_core nx spd)
  add_executable(delta_sortlast${DELTA_SUFFIX} ${DELTA_COMPOSE_DIR}/sortlast_main.cpp)
  target_link_libraries(delta_sortlast${DELTA_SUFFIX} PRIVATE delta_sortlast_core)
  # delta_render (render.cmake's main.cpp) runs the same driver given a sort-last option
  if(TARGET delta_render${DELTA_SUFFIX})
    target_link_libraries(delta_render${DELTA_SUFFIX} PRIVATE delta_sortlast_core)
  endif()
endif()

if(DELTA_SMPI AND NOT DELTA_BUILD_TESTS)
  # the SMPI twins of the composition's multi-rank test programs, run by the default build
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/compose ${PROJECT_BINARY_DIR}/tests/compose)
endif()
