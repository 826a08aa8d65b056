# compose/: the composition schemes of §4 and the gather of §5, a compositor in its own right:
# it links the pixel format and NX, nothing of the renderer, the scenes or the cost model.
add_library(delta_compose STATIC
  compose.cpp compose_frame.cpp compose_fatal.cpp compositor.cpp
  compose_bs.cpp compose_pp.cpp compose_ppb.cpp compose_dpf.cpp compose_dpfs.cpp compose_direct.cpp span_image.cpp
  compose_radixk.cpp compose_swap23.cpp span_exchange.cpp direct_buffers.cpp
  region_map.cpp bbox.cpp pixel_queue.cpp sparse_buffer.cpp gather.cpp)
target_include_directories(delta_compose PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                                                $<INSTALL_INTERFACE:include/delta_compose>)
target_link_libraries(delta_compose PUBLIC delta_pixel nx)
# C-like C++ as the NX layer: no exceptions or RTTI, so a C program links it without the C++ runtime
target_compile_options(delta_compose PRIVATE -fno-exceptions -fno-rtti)

# `cmake --install` puts the compositor where other projects find it: find_package(DeltaCompose)
# gives DeltaCompose::delta_compose (docs/COMPOSITION.md, "Composing another renderer's images").
# The Open MPI build only: the SMPI twins are for the simulated Delta.
if(NOT DELTA_SMPI)
  include(GNUInstallDirs)
  install(TARGETS delta_compose delta_pixel nx EXPORT DeltaComposeTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(FILES delta_compose.h compose.h compose_fatal.h compose_msg_types.h pixel_queue.h region_map.h
                bbox.h gather.h ${PROJECT_SOURCE_DIR}/delta_renderer/pixel/pixel.h
                ${PROJECT_SOURCE_DIR}/nx_shim/nx.h ${PROJECT_SOURCE_DIR}/nx_shim/cube.h
                ${PROJECT_SOURCE_DIR}/nx_shim/mesh.h ${PROJECT_SOURCE_DIR}/nx_shim/logical_mesh.h
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/delta_compose)
  install(EXPORT DeltaComposeTargets NAMESPACE DeltaCompose::
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/DeltaCompose)
  install(FILES ${PROJECT_SOURCE_DIR}/cmake/DeltaComposeConfig.cmake
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/DeltaCompose)
endif()
