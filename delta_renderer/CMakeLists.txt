# delta_renderer: the one-node rendering pipeline (render.cmake, issue 4) and the sort-last
# parts on N nodes: distribution, composition schemes, gather (compose.cmake, issue 5).
include(${CMAKE_CURRENT_SOURCE_DIR}/render.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/compose.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/accuracy.cmake OPTIONAL)
