# render/: the one-node pipeline of §3.2 (delta_render_core) and the accurate reference render
# with its switchable trades (delta_accuracy_core, docs/ACCURACY.md).
add_library(delta_render_core STATIC
  zbuffer.cpp frame_setup.cpp render_loop.cpp clip.cpp render_stats.cpp image_resolve.cpp)
target_include_directories(delta_render_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${GLM_INCLUDE_DIR})
target_link_libraries(delta_render_core PUBLIC delta_pixel spd m)
# No errno from math functions, so lrintf and sqrtf become single instructions. This changes no
# result (unlike -ffast-math, which the bit-exact goldens forbid).
target_compile_options(delta_render_core PRIVATE -fno-math-errno)
# The rendering loop at -O3 (unrolled vertex loops); IEEE semantics are kept, so the pictures are
# the same bits as at -O2.
set_source_files_properties(render_loop.cpp PROPERTIES COMPILE_OPTIONS -O3)

add_library(delta_accuracy_core STATIC accuracy_render.cpp accuracy_extremes.cpp)
target_link_libraries(delta_accuracy_core PUBLIC delta_render_core spd m)
# IEEE semantics kept (no -ffast-math): the trades' errors are measured to the last bit.
target_compile_options(delta_accuracy_core PRIVATE -fno-math-errno)
