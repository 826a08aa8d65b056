# Bad input to a multi-node job (issue 8 item 1; docs/BAD_INPUT.md, "Multi-node jobs"): the
# renderer's message printed once (by node 0), the whole job ends with the stated status within
# seconds, no --png or --report output left. Included from tests/hardening/CMakeLists.txt.
# Each test is one mpirun of 2 to 6 ranks (about 1 s each on 2 cores) or one smpirun of 16 to 64
# simulated nodes (about 2 s each).
set(HARD_JOB ${CMAKE_CURRENT_LIST_DIR}/job_fail.cmake)

# DIRECT: the program alone (one process, no launcher).
# hard_job(NAME n NP k [SMPI|DIRECT] EXIT e REGEX re [ONCE re] [FORBID re] [MAX_SECONDS s]
#          [ABSENT files...] [ENVIRONMENT N=V...] COMMAND prog args...)
function(hard_job)
  cmake_parse_arguments(J "SMPI;DIRECT" "NAME;NP;EXIT;REGEX;ONCE;FORBID;MAX_SECONDS" "ABSENT;ENVIRONMENT;COMMAND" ${ARGN})
  if(NOT J_MAX_SECONDS)
    set(J_MAX_SECONDS 30)
  endif()
  if(J_DIRECT)
    set(launch "")
    set(labels "hardening")
  elseif(J_SMPI)
    if(NOT DELTA_SMPIRUN_DELTA OR NOT DELTA_HAVE_SMPI)
      return()
    endif()
    set(launch ${DELTA_SMPIRUN_DELTA} -np ${J_NP})
    set(labels "hardening;smpi")
  else()
    if(NOT DELTA_MPIEXEC)
      return()
    endif()
    set(launch ${DELTA_MPIEXEC} ${DELTA_MPIRUN_FLAGS} -np ${J_NP})
    set(labels "hardening;mpi")
  endif()
  if(DELTA_SANITIZE)
    math(EXPR J_MAX_SECONDS "${J_MAX_SECONDS} * 3") # as delta_add_mpi_test: ASan is 2-4x slower
  endif()
  string(REPLACE ";" "|" cmd "${launch};${J_COMMAND}")
  string(REGEX REPLACE "^\\|" "" cmd "${cmd}")
  string(REPLACE ";" "|" absent "${J_ABSENT}")
  string(REPLACE ";" "|" environment "${J_ENVIRONMENT}")
  add_test(NAME hardening.${J_NAME}
           COMMAND ${CMAKE_COMMAND} "-DCMD=${cmd}" -DEXIT=${J_EXIT} "-DREGEX=${J_REGEX}" "-DONCE=${J_ONCE}"
                   "-DFORBID=${J_FORBID}" -DMAX_SECONDS=${J_MAX_SECONDS} "-DABSENT=${absent}"
                   "-DENVIRONMENT=${environment}" -P ${HARD_JOB})
  math(EXPR ctest_timeout "${J_MAX_SECONDS} + 60")
  set_tests_properties(hardening.${J_NAME} PROPERTIES TIMEOUT ${ctest_timeout} LABELS "${labels}"
                       PROCESSORS 2)
endfunction()

if(NOT TARGET delta_sortlast OR NOT TARGET delta_render)
  return()
endif()
set(SL $<TARGET_FILE:delta_sortlast>)
set(DR $<TARGET_FILE:delta_render>)
set(JOB_TMP ${CMAKE_CURRENT_BINARY_DIR}/tmp_jobs)
file(MAKE_DIRECTORY ${JOB_TMP})
# small and quick: teapot at size factor 2 (240 triangles), 64 x 64, one or two frames
set(SMALL --size-factor 2 --res 64 --frames 2)

# a bad scene file: node 0 alone reads it (§3.1), so node 0 alone can say what is wrong
hard_job(NAME job.bad_tri_nan NP 3 EXIT 1 ONCE "record 2 has a NaN coordinate"
         REGEX "delta_sortlast: .*/nan.tri: byte 428: record 2 has a NaN coordinate"
         ABSENT ${JOB_TMP}/nan-1.png ${JOB_TMP}/nan-2.png ${JOB_TMP}/nan.json
         COMMAND ${SL} --scene ${HARD_DATA}/nan.tri --scheme pp ${SMALL} --png ${JOB_TMP}/nan-%d.png
                 --report ${JOB_TMP}/nan.json)
