# Valgrind memcheck of one command (cmake -P): -DVALGRIND=path -DCMD=prog|args -DEXIT=n
# Passes when the command exits with n and memcheck reports no error and no definite or
# indirect leak (it would exit 99 instead).
cmake_minimum_required(VERSION 3.16)
string(REPLACE "|" ";" CMD "${CMD}")
execute_process(COMMAND ${VALGRIND} -q --error-exitcode=99 --leak-check=full
                        --errors-for-leak-kinds=definite,indirect ${CMD}
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc STREQUAL "${EXIT}")
  message(FATAL_ERROR "exit ${rc}, expected ${EXIT} (99 = memcheck found errors): ${CMD}\n${err}")
endif()
