# Faults in a multi-node job (issue 8 items 2 and 5; docs/HARDENING.md, "Faults" and "Message
# safety"): a node killed in rendering, in the distribution, in each composition phase of each
# scheme family, in the gather, inside a blocking wait; out of memory for its triangles; a
# composition message 4 bytes short or a stray copy of the wrong type. The job must end with a
# message and a non-zero status within 30 s, and never compose a wrong image (--check is on where
# the job could go on). Uses hard_job of bad_jobs.cmake; the faults come from the NX shim's
# NX_FAULT (nx_shim/nx_fault.h, docs/NX.md). Each test is one 2- or 4-rank mpirun of 1 to 5 s.
if(NOT DELTA_MPIEXEC OR NOT TARGET delta_sortlast)
  return()
endif()
set(NX_FAULT_HEADER ${PROJECT_SOURCE_DIR}/nx_shim/nx_fault.h)
set(have_nx_fault OFF)
if(EXISTS ${NX_FAULT_HEADER})
  file(READ ${NX_FAULT_HEADER} fault_text)
  if(fault_text MATCHES "kill-in-wait" AND fault_text MATCHES "truncate" AND fault_text MATCHES "stray")
    set(have_nx_fault ON)
  endif()
endif()
set(SL $<TARGET_FILE:delta_sortlast>)
set(FAULT_TMP ${CMAKE_CURRENT_BINARY_DIR}/tmp_faults)
file(MAKE_DIRECTORY ${FAULT_TMP})
# teapot at size factor 4 (about 1,000 triangles), 64 x 64, 2 frames, on a 2 x 2 mesh: every
# phase has one step, and --check makes node 0 compare each frame with its own one-node render
set(FAULT_RUN --scene teapot --size-factor 4 --res 64 --frames 2 --mesh 2x2 --check)
# msg_types.h: types of step 1 of each phase (the fault fires at the first such send)
set(T_BS0 1000000)
set(T_BS1 1000001)
set(T_PP1 1010001)
set(T_PP2 1020001)
set(T_DPF1 1030001)
set(T_DPF2 1040001)
set(T_DPFS_A 1050000)
set(T_DPFS_B 1060000)
set(T_GATHER_X 1070001)
set(T_GATHER_Y 1080001)
set(T_DIST_DATA 1090001)
set(KILLED "exited on signal 9")

# killed while rendering: SIGKILL 3 s after start (the distribution takes about 1 s), during a
# 1,000-frame run (30 s or more) of which rendering is about three quarters of the time: the kill
# lands where it lands; the test checks that the job ended early, within 30 s, with a status
hard_job(NAME fault.kill_timed_render.pp NP 2 EXIT nonzero REGEX "${KILLED}" ONCE "kill_after.sh: SIGKILL"
         FORBID "summary:" MAX_SECONDS 30 ABSENT ${FAULT_TMP}/timed.json
         COMMAND ${CMAKE_CURRENT_LIST_DIR}/kill_after.sh 1 3 ${SL} --scene mountain --res 128 --frames 1000
                 --scheme pp --report ${FAULT_TMP}/timed.json)

# out of memory for its triangles: node 1's data (ulimit -d) limited to 50,000 KiB, enough for MPI
# and a small run (between 20 and 25 MB) but not for its 1,048,576 triangles of Mountain at size
# factor 10 (50 MB more): margins of about 25 MB both ways. ASan reserves its shadow memory at
# start, which no such limit allows, so not in the sanitizer build.
if(NOT DELTA_SANITIZE)
  hard_job(NAME fault.out_of_memory NP 2 EXIT 1 ONCE "out of memory"
           REGEX "distribute: node 1: out of memory for 1048576 triangles" ABSENT ${FAULT_TMP}/oom.json
           COMMAND ${CMAKE_CURRENT_LIST_DIR}/rank_limit.sh 1 50000 ${SL} --scene mountain --size-factor 10
                   --res 64 --frames 1 --scheme pp --report ${FAULT_TMP}/oom.json)
