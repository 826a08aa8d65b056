# delta_compose on a picture smaller than the rank count: 6 x 1 pixels, every one drawn on every
# rank, composed on 7 ranks. Radix-k's single round then sends 6 one-pixel parts and one empty one
# from every rank, the most messages for the fewest pixels its send buffer must hold (an overrun
# of it corrupted the heap until session 14); every scheme's picture must be direct send's.
#   cmake -DCOMPOSE=delta_compose -DMPIEXEC=... -DMPIFLAGS=a|b -DOUT=dir -P tiny_compose.cmake
string(REPLACE "|" ";" MPIFLAGS "${MPIFLAGS}")
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT}/sub)
execute_process(COMMAND python3 -c "
import struct, sys
for r in range(7):
    with open('%s/rank-%03d.zc' % (sys.argv[1], r), 'wb') as f:
        f.write(struct.pack('<6f', *[0.5 - 0.01 * ((r * 3 + p) % 7) for p in range(6)]))
        f.write(bytes([40 * r % 256, 30 * p % 256, 200, 255][k] for p in range(6) for k in range(4)))
" ${OUT}/sub RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "could not write the sub-images")
endif()
foreach(scheme direct radixk pp dpfl swap23)
  execute_process(COMMAND ${MPIEXEC} ${MPIFLAGS} -np 7 ${COMPOSE} --input ${OUT}/sub --size 6x1 --scheme ${scheme}
                          --png ${OUT}/${scheme}.png --repeat 2 --quiet
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
  if(NOT rc EQUAL 0 OR NOT out MATCHES "total [0-9.]+ ms per picture")
    message(FATAL_ERROR "delta_compose --scheme ${scheme} on 7 ranks, 6 x 1 pixels, failed (${rc}):\n${out}\n${err}")
  endif()
  file(SHA256 ${OUT}/${scheme}.png got)
  if(scheme STREQUAL "direct")
    set(want ${got})
  elseif(NOT got STREQUAL want)
    message(FATAL_ERROR "delta_compose --scheme ${scheme} on 7 ranks, 6 x 1 pixels: the picture differs from direct send's")
  endif()
  message(STATUS "${scheme}: direct send's picture")
endforeach()
