# delta_compose on the sub-images that delta_render dumps: every scheme's picture against the
# one-node render of the same frame, byte for byte (BS refuses a rank count that is no power of
# two, with its message and status 2).
#   cmake -DRENDER=delta_render -DCOMPOSE=delta_compose -DMPIEXEC=... -DMPIFLAGS=a|b -DSCENE=teapot
#         -DNP=3 -DOUT=dir -P dump_compose.cmake
string(REPLACE "|" ";" MPIFLAGS "${MPIFLAGS}")
set(common --scene ${SCENE} --frame 10 --frames 20 --res 128)
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
execute_process(COMMAND ${RENDER} ${common} --png ${OUT}/one-%02d.png --quiet
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the one-node render failed (${rc}):\n${out}\n${err}")
endif()
execute_process(COMMAND ${MPIEXEC} ${MPIFLAGS} -np ${NP} ${RENDER} ${common} --scheme pp --dump-subimages ${OUT}/sub --quiet
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "delta_render --dump-subimages on ${NP} ranks failed (${rc}):\n${out}\n${err}")
endif()
file(SHA256 ${OUT}/one-10.png want)
# every scheme with the collect as runs of drawn pixels, two with the default, the paper's (full)
foreach(run bs pp ppb dpf dpfl dpfs dpfsl direct radixk swap23 pp:full dpfl:full)
  string(REPLACE ":" ";" run "${run}")
  list(GET run 0 scheme)
  set(collect runs)
  list(LENGTH run len)
  if(len EQUAL 2)
    list(GET run 1 collect)
  endif()
  execute_process(COMMAND ${MPIEXEC} ${MPIFLAGS} -np ${NP} ${COMPOSE} --input ${OUT}/sub --scheme ${scheme}
                          --collect ${collect} --png ${OUT}/${scheme}.png --repeat 2 --quiet
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
  math(EXPR pow2 "${NP} & (${NP} - 1)")
  if(scheme STREQUAL "bs" AND NOT pow2 EQUAL 0)
    if(NOT rc EQUAL 2 OR NOT err MATCHES "binary swap \\(bs\\) needs a power-of-two node count" OR EXISTS ${OUT}/bs.png)
      message(FATAL_ERROR "bs on ${NP} ranks: expected a refusal with status 2 (${rc}):\n${out}\n${err}")
    endif()
    continue()
  endif()
  if(NOT rc EQUAL 0 OR NOT out MATCHES "total [0-9.]+ ms per picture .*; peak memory per rank up to [0-9.]+ MiB")
    message(FATAL_ERROR "delta_compose --scheme ${scheme} on ${NP} ranks failed (${rc}) or printed no summary:\n${out}\n${err}")
  endif()
  file(SHA256 ${OUT}/${scheme}.png got)
  if(NOT got STREQUAL want)
    message(FATAL_ERROR "delta_compose --scheme ${scheme} --collect ${collect} on ${NP} ranks: the picture differs from the one-node render")
  endif()
  message(STATUS "${scheme} (collect ${collect}): identical to the one-node render")
endforeach()