endif()

if(NOT have_nx_fault)
  return()
endif()

# hard_fault(name scheme NX_FAULT [extra options...]): killed, the job ends with mpirun's note
function(hard_kill name scheme fault)
  hard_job(NAME fault.kill.${name} NP 4 EXIT nonzero REGEX "${KILLED}" ONCE "NX_FAULT fired"
           FORBID "summary:|pixels differ" ENVIRONMENT NX_FAULT=${fault}
           ABSENT ${FAULT_TMP}/${name}.json ${FAULT_TMP}/${name}-1.png ${FAULT_TMP}/${name}-2.png
           COMMAND ${SL} ${FAULT_RUN} --scheme ${scheme} ${ARGN} --report ${FAULT_TMP}/${name}.json)
endfunction()
# DPFS/DPFSL with 64-byte buffers send while they render: the first A-type send is mid-rendering
hard_kill(render.dpfs dpfs kill:1:${T_DPFS_A} --buffer-bytes 64)
hard_kill(distribution pp kill:0:${T_DIST_DATA})
hard_kill(bs.stage0 bs kill:1:${T_BS0})
hard_kill(bs.stage1 bs kill:2:${T_BS1})
hard_kill(pp.phase1 pp kill:1:${T_PP1})
hard_kill(pp.phase2 pp kill:1:${T_PP2})
hard_kill(ppb.phase1 ppb kill:3:${T_PP1})
hard_kill(ppb.phase2 ppb kill:3:${T_PP2})
hard_kill(dpf.phase1 dpf kill:1:${T_DPF1})
hard_kill(dpf.phase2 dpf kill:1:${T_DPF2})
hard_kill(dpfl.phase1 dpfl kill:2:${T_DPF1})
hard_kill(dpfl.phase2 dpfl kill:2:${T_DPF2})
# with 64 KB buffers nothing fills while rendering: the first A and B sends are the flushes of
# the second and third loops of §4.7
hard_kill(dpfs.a dpfs kill:1:${T_DPFS_A} --buffer-bytes 65536)
hard_kill(dpfs.b dpfs kill:1:${T_DPFS_B} --buffer-bytes 65536)
hard_kill(dpfsl.a dpfsl kill:3:${T_DPFS_A} --buffer-bytes 65536)
hard_kill(dpfsl.b dpfsl kill:3:${T_DPFS_B} --buffer-bytes 65536)
hard_kill(gather.x pp kill:1:${T_GATHER_X})
hard_kill(gather.y dpfsl kill:2:${T_GATHER_Y})
# the second frame's gather: frame 1's PNG is written and complete, frame 2's never appears
hard_job(NAME fault.kill.gather.frame2 NP 4 EXIT nonzero REGEX "${KILLED}" ONCE "NX_FAULT fired"
         FORBID "summary:|pixels differ" ENVIRONMENT NX_FAULT=kill:1:${T_GATHER_X}:2
         ABSENT ${FAULT_TMP}/g2-2.png ${FAULT_TMP}/g2.json
         COMMAND ${SL} ${FAULT_RUN} --scheme dpf --png ${FAULT_TMP}/g2-%d.png --report ${FAULT_TMP}/g2.json)
# inside a blocking wait (the 5th of node 3: in the first frame's composition or gather)
hard_kill(in_wait dpf kill-in-wait:3:5)
hard_kill(in_wait.bs bs kill-in-wait:1:6)

# a composition message 4 bytes short: the active-pixel messages of DPF, DPFL, DPFS and DPFSL
# carry a pixel count (pixel_queue.h) that pixel_msg_count checks against the length
function(hard_truncate name scheme fault regex)
  hard_job(NAME fault.truncate.${name} NP 4 EXIT 1 REGEX "${regex}" ONCE "compose: node [0-9]+: message type"
           FORBID "pixels differ|summary:" ENVIRONMENT NX_FAULT=${fault}
           ABSENT ${FAULT_TMP}/t_${name}.json
           COMMAND ${SL} ${FAULT_RUN} --scheme ${scheme} ${ARGN} --report ${FAULT_TMP}/t_${name}.json)
