# DeltaComposeConfig.cmake: find_package(DeltaCompose) after `cmake --install` of delta-sortlast.
# Gives DeltaCompose::delta_compose, the composition schemes as a library (delta_compose.h), with
# the NX layer and MPI it needs.
include(CMakeFindDependencyMacro)
find_dependency(MPI COMPONENTS C)
include(${CMAKE_CURRENT_LIST_DIR}/DeltaComposeTargets.cmake)