hard_job(NAME job.bad_tri_truncated NP 4 EXIT 1 ONCE "triangle count 4 needs a file of 508 bytes"
         REGEX "delta_render: .*/truncated.tri: byte 16: triangle count 4 needs a file of 508 bytes, but it has 488"
         ABSENT ${JOB_TMP}/trunc.png ${JOB_TMP}/trunc.json
         COMMAND ${DR} --scene ${HARD_DATA}/truncated.tri --scheme dpf --res 64 --frame 1 --frames 2
                 --png ${JOB_TMP}/trunc.png --report ${JOB_TMP}/trunc.json)
hard_job(NAME job.bad_tri_empty NP 2 EXIT 1 ONCE "no triangles"
         REGEX "delta_sortlast: [^ ]*/no_triangles.tri: scene 'tetra': no triangles, or a bounding box that is not finite"
         ABSENT ${JOB_TMP}/empty.json
         COMMAND ${SL} --scene ${HARD_DATA}/no_triangles.tri --scheme dpfsl ${SMALL} --report ${JOB_TMP}/empty.json)
hard_job(NAME job.bad_nff_syntax NP 2 EXIT 1 ONCE "expected a number"
         REGEX "delta_render: .*/syntax.nff:11: 'p': expected a number, got 'zero'"
         ABSENT ${JOB_TMP}/syntax.json
         COMMAND ${DR} --scene ${HARD_DATA}/syntax.nff --scheme dpfs ${SMALL} --report ${JOB_TMP}/syntax.json)
hard_job(NAME job.bad_nff_nan NP 3 EXIT 1 ONCE "is not finite"
         REGEX "delta_sortlast: .*/nan_vertex.nff:11: 'p': value 'nan' is not finite"
         ABSENT ${JOB_TMP}/nffnan-1.png ${JOB_TMP}/nffnan-2.png
         COMMAND ${SL} --scene ${HARD_DATA}/nan_vertex.nff --scheme ppb ${SMALL} --png ${JOB_TMP}/nffnan-%d.png)
hard_job(NAME job.missing_scene NP 2 EXIT 1 ONCE "cannot open"
         REGEX "delta_sortlast: .*/no_such_scene.tri: cannot open: No such file or directory"
         COMMAND ${SL} --scene ${JOB_TMP}/no_such_scene.tri --scheme dpfl ${SMALL})

# a scheme that cannot serve the node count, a mesh that does not fit: refused before anything is read
hard_job(NAME job.bs_on_6 NP 6 EXIT 2 ONCE "needs a power-of-two node count"
         REGEX "delta_sortlast: binary swap \\(bs\\) needs a power-of-two node count; 6 nodes \\(2 x 3\\) is not one"
         ABSENT ${JOB_TMP}/bs6.json
         COMMAND ${SL} --scene teapot --scheme bs ${SMALL} --report ${JOB_TMP}/bs6.json)
hard_job(NAME job.bs_on_3_mesh NP 3 EXIT 2 ONCE "needs a power-of-two node count"
         REGEX "delta_render: binary swap \\(bs\\) needs a power-of-two node count; 3 nodes \\(3 x 1\\) is not one"
         COMMAND ${DR} --scene teapot --scheme bs --mesh 3x1 ${SMALL})
hard_job(NAME job.mesh_misfit NP 4 EXIT 2 ONCE "has 9 nodes"
         REGEX "delta_sortlast: --mesh 3x3: --mesh 3x3 has 9 nodes but the job has 4"
         ABSENT ${JOB_TMP}/misfit.json
         COMMAND ${SL} --scene teapot --scheme pp --mesh 3x3 ${SMALL} --report ${JOB_TMP}/misfit.json)
hard_job(NAME job.mesh_malformed NP 2 EXIT 2 ONCE "expected ROWSxCOLUMNS"
         REGEX "delta_render: --mesh 2by1: --mesh '2by1': expected ROWSxCOLUMNS, e.g. 16x32"
         COMMAND ${DR} --scene teapot --mesh 2by1 ${SMALL})
# options every node parses alike (delta_sortlast: node 0 prints)
hard_job(NAME job.res_too_small NP 2 EXIT 2 ONCE "out of range"
         REGEX "delta_sortlast: --res: 40 out of range \\(64 to 2048\\)"
         COMMAND ${SL} --scene teapot --size-factor 2 --res 40 --scheme pp)
