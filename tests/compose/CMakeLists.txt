# tests/compose (issue 5): the composition contract, the region maps, the distribution, the gather.
set(COMPOSE_TEST_DIR ${CMAKE_CURRENT_SOURCE_DIR})

# the SMPI sub-build builds the simulated twins of the multi-rank programs only
add_executable(compose_contract${DELTA_SUFFIX} compose_contract.cpp)
target_link_libraries(compose_contract${DELTA_SUFFIX} PRIVATE compose_synth)
if(DELTA_SMPI)
  return()
endif()

# the conversion benchmark runs (figures only, never a failure on speed)
add_test(NAME compose.keys_bench_runs COMMAND keys_bench --repeat 3)
set_tests_properties(compose.keys_bench_runs PROPERTIES TIMEOUT 60 PASS_REGULAR_EXPRESSION "drawn pixels \\(listed")

add_executable(compose_units compose_units.cpp)
target_link_libraries(compose_units PRIVATE delta_compose)
add_test(NAME compose.units COMMAND compose_units)

foreach(np 1 2 3 4 6 8)
  delta_add_mpi_test(NAME compose.contract.np${np} NP ${np} TIMEOUT 150 COMMAND $<TARGET_FILE:compose_contract>)
endforeach()
delta_add_mpi_test(NAME compose.contract.big.np4 NP 4 TIMEOUT 150 COMMAND $<TARGET_FILE:compose_contract> --big)

# delta_compose on dumped sub-images: every scene at 2, 3 and 4 ranks, every scheme, against the
# one-node render byte for byte; and its bad input.
string(REPLACE ";" "|" DC_MPIFLAGS "${DELTA_MPIRUN_FLAGS}") # one argument through the list below
set(DC_ARGS -DRENDER=$<TARGET_FILE:delta_render> -DCOMPOSE=$<TARGET_FILE:delta_compose_program>
            -DMPIEXEC=${DELTA_MPIEXEC} -DMPIFLAGS=${DC_MPIFLAGS})
foreach(scene tetra teapot lattice tree mountain)
  foreach(np 2 3 4)
    add_test(NAME compose.dump.${scene}.np${np}
             COMMAND ${CMAKE_COMMAND} ${DC_ARGS} -DSCENE=${scene} -DNP=${np}
                     -DOUT=${CMAKE_CURRENT_BINARY_DIR}/dump_${scene}_${np} -P ${COMPOSE_TEST_DIR}/dump_compose.cmake)
    set_tests_properties(compose.dump.${scene}.np${np} PROPERTIES TIMEOUT 300 LABELS mpi)
  endforeach()
endforeach()
add_test(NAME compose.tiny.np7 COMMAND ${CMAKE_COMMAND} ${DC_ARGS} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/tiny
                                       -P ${COMPOSE_TEST_DIR}/tiny_compose.cmake)
set_tests_properties(compose.tiny.np7 PROPERTIES TIMEOUT 300 LABELS mpi PROCESSORS 2)
add_test(NAME compose.bad_input COMMAND ${CMAKE_COMMAND} ${DC_ARGS} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/bad_input
                                        -P ${COMPOSE_TEST_DIR}/compose_bad_input.cmake)
set_tests_properties(compose.bad_input PROPERTIES TIMEOUT 300 LABELS "mpi;hardening")

# The compositor's C example (docs/examples) built in the tree: every scheme on 2, 3 and 4 ranks
# (BS not on 3), three moving frames through one compositor, each picture checked at rank 0;
# the picture collected as runs, and (below) as every pixel's colour, the default.
add_executable(compose_example_intree ${PROJECT_SOURCE_DIR}/docs/examples/compose_example.c)
target_link_libraries(compose_example_intree PRIVATE delta_compose)
set_target_properties(compose_example_intree PROPERTIES LINKER_LANGUAGE CXX)
foreach(scheme bs pp ppb dpf dpfl dpfs dpfsl direct radixk swap23)
  foreach(np 2 3 4)
    if(scheme STREQUAL "bs" AND np EQUAL 3)
      continue()
    endif()
    delta_add_mpi_test(NAME compose.library.${scheme}.np${np} NP ${np} TIMEOUT 60
                       COMMAND $<TARGET_FILE:compose_example_intree> ${scheme} runs)
    set_tests_properties(compose.library.${scheme}.np${np} PROPERTIES
                         PASS_REGULAR_EXPRESSION "frame 3: the picture is right"
                         FAIL_REGULAR_EXPRESSION "WRONG")
  endforeach()
