# One folder of tests per component; each is owned with its component.
foreach(part arch nx spd render compose bench hardening legacy accuracy)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
