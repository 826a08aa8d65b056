# Issue 16, item 10: NFF spheres amplify memory about 920x (some 10 bytes of 's' become 192
# triangles of 60 bytes). A 10 MB file of a million spheres asked for about 11 GB and went to the
# OOM killer; it must be refused before anything is tessellated, with the numbers. Run under an
# address-space limit of 8 GB, so that a regression fails here with "out of memory" instead of
# taking the machine's memory.
#   cmake -DSPDSTAT=... -DRENDER=... -DOUT=dir -P nff_amplification.cmake
cmake_policy(SET CMP0054 NEW) # "RENDER" below is a word, not the variable
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
string(REPEAT "s 0 0 0 1\n" 1000 block)
string(REPEAT "${block}" 1000 spheres)
file(WRITE ${OUT}/spheres.nff "v\nfrom 0 0 5\nat 0 0 0\nup 0 1 0\nangle 45\nhither 1\nresolution 64 64\nl 1 1 1\n${spheres}")
foreach(prog SPDSTAT RENDER)
  set(args ${OUT}/spheres.nff)
  if(prog STREQUAL "RENDER")
    set(args --scene ${OUT}/spheres.nff --frames 1 --res 64)
  endif()
  string(REPLACE ";" " " argline "${args}")
  execute_process(COMMAND sh -c "ulimit -v 8000000; exec '${${prog}}' ${argline}"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
  if(rc EQUAL 0 OR NOT err MATCHES "spheres.nff: 1000000 spheres and 0 cones tessellate to 192000000 triangles \\([0-9.]+ GiB\\), more than this machine holds for a scene: at most [0-9]+ triangles")
    message(FATAL_ERROR "${prog}: expected the file refused with its numbers (status ${rc}):\n${out}\n${err}")
  endif()
  message(STATUS "${prog}: ${err}")
endforeach()
