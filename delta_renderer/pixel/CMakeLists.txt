# pixel/: the 8-byte pixel of §4.3 and its wire layouts, shared by whatever writes pixels (the
# renderer) and whatever merges them (the compositor). Header only.
add_library(delta_pixel INTERFACE)
target_include_directories(delta_pixel INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                                              $<INSTALL_INTERFACE:include/delta_compose>)
