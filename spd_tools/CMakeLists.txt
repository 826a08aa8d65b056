# spd_tools: scene generators and file formats (issue 3). Plain C++, no MPI, so the spd
# library also compiles in the SMPI build (smpicxx).
add_library(spd STATIC
  scene.cpp
  spd_util.cpp
  tri_format.cpp
  nff_read.cpp
  nff_write.cpp
  tessellate.cpp
  spd_generators.cpp
  scene_load.cpp)
target_include_directories(spd PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(spd PUBLIC m)
