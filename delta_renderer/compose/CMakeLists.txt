# compose/: the composition schemes of §4 and the gather of §5, a compositor in its own right:
# it links the pixel format and NX, nothing of the renderer, the scenes or the cost model.
add_library(delta_compose STATIC
  compose.cpp compose_fatal.cpp
  compose_bs.cpp compose_pp.cpp compose_ppb.cpp compose_dpf.cpp compose_dpfs.cpp
  region_map.cpp bbox.cpp pixel_queue.cpp sparse_buffer.cpp gather.cpp)
target_include_directories(delta_compose PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(delta_compose PUBLIC delta_pixel nx)
