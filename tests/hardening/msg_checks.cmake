# The message-safety checks of pixel_queue.h on 2 ranks (tests/hardening/test_msg_checks.cpp):
# each wrong message is reported once with its type, sender and lengths, status 1; the right one
# passes. About 1 s each.
if(NOT DELTA_MPIEXEC OR NOT TARGET delta_compose)
  return()
endif()
add_executable(test_msg_checks ${CMAKE_CURRENT_LIST_DIR}/test_msg_checks.cpp)
target_link_libraries(test_msg_checks PRIVATE delta_compose)
set(MC $<TARGET_FILE:test_msg_checks>)
delta_add_mpi_test(NAME hardening.msg_checks.ok NP 2 TIMEOUT 60 COMMAND ${MC} ok)
set_tests_properties(hardening.msg_checks.ok PROPERTIES LABELS "hardening;mpi")
hard_job(NAME msg_checks.short NP 2 EXIT 1 ONCE "compose: node 0"
         REGEX "compose: node 0: message type 1010001 from node 1: 60 bytes; expected 64 bytes from node 1"
         COMMAND ${MC} short)
hard_job(NAME msg_checks.sender NP 2 EXIT 1 ONCE "compose: node 0"
         REGEX "compose: node 0: message type 1010001 from node 1: 64 bytes; expected 64 bytes from node 2"
         COMMAND ${MC} sender)
hard_job(NAME msg_checks.stray NP 2 EXIT 1 ONCE "a stray message"
         REGEX "test_msg_checks: node 0: a stray message after frame 1: type 1010002 from node 1, 64 bytes"
         COMMAND ${MC} stray)
hard_job(NAME msg_checks.count NP 2 EXIT 1 ONCE "do not fill"
         REGEX "compose: node 0: message type 1010001 from node 1: 3 pixels do not fill its 36 bytes"
         COMMAND ${MC} count)

# The same for one step of radix-k and 2-3 swap (span_exchange.h, test_span_checks.cpp).
add_executable(test_span_checks ${CMAKE_CURRENT_LIST_DIR}/test_span_checks.cpp)
target_link_libraries(test_span_checks PRIVATE delta_compose)
set(SC $<TARGET_FILE:test_span_checks>)
delta_add_mpi_test(NAME hardening.span_checks.ok NP 2 TIMEOUT 60 COMMAND ${SC} ok)
set_tests_properties(hardening.span_checks.ok PROPERTIES LABELS "hardening;mpi")
hard_job(NAME span_checks.range NP 2 EXIT 1 ONCE "compose: node 0"
         REGEX "compose: node 0: message type 1120000 from node 1: span 0 .8 pixels at 16. lies outside .0, 16."
         COMMAND ${SC} range)
hard_job(NAME span_checks.sender NP 2 EXIT 1 ONCE "compose: node 0"
         REGEX "compose: node 0: message type 1120000 from node 1: no piece of this step comes from that node"
         COMMAND ${SC} sender)