endforeach()
# radix-k's single round from the buffers (direct_buffers.h) on the other node counts it takes: 5 to 8
foreach(np 5 6 7 8)
  delta_add_mpi_test(NAME compose.library.radixk.np${np} NP ${np} TIMEOUT 90
                     COMMAND $<TARGET_FILE:compose_example_intree> radixk full)
  set_tests_properties(compose.library.radixk.np${np} PROPERTIES
                       PASS_REGULAR_EXPRESSION "frame 3: the picture is right" FAIL_REGULAR_EXPRESSION "WRONG")
endforeach()
foreach(scheme pp dpfl swap23) # the default collect, the paper's gather
  delta_add_mpi_test(NAME compose.library.${scheme}.full.np4 NP 4 TIMEOUT 60
                     COMMAND $<TARGET_FILE:compose_example_intree> ${scheme} full)
  set_tests_properties(compose.library.${scheme}.full.np4 PROPERTIES
                       PASS_REGULAR_EXPRESSION "frame 3: the picture is right" FAIL_REGULAR_EXPRESSION "WRONG")
endforeach()

# The compositor installed and used by another project (docs/examples), not under the sanitizers
# (an instrumented library cannot link into the example's plain build).
if(NOT DELTA_SANITIZE)
  add_test(NAME compose.install_consumer
           COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DSRC=${PROJECT_SOURCE_DIR}
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/install_consumer -DCC=${CMAKE_C_COMPILER}
                   -DMPIEXEC=${DELTA_MPIEXEC} "-DMPIFLAGS=${DELTA_MPIRUN_FLAGS}"
                   -P ${COMPOSE_TEST_DIR}/install_consumer.cmake)
  set_tests_properties(compose.install_consumer PROPERTIES TIMEOUT 300 LABELS mpi)
endif()

add_executable(compose_distribute_test distribute_test.cpp)
target_link_libraries(compose_distribute_test PRIVATE delta_sortlast_core spd)
foreach(np 1 3 4)
  delta_add_mpi_test(NAME compose.distribute.np${np} NP ${np} TIMEOUT 90
                     COMMAND $<TARGET_FILE:compose_distribute_test> ${CMAKE_CURRENT_BINARY_DIR})
endforeach()

