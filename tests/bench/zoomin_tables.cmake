# PP: rend 0.5, 0.7 and comp 0.1, 0.3 over 2 frames -> 0.6, 0.2, total 0.8, 159,600 / 0.8 s =
# 0.1995 M triangles/s. DPFSL: 0.4, 0.6 and 0.05, 0.15 -> 0.5, 0.1, 0.6, 0.266; ratio 0.75.
set(D ${SRC}/tests/bench/data)
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${PYTHON} ${SRC}/bench/zoomin.py --renderer unused --out ${OUT}
                        --report ${D}/report-pp-2.json,${D}/report-dpfsl-2.json
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "zoomin.py failed (${rc}):\n${out}\n${err}")
endif()
foreach(expect
    "\"teapot\" scene, 159600 triangles, 2 frames"
    "PP       Rend        0.6000"
    "         Comp        0.2000"
    "         Total       0.8000"
    "         Mtri/s       0.200"
    "DPFSL    Rend        0.5000"
    "         Total       0.6000"
    "         Mtri/s       0.266"
    "DPFSL total / PP total: N=2 0.75")
  string(FIND "${out}" "${expect}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "expected '${expect}' in the table:\n${out}")
  endif()
endforeach()
file(READ ${OUT}/zoomin.csv csv)
if(NOT csv MATCHES "teapot,pp,2,1x2,group-interleave,159600,2,0.6,0.2,0.8,0.01,4000.0,0.1995")
  message(FATAL_ERROR "unexpected CSV:\n${csv}")
endif()
message(STATUS "${out}")
