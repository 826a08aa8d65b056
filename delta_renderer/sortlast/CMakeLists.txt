# sortlast/: the sort-last renderer on N nodes: §3.1's distribution, the frame driver (render,
# compose, gather, time, report) and the programs' command line.
add_library(delta_sortlast_core STATIC
  options.cpp sortlast_options.cpp distribute.cpp sortlast.cpp sortlast_report.cpp)
target_include_directories(delta_sortlast_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(delta_sortlast_core PUBLIC delta_compose delta_sim delta_render_core delta_io spd nx)
