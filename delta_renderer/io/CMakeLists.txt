# io/: files out and in: PNG pictures, the per-frame view as JSON, and the temporary-then-rename
# rule every output follows.
add_library(delta_io STATIC image_io.cpp view_json.cpp subimage_file.cpp json_text.cpp)
target_include_directories(delta_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(delta_io PUBLIC delta_render_core PNG::PNG)
