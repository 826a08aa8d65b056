# compose.cmake (issue 5): sort-last on N nodes -- the data distribution (§3.1), the seven
# composition schemes (§4), the gather (§5) and the N-node frame driver, as the static library
# delta_compose. Included from delta_renderer/CMakeLists.txt.
set(DELTA_COMPOSE_DIR ${CMAKE_CURRENT_LIST_DIR})

add_library(delta_compose STATIC
  ${DELTA_COMPOSE_DIR}/compose.cpp
  ${DELTA_COMPOSE_DIR}/region_map.cpp
  ${DELTA_COMPOSE_DIR}/bbox.cpp
  ${DELTA_COMPOSE_DIR}/pixel_queue.cpp
  ${DELTA_COMPOSE_DIR}/compose_bs.cpp
  ${DELTA_COMPOSE_DIR}/compose_pp.cpp
  ${DELTA_COMPOSE_DIR}/compose_ppb.cpp
  ${DELTA_COMPOSE_DIR}/compose_dpf.cpp
  ${DELTA_COMPOSE_DIR}/compose_dpfs.cpp
  ${DELTA_COMPOSE_DIR}/gather.cpp
  ${DELTA_COMPOSE_DIR}/distribute.cpp)
target_include_directories(delta_compose PUBLIC ${DELTA_COMPOSE_DIR})
target_link_libraries(delta_compose PUBLIC nx spd)
