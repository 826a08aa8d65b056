# `cmake --install` of the build into a fresh prefix, then docs/examples built as another project
# would build it (find_package(DeltaCompose)) and run on 1 to 4 ranks, each picture checked.
#   cmake -DBUILD=<build> -DSRC=<source> -DOUT=<scratch> -DMPIEXEC=... -DMPIFLAGS=a;b -P install_consumer.cmake
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD} --prefix ${OUT}/prefix
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc}):\n${out}\n${err}")
endif()
foreach(f include/delta_compose/delta_compose.h include/delta_compose/nx.h lib/cmake/DeltaCompose/DeltaComposeConfig.cmake)
  if(NOT EXISTS ${OUT}/prefix/${f})
    message(FATAL_ERROR "cmake --install did not install ${f}")
  endif()
endforeach()
file(GLOB libs ${OUT}/prefix/lib*/libdelta_compose.a)
if(NOT libs)
  message(FATAL_ERROR "cmake --install did not install libdelta_compose.a")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SRC}/docs/examples -B ${OUT}/example -DCMAKE_PREFIX_PATH=${OUT}/prefix
                        -DCMAKE_C_COMPILER=${CC}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring docs/examples against the installed package failed (${rc}):\n${out}\n${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${OUT}/example RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "building docs/examples failed (${rc}):\n${out}\n${err}")
endif()
foreach(run "1;dpfl" "2;pp" "3;dpfsl" "4;bs" "4;ppb")
  list(GET run 0 np)
  list(GET run 1 scheme)
  execute_process(COMMAND ${MPIEXEC} ${MPIFLAGS} -np ${np} ${OUT}/example/compose_example ${scheme}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
  if(NOT rc EQUAL 0 OR NOT out MATCHES "the picture is right")
    message(FATAL_ERROR "compose_example on ${np} ranks with ${scheme} failed (${rc}):\n${out}\n${err}")
  endif()
  message(STATUS "${out}")
endforeach()