hard_job(NAME job.res_too_large NP 3 EXIT 2 ONCE "out of range"
         REGEX "delta_sortlast: --res: 4096 out of range \\(64 to 2048\\)"
         COMMAND ${SL} --scene teapot --size-factor 2 --res 4096 --scheme dpf)
hard_job(NAME job.unknown_scheme NP 2 EXIT 2 ONCE "is not one of"
         REGEX "delta_sortlast: --scheme: 'bsw' is not one of bs, pp, ppb, dpf, dpfl, dpfs, dpfsl, direct, radixk, swap23"
         COMMAND ${SL} --scene teapot --scheme bsw ${SMALL})
hard_job(NAME job.png_without_number NP 2 EXIT 2 ONCE "has no frame number"
         REGEX "delta_render: --png '.*/one.png' has no frame number \\(%d\\) but 2 frames are rendered"
         ABSENT ${JOB_TMP}/one.png
         COMMAND ${DR} --scene teapot --scheme pp ${SMALL} --png ${JOB_TMP}/one.png)
hard_job(NAME job.buffer_bytes NP 2 EXIT 2 ONCE "out of range"
         REGEX "delta_sortlast: --buffer-bytes: 16 out of range \\(64 to 67108864\\)"
         COMMAND ${SL} --scene teapot --scheme dpfs --buffer-bytes 16 ${SMALL})
# an output place that cannot be written: the run fails before its first frame, nothing is left
hard_job(NAME job.report_no_dir NP 2 EXIT 1 ONCE "cannot create a temporary file"
         REGEX "delta_sortlast: --report: .*/no_dir/r.json: cannot create a temporary file beside it: No such file or directory"
         FORBID "frame +1 +rend" ABSENT ${JOB_TMP}/no_dir/r.json
         COMMAND ${SL} --scene teapot --scheme pp ${SMALL} --report ${JOB_TMP}/no_dir/r.json)
hard_job(NAME job.png_no_dir NP 2 EXIT 1 ONCE "cannot create a temporary file"
         REGEX "delta_sortlast: --png: .*/no_dir/p-1.png: cannot create a temporary file beside it: No such file or directory"
         FORBID "frame +1 +rend" ABSENT ${JOB_TMP}/no_dir/p-1.png ${JOB_TMP}/no_dir/p-2.png
         COMMAND ${SL} --scene teapot --scheme dpfsl ${SMALL} --png ${JOB_TMP}/no_dir/p-%d.png)
hard_job(NAME job.report_is_folder NP 2 EXIT 1 ONCE "is a folder"
         REGEX "delta_sortlast: --report: .*/tmp_jobs: is a folder, not a file"
         FORBID "frame +1 +rend" COMMAND ${SL} --scene teapot --scheme pp ${SMALL} --report ${JOB_TMP})

# the same on the simulated Delta (all nodes in one process: node 0's message once, status 1 or 2)
if(DELTA_SMPI_BIN_DIR)
  set(SL_SMPI ${DELTA_SMPI_BIN_DIR}/delta_renderer/delta_sortlast_smpi)
  hard_job(NAME job.smpi.bad_tri_nan.np64 NP 64 SMPI EXIT 1 ONCE "record 2 has a NaN coordinate"
           REGEX "delta_sortlast: .*/nan.tri: byte 428: record 2 has a NaN coordinate"
           ABSENT ${JOB_TMP}/smpi_nan.json
           COMMAND ${SL_SMPI} --scene ${HARD_DATA}/nan.tri --scheme dpfsl ${SMALL} --report ${JOB_TMP}/smpi_nan.json)
  hard_job(NAME job.smpi.bs_on_48 NP 48 SMPI EXIT 2 ONCE "needs a power-of-two node count"
           REGEX "delta_sortlast: binary swap \\(bs\\) needs a power-of-two node count; 48 nodes \\(6 x 8\\) is not one"
           COMMAND ${SL_SMPI} --scene teapot --scheme bs ${SMALL})
  hard_job(NAME job.smpi.mesh_misfit.np16 NP 16 SMPI EXIT 2 ONCE "has 32 nodes"
           REGEX "delta_sortlast: --mesh 4x8: --mesh 4x8 has 32 nodes but the job has 16"
           COMMAND ${SL_SMPI} --scene teapot --scheme pp --mesh 4x8 ${SMALL})
endif()