# The same contract on the simulated Delta (SMPI), at 64 nodes always and at 512 nodes with
# -DDELTA_LONG_TESTS=ON (the simulation of 512 ranks takes many minutes of one core).
option(DELTA_LONG_TESTS "also run the long SMPI tests (512 simulated nodes)" OFF)
if(DELTA_HAVE_SMPI)
  set(smpi_counts 64)
  if(DELTA_LONG_TESTS)
    list(APPEND smpi_counts 512)
  endif()
  foreach(np ${smpi_counts})
    add_test(NAME compose.smpi.contract.np${np}
             COMMAND sh ${DELTA_SMPIRUN_DELTA} -np ${np}
                     ${DELTA_SMPI_BIN_DIR}/tests/compose/compose_contract_smpi --quick)
    set_tests_properties(compose.smpi.contract.np${np} PROPERTIES TIMEOUT 1800 LABELS smpi
                         PASS_REGULAR_EXPRESSION "compose_contract: ${np} nodes, [0-9]+ cases per node, 0 failures")
  endforeach()
  # The modern schemes' contract on all 512 nodes, always (the paper's seven at 512 with
  # DELTA_LONG_TESTS): the quick cases of one scheme.
  foreach(scheme direct radixk swap23)
    add_test(NAME compose.smpi.contract.np512.${scheme}
             COMMAND sh ${DELTA_SMPIRUN_DELTA} -np 512
                     ${DELTA_SMPI_BIN_DIR}/tests/compose/compose_contract_smpi --quick ${scheme})
    set_tests_properties(compose.smpi.contract.np512.${scheme} PROPERTIES TIMEOUT 1800 LABELS smpi
                         PASS_REGULAR_EXPRESSION "compose_contract: 512 nodes, [0-9]+ cases per node, 0 failures")
  endforeach()
  # Every scheme on all 512 nodes of the 16 x 32 Delta, always: Teapot at size factor 4 (992
  # triangles, fewer than two per node), 128 x 128 (32 pixels a node after PP), frames 1 and 2
  # of a 2-frame zoom (the first and the last view), the gathered picture against node 0's
  # one-node render (--check exits 1 on any difference). 5 to 10 s of host CPU each.
  foreach(scheme bs pp ppb dpf dpfl dpfs dpfsl direct radixk swap23)
    add_test(NAME compose.smpi.check.np512.${scheme}
             COMMAND ${CMAKE_COMMAND} -DEXPECT=zero
                     "-DREGEX=frame  1  check: identical to the one-node render.*frame  2  check: identical to the one-node render"
                     "-DCMD=sh;${DELTA_SMPIRUN_DELTA};-np;512;${DELTA_SMPI_BIN_DIR}/delta_renderer/delta_sortlast_smpi;--scene;teapot;--size-factor;4;--res;128;--frames;2;--check;--scheme;${scheme}"
                     -P ${COMPOSE_TEST_DIR}/run_expect.cmake)
    set_tests_properties(compose.smpi.check.np512.${scheme} PROPERTIES TIMEOUT 600 LABELS smpi)
  endforeach()
  # The i860 cost model (docs/COST_MODEL.md): simulated times are deterministic; the calibration
  # reads only the two cells of paper_claims.json's "calibration"; the committed constants give
  # those cells. 512 x 512, 20 frames, as the cells (a few seconds of host time per run).
  find_program(DELTA_PYTHON3 NAMES python3)
  set(COST_TESTS ${DELTA_PYTHON3} ${COMPOSE_TEST_DIR}/cost_model_tests.py)
  set(CLAIMS ${PROJECT_SOURCE_DIR}/bench/paper_claims.json)
  if(DELTA_PYTHON3)
    foreach(scheme pp ppb dpf dpfsl)
      add_test(NAME compose.smpi.cost.determinism.${scheme}
               COMMAND ${COST_TESTS} determinism ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR} ${scheme} 8)
      set_tests_properties(compose.smpi.cost.determinism.${scheme} PROPERTIES TIMEOUT 300 LABELS smpi)
    endforeach()
    add_test(NAME bench.calibration_isolation
             COMMAND ${COST_TESTS} isolation ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR} ${CLAIMS})
    add_test(NAME compose.smpi.cost.reproduces_cells
             COMMAND ${COST_TESTS} reproduces ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR} ${CLAIMS} 1e-4)
    set_tests_properties(bench.calibration_isolation compose.smpi.cost.reproduces_cells
                         PROPERTIES TIMEOUT 600 LABELS smpi)
    add_test(NAME bench.platforms_current COMMAND ${COST_TESTS} platforms ${PROJECT_SOURCE_DIR})
    set_tests_properties(bench.platforms_current PROPERTIES TIMEOUT 60
                         PASS_REGULAR_EXPRESSION "platforms: [0-9]+ files as gen_platforms.py writes them")
  endif()
endif()

