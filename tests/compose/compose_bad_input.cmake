# delta_compose given bad input: every case ends every rank with a message naming the problem, a
# non-zero status, no picture, and no hang (the timeout).
#   cmake -DRENDER=... -DCOMPOSE=... -DMPIEXEC=... -DMPIFLAGS=a|b -DOUT=dir -P compose_bad_input.cmake
string(REPLACE "|" ";" MPIFLAGS "${MPIFLAGS}")
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
execute_process(COMMAND ${MPIEXEC} ${MPIFLAGS} -np 3 ${RENDER} --scene tetra --frame 10 --res 64 --scheme pp
                        --dump-subimages ${OUT}/good --quiet
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "delta_render --dump-subimages failed (${rc}):\n${out}\n${err}")
endif()
function(case name np dir want status)
  file(REMOVE ${OUT}/${name}.png)
  execute_process(COMMAND ${MPIEXEC} ${MPIFLAGS} -np ${np} ${COMPOSE} --input ${dir} --png ${OUT}/${name}.png ${ARGN}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
  if(rc EQUAL 0 OR NOT err MATCHES "${want}" OR EXISTS ${OUT}/${name}.png)
    message(FATAL_ERROR "${name}: expected a failure matching '${want}' and no picture (status ${rc}):\n${out}\n${err}")
  endif()
  if(status AND NOT rc EQUAL ${status} AND NOT rc MATCHES "^${status}$")
    message(FATAL_ERROR "${name}: status ${rc}, expected ${status}:\n${err}")
  endif()
  message(STATUS "${name}: ${rc}: ${want}")
endfunction()
function(copy_good name)
  file(REMOVE_RECURSE ${OUT}/${name})
  file(COPY ${OUT}/good/ DESTINATION ${OUT}/${name})
endfunction()
# a file count that is not the job's ranks
case(count_mismatch 2 ${OUT}/good "holds 3 rank files .* for a job of 2 ranks" 2)
# a missing rank file (a gap)
copy_good(gap)
file(REMOVE ${OUT}/gap/rank-001.zc)
case(gap 3 ${OUT}/gap "rank-002.zc: a rank is missing" 2)
# no such folder
case(no_dir 2 ${OUT}/nowhere "nowhere: No such file or directory" 2)
# a file of the wrong size
copy_good(short)
file(READ ${OUT}/short/rank-002.zc head LIMIT 100 HEX)
file(WRITE ${OUT}/short/rank-002.zc "0123456789")
case(wrong_size 3 ${OUT}/short "rank 2: .*rank-002.zc: 10 bytes; a 64 x 64 sub-image is 32768" 2)
# a NaN depth: the rank that has it names the pixel, the others name the rank
copy_good(nan)
execute_process(COMMAND python3 -c "import struct,sys; f=open(sys.argv[1],'r+b'); f.seek(4*70); f.write(struct.pack('<f', float('nan')))" ${OUT}/nan/rank-001.zc)
case(nan_depth 3 ${OUT}/nan "rank 1: the depth at row 1, column 6 is nan.*|rank 1's image is bad" 1)
# a depth outside [0, 1]
copy_good(big)
execute_process(COMMAND python3 -c "import struct,sys; f=open(sys.argv[1],'r+b'); f.seek(4*5); f.write(struct.pack('<f', 2.5))" ${OUT}/big/rank-000.zc)
case(depth_above_one 3 ${OUT}/big "rank 0: the depth at row 0, column 5 is 2.5" 1)
# the same through direct send, whose agreement comes after the exchange: a sender's bad image
# (rank 1) and the display rank's own (rank 0)
case(nan_depth_direct 3 ${OUT}/nan "rank 1: the depth at row 1, column 6 is nan.*|rank 1's image is bad" 1 --scheme direct)
case(depth_above_one_direct 3 ${OUT}/big "rank 0: the depth at row 0, column 5 is 2.5" 1 --scheme direct)
# and through radix-k's single round from the buffers (3 ranks), where every rank sends and
# composites before the agreement (its NaN and two-bad cases below)
case(depth_above_one_radixk 3 ${OUT}/big "rank 0: the depth at row 0, column 5 is 2.5" 1 --scheme radixk)
# DPF and DPFL take another node's pixels from the buffers straight into its queue, a node at a
# time: two bad depths on rank 1, a NaN at row 3 (node 0's under DPFL on the 1 x 3 mesh, met
# first) and 2.5 at row 1 (its own, met later), and the message names the first in screen order
copy_good(two)
execute_process(COMMAND python3 -c "import struct,sys; f=open(sys.argv[1],'r+b'); f.seek(4*(3*64+2)); f.write(struct.pack('<f', float('nan'))); f.seek(4*70); f.write(struct.pack('<f', 2.5))" ${OUT}/two/rank-001.zc)
foreach(scheme dpfl dpf radixk)
  case(two_bad_${scheme} 3 ${OUT}/two "rank 1: the depth at row 1, column 6 is 2.5" 1 --scheme ${scheme})
  case(nan_depth_${scheme} 3 ${OUT}/nan "rank 1: the depth at row 1, column 6 is nan.*|rank 1's image is bad" 1 --scheme ${scheme})
endforeach()
# a FIFO in place of a rank file: refused, never opened (it would block)
copy_good(fifo)
file(REMOVE ${OUT}/fifo/rank-001.zc)
execute_process(COMMAND mkfifo ${OUT}/fifo/rank-001.zc RESULT_VARIABLE rc)
if(rc EQUAL 0)
  case(fifo 3 ${OUT}/fifo "rank-001.zc: not a regular file" 2)
endif()
# a broken description beside the files
copy_good(meta)
file(WRITE ${OUT}/meta/subimages.txt "delta-subimages 1\nwidth -4\n")
case(bad_meta 3 ${OUT}/meta "subimages.txt: not a delta-subimages 1 description" 2)
# a scheme that cannot take the ranks, and a bad option
case(bs_on_3 3 ${OUT}/good "binary swap \\(bs\\) needs a power-of-two node count" 2 --scheme bs)
case(bad_scheme 3 ${OUT}/good "scheme 'xyz' is not one of" 2 --scheme xyz)
case(bad_repeat 2 ${OUT}/good "--repeat: '0' is not a whole number" 2 --repeat 0)
case(bad_collect 2 ${OUT}/good "--collect: 'sideways' is not runs or full" 2 --collect sideways)
