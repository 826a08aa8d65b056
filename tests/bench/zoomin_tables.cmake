# The benchmark's table printer (bench/zoomin.py) on fixed reports: every figure must come out as
# computed by hand from the reports (tests/bench/data, and the ones make_reports.py writes).
set(D ${SRC}/tests/bench/data)
file(REMOVE_RECURSE ${OUT})

function(expect_all text)
  foreach(expect ${ARGN})
    string(FIND "${text}" "${expect}" at)
    if(at EQUAL -1)
      message(FATAL_ERROR "expected '${expect}' in the tables:\n${text}")
    endif()
  endforeach()
endfunction()

# 1. Tables 6/7, the rate, the DPFSL/PP ratio and the CSV.
# PP: rend 0.5, 0.7 and comp 0.1, 0.3 over 2 frames -> 0.6, 0.2, total 0.8, 159,600 / 0.8 s =
# 0.1995 M triangles/s. DPFSL: 0.4, 0.6 and 0.05, 0.15 -> 0.5, 0.1, 0.6, 0.266; ratio 0.75.
execute_process(COMMAND ${PYTHON} ${SRC}/bench/zoomin.py --renderer unused --out ${OUT}/a
                        --report ${D}/report-pp-2.json,${D}/report-dpfsl-2.json
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "zoomin.py failed (${rc}):\n${out}\n${err}")
endif()
expect_all("${out}"
    "\"teapot\" scene, 159600 triangles, 2 frames"
    "PP       Rend        0.6000"
    "         Comp        0.2000"
    "         Total       0.8000"
    "         Mtri/s       0.200"
    "DPFSL    Rend        0.5000"
    "         Total       0.6000"
    "         Mtri/s       0.266"
    "DPFSL total / PP total: N=2 0.75")
file(READ ${OUT}/a/zoomin.csv csv)
if(NOT csv MATCHES "report,teapot,pp,2,1x2,group-interleave,159600,2,0.6,0.2,0.8,0.01,4000.0,0.1995")
  message(FATAL_ERROR "unexpected CSV:\n${csv}")
endif()

# 2. Tables 1, 4, 5, 8, 9, 10 on the reports of make_reports.py (times chosen there).
execute_process(COMMAND ${PYTHON} ${SRC}/tests/bench/make_reports.py ${OUT}/fixed
                RESULT_VARIABLE rc OUTPUT_VARIABLE list OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "make_reports.py failed")
endif()
execute_process(COMMAND ${PYTHON} ${SRC}/bench/zoomin.py --renderer unused --out ${OUT}/b --report ${list}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "zoomin.py failed (${rc}):\n${out}\n${err}")
endif()
# Table 1: BS comp 0.5; PP comp (0.2 teapot + 0.4 tetra) / 2 = 0.3; equation (1) on 2 x 2 at
# 512 x 512 with alpha 157 us, beta 0.21 us/B, gamma 0.58 us: (157e-6 + 8 * 131072 * 0.21e-6 +
# 131072 * 0.58e-6) + (157e-6 + 8 * 65536 * 0.21e-6 + 65536 * 0.58e-6) = 0.44465 s.
# Table 4 (the paper's gain, (T_old - T_new) / T_old): DPF 1.0 -> DPFS 0.8 is +20%; DPFL 0.9 ->
# DPFSL 0.6 is +33.3%. Table 5: 159600 / 0.9 s =
# 0.177, / 0.6 s = 0.266. Table 8: 4 * 0.6 / 0.4 = 6.0 on 8 nodes, 75%. Table 9: 262144 / 1.0 s
# and / 0.8 s. Table 10 at 4 nodes: the median of 0.01 .. 0.07 over the 8 group-interleaved runs.
expect_all("${out}"
    "     4     2x2     0.5000     0.3000     0.4446"
    "     4    1.0000    0.8000   +20.0%    0.9000    0.6000   +33.3%"
    "teapot          4      0.177      0.266    +33.3%"
    "teapot        4.0 / 100%     6.0 / 75%"
    "     4       0.262       0.328"
    "     4     2x2     0.0350     0.0100     0.0700      8")
foreach(f tables.txt zoomin.json zoomin.csv)
  if(NOT EXISTS ${OUT}/b/${f})
    message(FATAL_ERROR "zoomin.py wrote no ${f}")
  endif()
endforeach()

# 2b. docs/RESULTS.md's generator on the same tables: BS (0.5 s) slower than PP (0.3 s), group
# interleaving faster than interleaving (0.328 against 0.262), DPFSL's efficiency 75% at 8 nodes.
execute_process(COMMAND ${PYTHON} ${SRC}/bench/results_md.py --delta ${OUT}/b --out ${OUT}/RESULTS.md
                        --notes ${OUT}/none.json --preamble ${OUT}/none.md
                RESULT_VARIABLE rc OUTPUT_VARIABLE rout ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "results_md.py failed (${rc}):\n${rout}\n${err}")
endif()
file(READ ${OUT}/RESULTS.md md)
expect_all("${md}"
    "| `bs_slower_than_pp` | BS slower at 1 of 1 node counts | **reproduced** |"
    "| `gi_better_than_i_ppb` | GI faster in 1 of 1 cells | **reproduced** |"
    "| `dpfsl_efficiency_first` | 75 to 75 | **not reproduced** |"
    "Table 9. The rendering rate")

# 3. Bad arguments: a clear message and a non-zero exit.
execute_process(COMMAND ${PYTHON} ${SRC}/bench/zoomin.py --schemes pp,xyz --report x
                RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
if(rc EQUAL 0 OR NOT err MATCHES "unknown scheme 'xyz'")
  message(FATAL_ERROR "--schemes pp,xyz: expected a refusal, got ${rc}: ${err}")
endif()
message(STATUS "${out}")
