# Valgrind memcheck of a 2-rank run of every composition scheme (issue 8 item 3): one frame at
# 64 x 64 with --check (node 0 also renders alone and compares), --report and --png, so the
# distribution, rendering, composition, gather, check and both outputs run under memcheck on
# both ranks. Open MPI's own leaks and its PMIx thread are suppressed (valgrind_mpi.supp); the
# canary hardening.memcheck_mpi.own_leak shows that a leak of our own still is not. About 10 s
# per test on the shared 2-core machine. Not in the sanitizer build (valgrind cannot run ASan).
find_program(HARD_VALGRIND valgrind)
if(NOT HARD_VALGRIND OR DELTA_SANITIZE OR NOT DELTA_MPIEXEC OR NOT TARGET delta_sortlast)
  return()
endif()
set(MC_TMP ${CMAKE_CURRENT_BINARY_DIR}/tmp_memcheck)
file(MAKE_DIRECTORY ${MC_TMP})
set(MC_SUPP "/usr/share/openmpi/openmpi-valgrind.supp")
if(NOT EXISTS ${MC_SUPP})
  set(MC_SUPP "")
endif()
list(APPEND MC_SUPP ${CMAKE_CURRENT_LIST_DIR}/valgrind_mpi.supp)
string(REPLACE ";" "|" mc_supp "${MC_SUPP}")
string(REPLACE ";" "|" mc_launch "${DELTA_MPIEXEC};${DELTA_MPIRUN_FLAGS};-np;2")
foreach(scheme bs pp ppb dpf dpfl dpfs dpfsl direct radixk swap23)
  set(cmd $<TARGET_FILE:delta_sortlast> --scene teapot --size-factor 4 --res 64 --frames 1 --check
          --scheme ${scheme} --report ${MC_TMP}/${scheme}.json --png ${MC_TMP}/${scheme}.png)
  string(REPLACE ";" "|" cmd "${cmd}")
  add_test(NAME hardening.memcheck_mpi.${scheme}
           COMMAND ${CMAKE_COMMAND} "-DLAUNCH=${mc_launch}" -DVALGRIND=${HARD_VALGRIND} "-DSUPP=${mc_supp}"
                   "-DCMD=${cmd}" "-DEXPECT=frame  1  check: identical to the one-node render"
                   -P ${CMAKE_CURRENT_LIST_DIR}/memcheck_mpi.cmake)
  set_tests_properties(hardening.memcheck_mpi.${scheme} PROPERTIES TIMEOUT 300 LABELS "hardening;mpi"
                       PROCESSORS 2)
endforeach()
# the canary: each rank leaks 777 bytes of its own after MPI_Init; both leaks, and only they, show
add_executable(mpi_leak_canary ${CMAKE_CURRENT_LIST_DIR}/asan_mpi_leak.c)
target_link_libraries(mpi_leak_canary PRIVATE MPI::MPI_C)
add_test(NAME hardening.memcheck_mpi.own_leak
         COMMAND ${CMAKE_COMMAND} "-DLAUNCH=${mc_launch}" -DVALGRIND=${HARD_VALGRIND} "-DSUPP=${mc_supp}"
                 -DCMD=$<TARGET_FILE:mpi_leak_canary> -DEXIT=99 -DLEAKS=2
                 "-DLEAK_RE=777 bytes in 1 blocks are definitely lost" -P ${CMAKE_CURRENT_LIST_DIR}/memcheck_mpi.cmake)
set_tests_properties(hardening.memcheck_mpi.own_leak PROPERTIES TIMEOUT 300 LABELS "hardening;mpi" PROCESSORS 2)
