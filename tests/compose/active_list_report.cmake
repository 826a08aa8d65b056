# active_list_report.cmake: a sort-last run's pre-processing looks at no more pixels than were
# drawn. Runs CMD (a ;-list: delta_sortlast ... --check --report REPORT, 2 frames) and reads
# REPORT: on every node and frame of PPB, DPF or DPFL, pixels_scanned must be 0 and
# pixels_queued the frame's active pixels (which --check makes sure are the pixels the renderer
# drew: the driver counts them apart); some node must have drawn something; and the clear of
# frame 2 resets fewer pixels than the screen (what frame 1 drew and composed) but not none.
# With -DMODE=scan (PPB's --ppb-boxes scan, the paper's) the pre-processing is one pass over the
# screen instead: pixels_scanned is SCREEN and nothing is queued; -DSCANNED=K for a pass over K
# pixels (DPF's and DPFL's --dpf-queues scan: the pixels a node does not own, SCREEN - SCREEN / N).
#   cmake -DCMD="mpirun;...;--report;r.json" -DREPORT=r.json -DSCREEN=16384 [-DMODE=scan [-DSCANNED=K]] -P active_list_report.cmake
execute_process(COMMAND ${CMD} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "expected success, got exit status ${rc}")
endif()
file(READ "${REPORT}" json)
string(JSON frames LENGTH "${json}" frames)
if(NOT frames EQUAL 2)
  message(FATAL_ERROR "${REPORT}: ${frames} frames, expected 2")
endif()
set(drawn 0)
math(EXPR last_frame "${frames} - 1")
foreach(f RANGE ${last_frame})
  string(JSON nodes LENGTH "${json}" frames ${f} nodes)
  math(EXPR last_node "${nodes} - 1")
  foreach(n RANGE ${last_node})
    foreach(key active_pixels pixels_scanned pixels_queued pixels_cleared)
      string(JSON ${key} GET "${json}" frames ${f} nodes ${n} ${key})
    endforeach()
    message("frame ${f} node ${n}: active ${active_pixels}, scanned ${pixels_scanned}, queued ${pixels_queued}, cleared ${pixels_cleared}")
    if(MODE STREQUAL "scan")
      if(NOT DEFINED SCANNED)
        set(SCANNED ${SCREEN})
      endif()
      if(NOT pixels_scanned EQUAL SCANNED OR NOT pixels_queued EQUAL 0)
        message(FATAL_ERROR "frame ${f} node ${n}: ${pixels_scanned} pixels scanned, ${pixels_queued} queued; the scan looks at ${SCANNED} pixels and queues none")
      endif()
    else()
      if(NOT pixels_scanned EQUAL 0)
        message(FATAL_ERROR "frame ${f} node ${n}: ${pixels_scanned} pixels scanned before composition")
      endif()
      if(NOT pixels_queued EQUAL active_pixels)
        message(FATAL_ERROR "frame ${f} node ${n}: ${pixels_queued} pixels queued of ${active_pixels} active")
      endif()
    endif()
    math(EXPR drawn "${drawn} + ${active_pixels}")
    if(f EQUAL 1 AND (pixels_cleared EQUAL 0 OR NOT pixels_cleared LESS SCREEN))
      message(FATAL_ERROR "frame 2 node ${n}: the clear reset ${pixels_cleared} pixels of ${SCREEN}")
    endif()
  endforeach()
endforeach()
if(drawn EQUAL 0)
  message(FATAL_ERROR "no node drew anything: the test sees nothing")
endif()
