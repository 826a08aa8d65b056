# tests/nx: the NX shim under mpirun (1 to 4 ranks) and under smpirun on the simulated Delta
# (16 and 512 nodes). The programs are built in both builds (the SMPI build adds this folder
# from nx_shim/); the tests are registered by the default build only.
foreach(prog nx_smoke nx_conformance nx_globals nx_bad_use nx_fault nx_period nx_stall)
  add_executable(${prog}${DELTA_SUFFIX} ${prog}.c)
  target_link_libraries(${prog}${DELTA_SUFFIX} nx)
endforeach()
if(DELTA_SMPI)
  return()
endif()

set(NX_EXPECT_FAILURE ${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.sh)

# ---- the eager limit the shim gives Open MPI (NX's system buffers; docs/NX.md, "Eager sends"):
# room for a 4 KB NX message by default, Open MPI's own 4096 with NX_EAGER_BYTES=0, the chosen
# one with NX_EAGER_BYTES=N, and the user's --mca kept over either
add_executable(nx_eager nx_eager.c)
target_link_libraries(nx_eager nx)
foreach(case default:4160: zero:4096:-x|NX_EAGER_BYTES=0 chosen:16384:-x|NX_EAGER_BYTES=16384
             user_mca:2048:-x|NX_EAGER_BYTES=16384|--mca|btl_vader_eager_limit|2048
             user_mca_default:2048:--mca|btl_vader_eager_limit|2048)
  string(REPLACE ":" ";" case "${case}")
  list(GET case 0 name)
  list(GET case 1 bytes)
  list(GET case 2 launch)
  string(REPLACE "|" ";" launch "${launch}")
  delta_add_mpi_test(NAME nx.eager.${name} NP 2 TIMEOUT 60 COMMAND ${launch} $<TARGET_FILE:nx_eager> ${bytes})
  set_tests_properties(nx.eager.${name} PROPERTIES
                       PASS_REGULAR_EXPRESSION "nx_eager: 2 nodes, btl_vader_eager_limit ${bytes} on every node")
endforeach()

# ---- messages held before their receive (docs/NX.md, "System buffers"): 20 rounds, each message
# taken while node 0 waits in a gsync and only then received; the held messages share one buffer
# (one per round if each went back to malloc), and every byte arrives
add_executable(nx_sysbuf nx_sysbuf.c)
target_link_libraries(nx_sysbuf nx)
foreach(np 2 3)
  add_test(NAME nx.sysbuf.np${np}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/expect_lines.sh
                   "nx_sysbuf: 20 rounds of 300000 bytes, 0 wrong"
                   "nx: node 0: 20 messages held before their receive, in 1 system buffers made [(]300000 bytes[)]"
                   -- ${DELTA_MPIEXEC} ${DELTA_MPIRUN_FLAGS} -np ${np} -x NX_STATS=1 $<TARGET_FILE:nx_sysbuf> 20 300000)
  set_tests_properties(nx.sysbuf.np${np} PROPERTIES TIMEOUT 60 LABELS mpi PROCESSORS 2)
endforeach()

# ---- waiting with more nodes than cores (docs/NX.md, "Waiting"): the shim's waits yield, so it
# turns off Open MPI's yield at every empty poll (on by default when mpirun oversubscribes) unless
# the user set it. Plain mpirun here: delta_add_mpi_test's flags set it. On the 2-core CI machine
# 4 ranks oversubscribe.
cmake_host_system_information(RESULT delta_cores QUERY NUMBER_OF_LOGICAL_CORES)
if(delta_cores LESS 4)
  add_test(NAME nx.wait.oversubscribed
           COMMAND ${DELTA_MPIEXEC} --allow-run-as-root --oversubscribe --mca btl self,vader --bind-to none
                   -np 4 $<TARGET_FILE:nx_eager> 0 mpi_yield_when_idle)
  set_tests_properties(nx.wait.oversubscribed PROPERTIES TIMEOUT 60 LABELS mpi PROCESSORS 2
                       PASS_REGULAR_EXPRESSION "nx_eager: 4 nodes, mpi_yield_when_idle 0 on every node")
endif()
delta_add_mpi_test(NAME nx.wait.user_mca NP 4 TIMEOUT 60 COMMAND $<TARGET_FILE:nx_eager> 1 mpi_yield_when_idle)
set_tests_properties(nx.wait.user_mca PROPERTIES
                     PASS_REGULAR_EXPRESSION "nx_eager: 4 nodes, mpi_yield_when_idle 1 on every node")

# ---- real MPI: every call and its semantics on 1, 2, 3 and 4 ranks
foreach(np 1 2 3 4)
  delta_add_mpi_test(NAME nx.conformance.np${np} NP ${np} TIMEOUT 120
                     COMMAND $<TARGET_FILE:nx_conformance>)
  set_tests_properties(nx.conformance.np${np} PROPERTIES
                       PASS_REGULAR_EXPRESSION "nx_conformance: ${np} nodes, MPI, 0 failures")
endforeach()
foreach(np 2 3)
  delta_add_mpi_test(NAME nx.smoke.np${np} NP ${np} TIMEOUT 60 COMMAND $<TARGET_FILE:nx_smoke>)
endforeach()
# the host-cost benchmark (bench/nx_hostcost.cpp): every message it times arrives intact
delta_add_mpi_test(NAME nx.hostcost.np3 NP 3 TIMEOUT 60 COMMAND $<TARGET_FILE:nx_hostcost> --rounds 20)
set_tests_properties(nx.hostcost.np3 PROPERTIES PASS_REGULAR_EXPRESSION "nx_hostcost: 0 rounds with a wrong message")
# types above a (pretended) small MPI_TAG_UB take the header path
delta_add_mpi_test(NAME nx.big_types.tag_limit NP 3 TIMEOUT 60
                   COMMAND -x NX_TAG_LIMIT=300 $<TARGET_FILE:nx_conformance>)
set_tests_properties(nx.big_types.tag_limit PROPERTIES
                     PASS_REGULAR_EXPRESSION "nx_conformance: 3 nodes, MPI, 0 failures")
delta_add_mpi_test(NAME nx.globals.np2 NP 2 TIMEOUT 60 COMMAND $<TARGET_FILE:nx_globals>)
# a node returns from main while the others still send to it: everyone ends, status 0
delta_add_mpi_test(NAME nx.exit.early_return NP 3 TIMEOUT 60
                   COMMAND $<TARGET_FILE:nx_bad_use> early)

# ---- bad use: non-zero exit and a message, never a hang
function(nx_expect_failure name np timeout regex)
  add_test(NAME ${name}
           COMMAND ${NX_EXPECT_FAILURE} "${regex}" ${DELTA_MPIEXEC} ${DELTA_MPIRUN_FLAGS}
                   -np ${np} ${ARGN})
  set_tests_properties(${name} PROPERTIES TIMEOUT ${timeout} LABELS "mpi;bad_use" PROCESSORS 2)
endfunction()
set(bad $<TARGET_FILE:nx_bad_use>)
nx_expect_failure(nx.wait.bad_value 2 60 "nx: NX_WAIT='often': expected spin, yield or auto"
  -x NX_WAIT=often $<TARGET_FILE:nx_eager> 0)
nx_expect_failure(nx.eager.bad_value 2 60 "nx: NX_EAGER_BYTES='lots' is not a byte count from 0 to 32768"
  -x NX_EAGER_BYTES=lots $<TARGET_FILE:nx_eager> 0)
nx_expect_failure(nx.bad.eqmsglong 3 60
  "node 1: EQMSGLONG: message of type 77 from node 0 is 8 bytes, longer than the receive buffer of 4 bytes"
  ${bad} eqmsglong)
nx_expect_failure(nx.bad.mesh_syntax 2 60 "--mesh '4by4': expected ROWSxCOLUMNS" ${bad} mesh --mesh 4by4)
nx_expect_failure(nx.bad.mesh_misfit 4 60 "--mesh 3x2 has 6 nodes but the job has 4"
  ${bad} mesh --mesh 3x2)
nx_expect_failure(nx.bad.mesh_missing 2 60 "--mesh needs a value" ${bad} mesh --mesh)
nx_expect_failure(nx.bad.ids 2 60 "out of message ids: 4096 are outstanding" ${bad} ids)
nx_expect_failure(nx.bad.node 2 60 "csend: no node 5 \\(numnodes is 2\\)" ${bad} badnode)
nx_expect_failure(nx.bad.exit_status 3 30 "node 1: exit\\(3\\); ending the job" ${bad} exit)
# a rank killed mid-run ends the whole job, non-zero, within 30 s
nx_expect_failure(nx.bad.rank_dies 3 30 "signal 9|Killed|exited on signal" ${bad} die)
# ---- NX_FAULT (nx_shim/nx_fault.h): each mode fires where asked (tests/nx/nx_fault.c)
set(fault $<TARGET_FILE:nx_fault>)
nx_expect_failure(nx.fault.kill 2 30
  "NX_FAULT fired: node 1 kills itself before send 2 of type 100 \\(24 bytes to node 0\\)"
  -x NX_FAULT=kill:1:100-100:2 ${fault})
nx_expect_failure(nx.fault.kill_in_wait 2 30
  "NX_FAULT fired: node 0 kills itself in blocking wait 2 \\(crecv\\)"
  -x NX_FAULT=kill-in-wait:0:2 ${fault})
nx_expect_failure(nx.fault.bad_spec 2 30 "NX_FAULT='kill:1': missing the message type range"
  -x NX_FAULT=kill:1 ${fault})
delta_add_mpi_test(NAME nx.fault.truncate NP 2 TIMEOUT 30
                   COMMAND -x NX_FAULT=truncate:1:100:3 ${fault})
set_tests_properties(nx.fault.truncate PROPERTIES PASS_REGULAR_EXPRESSION
  "NX_FAULT fired: node 1 truncates send 3 of type 100 to node 0: 28 bytes, not 32.*node 0 got: 100/16 200/16 100/24 200/16 100/28[\r\n]|node 0 got: 100/16 200/16 100/24 200/16 100/28[\r\n].*NX_FAULT fired: node 1 truncates send 3 of type 100 to node 0: 28 bytes, not 32")
delta_add_mpi_test(NAME nx.fault.stray NP 3 TIMEOUT 30
                   COMMAND -x NX_FAULT=stray:1:200:2 ${fault})
set_tests_properties(nx.fault.stray PROPERTIES PASS_REGULAR_EXPRESSION
  "node 0 got: 100/16 200/16 100/24 201/16 200/16 100/32[\r\n]")
delta_add_mpi_test(NAME nx.fault.unset NP 2 TIMEOUT 30 COMMAND ${fault})
set_tests_properties(nx.fault.unset PROPERTIES PASS_REGULAR_EXPRESSION
  "node 0 got: 100/16 200/16 100/24 200/16 100/32[\r\n]")
# ---- period code (tests/nx/nx_period.c): FORCE_TYPE + mynode() as the iPSC headers had it, led,
# and killproc/killcube ending the job with the caller's message
delta_add_mpi_test(NAME nx.period.force_type NP 3 TIMEOUT 60 COMMAND $<TARGET_FILE:nx_period>)
set_tests_properties(nx.period.force_type PROPERTIES
                     PASS_REGULAR_EXPRESSION "nx_period: 3 nodes, FORCE_TYPE \\+ mynode\\(\\): 0 wrong")
nx_expect_failure(nx.period.killproc 3 30
  "nx: node 1: killproc\\(0, 0\\): that node's process ended; a process here is a whole node, so the job ends"
  $<TARGET_FILE:nx_period> killproc)
nx_expect_failure(nx.period.killcube 3 30 "nx: node 2: killcube\\(-1, -1\\): the job ends"
  $<TARGET_FILE:nx_period> killcube)
# ---- a collective while handlers are posted on some nodes (tests/nx/nx_stall.c): every node
# uses the same collective form, every collective's result is right, every request is counted
set(stall $<TARGET_FILE:nx_stall>)
foreach(case np3:one np4:one np4:subset)
  string(REPLACE ":" ";" case "${case}")
  list(GET case 0 np)
  list(GET case 1 who)
  string(REPLACE "np" "" np_n ${np})
  delta_add_mpi_test(NAME nx.handlers.collectives_${who}.${np} NP ${np_n} TIMEOUT 60
                     COMMAND ${stall} collectives ${who})
  set_tests_properties(nx.handlers.collectives_${who}.${np} PROPERTIES PASS_REGULAR_EXPRESSION
                       "nx_stall collectives: ${np_n} nodes, handlers on [0-9]+, 16 collectives, [0-9]+ requests counted, 0 failures")
endforeach()
# ---- a node that ends while others wait for it (docs/NX.md, "Start and end"): the job ends,
# non-zero, naming the ended node and the wait; no collective completes without it
nx_expect_failure(nx.exit.early_gsync 3 30
  "gsync: node 1 has ended \\(returned from main or called exit\\(0\\)\\) without joining this collective"
  ${stall} early_gsync)
nx_expect_failure(nx.exit.early_crecv 3 30
  "crecvx: waits for a message of type 5 from node 1, which has ended"
  ${stall} early_crecv)
# ---- a node that stops making progress: NX_TIMEOUT ends the job naming the wait, and the
# waiting nodes sleep meanwhile (under a fifth of a core each over a 3 s stall)
nx_expect_failure(nx.timeout.stop 3 30
  "node 0: NX_TIMEOUT: crecvx has waited [0-9]+ s for a message of type 5 from node 1, with no message arriving|node 2: NX_TIMEOUT: gsync has waited [0-9]+ s for every node to join it"
  -x NX_TIMEOUT=2 ${stall} stop)
nx_expect_failure(nx.timeout.livelock 3 30
  "NX_TIMEOUT: gsync has waited [0-9]+ s for every node to join it"
  -x NX_TIMEOUT=2 ${stall} livelock)
nx_expect_failure(nx.timeout.bad_value 2 30 "nx: NX_TIMEOUT='soon': expected seconds"
  -x NX_TIMEOUT=soon ${stall} stall 0)
foreach(mode auto spin)
  delta_add_mpi_test(NAME nx.wait.stall_cpu_${mode} NP 3 TIMEOUT 60
                     COMMAND -x NX_WAIT=${mode} ${stall} stall 3)
  set_tests_properties(nx.wait.stall_cpu_${mode} PROPERTIES
    PASS_REGULAR_EXPRESSION "node 0 waited [0-9.]+ s in crecvx using [0-9]+% of a core: low"
    FAIL_REGULAR_EXPRESSION "HIGH")
endforeach()
# a job hung with the watchdog off still ends promptly on SIGTERM (ctest's, a batch system's)
add_test(NAME nx.exit.sigterm
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/ends_after_term.sh 3 10 ${DELTA_MPIEXEC} ${DELTA_MPIRUN_FLAGS}
                 -np 3 -x NX_TIMEOUT=0 ${stall} stop)
set_tests_properties(nx.exit.sigterm PROPERTIES TIMEOUT 60 LABELS "mpi;bad_use" PROCESSORS 2
                     PASS_REGULAR_EXPRESSION "ends_after_term: ended within")
add_test(NAME nx.mesh.good COMMAND ${DELTA_MPIEXEC} ${DELTA_MPIRUN_FLAGS} -np 4 ${bad} mesh --mesh 1x4)
set_tests_properties(nx.mesh.good PROPERTIES TIMEOUT 60 PASS_REGULAR_EXPRESSION "mesh 1x4" PROCESSORS 2)

# ---- the simulated Delta (SMPI twins from the sub-build)
if(DELTA_HAVE_SMPI)
  set(smpi_bin ${DELTA_SMPI_BIN_DIR}/tests/nx)
  delta_add_smpi_test(NAME nx.smpi.conformance.np16 NP 16 TIMEOUT 300
                      PLATFORM ${DELTA_PLATFORM_DIR}/delta_4x4.xml
                      COMMAND ${smpi_bin}/nx_conformance_smpi)
  set_tests_properties(nx.smpi.conformance.np16 PROPERTIES
                       PASS_REGULAR_EXPRESSION "nx_conformance: 16 nodes, SMPI, 0 failures")
  # The conformance program on 512 nodes of the 16 x 32 Delta, all but the all-to-all check
  # (512 x 511 messages in flight at once: minutes of SimGrid's solver; it runs at 16 nodes).
  # About 20 s of CPU (docs/SIMULATED_DELTA.md).
  add_test(NAME nx.smpi.conformance.np512
           COMMAND env NX_CONF_SKIP=all_to_all ${DELTA_SMPIRUN} -np 512
                   -platform ${DELTA_PLATFORM_DIR}/delta_16x32.xml
                   -hostfile ${DELTA_PLATFORM_DIR}/delta_16x32.hosts
                   --log=xbt_cfg.thres:warning --log=smpi_request.thres:error
                   --log=smpi_mpi.thres:error ${smpi_bin}/nx_conformance_smpi)
  set_tests_properties(nx.smpi.conformance.np512 PROPERTIES TIMEOUT 300 LABELS "smpi"
                       PASS_REGULAR_EXPRESSION "nx_conformance: 512 nodes, SMPI, 0 failures")
  # 512 nodes on the 16 x 32 Delta: ring, reduction, sync, and every node's globals its own.
  delta_add_smpi_test(NAME nx.smpi.smoke.np512 NP 512 TIMEOUT 300
                      PLATFORM ${DELTA_PLATFORM_DIR}/delta_16x32.xml
                      COMMAND ${smpi_bin}/nx_smoke_smpi)
  set_tests_properties(nx.smpi.smoke.np512 PROPERTIES PASS_REGULAR_EXPRESSION "nx_smoke: 512 nodes ok")
  delta_add_smpi_test(NAME nx.smpi.globals.np512 NP 512 TIMEOUT 300
                      PLATFORM ${DELTA_PLATFORM_DIR}/delta_16x32.xml
                      COMMAND ${smpi_bin}/nx_globals_smpi)
  set_tests_properties(nx.smpi.globals.np512 PROPERTIES
                       PASS_REGULAR_EXPRESSION "nx_globals: 512 nodes, 0 with mixed globals")
  delta_add_smpi_test(NAME nx.smpi.globals.np16 NP 16 TIMEOUT 120
                      PLATFORM ${DELTA_PLATFORM_DIR}/delta_4x4.xml
                      COMMAND ${smpi_bin}/nx_globals_smpi)
  set_tests_properties(nx.smpi.globals.np16 PROPERTIES
                       PASS_REGULAR_EXPRESSION "nx_globals: 16 nodes, 0 with mixed globals")
  # the simulated machine is what docs/SIMULATED_DELTA.md says: alpha + beta L within 5%,
  # neighbours and far corners, and contention on a shared link
  foreach(mesh 4x4 16x32)
    string(REPLACE "x" ";" rc ${mesh})
    list(GET rc 0 r)
    list(GET rc 1 c)
    math(EXPR np "${r} * ${c}")
    delta_add_smpi_test(NAME nx.smpi.model.${mesh} NP ${np} TIMEOUT 300
                        PLATFORM ${DELTA_PLATFORM_DIR}/delta_${mesh}.xml
                        COMMAND ${DELTA_SMPI_BIN_DIR}/nx_shim/nx_pingpong_smpi --check --contention)
    set_tests_properties(nx.smpi.model.${mesh} PROPERTIES PASS_REGULAR_EXPRESSION "model check: passed")
  endforeach()
  # the host-cost benchmark (bench/nx_hostcost.cpp) runs and every message it times arrives intact
  delta_add_smpi_test(NAME nx.smpi.hostcost.np16 NP 16 TIMEOUT 120
                      PLATFORM ${DELTA_PLATFORM_DIR}/delta_4x4.xml
                      COMMAND ${DELTA_SMPI_BIN_DIR}/nx_shim/nx_hostcost_smpi --rounds 20)
  set_tests_properties(nx.smpi.hostcost.np16 PROPERTIES
                       PASS_REGULAR_EXPRESSION "nx_hostcost: 0 rounds with a wrong message")
  # bad use under SMPI ends the simulation with a non-zero status and the message
  add_test(NAME nx.smpi.bad.eqmsglong
           COMMAND ${NX_EXPECT_FAILURE} "EQMSGLONG: message of type 77 from node 0"
                   ${DELTA_SMPIRUN_DELTA} -np 4 ${smpi_bin}/nx_bad_use_smpi eqmsglong)
  add_test(NAME nx.smpi.bad.mesh_misfit
           COMMAND ${NX_EXPECT_FAILURE} "--mesh 3x3 has 9 nodes but the job has 8"
                   ${DELTA_SMPIRUN_DELTA} -np 8 ${smpi_bin}/nx_bad_use_smpi mesh --mesh 3x3)
  set_tests_properties(nx.smpi.bad.eqmsglong nx.smpi.bad.mesh_misfit PROPERTIES TIMEOUT 60
                       LABELS "smpi;bad_use")
  # smpirun-delta's fix of SimGrid 3.32's activity lists (nx_shim/smpi_activity_preload.c) is
  # loaded and at work: DPFS's msgdone polls complete receives in tests, and each of those must
  # leave its actor's list (the simulated figures are bench.smpi.sim_figures.*'s to guard)
  add_test(NAME nx.smpi.activity_preload
           COMMAND env DELTA_SMPI_PRELOAD_STATS=1 ${DELTA_SMPIRUN_DELTA} -np 16
                   ${DELTA_SMPI_BIN_DIR}/delta_renderer/delta_render_smpi --scene teapot --scheme dpfs
                   --frames 2 --res 128 --quiet)
  set_tests_properties(nx.smpi.activity_preload PROPERTIES TIMEOUT 120 LABELS "smpi" PASS_REGULAR_EXPRESSION
    "smpi_activity_preload: on \\(SimGrid 3.32\\); [1-9][0-9]* activities taken out of their actor's list after a test, 0 lists left alone")
  # a collective while handlers are posted on one node or on every odd node (SMPI used to mix
  # its blocking and non-blocking collectives there, which SimGrid reports as a deadlock)
  foreach(np 4 16)
    foreach(who one subset)
      add_test(NAME nx.smpi.handlers.collectives_${who}.np${np}
               COMMAND ${DELTA_SMPIRUN_DELTA} -np ${np} ${smpi_bin}/nx_stall_smpi collectives ${who})
      set_tests_properties(nx.smpi.handlers.collectives_${who}.np${np} PROPERTIES TIMEOUT 120
        LABELS "smpi" PASS_REGULAR_EXPRESSION
        "nx_stall collectives: ${np} nodes, handlers on [0-9]+, 16 collectives, [0-9]+ requests counted, 0 failures")
    endforeach()
  endforeach()
  # a deadlocked simulation ends non-zero (SimGrid 3.32 ends it with 0), each node's NX call named
  # by the shim and SimGrid's listing summed up by smpirun-delta; a node that returns from main
  # while the others wait for it in gsync is named too (SimGrid aborts on the send to it)
  set(sstall ${smpi_bin}/nx_stall_smpi)
  add_test(NAME nx.smpi.hang.deadlock
           COMMAND ${NX_EXPECT_FAILURE} "nx: node 1: waits in crecvx for a message of type 5 from node 0"
                   ${DELTA_SMPIRUN_DELTA} -np 4 ${sstall} deadlock)
  add_test(NAME nx.smpi.hang.deadlock_summary
           COMMAND ${NX_EXPECT_FAILURE} "smpirun-delta: the simulation deadlocked: 4 of 4 nodes wait"
                   ${DELTA_SMPIRUN_DELTA} -np 4 ${sstall} deadlock)
  add_test(NAME nx.smpi.exit.early_gsync
           COMMAND ${NX_EXPECT_FAILURE} "nx: node 1: had ended \\(returned from main\\)"
                   ${DELTA_SMPIRUN_DELTA} -np 4 ${sstall} early_gsync)
  add_test(NAME nx.smpi.exit.early_crecv
           COMMAND ${NX_EXPECT_FAILURE} "nx: node 0: waits in crecvx for a message of type 5 from node 1"
                   ${DELTA_SMPIRUN_DELTA} -np 4 ${sstall} early_crecv)
  set_tests_properties(nx.smpi.hang.deadlock nx.smpi.hang.deadlock_summary nx.smpi.exit.early_gsync
                       nx.smpi.exit.early_crecv PROPERTIES TIMEOUT 60 LABELS "smpi;bad_use")
  # smpirun-delta reads the simulation's stderr for a deadlock report: its stdout stays stdout
  add_test(NAME nx.smpi.wrapper.stdout
           COMMAND sh -c "\"$0\" -np 4 \"$1\" 2>/dev/null" ${DELTA_SMPIRUN_DELTA} ${smpi_bin}/nx_period_smpi)
  set_tests_properties(nx.smpi.wrapper.stdout PROPERTIES TIMEOUT 60 LABELS "smpi"
                       PASS_REGULAR_EXPRESSION "nx_period: 4 nodes, FORCE_TYPE \\+ mynode\\(\\): 0 wrong")
  # period code on the simulated Delta (exit(1) there ends the whole simulation)
  add_test(NAME nx.smpi.period.force_type COMMAND ${DELTA_SMPIRUN_DELTA} -np 4 ${smpi_bin}/nx_period_smpi)
  set_tests_properties(nx.smpi.period.force_type PROPERTIES TIMEOUT 60 LABELS "smpi"
                       PASS_REGULAR_EXPRESSION "nx_period: 4 nodes, FORCE_TYPE \\+ mynode\\(\\): 0 wrong")
  add_test(NAME nx.smpi.period.killproc
           COMMAND ${NX_EXPECT_FAILURE} "nx: node 1: killproc\\(0, 0\\): that node's process ended"
                   ${DELTA_SMPIRUN_DELTA} -np 4 ${smpi_bin}/nx_period_smpi killproc)
  set_tests_properties(nx.smpi.period.killproc PROPERTIES TIMEOUT 60 LABELS "smpi;bad_use")
  # NX_FAULT in the SMPI build (a SIGKILL there ends the whole simulation)
  set(sfault ${smpi_bin}/nx_fault_smpi)
  add_test(NAME nx.smpi.fault.kill
           COMMAND ${NX_EXPECT_FAILURE}
                   "NX_FAULT fired: node 1 kills itself before send 2 of type 100 \\(24 bytes to node 0\\)"
                   env NX_FAULT=kill:1:100-100:2 ${DELTA_SMPIRUN_DELTA} -np 4 ${sfault})
  add_test(NAME nx.smpi.fault.kill_in_wait
           COMMAND ${NX_EXPECT_FAILURE}
                   "NX_FAULT fired: node 0 kills itself in blocking wait 2 \\(crecv\\)"
                   env NX_FAULT=kill-in-wait:0:2 ${DELTA_SMPIRUN_DELTA} -np 4 ${sfault})
  add_test(NAME nx.smpi.fault.truncate
           COMMAND env NX_FAULT=truncate:1:100:3 ${DELTA_SMPIRUN_DELTA} -np 4 ${sfault})
  set_tests_properties(nx.smpi.fault.truncate PROPERTIES PASS_REGULAR_EXPRESSION
                       "node 0 got: 100/16 200/16 100/24 200/16 100/28[\r\n]")
  add_test(NAME nx.smpi.fault.stray
           COMMAND env NX_FAULT=stray:1:200:2 ${DELTA_SMPIRUN_DELTA} -np 4 ${sfault})
  set_tests_properties(nx.smpi.fault.stray PROPERTIES PASS_REGULAR_EXPRESSION
                       "node 0 got: 100/16 200/16 100/24 201/16 200/16 100/32[\r\n]")
  set_tests_properties(nx.smpi.fault.kill nx.smpi.fault.kill_in_wait nx.smpi.fault.truncate
                       nx.smpi.fault.stray PROPERTIES TIMEOUT 60 LABELS "smpi;fault")
endif()
