# Tests of spd_tools (issue 3). Plain programs (no MPI); data in tests/data.
set(SPD_TEST_DATA ${PROJECT_SOURCE_DIR}/tests/data)

function(spd_add_test name)
  add_executable(test_spd_${name} test_spd_${name}.cpp)
  target_link_libraries(test_spd_${name} PRIVATE spd)
  target_include_directories(test_spd_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                             ${PROJECT_SOURCE_DIR}/spd_tools)
  add_test(NAME spd.${name} COMMAND test_spd_${name} ${ARGN})
  set_tests_properties(spd.${name} PROPERTIES TIMEOUT 120 LABELS spd)
endfunction()

spd_add_test(counts)
spd_add_test(reference ${SPD_TEST_DATA})
spd_add_test(winding)
spd_add_test(mountain)
# Each program its own folder: badinput counts the temporaries left in its folder, and the
# tests run in parallel (a shared folder made it fail on the others' temporaries).
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/tmp ${CMAKE_CURRENT_BINARY_DIR}/tmp/roundtrip
     ${CMAKE_CURRENT_BINARY_DIR}/tmp/badinput)
spd_add_test(roundtrip ${CMAKE_CURRENT_BINARY_DIR}/tmp/roundtrip)
spd_add_test(badinput ${CMAKE_CURRENT_BINARY_DIR}/tmp/badinput)

# The benchmark runs (small sizes); it prints figures and never fails on speed.
if(TARGET spd_bench)
  add_test(NAME spd.bench_runs COMMAND spd_bench --quick --repeat 1 --dir ${CMAKE_CURRENT_BINARY_DIR}/tmp)
  set_tests_properties(spd.bench_runs PROPERTIES TIMEOUT 120 LABELS spd)
endif()

# The programs: exit codes, messages, no output on failure, determinism at the default sizes.
if(NOT TARGET spdgen OR NOT TARGET spdstat)
  return()
endif()
set(SPD_CLI ${CMAKE_CURRENT_SOURCE_DIR}/cli_check.cmake)
set(SPD_TMP ${CMAKE_CURRENT_BINARY_DIR}/tmp)
function(spd_cli_test name mode regex)
  cmake_parse_arguments(C "" "ABSENT" "CMD" ${ARGN})
  string(REPLACE ";" "|" cmd "${C_CMD}")
  add_test(NAME spd.cli.${name}
           COMMAND ${CMAKE_COMMAND} -DMODE=${mode} "-DCMD=${cmd}" "-DREGEX=${regex}"
                   -DABSENT=${C_ABSENT} -P ${SPD_CLI})
  set_tests_properties(spd.cli.${name} PROPERTIES TIMEOUT 120 LABELS spd)
endfunction()
spd_cli_test(list pass "mountain +default size factor +9 .*524288"
             CMD $<TARGET_FILE:spdgen> --list)
spd_cli_test(count pass "^235200\n$" CMD $<TARGET_FILE:spdgen> lattice --count)
spd_cli_test(unknown_scene fail "unknown scene 'cube'" ABSENT ${SPD_TMP}/cube.tri
             CMD $<TARGET_FILE:spdgen> cube -o ${SPD_TMP}/cube.tri)
spd_cli_test(size_factor fail "mountain: size factor 12 out of range 1..11" ABSENT ${SPD_TMP}/m.tri
             CMD $<TARGET_FILE:spdgen> mountain -s 12 -o ${SPD_TMP}/m.tri)
spd_cli_test(bad_option fail "unknown option '--fast'" CMD $<TARGET_FILE:spdgen> tetra --fast)
spd_cli_test(no_dir fail "cannot create" CMD $<TARGET_FILE:spdgen> tetra -s 2 -o ${SPD_TMP}/nodir/t.tri)
spd_cli_test(stat_missing fail "spdstat: .*missing.tri: cannot open"
             CMD $<TARGET_FILE:spdstat> ${SPD_TMP}/missing.tri)
spd_cli_test(stat_nff_error fail "teapot_patches.txt: not a scene name"
             CMD $<TARGET_FILE:spdstat> ${SPD_TEST_DATA}/teapot_patches.txt)
spd_cli_test(stat_reference pass "triangles +6048 .*view +from 0.75 1 0.75"
             CMD $<TARGET_FILE:spdstat> ${SPD_TEST_DATA}/lattice.nff)
foreach(scene teapot lattice tetra tree mountain)
  add_test(NAME spd.cli.deterministic_${scene}
           COMMAND ${CMAKE_COMMAND} -DMODE=same "-DCMD=$<TARGET_FILE:spdgen>|${scene}"
                   -DOUT_A=${SPD_TMP}/det_${scene}_a.tri -DOUT_B=${SPD_TMP}/det_${scene}_b.tri
                   -P ${SPD_CLI})
  set_tests_properties(spd.cli.deterministic_${scene} PROPERTIES TIMEOUT 120 LABELS spd)
endforeach()
add_test(NAME spd.cli.deterministic_nff
         COMMAND ${CMAKE_COMMAND} -DMODE=same "-DCMD=$<TARGET_FILE:spdgen>|teapot|-f|nff"
                 -DOUT_A=${SPD_TMP}/det_a.nff -DOUT_B=${SPD_TMP}/det_b.nff -P ${SPD_CLI})
set_tests_properties(spd.cli.deterministic_nff PROPERTIES TIMEOUT 120 LABELS spd)