endfunction()
# (an empty last message is a bare 12-byte header: cut to 8, it is shorter than its header)
set(short ": ([0-9]+ pixels do not fill its [0-9]+ bytes|[0-9]+ bytes, shorter than its header)")
hard_truncate(dpf.phase1 dpf truncate:1:${T_DPF1} "compose: node [0-9]+: message type ${T_DPF1} from node 1${short}")
hard_truncate(dpf.phase2 dpf truncate:1:${T_DPF2} "compose: node [0-9]+: message type ${T_DPF2} from node 1${short}")
hard_truncate(dpfl.phase1 dpfl truncate:2:${T_DPF1} "compose: node [0-9]+: message type ${T_DPF1} from node 2${short}")
hard_truncate(dpfl.phase2 dpfl truncate:2:${T_DPF2} "compose: node [0-9]+: message type ${T_DPF2} from node 2${short}")
hard_truncate(dpfs.a dpfs truncate:1:${T_DPFS_A} "compose: node [0-9]+: message type ${T_DPFS_A} from node 1${short}")
hard_truncate(dpfs.b dpfs truncate:1:${T_DPFS_B} "compose: node [0-9]+: message type ${T_DPFS_B} from node 1${short}")
hard_truncate(dpfsl.a dpfsl truncate:3:${T_DPFS_A} "compose: node [0-9]+: message type ${T_DPFS_A} from node 3${short}")
hard_truncate(dpfsl.b dpfsl truncate:3:${T_DPFS_B} "compose: node [0-9]+: message type ${T_DPFS_B} from node 3${short}")

# a stray copy of the next stage's type, longer than that stage's receive. Node 0's stage-2
# receive takes whichever of the copy (from node 1) and node 2's own message it finds first; node 2
# does not wait for node 1, so either comes first: the copy is NX's EQMSGLONG, or it is left over
# after the frame (CI saw both)
hard_job(NAME fault.stray.bs NP 4 EXIT 1 ONCE "EQMSGLONG|a stray message after frame"
         REGEX "nx: node 0: EQMSGLONG: message of type ${T_BS1} from node 1 is 16384 bytes, longer than the receive buffer of 8192 bytes|node 0: a stray message after frame 1: type ${T_BS1} from node 1, 16384 bytes"
         FORBID "pixels differ|summary:" ENVIRONMENT NX_FAULT=stray:1:${T_BS0}
         COMMAND ${SL} --scene teapot --size-factor 4 --res 64 --frames 2 --mesh 1x4 --check --scheme bs)

# The checks of PP, PPB, BS, the gather and the DPF streams, and the stray check after each frame
# (pixel_queue.h's portion_msg_check, pixel_msg_check_sender, compose_leftover_check): registered
# once the composition files call them (each test when its file does), so that main stays green
# until then. docs/HARDENING.md, "Message safety", has what these runs did before.
function(hard_uses var file what)
  set(${var} OFF PARENT_SCOPE)
  if(EXISTS ${PROJECT_SOURCE_DIR}/delta_renderer/${file})
    file(READ ${PROJECT_SOURCE_DIR}/delta_renderer/${file} text)
    if(text MATCHES "${what}")
      set(${var} ON PARENT_SCOPE)
    endif()
  endif()
