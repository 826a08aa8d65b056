# Tests of issue 7, speed against accuracy (docs/ACCURACY.md): depth precision at each extreme
# with the remedy, the probe's own sensitivity, degenerate triangles, the accurate flag.
if(NOT TARGET delta_accuracy_core)
  return()
endif()
add_executable(accuracy_tests accuracy_tests.cpp)
target_link_libraries(accuracy_tests PRIVATE delta_accuracy_core delta_sortlast_core spd)

foreach(c ratio_1.1 ratio_1e1 ratio_1e3 ratio_1e5 ratio_1e7 translate_1e4 translate_1e4_ratio_1e7
          translate_1e6 translate_1e6_ratio_1e7 tiny_1e-6 tiny_1e-6_ratio_1e7 huge_1e6 huge_1e6_ratio_1e7)
  add_test(NAME accuracy.extreme.${c} COMMAND accuracy_tests extreme ${c})
  set_tests_properties(accuracy.extreme.${c} PROPERTIES TIMEOUT 60 LABELS accuracy)
endforeach()
foreach(t detects degenerate counters reference trade_options trades_zbuffer)
  add_test(NAME accuracy.${t} COMMAND accuracy_tests ${t})
  set_tests_properties(accuracy.${t} PROPERTIES TIMEOUT 120 LABELS accuracy)
endforeach()
# the program: the extremes table, bad options and outputs (messages, exit codes, no output
# left half-written), a one-frame trade table with its CSV and plot data
add_test(NAME accuracy.cli.extremes COMMAND delta_accuracy --extremes --res 128)
set_tests_properties(accuracy.cli.extremes PROPERTIES TIMEOUT 60 LABELS accuracy
                     PASS_REGULAR_EXPRESSION "1e\\+07 +1e\\+06 +10000 .*%")
set(ACC_CLI ${PROJECT_SOURCE_DIR}/tests/render/cli_check.cmake)
set(ACC_TMP ${CMAKE_CURRENT_BINARY_DIR}/tmp)
set(DA $<TARGET_FILE:delta_accuracy>)
function(accuracy_cli name mode)
  cmake_parse_arguments(C "" "REGEX;DIR;FILES" "CMD" ${ARGN})
  string(REPLACE ";" "|" cmd "${C_CMD}")
  add_test(NAME accuracy.cli.${name}
           COMMAND ${CMAKE_COMMAND} -DMODE=${mode} "-DCMD=${cmd}" "-DREGEX=${C_REGEX}" -DDIR=${C_DIR}
                   "-DFILES=${C_FILES}" -P ${ACC_CLI})
  set_tests_properties(accuracy.cli.${name} PROPERTIES TIMEOUT 120 LABELS accuracy)
endfunction()
accuracy_cli(res_low fail REGEX "--res: '10' is not an integer in 64..2048" CMD ${DA} --res 10)
accuracy_cli(unknown_option fail REGEX "unknown option '--bogus'" CMD ${DA} --bogus)
accuracy_cli(scene_bad fail REGEX "--scene: 'cube' is not one of the SPD scenes" CMD ${DA} --scene cube)
accuracy_cli(frame_bad fail REGEX "--frame: '21' is not an integer in 1..20" CMD ${DA} --frame 21)
accuracy_cli(csv_unwritable fail REGEX "cannot create '.*no/such/dir/t.csv.tmp" CMD ${DA} --scene tetra --frame 1 --csv ${ACC_TMP}/no/such/dir/t.csv)
accuracy_cli(plot_unwritable fail REGEX "cannot create '.*no/such/dir/p.dat.tmp" CMD ${DA} --scene tetra --frame 1 --plot ${ACC_TMP}/no/such/dir/p)
accuracy_cli(table files DIR ${ACC_TMP}/table FILES "t.csv|p.dat|p.gp"
             CMD ${DA} --scene teapot --frame 20 --res 64 --csv ${ACC_TMP}/table/t.csv --plot ${ACC_TMP}/table/p)

# Depth in pixel messages (docs/ACCURACY.md, "Depth in pixel messages"): the wire layouts of an
# active pixel (12, 9 and 8 bytes), and DPF, DPFL, DPFS, DPFSL with --depth 24 and 16 composing
# exactly the one-node render of the same quantisation, at the layout's bytes per pixel.
if(TARGET delta_compose)
  add_executable(pixel_wire_tests pixel_wire_tests.cpp)
  target_link_libraries(pixel_wire_tests PRIVATE delta_compose)
  add_test(NAME accuracy.wire.units COMMAND pixel_wire_tests units)
  set_tests_properties(accuracy.wire.units PROPERTIES TIMEOUT 60 LABELS accuracy)
  accuracy_cli(wire_layout_mismatch fail REGEX "carries pixels with 16-bit depth; this run composes 24-bit depth"
               CMD $<TARGET_FILE:pixel_wire_tests> mismatch)
  accuracy_cli(wire_layout_unknown fail REGEX "names pixel layout 7; known are 0 to 2"
               CMD $<TARGET_FILE:pixel_wire_tests> bad_layout)
endif()
set(WIRE_CHECK ${CMAKE_CURRENT_SOURCE_DIR}/wire_check.cmake)
if(TARGET delta_sortlast_core AND DELTA_MPIEXEC)
  string(REPLACE ";" "|" mpirun_flags "${DELTA_MPIRUN_FLAGS}")
  foreach(np 2 4)
    # the paper's float32 layout too at 2 ranks: its 12 bytes a pixel are unchanged
    set(depths "24|16")
    if(np EQUAL 2)
      set(depths "24|16|float")
    endif()
    foreach(scheme dpf dpfl dpfs dpfsl)
      set(cmd "${DELTA_MPIEXEC}|${mpirun_flags}|-np|${np}|$<TARGET_FILE:delta_render>|--scene|teapot|--scheme|${scheme}|--check|--res|64")
      add_test(NAME accuracy.mpi.wire.${scheme}.np${np}
               COMMAND ${CMAKE_COMMAND} "-DCMD=${cmd}" "-DDEPTHS=${depths}" -DFRAMES=3
                       -DREPORT=${ACC_TMP}/wire-${scheme}-np${np} -P ${WIRE_CHECK})
      set(t 180)
      if(DELTA_SANITIZE)
        set(t 540)
      endif()
      set_tests_properties(accuracy.mpi.wire.${scheme}.np${np} PROPERTIES TIMEOUT ${t} LABELS "accuracy;mpi" PROCESSORS 2)
    endforeach()
  endforeach()
endif()
# the simulated Delta: 16 and 64 nodes (4 x 4, 8 x 8)
if(DELTA_HAVE_SMPI)
  foreach(np 16 64)
    foreach(scheme dpf dpfl dpfs dpfsl)
      set(cmd "sh|${DELTA_SMPIRUN_DELTA}|-np|${np}|${DELTA_SMPI_BIN_DIR}/delta_renderer/delta_render_smpi|--scene|teapot|--scheme|${scheme}|--check|--res|64")
      add_test(NAME accuracy.smpi.wire.${scheme}.np${np}
               COMMAND ${CMAKE_COMMAND} "-DCMD=${cmd}" "-DDEPTHS=24|16" -DFRAMES=3
                       -DREPORT=${ACC_TMP}/wire-smpi-${scheme}-np${np} -P ${WIRE_CHECK})
      set_tests_properties(accuracy.smpi.wire.${scheme}.np${np} PROPERTIES TIMEOUT 600 LABELS "accuracy;smpi")
    endforeach()
  endforeach()
endif()
