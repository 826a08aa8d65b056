# sim/: the count-based i860 cost model of the simulated Delta (docs/COST_MODEL.md). It reads the
# renderer's and the compositor's counters; the compositor reaches it only through the cost hook
# the frame driver installs (compose.h's ComposeCostHook).
add_library(delta_sim STATIC sim_cost.cpp)
target_include_directories(delta_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(delta_sim PUBLIC delta_compose delta_render_core nx)