endfunction()
hard_uses(pp_checks compose/compose_pp.cpp portion_msg_check)
hard_uses(bs_checks compose/compose_bs.cpp portion_msg_check)
hard_uses(ppb_checks compose/compose_ppb.cpp portion_msg_check)
hard_uses(gather_checks compose/gather.cpp portion_msg_check)
hard_uses(dpf_checks compose/compose_dpf.cpp pixel_msg_check_sender)
hard_uses(stray_checks sortlast/sortlast.cpp compose_leftover_check)
set(portion_short "compose: node [0-9]+: message type [0-9]+ from node [0-9]+: [0-9]+ bytes(. expected [0-9]+ bytes| with a header no message of this step has)")
function(hard_bad_message name mesh scheme fault regex)
  # (the messages hold a ';', which would split a list of matches: ONCE counts their heads)
  hard_job(NAME fault.${name} NP 4 EXIT 1 REGEX "${regex}"
           ONCE "compose: node [0-9]+: message type [0-9]+ from|a stray message after frame"
           FORBID "pixels differ|summary:" ENVIRONMENT NX_FAULT=${fault}
           ABSENT ${FAULT_TMP}/m_${name}-1.png ${FAULT_TMP}/m_${name}-2.png
           COMMAND ${SL} --scene teapot --size-factor 4 --res 64 --frames 2 --mesh ${mesh} --check
                   --scheme ${scheme} --png ${FAULT_TMP}/m_${name}-%d.png)
endfunction()
if(pp_checks)
  hard_bad_message(truncate.pp.phase1 2x2 pp truncate:1:${T_PP1} "${portion_short}")
  hard_bad_message(truncate.pp.phase2 1x4 pp truncate:1:${T_PP2} "${portion_short}")
endif()
if(bs_checks)
  hard_bad_message(truncate.bs.stage1 2x2 bs truncate:1:${T_BS1} "${portion_short}")
endif()
if(ppb_checks)
  hard_bad_message(truncate.ppb.phase1 2x2 ppb truncate:1:${T_PP1} "${portion_short}")
  hard_bad_message(truncate.ppb.phase2 1x4 ppb truncate:1:1020002 "${portion_short}")
endif()
if(gather_checks)
  hard_bad_message(truncate.gather.x 2x2 dpf truncate:1:${T_GATHER_X} "${portion_short}")
  hard_bad_message(truncate.gather.y 2x2 pp truncate:2:${T_GATHER_Y} "${portion_short}")
  # node 0 takes whichever of the stray copy (from node 1) and node 2's own message comes first:
  # the copy fails the length and sender check, or it is left over after the frame
  hard_bad_message(stray.gather.x 1x4 dpf stray:1:${T_GATHER_X}
                   "compose: node 0: message type 1070002 from node 1: [0-9]+ bytes. expected [0-9]+ bytes from node 2|node 0: a stray message after frame 1: type 1070002 from node 1")
endif()
if(dpf_checks)
  # (as in the gather: the copy is caught by the sender check, or left over after the frame)
  hard_bad_message(stray.dpf.phase2 1x4 dpf stray:1:${T_DPF2}
                   "compose: node [0-9]+: message type 1040002 from node 1. this step's sender is node [0-9]+|node [0-9]+: a stray message after frame 1: type 1040002 from node 1")
  hard_bad_message(stray.dpfl.phase2 1x4 dpfl stray:1:${T_DPF2}
                   "compose: node [0-9]+: message type 1040002 from node 1. this step's sender is node [0-9]+|node [0-9]+: a stray message after frame 1: type 1040002 from node 1")
endif()
if(stray_checks)
  set(stray_left "node [0-9]+: a stray message after frame 1: type [0-9]+ from node [0-9]+, [0-9]+ bytes")
  hard_bad_message(stray.pp.phase2 1x4 pp stray:1:${T_PP2} "${stray_left}")
  hard_bad_message(stray.ppb.phase2 1x4 ppb stray:1:${T_PP2} "${stray_left}")
  hard_bad_message(stray.dpf.phase1 2x2 dpf stray:1:${T_DPF1} "${stray_left}")
  hard_bad_message(stray.dpfs.a 2x2 dpfs stray:1:${T_DPFS_A} "${stray_left}")
  hard_bad_message(stray.dpfsl.b 2x2 dpfsl stray:1:${T_DPFS_B} "${stray_left}")
  hard_bad_message(stray.gather.y 2x2 pp stray:2:${T_GATHER_Y} "${stray_left}")
endif()