# delta_sortlast on 4 ranks: every scheme's gathered picture equals the one-node render (--check)
# for all 20 frames of the zoom-in at a low resolution; DPFS/DPFSL poll every 300 triangles here to
# bound CI time under mpi_yield_when_idle (the paper's 30 runs in compose.check.dpfsl.poll30).
if(TARGET delta_sortlast)
  set(SORTLAST $<TARGET_FILE:delta_sortlast>)
  set(EXPECT ${CMAKE_COMMAND})
  set(EXPECT_SCRIPT -P ${COMPOSE_TEST_DIR}/run_expect.cmake)
  foreach(scheme bs pp ppb dpf dpfl dpfs dpfsl direct radixk swap23)
    set(extra "")
    if(scheme MATCHES "^dpfs")
      set(extra --poll-every 300)
    endif()
    delta_add_mpi_test(NAME compose.check.${scheme}.teapot NP 4 TIMEOUT 120
                       COMMAND ${SORTLAST} --scene teapot --scheme ${scheme} --check --res 64 --quiet ${extra})
  endforeach()
  # the default under a real MPI, auto (each frame's n from the last), over 4 frames, and the
  # paper's n = 30
  delta_add_mpi_test(NAME compose.check.dpfsl.default NP 4 TIMEOUT 120
                     COMMAND ${SORTLAST} --scene teapot --scheme dpfsl --check --res 128 --frames 4 --quiet)
  delta_add_mpi_test(NAME compose.check.dpfsl.poll30 NP 4 TIMEOUT 120
                     COMMAND ${SORTLAST} --scene teapot --scheme dpfsl --check --res 128 --frame 20 --poll-every 30 --quiet)
  # the other scenes, the last frame (fullest screen), a sparse and a full scheme
  foreach(scene tetra lattice tree mountain)
    foreach(scheme dpfl ppb)
      delta_add_mpi_test(NAME compose.check.${scheme}.${scene} NP 4 TIMEOUT 120
                         COMMAND ${SORTLAST} --scene ${scene} --scheme ${scheme} --check --res 64 --frame 20 --quiet)
    endforeach()
  endforeach()
  # delta_render itself, given a sort-last option, runs the same driver
  foreach(scheme pp dpfl dpfsl)
    delta_add_mpi_test(NAME compose.delta_render.check.${scheme} NP 4 TIMEOUT 120
                       COMMAND $<TARGET_FILE:delta_render> --scene teapot --scheme ${scheme} --check --res 64 --frame 20 --quiet)
  endforeach()
  # other shapes and distributions
  delta_add_mpi_test(NAME compose.check.dpf.mesh4x1.interleave NP 4 TIMEOUT 120
                     COMMAND ${SORTLAST} --scene teapot --scheme dpf --mesh 4x1 --distribute interleave --check --res 64 --frame 10 --quiet)
  delta_add_mpi_test(NAME compose.check.pp.mesh3x2.group NP 6 TIMEOUT 120
                     COMMAND ${SORTLAST} --scene teapot --scheme pp --mesh 3x2 --distribute group --check --res 64 --frame 10 --quiet)
  delta_add_mpi_test(NAME compose.check.dpfs.np3 NP 3 TIMEOUT 120
                     COMMAND ${SORTLAST} --scene teapot --scheme dpfs --check --res 64 --frame 1 --quiet)
  # fewer triangles than nodes (node 3 gets none), and a frame with nothing on screen
  delta_add_mpi_test(NAME compose.check.three_triangles NP 4 TIMEOUT 120
                     COMMAND ${SORTLAST} --scene ${COMPOSE_TEST_DIR}/data/three.nff --scheme dpfsl --check --frames 2 --quiet)
  delta_add_mpi_test(NAME compose.check.empty_frame NP 4 TIMEOUT 120
                     COMMAND ${SORTLAST} --scene ${COMPOSE_TEST_DIR}/data/backfacing.nff --scheme ppb --check --frames 2 --quiet)
  # The pre-processing of DPF and DPFL, and of PPB with --ppb-boxes list, takes the rasteriser's
  # list of the pixels it drew, not the screen (none scanned, every active pixel queued;
  # docs/COMPOSITION.md), 2 ranks; PPB's default (the paper's) is one pass over the screen, and
  # DPF's and DPFL's --dpf-queues scan one over the half of it that the other node owns.
  foreach(run "dpf;dpf;" "dpfl;dpfl;" "ppb;ppb;--ppb-boxes;list" "ppb.scan;ppb;" "dpf.scan;dpf;--dpf-queues;scan"
              "dpfl.scan;dpfl;--dpf-queues;scan")
    list(GET run 0 name)
    list(GET run 1 scheme)
    list(SUBLIST run 2 -1 extra)
    set(mode list)
    set(scanned 16384)
    if(name MATCHES "scan$")
      set(mode scan)
    endif()
    if(name MATCHES "^dpf")
      set(scanned 8192)
    endif()
    set(report ${CMAKE_CURRENT_BINARY_DIR}/active_list_${name}.json)
    add_test(NAME compose.check.active_list.${name}
             COMMAND ${CMAKE_COMMAND} -DREPORT=${report} -DSCREEN=16384 -DMODE=${mode} -DSCANNED=${scanned}
                     "-DCMD=${DELTA_MPIEXEC};${DELTA_MPIRUN_FLAGS};-np;2;${SORTLAST};--scene;teapot;--scheme;${scheme};${extra};--res;128;--frames;2;--check;--quiet;--report;${report}"
                     -P ${COMPOSE_TEST_DIR}/active_list_report.cmake)
    set_tests_properties(compose.check.active_list.${name} PROPERTIES TIMEOUT 120 LABELS mpi PROCESSORS 2)
  endforeach()
  # The clear of a tracked Z-buffer (what was drawn and what the composition wrote) leaves it as
  # a full clear would: --check fails a frame on any pixel the clear left, and on any picture
  # that differs, over 8 frames of the zoom-in; one mesh row (1 x 2) and two rows of three
  # (2 x 3: phase 1 fills row neighbours' parts).
  foreach(scheme ppb dpf dpfl dpfs dpfsl)
    foreach(np 2 6)
      delta_add_mpi_test(NAME compose.check.clear.${scheme}.np${np} NP ${np} TIMEOUT 120
                         COMMAND ${SORTLAST} --scene teapot --scheme ${scheme} --res 128 --frames 8 --check --quiet)
    endforeach()
  endforeach()
  # the same with DPF's and DPFL's queues from the paper's pass over the Z-buffer (--dpf-queues scan)
  foreach(scheme dpf dpfl)
    delta_add_mpi_test(NAME compose.check.clear.${scheme}.scan.np6 NP 6 TIMEOUT 120
                       COMMAND ${SORTLAST} --scene teapot --scheme ${scheme} --dpf-queues scan --res 128 --frames 8 --check --quiet)
  endforeach()
  # bad use: a clear message, a non-zero exit on every rank, no hang
  set(MPI_RUN ${DELTA_MPIEXEC} ${DELTA_MPIRUN_FLAGS})
  add_test(NAME compose.bad.bs_on_6
           COMMAND ${EXPECT} -DEXPECT=nonzero "-DREGEX=power-of-two.*6 nodes"
                   "-DCMD=${MPI_RUN};-np;6;${SORTLAST};--scene;teapot;--scheme;bs" ${EXPECT_SCRIPT})
  add_test(NAME compose.bad.mesh_does_not_fit
           COMMAND ${EXPECT} -DEXPECT=nonzero "-DREGEX=--mesh 3x2"
                   "-DCMD=${MPI_RUN};-np;4;${SORTLAST};--scene;teapot;--mesh;3x2" ${EXPECT_SCRIPT})
  add_test(NAME compose.bad.unknown_scheme
           COMMAND ${EXPECT} -DEXPECT=nonzero "-DREGEX=--scheme: 'dpx'"
                   "-DCMD=${MPI_RUN};-np;2;${SORTLAST};--scene;teapot;--scheme;dpx" ${EXPECT_SCRIPT})
  add_test(NAME compose.bad.missing_scene
           COMMAND ${EXPECT} -DEXPECT=nonzero "-DREGEX=/nonexistent.tri: cannot open"
                   "-DCMD=${MPI_RUN};-np;3;${SORTLAST};--scene;/nonexistent.tri;--scheme;dpfl" ${EXPECT_SCRIPT})
  # --dump-subimages: one .zc per rank, 64 x 64 x (4 + 4) bytes
  set(DUMP ${CMAKE_CURRENT_BINARY_DIR}/dump)
  add_test(NAME compose.dump_subimages
           COMMAND ${EXPECT} -DEXPECT=zero "-DFILES=${DUMP}/rank-000.zc=32768;${DUMP}/rank-001.zc=32768"
                   "-DCMD=${MPI_RUN};-np;2;${SORTLAST};--scene;teapot;--res;64;--frame;20;--quiet;--dump-subimages;${DUMP};--report;${DUMP}/report.json" ${EXPECT_SCRIPT})
  set_tests_properties(compose.bad.bs_on_6 compose.bad.mesh_does_not_fit compose.bad.unknown_scheme
                       compose.bad.missing_scene compose.dump_subimages PROPERTIES TIMEOUT 60 PROCESSORS 2)
endif()
