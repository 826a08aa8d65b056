# tests/hardening (issue 8): the fuzz harnesses' regressions and seeds replayed without
# libFuzzer, and every bad-input case of the spd tools (docs/BAD_INPUT.md) not already in
# tests/spd. Plain programs, no MPI.
set(HARD_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(HARD_TMP ${CMAKE_CURRENT_BINARY_DIR}/tmp)
set(FUZZ_DIR ${PROJECT_SOURCE_DIR}/fuzz)
file(MAKE_DIRECTORY ${HARD_TMP})

# The harness bodies with a plain main: every kept crash input and every seed.
foreach(h nff tri)
  add_executable(fuzz_replay_${h} ${FUZZ_DIR}/fuzz_${h}.cpp ${FUZZ_DIR}/replay_main.cpp)
  target_link_libraries(fuzz_replay_${h} PRIVATE spd)
  target_include_directories(fuzz_replay_${h} PRIVATE ${FUZZ_DIR} ${PROJECT_SOURCE_DIR}/spd_tools)
  set(inputs ${FUZZ_DIR}/corpus/${h})
  file(GLOB kept ${FUZZ_DIR}/regressions/${h}/*)
  if(kept)
    list(APPEND inputs ${FUZZ_DIR}/regressions/${h})
  endif()
  if(h STREQUAL "nff")
    file(GLOB reference ${PROJECT_SOURCE_DIR}/tests/data/*.nff)
    list(APPEND inputs ${reference} ${HARD_DATA})
  else()
    list(APPEND inputs ${HARD_DATA})
  endif()
  add_test(NAME hardening.fuzz_replay.${h} COMMAND fuzz_replay_${h} ${inputs})
  set_tests_properties(hardening.fuzz_replay.${h} PROPERTIES TIMEOUT 120 LABELS hardening
                       PASS_REGULAR_EXPRESSION "no invariant broken")
endforeach()

# The option parser's harness (delta_render and delta_sortlast: options_parse with the sort-last
# hook) against the libraries the programs link; DELTA_FUZZ=ON (fuzz/run.sh, clang) builds the
# libFuzzer binary from the same libraries.
if(TARGET delta_sortlast_core)
  add_executable(fuzz_replay_options ${FUZZ_DIR}/fuzz_options.cpp ${FUZZ_DIR}/replay_main.cpp)
  target_link_libraries(fuzz_replay_options PRIVATE delta_sortlast_core)
  set(inputs ${FUZZ_DIR}/corpus/options)
  file(GLOB kept ${FUZZ_DIR}/regressions/options/*)
  if(kept)
    list(APPEND inputs ${FUZZ_DIR}/regressions/options)
  endif()
  add_test(NAME hardening.fuzz_replay.options COMMAND fuzz_replay_options ${inputs})
  set_tests_properties(hardening.fuzz_replay.options PROPERTIES TIMEOUT 120 LABELS hardening
                       PASS_REGULAR_EXPRESSION "no invariant broken")
  if(DELTA_FUZZ)
    add_executable(fuzz_options ${FUZZ_DIR}/fuzz_options.cpp)
    target_link_libraries(fuzz_options PRIVATE delta_sortlast_core)
    target_link_options(fuzz_options PRIVATE -fsanitize=fuzzer)
  endif()
endif()

# A .tri file that shrinks while it is streamed.
add_executable(test_tri_shrink test_tri_shrink.cpp)
target_link_libraries(test_tri_shrink PRIVATE spd)
target_include_directories(test_tri_shrink PRIVATE ${PROJECT_SOURCE_DIR}/tests/spd
                           ${PROJECT_SOURCE_DIR}/spd_tools)
add_test(NAME hardening.tri_shrink COMMAND test_tri_shrink ${HARD_TMP})
set_tests_properties(hardening.tri_shrink PROPERTIES TIMEOUT 60 LABELS hardening)

# The sanitizer pass's Open MPI leak suppressions hide MPI's leaks and only those.
if(DELTA_SANITIZE AND NOT DELTA_SMPI AND DELTA_MPIEXEC)
  add_executable(asan_mpi_leak asan_mpi_leak.c)
  target_link_libraries(asan_mpi_leak PRIVATE MPI::MPI_C)
  delta_add_mpi_test(NAME hardening.asan_mpi_leak NP 2 TIMEOUT 60 COMMAND $<TARGET_FILE:asan_mpi_leak>)
  set_tests_properties(hardening.asan_mpi_leak PROPERTIES
    ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan_mpi.supp:print_suppressions=0:fast_unwind_on_malloc=0"
    PASS_REGULAR_EXPRESSION "SUMMARY: AddressSanitizer: 777 byte\\(s\\) leaked in 1 allocation\\(s\\)"
    FAIL_REGULAR_EXPRESSION "AddressSanitizer: [0-9]*[0-689][0-9]* byte;AddressSanitizer: (7|77|7777+) byte;leaked in ([02-9]|[0-9][0-9]+) allocation")
endif()

# Bad input to multi-node jobs (mpirun, smpirun).
include(${CMAKE_CURRENT_SOURCE_DIR}/bad_jobs.cmake)

# Bad input on the command line: exact exit status, one-line message naming the problem,
# nothing on stdout, no output file or temporary left.
if(NOT TARGET spdgen OR NOT TARGET spdstat)
  return()
endif()
set(HARD_CHECK ${CMAKE_CURRENT_SOURCE_DIR}/expect_fail.cmake)
function(hard_fail name exit regex)
  cmake_parse_arguments(C "MULTILINE" "ABSENT" "CMD" ${ARGN})
  string(REPLACE ";" "|" cmd "${C_CMD}")
  set(extra "")
  if(C_MULTILINE)
    set(extra -DMULTILINE=1)
  endif()
  add_test(NAME hardening.bad.${name}
           COMMAND ${CMAKE_COMMAND} "-DCMD=${cmd}" -DEXIT=${exit} "-DREGEX=${regex}"
                   -DABSENT=${C_ABSENT} ${extra} -P ${HARD_CHECK})
  set_tests_properties(hardening.bad.${name} PROPERTIES TIMEOUT 60 LABELS hardening)
endfunction()
set(GEN $<TARGET_FILE:spdgen>)
set(STAT $<TARGET_FILE:spdstat>)

# spdgen: options
hard_fail(spdgen_no_scene 2 "^usage: spdgen SCENE" MULTILINE CMD ${GEN})
hard_fail(spdgen_two_scenes 2 "spdgen: more than one scene given \\('tetra' and 'lattice'\\)"
          CMD ${GEN} tetra lattice)
hard_fail(spdgen_s_missing 2 "spdgen: -s needs an integer, got '\\(nothing\\)'" CMD ${GEN} tetra -s)
hard_fail(spdgen_s_not_number 2 "spdgen: --size-factor needs an integer, got '9x'"
          CMD ${GEN} tetra --size-factor 9x)
hard_fail(spdgen_s_zero 2 "spdgen: size factor 0 is out of range" CMD ${GEN} tetra -s 0)
hard_fail(spdgen_s_huge 2 "spdgen: -s needs an integer, got '99999999999'" CMD ${GEN} tetra -s 99999999999)
hard_fail(spdgen_o_missing 2 "spdgen: -o needs a file name" CMD ${GEN} tetra -o)
hard_fail(spdgen_f_missing 2 "spdgen: --format must be tri or nff, got '\\(nothing\\)'" CMD ${GEN} tetra -f)
hard_fail(spdgen_f_unknown 2 "spdgen: --format must be tri or nff, got 'obj'" CMD ${GEN} tetra -f obj)
hard_fail(spdgen_res_missing 2 "spdgen: --sphere-res needs an integer" CMD ${GEN} lattice --sphere-res)
hard_fail(spdgen_tri_stdout 2 "spdgen: a .tri file cannot go to stdout" CMD ${GEN} tetra -o -)
hard_fail(spdgen_count_range 2 "spdgen: teapot: size factor 1 out of range 2..400"
          CMD ${GEN} teapot -s 1 --count)
# spdgen: values out of range (refused before anything is generated), unwritable outputs
hard_fail(spdgen_nff_size_factor 2 "spdgen: tree: size factor 15 out of range 1..14"
          ABSENT ${HARD_TMP}/tree.nff CMD ${GEN} tree -s 15 -f nff -o ${HARD_TMP}/tree.nff)
hard_fail(spdgen_size_factor_negative 2 "spdgen: teapot: size factor -3 out of range 2..400"
          ABSENT ${HARD_TMP}/teapot.tri CMD ${GEN} teapot -s -3 -o ${HARD_TMP}/teapot.tri)
hard_fail(spdgen_sphere_res 2 "spdgen: --sphere-res 65 out of range 1..64" ABSENT ${HARD_TMP}/lat.tri
          CMD ${GEN} lattice -s 1 --sphere-res 65 -o ${HARD_TMP}/lat.tri)
hard_fail(spdgen_sphere_res_negative 2 "spdgen: --sphere-res -1 out of range 1..64" ABSENT ${HARD_TMP}/lat_neg.tri
          CMD ${GEN} lattice -s 1 --sphere-res -1 -o ${HARD_TMP}/lat_neg.tri)
hard_fail(spdgen_cone_res_zero 2 "spdgen: --cone-res 0 out of range 1..64" ABSENT ${HARD_TMP}/lat_cone.tri
          CMD ${GEN} lattice -s 1 --cone-res 0 -o ${HARD_TMP}/lat_cone.tri)
hard_fail(spdgen_nff_no_dir 1 "spdgen: .*/no_dir/t.nff: cannot create a temporary file beside it: No such file or directory"
          ABSENT ${HARD_TMP}/no_dir/t.nff CMD ${GEN} tetra -s 2 -f nff -o ${HARD_TMP}/no_dir/t.nff)
file(MAKE_DIRECTORY ${HARD_TMP}/a_directory)
hard_fail(spdgen_onto_directory 1 "spdgen: .*/a_directory: is a folder, not a file"
          ABSENT ${HARD_TMP}/a_directory/x CMD ${GEN} tetra -s 2 -o ${HARD_TMP}/a_directory)

# spdstat: options
hard_fail(spdstat_no_scene 2 "^usage: spdstat" CMD ${STAT})
hard_fail(spdstat_s_missing 2 "spdstat: -s needs a value" CMD ${STAT} tetra -s)
hard_fail(spdstat_s_not_number 2 "spdstat: bad size factor 'x'" CMD ${STAT} tetra --size-factor x)
hard_fail(spdstat_unknown_option 2 "spdstat: unknown option '--bbox'" CMD ${STAT} tetra --bbox)
hard_fail(spdstat_two_scenes 2 "spdstat: more than one scene given \\('tetra' and 'tree'\\)"
          CMD ${STAT} tetra tree)
hard_fail(spdstat_unknown_scene 1 "spdstat: cube: not a scene name" CMD ${STAT} cube)
hard_fail(spdstat_size_factor 2 "spdstat: tetra: size factor 13 out of range 1..12" CMD ${STAT} tetra -s 13)
# spdstat: bad files (the reader's message, with the file and byte offset or line)
hard_fail(spdstat_truncated 1 "spdstat: .*truncated.tri: byte 16: triangle count 4 needs a file of 508 bytes, but it has 488 \\(truncated\\?\\)"
          CMD ${STAT} ${HARD_DATA}/truncated.tri)
hard_fail(spdstat_short_header 1 "spdstat: .*short_header.tri: byte 40: truncated header"
          CMD ${STAT} ${HARD_DATA}/short_header.tri)
hard_fail(spdstat_bad_magic 1 "spdstat: .*bad_magic.tri: byte 0: not a .tri file \\(bad magic\\)"
          CMD ${STAT} ${HARD_DATA}/bad_magic.tri)
hard_fail(spdstat_count_mismatch 1 "spdstat: .*count_mismatch.tri: byte 16: triangle count 5 needs a file of 556 bytes, but it has 508"
          CMD ${STAT} ${HARD_DATA}/count_mismatch.tri)
hard_fail(spdstat_nan 1 "spdstat: .*nan.tri: byte 428: record 2 has a NaN coordinate"
          CMD ${STAT} ${HARD_DATA}/nan.tri)
hard_fail(spdstat_inf 1 "spdstat: .*inf.tri: byte 460: record 3 has an infinite coordinate"
          CMD ${STAT} ${HARD_DATA}/inf.tri)
hard_fail(spdstat_nff_syntax 1 "spdstat: .*syntax.nff:11: 'p': expected a number, got 'zero'"
          CMD ${STAT} ${HARD_DATA}/syntax.nff)
hard_fail(spdstat_nff_beyond_float 1 "spdstat: .*beyond_float.nff:10: 'p': value '1e39' is beyond the float range"
          CMD ${STAT} ${HARD_DATA}/beyond_float.nff)
hard_fail(spdstat_nff_sphere_beyond_float 1 "spdstat: .*sphere_beyond_float.nff:8: 's': the sphere reaches beyond the float range"
          CMD ${STAT} ${HARD_DATA}/sphere_beyond_float.nff)
hard_fail(spdstat_header_size 1 "spdstat: .*header_size.tri: byte 12: header size 300, expected 316"
          CMD ${STAT} ${HARD_DATA}/header_size.tri)
hard_fail(spdstat_nff_negative_hither 1 "spdstat: .*negative_hither.nff:6: negative hither -1"
          CMD ${STAT} ${HARD_DATA}/negative_hither.nff)
hard_fail(spdstat_nff_bad_resolution 1 "spdstat: .*bad_resolution.nff:7: resolution 64.5 64 must be integers 1..65536"
          CMD ${STAT} ${HARD_DATA}/bad_resolution.nff)
hard_fail(spdstat_nff_sphere_radius0 1 "spdstat: .*sphere_radius0.nff:8: sphere of radius 0"
          CMD ${STAT} ${HARD_DATA}/sphere_radius0.nff)
hard_fail(spdstat_nff_kd_beyond_float 1 "spdstat: .*kd_beyond_float.nff:8: 'f': Kd x colour is beyond the float range"
          CMD ${STAT} ${HARD_DATA}/kd_beyond_float.nff)
hard_fail(spdstat_missing_file 1 "spdstat: .*/nothing_here.nff: cannot open: No such file or directory"
          CMD ${STAT} ${HARD_TMP}/nothing_here.nff)
file(MAKE_DIRECTORY ${HARD_TMP}/dir.nff ${HARD_TMP}/dir.tri)
hard_fail(spdstat_nff_directory 1 "spdstat: .*/dir.nff: not a regular file" CMD ${STAT} ${HARD_TMP}/dir.nff)
hard_fail(spdstat_tri_directory 1 "spdstat: .*/dir.tri: not a regular file" CMD ${STAT} ${HARD_TMP}/dir.tri)

# --list pairs each scene with its own formula (it printed the previous scene's before)
add_test(NAME hardening.spdgen_list_formulas
         COMMAND ${CMAKE_COMMAND} -DMODE=pass "-DCMD=${GEN}|--list"
                 "-DREGEX=teapot [^\n]*T = 64 n\\^2 - 8 n[^\n]*\nlattice [^\n]*T = \\(n\\+1\\)\\^3[^\n]*\ntetra [^\n]*T = 4\\^SF\ntree [^\n]*T = \\(2\\^\\(SF\\+1\\) - 1\\)[^\n]*\nmountain [^\n]*T = 2 \\* 4\\^SF"
                 -P ${PROJECT_SOURCE_DIR}/tests/spd/cli_check.cmake)
set_tests_properties(hardening.spdgen_list_formulas PROPERTIES TIMEOUT 60 LABELS hardening)

# Valgrind memcheck of the tools on small scenes, good and bad input (the sanitizer pass covers
# the rest; memcheck also sees uninitialised reads, which ASan does not).
# Not in the sanitizer build: valgrind cannot run ASan-instrumented programs.
find_program(HARD_VALGRIND valgrind)
if(HARD_VALGRIND AND NOT DELTA_SANITIZE)
  function(hard_memcheck name exit)
    string(REPLACE ";" "|" cmd "${ARGN}")
    add_test(NAME hardening.memcheck.${name}
             COMMAND ${CMAKE_COMMAND} -DVALGRIND=${HARD_VALGRIND} "-DCMD=${cmd}" -DEXIT=${exit}
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/memcheck.cmake)
    set_tests_properties(hardening.memcheck.${name} PROPERTIES TIMEOUT 120 LABELS hardening)
  endfunction()
  hard_memcheck(spdgen_tri 0 ${GEN} tetra -s 3 -o ${HARD_TMP}/mc_tetra.tri)
  hard_memcheck(spdgen_nff 0 ${GEN} lattice -s 2 -f nff -o ${HARD_TMP}/mc_lattice.nff)
  hard_memcheck(spdstat_scene 0 ${STAT} teapot -s 3)
  hard_memcheck(spdstat_nff 0 ${STAT} ${PROJECT_SOURCE_DIR}/tests/data/tetra.nff)
  hard_memcheck(spdstat_bad_tri 1 ${STAT} ${HARD_DATA}/nan.tri)
  hard_memcheck(spdstat_bad_nff 1 ${STAT} ${HARD_DATA}/syntax.nff)
  hard_memcheck(spdgen_unwritable 1 ${GEN} tetra -s 2 -o ${HARD_TMP}/no_dir/mc.tri)
endif()

# Bad options of delta_render and delta_sortlast (one node, no MPI job).
include(${CMAKE_CURRENT_SOURCE_DIR}/bad_options.cmake)

# Faults in multi-node jobs: killed nodes, out of memory, short and stray messages (NX_FAULT).
include(${CMAKE_CURRENT_SOURCE_DIR}/faults.cmake)

# Valgrind memcheck of a 2-rank run of every scheme.
include(${CMAKE_CURRENT_SOURCE_DIR}/memcheck_schemes.cmake)

# Peak memory per node against the formula (mpirun 4 ranks, SMPI 64 nodes).
include(${CMAKE_CURRENT_SOURCE_DIR}/memory_bounds.cmake)

# The message-safety checks (pixel_queue.h) on 2 ranks.
include(${CMAKE_CURRENT_SOURCE_DIR}/msg_checks.cmake)

# Issue 16, item 7: outputs onto devices and FIFOs (mknod/mkfifo twins in a scratch folder)
string(REPLACE ";" "|" HARD_MPIFLAGS "${DELTA_MPIRUN_FLAGS}")
add_test(NAME hardening.special_outputs
         COMMAND ${CMAKE_COMMAND} -DRENDER=$<TARGET_FILE:delta_render> -DSORTLAST=$<TARGET_FILE:delta_sortlast>
                 -DCOMPOSE=$<TARGET_FILE:delta_compose_program> -DSPDGEN=$<TARGET_FILE:spdgen>
                 -DMPIEXEC=${DELTA_MPIEXEC} -DMPIFLAGS=${HARD_MPIFLAGS}
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/special_outputs -P ${CMAKE_CURRENT_SOURCE_DIR}/special_outputs.cmake)
set_tests_properties(hardening.special_outputs PROPERTIES TIMEOUT 300 LABELS "hardening;mpi")

# Issue 16, item 8: a FIFO as the scene is refused at once (.tri, .nff; spdstat, 1 node, 3 nodes, SMPI)
set(FIFO_SMPI "")
if(DELTA_HAVE_SMPI)
  set(FIFO_SMPI -DSMPIRUN=${DELTA_SMPIRUN_DELTA} -DRENDER_SMPI=${DELTA_SMPI_BIN_DIR}/delta_renderer/delta_render_smpi)
endif()
add_test(NAME hardening.fifo_scene
         COMMAND ${CMAKE_COMMAND} -DRENDER=$<TARGET_FILE:delta_render> -DSPDSTAT=$<TARGET_FILE:spdstat>
                 -DMPIEXEC=${DELTA_MPIEXEC} -DMPIFLAGS=${HARD_MPIFLAGS} ${FIFO_SMPI}
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/fifo_scene -P ${CMAKE_CURRENT_SOURCE_DIR}/fifo_scene.cmake)
set_tests_properties(hardening.fifo_scene PROPERTIES TIMEOUT 400 LABELS "hardening;mpi")

# Issue 16, item 10: an NFF file of a million spheres is refused before it is tessellated.
# Both this and one_node_low_memory limit the address space (ulimit -v), which AddressSanitizer's
# shadow memory cannot start under: the sanitizer pass leaves them out.
if(NOT DELTA_SANITIZE)
add_test(NAME hardening.nff_amplification
         COMMAND ${CMAKE_COMMAND} -DSPDSTAT=$<TARGET_FILE:spdstat> -DRENDER=$<TARGET_FILE:delta_render>
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/nff_amplification -P ${CMAKE_CURRENT_SOURCE_DIR}/nff_amplification.cmake)
set_tests_properties(hardening.nff_amplification PROPERTIES TIMEOUT 300 LABELS hardening)
endif()

# Issue 16, items 9 and 11: a vertex near the float range, control bytes, the file in messages
find_program(HARD_PYTHON3 NAMES python3)
if(HARD_PYTHON3)
  add_test(NAME hardening.scene_extremes
           COMMAND ${CMAKE_COMMAND} -DRENDER=$<TARGET_FILE:delta_render> -DSPDGEN=$<TARGET_FILE:spdgen>
                   -DSPDSTAT=$<TARGET_FILE:spdstat> -DMPIEXEC=${DELTA_MPIEXEC} -DMPIFLAGS=${HARD_MPIFLAGS}
                   -DPYTHON=${HARD_PYTHON3} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/scene_extremes
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/scene_extremes.cmake)
  set_tests_properties(hardening.scene_extremes PROPERTIES TIMEOUT 300 LABELS "hardening;mpi")
endif()

# Issue 16, item 11: one node out of address space. It started MPI (a singleton, with a server of
# its own) whose failure printed some 20 lines of ORTE/PMIx text and no word of the program's; one
# node now never starts MPI, so the program's own message is all there is.
if(NOT DELTA_SANITIZE) # ulimit -v: see hardening.nff_amplification
hard_fail(one_node_low_memory 1 "^delta_render: out of memory for a 2048 x 2048 Z-buffer \\(33554432 bytes\\)"
          CMD sh -c "ulimit -v 30000 && exec $<TARGET_FILE:delta_render> --scene tetra --frames 1 --res 2048 --quiet")
endif()
