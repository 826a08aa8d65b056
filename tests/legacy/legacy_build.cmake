# Builds with Makefile.legacy into OUT, then renders the teapot's golden frame 10 with the
# legacy delta_render and compares it with tests/golden/teapot-10.png bit for bit.
execute_process(COMMAND ${MAKE} -f Makefile.legacy BUILD=${OUT} -j2
                WORKING_DIRECTORY ${SRC} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "make -f Makefile.legacy failed (${rc}):\n${out}\n${err}")
endif()
foreach(p delta_render delta_sortlast delta_compose imgdiff spdgen spdstat nx_pingpong nx_hostcost)
  if(NOT EXISTS ${OUT}/${p})
    message(FATAL_ERROR "Makefile.legacy did not build ${p}")
  endif()
endforeach()
execute_process(COMMAND ${OUT}/delta_render --scene teapot --res 256 --frame 10
                        --png ${OUT}/teapot-%02d.png
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "legacy delta_render failed (${rc}):\n${out}\n${err}")
endif()
execute_process(COMMAND ${IMGDIFF} ${OUT}/teapot-10.png ${SRC}/tests/golden/teapot-10.png
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "legacy picture differs from the golden:\n${out}\n${err}")
endif()
message(STATUS "${out}")
# The legacy delta_render offers the accuracy options too (the configurable renderer is linked).
execute_process(COMMAND ${OUT}/delta_render --scene tetra --res 64 --frames 2 --accurate --quiet
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "summary: 2 frames")
  message(FATAL_ERROR "legacy delta_render --accurate failed (${rc}):\n${out}\n${err}")
endif()
