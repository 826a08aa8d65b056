# Issue 16, items 9 and 11: a vertex near the float range, control bytes from a scene, and the
# file named in the messages about a scene's content.
#   cmake -DRENDER=... -DSPDGEN=... -DSPDSTAT=... -DMPIEXEC=... -DMPIFLAGS=a|b -DPYTHON=... -DOUT=dir -P ...
string(REPLACE "|" ";" MPIFLAGS "${MPIFLAGS}")
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
function(expect name want_rc regex)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
  if(NOT rc STREQUAL "${want_rc}" OR NOT "${out}${err}" MATCHES "${regex}")
    message(FATAL_ERROR "${name}: expected status ${want_rc} and '${regex}', got ${rc}:\n${out}\n${err}")
  endif()
  set(last_out "${out}" PARENT_SCOPE)
  set(last_err "${err}" PARENT_SCOPE)
  message(STATUS "${name}: ${rc}")
endfunction()
execute_process(COMMAND ${SPDGEN} tetra -s 2 -f nff -o ${OUT}/tetra.nff RESULT_VARIABLE rc)
file(READ ${OUT}/tetra.nff tetra)

# item 9: one vertex at 1e38 made the projection overflow: a blank picture, exit 0, and -inf in
# --view-json. Now refused, naming the vertex; no picture, no JSON.
file(WRITE ${OUT}/far.nff "${tetra}p 3\n1e38 0 0\n0 1 0\n0 0 1\n")
expect(far_vertex 1 "far.nff: scene 'far': frame 1's view does not fit in float .* the furthest point: triangle [0-9]+, vertex 1, at \\(1e\\+38, 0, 0\\)"
       ${RENDER} --scene ${OUT}/far.nff --frames 2 --png ${OUT}/far-%02d.png --view-json ${OUT}/far.json --quiet)
if(EXISTS ${OUT}/far-01.png OR EXISTS ${OUT}/far.json)
  message(FATAL_ERROR "far_vertex: an output was written")
endif()
expect(far_vertex_np2 1 "far.nff: scene 'far': frame 1's view does not fit in float"
       ${MPIEXEC} ${MPIFLAGS} -np 2 ${RENDER} --scene ${OUT}/far.nff --frames 2 --quiet)
# a vertex at 1e30 still fits: drawn, and every JSON parses (the report's and the view's)
file(WRITE ${OUT}/big.nff "${tetra}p 3\n1e30 0 0\n0 1 0\n0 0 1\n")
expect(big_vertex 0 "summary: 2 frames" ${RENDER} --scene ${OUT}/big.nff --frames 2 --view-json ${OUT}/big.json --quiet)
expect(big_vertex_np2 0 "summary: 2 frames" ${MPIEXEC} ${MPIFLAGS} -np 2 ${RENDER} --scene ${OUT}/big.nff --frames 2
       --report ${OUT}/big-report.json --quiet)
foreach(j big.json big-report.json)
  execute_process(COMMAND ${PYTHON} -c "import json,sys; json.load(open(sys.argv[1]))" ${OUT}/${j} RESULT_VARIABLE rc ERROR_VARIABLE e)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${j} does not parse as JSON: ${e}")
  endif()
endforeach()

# item 11: the file is named in the messages about what a scene holds (its own name is only the
# file's base name)
file(WRITE ${OUT}/nolight.nff "v\nfrom 0 0 5\nat 0 0 0\nup 0 1 0\nangle 45\nhither 1\nresolution 64 64\np 3\n0 0 0\n1 0 0\n0 1 0\n")
expect(no_light 1 "delta_render: .*nolight.nff: scene 'nolight' has no light" ${RENDER} --scene ${OUT}/nolight.nff --frames 1)
expect(no_light_np2 1 "delta_render: .*nolight.nff: scene 'nolight' has no light"
       ${MPIEXEC} ${MPIFLAGS} -np 2 ${RENDER} --scene ${OUT}/nolight.nff --frames 1)
file(WRITE ${OUT}/empty.nff "v\nfrom 0 0 5\nat 0 0 0\nup 0 1 0\nangle 45\nhither 1\nresolution 64 64\nl 1 1 1\n")
expect(no_triangles 1 "delta_render: .*empty.nff: scene 'empty': no triangles" ${RENDER} --scene ${OUT}/empty.nff --frames 1)

# item 11: control bytes from a scene never reach the terminal raw: an ESC sequence in a .tri
# file's scene name (stdout's header line) and in a word of an NFF file (the error message)
execute_process(COMMAND ${SPDGEN} tetra -s 2 -o ${OUT}/esc.tri)
execute_process(COMMAND ${PYTHON} -c "import sys; f=open(sys.argv[1],'r+b'); f.seek(24); f.write(b'x\\x1b[2Jy\\x07'); f.close()" ${OUT}/esc.tri)
string(ASCII 27 ESC)
expect(control_name 0 "scene x\\\\x1b\\[2Jy\\\\x07: " ${RENDER} --scene ${OUT}/esc.tri --frames 1)
expect(control_name_np2 0 "sort-last: scene x\\\\x1b\\[2Jy\\\\x07, " ${MPIEXEC} ${MPIFLAGS} -np 2 ${RENDER} --scene ${OUT}/esc.tri --frames 1)
file(WRITE ${OUT}/esc.nff "${tetra}p 3\n0 0 0\n1 0 0\nz${ESC}]0;owned\n")
expect(control_word 1 "expected a number, got 'z\\\\x1b\\]0;owned'" ${SPDSTAT} ${OUT}/esc.nff)
expect(control_word_render 1 "expected a number, got 'z\\\\x1b\\]0;owned'" ${RENDER} --scene ${OUT}/esc.nff --frames 1)
foreach(text "${last_out}${last_err}")
  string(FIND "${text}" "${ESC}" at)
  if(NOT at EQUAL -1)
    message(FATAL_ERROR "a raw ESC byte reached the output:\n${text}")
  endif()
endforeach()
