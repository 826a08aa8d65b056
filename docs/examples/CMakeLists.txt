# A program of another project that composes its own images with delta-sortlast's compositor,
# found after `cmake --install` (docs/COMPOSITION.md, "Composing another renderer's images").
cmake_minimum_required(VERSION 3.16)
project(compose_example C)
find_package(DeltaCompose REQUIRED)
add_executable(compose_example compose_example.c)
target_link_libraries(compose_example PRIVATE DeltaCompose::delta_compose)
