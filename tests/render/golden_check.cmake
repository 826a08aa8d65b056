# A golden picture (cmake -P): render one frame and compare it bit for bit with the golden PNG.
#   -DRENDER=delta_render -DIMGDIFF=imgdiff -DSCENE=s -DRES=n -DFRAME=k -DGOLDEN=file.png -DOUT=file.png
#   [-DRUNNER=smpirun|-np|1|...]  a launcher before RENDER (words separated by '|')
cmake_minimum_required(VERSION 3.16)
file(REMOVE ${OUT})
string(REPLACE "|" ";" RUNNER "${RUNNER}")
execute_process(COMMAND ${RUNNER} ${RENDER} --scene ${SCENE} --res ${RES} --frames 20 --frame ${FRAME} --png ${OUT} --quiet
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "delta_render failed (${rc}): ${err}")
endif()
execute_process(COMMAND ${IMGDIFF} ${GOLDEN} ${OUT} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${SCENE} frame ${FRAME} at ${RES} differs from ${GOLDEN} (the new picture is ${OUT};"
                      " regenerate goldens only on purpose: tests/golden/regenerate.sh)")
endif()
file(REMOVE ${OUT})
