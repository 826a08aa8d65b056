# Helpers for tests that run under mpirun (the Open MPI build) or smpirun (the SMPI sub-build).
# Every multi-rank test gets a timeout, so that a bug shows up as a failure, never as a hang.
#
#   delta_add_mpi_test(NAME n NP k [TIMEOUT s] COMMAND prog args...)
#       mpirun -np k prog args... ; ranks beyond the cores yield when idle (see DEVELOPERS).
#   delta_add_smpi_test(NAME n NP k PLATFORM file.xml [TIMEOUT s] [SMPI_ARGS ...] COMMAND prog args...)
#       smpirun -np k -platform file.xml prog args... ; added only when the SMPI sub-build exists.

find_program(DELTA_MPIEXEC_REAL NAMES mpirun mpiexec)
# every test's mpirun goes through a wrapper that gives the job its own session directory
# (cmake/mpirun_private_tmp.sh.in says why)
set(DELTA_MPIEXEC "")
if(DELTA_MPIEXEC_REAL)
  set(DELTA_MPIEXEC ${CMAKE_BINARY_DIR}/mpirun-private-tmp)
  configure_file(${CMAKE_CURRENT_LIST_DIR}/mpirun_private_tmp.sh.in ${DELTA_MPIEXEC} @ONLY
                 FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
                                  WORLD_READ WORLD_EXECUTE)
endif()
find_program(DELTA_SMPIRUN NAMES smpirun)
set(DELTA_MPIRUN_FLAGS --allow-run-as-root --oversubscribe --mca mpi_yield_when_idle 1
    --mca btl self,vader --bind-to none)

function(delta_add_mpi_test)
  cmake_parse_arguments(T "" "NAME;NP;TIMEOUT" "COMMAND;LABELS" ${ARGN})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 120)
  endif()
  if(DELTA_SANITIZE)
    # ASan + UBSan run these programs 2-4x slower; the bound still catches a hang
    math(EXPR T_TIMEOUT "${T_TIMEOUT} * 3")
  endif()
  add_test(NAME ${T_NAME}
           COMMAND ${DELTA_MPIEXEC} ${DELTA_MPIRUN_FLAGS} -np ${T_NP} ${T_COMMAND})
  set_tests_properties(${T_NAME} PROPERTIES TIMEOUT ${T_TIMEOUT} LABELS "mpi;${T_LABELS}"
                       PROCESSORS 2)
endfunction()

function(delta_add_smpi_test)
  cmake_parse_arguments(T "" "NAME;NP;TIMEOUT;PLATFORM" "COMMAND;SMPI_ARGS;LABELS" ${ARGN})
  if(NOT DELTA_SMPIRUN OR NOT DELTA_HAVE_SMPI)
    return()
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  # a platform's hostfile (node n's host on line n, platforms/gen_platforms.py) goes with it
  set(T_HOSTFILE "")
  string(REGEX REPLACE "\\.xml$" ".hosts" T_HOSTS "${T_PLATFORM}")
  if(EXISTS "${T_HOSTS}" AND NOT T_HOSTS STREQUAL T_PLATFORM)
    set(T_HOSTFILE -hostfile ${T_HOSTS})
  endif()
  add_test(NAME ${T_NAME}
           COMMAND ${DELTA_SMPIRUN} -np ${T_NP} -platform ${T_PLATFORM} ${T_HOSTFILE}
                   --log=xbt_cfg.thres:warning ${T_SMPI_ARGS} ${T_COMMAND})
  set_tests_properties(${T_NAME} PROPERTIES TIMEOUT ${T_TIMEOUT} LABELS "smpi;${T_LABELS}")
endfunction()
