# spd_tools: scene generators and file formats (issue 3). Plain C++, no MPI, so the spd
# library also compiles in the SMPI build (smpicxx).
add_library(spd STATIC
  scene.cpp
  spd_util.cpp
  safe_output.cpp
  tri_format.cpp
  nff_read.cpp
  nff_write.cpp
  tessellate.cpp
  spd_emit.cpp
  gen_tetra.cpp
  gen_mountain.cpp
  gen_tree.cpp
  gen_lattice.cpp
  gen_teapot.cpp
  spd_generators.cpp
  scene_load.cpp)
target_include_directories(spd PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(spd PUBLIC m)

set(SPD_TEAPOT_TXT ${PROJECT_SOURCE_DIR}/tests/data/teapot_patches.txt)
set(SPD_TEAPOT_CPP ${CMAKE_CURRENT_BINARY_DIR}/teapot_data.cpp)
add_custom_command(OUTPUT ${SPD_TEAPOT_CPP}
  COMMAND ${CMAKE_COMMAND} -DIN=${SPD_TEAPOT_TXT} -DOUT=${SPD_TEAPOT_CPP}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_teapot.cmake
  DEPENDS ${SPD_TEAPOT_TXT} ${CMAKE_CURRENT_SOURCE_DIR}/embed_teapot.cmake
  COMMENT "Embedding the teapot's control points")
target_sources(spd PRIVATE ${SPD_TEAPOT_CPP})

# Plain (non-MPI) tools; not needed in the SMPI sub-build.
if(NOT DELTA_SMPI)
  add_executable(spdgen spdgen.cpp)
  target_link_libraries(spdgen PRIVATE spd)
  add_executable(spdstat spdstat.cpp)
  target_link_libraries(spdstat PRIVATE spd)
endif()

# The benchmark (bench/spd_bench.cpp): generation time and peak memory per scene.
if(NOT DELTA_SMPI AND EXISTS ${PROJECT_SOURCE_DIR}/bench/spd_bench.cpp)
  add_executable(spd_bench ${PROJECT_SOURCE_DIR}/bench/spd_bench.cpp)
  target_link_libraries(spd_bench PRIVATE spd)
endif()
