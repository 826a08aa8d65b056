# Tests of the one-node renderer (issue 4): unit tests of the pipeline, the programs
# delta_render and imgdiff (messages and exit codes), and the golden pictures.
add_executable(render_tests render_tests.cpp)
target_link_libraries(render_tests PRIVATE delta_render_core spd)

foreach(t fill_rule tiling interpolation lighting culling clipping scale subpixel sink order
          setup_errors zoom table3_stats active_list)
  add_test(NAME render.${t} COMMAND render_tests ${t})
  set_tests_properties(render.${t} PROPERTIES TIMEOUT 120 LABELS render)
endforeach()

# The programs: messages, exit codes, files.
set(RENDER_CLI ${CMAKE_CURRENT_SOURCE_DIR}/cli_check.cmake)
set(RENDER_TMP ${CMAKE_CURRENT_BINARY_DIR}/tmp)
set(RENDER_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(DR $<TARGET_FILE:delta_render>)
set(ID $<TARGET_FILE:imgdiff>)
function(render_cli name mode)
  cmake_parse_arguments(C "" "REGEX;NOT_REGEX;DIR;FILES;FILE;FRAMES;CODE" "CMD" ${ARGN})
  string(REPLACE ";" "|" cmd "${C_CMD}")
  add_test(NAME render.cli.${name}
           COMMAND ${CMAKE_COMMAND} -DMODE=${mode} "-DCMD=${cmd}" "-DREGEX=${C_REGEX}" "-DNOT_REGEX=${C_NOT_REGEX}" -DDIR=${C_DIR}
                   "-DFILES=${C_FILES}" -DFILE=${C_FILE} -DFRAMES=${C_FRAMES} -DCODE=${C_CODE} -P ${RENDER_CLI})
  set_tests_properties(render.cli.${name} PROPERTIES TIMEOUT 120 LABELS render)
endfunction()

render_cli(help pass REGEX "usage: .*--subpixel keep\\|discard" CMD ${DR} --help)
render_cli(no_scene fail REGEX "no scene" CMD ${DR} --frames 3)
render_cli(unknown_option fail REGEX "unknown option '--bogus'" CMD ${DR} --scene tetra --bogus)
render_cli(res_low fail REGEX "--res: 32 out of range \\(64 to 2048\\)" CMD ${DR} --scene tetra --res 32)
render_cli(res_high fail REGEX "--res: 4096 out of range" CMD ${DR} --scene tetra --res 4096)
render_cli(res_text fail REGEX "--res: 'big' is not an integer" CMD ${DR} --scene tetra --res big)
render_cli(res_missing fail REGEX "--res needs a value" CMD ${DR} --scene tetra --res)
render_cli(frame_beyond fail REGEX "--frame 6 is beyond --frames 5" CMD ${DR} --scene tetra --frames 5 --frame 6)
render_cli(subpixel_bad fail REGEX "--subpixel: 'maybe' is not keep or discard" CMD ${DR} --scene tetra --subpixel maybe)
render_cli(cull_bad fail REGEX "--cull: 'sometimes'" CMD ${DR} --scene tetra --cull sometimes)
render_cli(lights_bad fail REGEX "has 1 light\\(s\\); 2 asked for" CMD ${DR} --scene tetra --size-factor 3 --lights 2)
render_cli(zoom_bad fail REGEX "--zoom-start: 'nan' is not a finite number" CMD ${DR} --scene tetra --zoom-start nan)
render_cli(scene_missing fail REGEX "no_such_file.tri" CMD ${DR} --scene ${RENDER_TMP}/no_such_file.tri)
render_cli(nan_camera fail REGEX "nan_from.nff:3: .*not finite" CMD ${DR} --scene ${RENDER_DATA}/nan_from.nff)
render_cli(inf_light fail REGEX "inf_light.nff:9: .*not finite" CMD ${DR} --scene ${RENDER_DATA}/inf_light.nff)
render_cli(png_pattern_bad fail REGEX "only an integer conversion" CMD ${DR} --scene tetra --png out-%s.png)
render_cli(png_no_number fail REGEX "has no frame number" CMD ${DR} --scene tetra --size-factor 3 --frames 2 --png ${RENDER_TMP}/x.png)
# a pattern whose name fits for frame 1 but not for the last frame (1,023 characters, %d)
string(REPEAT "a" 1016 long_name)
render_cli(png_last_frame_too_long fail CODE 2 REGEX "--png: the file name of frame 100000 would be longer than 1023 characters \\('aaaa"
           CMD ${DR} --scene tetra --frames 100000 --png ${long_name}-%d.png)
render_cli(png_unwritable fail REGEX "cannot create a temporary file" CMD ${DR} --scene tetra --size-factor 3 --frames 1 --png ${RENDER_TMP}/no/such/dir/x.png)
render_cli(png_frames files DIR ${RENDER_TMP}/png FILES "t-01.png|t-02.png|t-03.png"
           CMD ${DR} --scene tetra --size-factor 4 --frames 3 --res 64 --png ${RENDER_TMP}/png/t-%02d.png)
render_cli(png_one_frame files DIR ${RENDER_TMP}/one FILES "t-07.png"
           CMD ${DR} --scene teapot --size-factor 4 --frame 7 --res 64 --png-channels 4 --png ${RENDER_TMP}/one/t-%02d.png)
render_cli(view_json json DIR ${RENDER_TMP}/json FILE ${RENDER_TMP}/json/view.json FRAMES 20
           CMD ${DR} --scene mountain --size-factor 3 --res 64 --view-json ${RENDER_TMP}/json/view.json)
render_cli(lights_all pass REGEX "summary: 2 frames" CMD ${DR} --scene tree --size-factor 3 --res 64 --frames 2 --lights all)
render_cli(stats pass REGEX "frame 20 .*depth-complexity [0-9.]+.*summary: 20 frames"
           CMD ${DR} --scene lattice --size-factor 3 --res 128)

set(G ${PROJECT_SOURCE_DIR}/tests/golden)
# the accuracy options (docs/ACCURACY.md): bad values, the renderer they choose
render_cli(help_accurate pass REGEX "--accurate .*--subpixel-bits N .*--depth float\\|24\\|16\\|double .*--depth-mapping standard\\|reversed .*--lighting vertex\\|pixel .*--transform float\\|double\\|eye-relative" CMD ${DR} --help)
render_cli(subpixel_bits_high fail CODE 2 REGEX "--subpixel-bits: 17 out of range \\(0 to 16\\)" CMD ${DR} --scene tetra --subpixel-bits 17)
render_cli(subpixel_bits_text fail CODE 2 REGEX "--subpixel-bits: 'x' is not an integer" CMD ${DR} --scene tetra --subpixel-bits x)
render_cli(depth_bad fail CODE 2 REGEX "--depth: '32' is not float, 24, 16 or double" CMD ${DR} --scene tetra --depth 32)
render_cli(depth_mapping_bad fail CODE 2 REGEX "--depth-mapping: 'inverse' is not standard or reversed" CMD ${DR} --scene tetra --depth-mapping inverse)
render_cli(lighting_missing fail CODE 2 REGEX "--lighting needs a value \\(vertex or pixel\\)" CMD ${DR} --scene tetra --lighting)
render_cli(transform_bad fail CODE 2 REGEX "--transform: 'half' is not float, double or eye-relative" CMD ${DR} --scene tetra --transform half)
render_cli(accurate pass REGEX "renderer: the accurate reference \\(subpixel bits 0 \\(no snap\\), depth double standard, lighting per pixel, transform double, subpixel keep\\).*summary: 1 frames"
           CMD ${DR} --scene lattice --size-factor 3 --res 64 --frame 20 --accurate)
render_cli(trades pass REGEX "renderer: configurable \\(subpixel bits 4, depth 24-bit reversed, lighting per vertex, transform float eye-relative, subpixel discard\\).*summary: 1 frames"
           CMD ${DR} --scene lattice --size-factor 3 --res 64 --frame 20 --subpixel-bits 4 --depth 24 --depth-mapping reversed --transform eye-relative --subpixel discard)
render_cli(trades_fast pass REGEX "culling on.*summary: 1 frames" NOT_REGEX "renderer:"
           CMD ${DR} --scene lattice --size-factor 3 --res 64 --frame 20 --subpixel-bits 8 --depth float --depth-mapping standard --lighting vertex --transform float)
render_cli(imgdiff_same pass REGEX "0 pixels differ.*PSNR inf" CMD ${ID} ${G}/tetra-01.png ${G}/tetra-01.png)
render_cli(imgdiff_differ fail REGEX "^$" CMD ${ID} ${G}/tetra-01.png ${G}/tetra-20.png)
render_cli(imgdiff_threshold pass REGEX "pixels differ" CMD ${ID} ${G}/tetra-01.png ${G}/tetra-20.png --max-differing 100000 --min-psnr 1)
render_cli(imgdiff_missing fail CODE 2 REGEX "no_such.png" CMD ${ID} ${G}/tetra-01.png ${RENDER_TMP}/no_such.png)
render_cli(imgdiff_not_png fail CODE 2 REGEX "not a PNG file" CMD ${ID} ${G}/tetra-01.png ${RENDER_DATA}/nan_from.nff)
render_cli(imgdiff_size fail CODE 1 REGEX "sizes differ" CMD ${ID} ${G}/tetra-01.png ${G}/tetra-20-512.png)

# Golden pictures: frames 1, 10 and 20 of each scene at 256 x 256, and tetra's frame 20 at 512.
# Regenerated only on purpose: tests/golden/regenerate.sh BUILD_DIR (see tests/golden/README.md).
foreach(scene tetra mountain tree lattice teapot)
  foreach(frame 1 10 20)
    set(name ${scene}-${frame})
    if(frame LESS 10)
      set(name ${scene}-0${frame})
    endif()
    add_test(NAME render.golden.${name}
             COMMAND ${CMAKE_COMMAND} -DRENDER=${DR} -DIMGDIFF=${ID} -DSCENE=${scene} -DRES=256
                     -DFRAME=${frame} -DGOLDEN=${G}/${name}.png -DOUT=${RENDER_TMP}/golden-${name}.png
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/golden_check.cmake)
    set_tests_properties(render.golden.${name} PROPERTIES TIMEOUT 120 LABELS "render;golden")
  endforeach()
endforeach()
add_test(NAME render.golden.tetra-20-512
         COMMAND ${CMAKE_COMMAND} -DRENDER=${DR} -DIMGDIFF=${ID} -DSCENE=tetra -DRES=512 -DFRAME=20
                 -DGOLDEN=${G}/tetra-20-512.png -DOUT=${RENDER_TMP}/golden-tetra-20-512.png
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/golden_check.cmake)
set_tests_properties(render.golden.tetra-20-512 PROPERTIES TIMEOUT 120 LABELS "render;golden")
file(MAKE_DIRECTORY ${RENDER_TMP})

# The same bits from the SMPI build (smpicxx) under smpirun, on a one-host platform.
if(DELTA_HAVE_SMPI AND DELTA_SMPIRUN)
  foreach(name tetra-10 teapot-20)
    string(REPLACE "-" ";" parts ${name})
    list(GET parts 0 scene)
    list(GET parts 1 frame)
    add_test(NAME render.smpi.golden.${name}
             COMMAND ${CMAKE_COMMAND} "-DRUNNER=${DELTA_SMPIRUN}|-np|1|-platform|${RENDER_DATA}/one_host.xml"
                     -DRENDER=${DELTA_SMPI_BIN_DIR}/delta_renderer/delta_render_smpi -DIMGDIFF=${ID}
                     -DSCENE=${scene} -DRES=256 -DFRAME=${frame} -DGOLDEN=${G}/${name}.png
                     -DOUT=${RENDER_TMP}/smpi-golden-${name}.png -P ${CMAKE_CURRENT_SOURCE_DIR}/golden_check.cmake)
    set_tests_properties(render.smpi.golden.${name} PROPERTIES TIMEOUT 120 LABELS "render;golden;smpi")
  endforeach()
endif()

# The benchmark runs (one repeat, small resolution); it prints figures and never fails on speed.
if(TARGET render_bench)
  add_test(NAME render.bench_runs COMMAND render_bench --scene tetra --scene teapot --repeat 1 --res 256)
  set_tests_properties(render.bench_runs PROPERTIES TIMEOUT 120 LABELS render)
endif()

# On more than one node without a sort-last option delta_render runs the sort-last path with its
# defaults (DPFSL, group interleaving; node 0 reads the scene): the summary, and the golden picture
# bit for bit (the stale picture removed first, so that only this run's can pass).
if(DELTA_MPIEXEC)
  set(NP2_PNG ${RENDER_TMP}/np2-teapot-10.png)
  add_test(NAME render.mpi.default_sortlast_clean COMMAND ${CMAKE_COMMAND} -E rm -f ${NP2_PNG})
  set_tests_properties(render.mpi.default_sortlast_clean PROPERTIES FIXTURES_SETUP render_np2_clean LABELS render)
  delta_add_mpi_test(NAME render.mpi.default_sortlast NP 2 TIMEOUT 60
                     COMMAND ${DR} --scene teapot --res 256 --frames 20 --frame 10 --png ${NP2_PNG})
  set_tests_properties(render.mpi.default_sortlast PROPERTIES
                       PASS_REGULAR_EXPRESSION "sort-last: scene teapot, 159600 triangles on 2 nodes .*scheme dpfsl, distribution group-interleave.*summary: 1 frames"
                       FIXTURES_REQUIRED render_np2_clean FIXTURES_SETUP render_np2)
  add_test(NAME render.mpi.default_sortlast_golden COMMAND ${ID} ${G}/teapot-10.png ${NP2_PNG})
  set_tests_properties(render.mpi.default_sortlast_golden PROPERTIES FIXTURES_REQUIRED render_np2 LABELS render)
  # --check: every frame identical to the one-node render, with the defaults and with the
  # accuracy options (the configurable renderer composes like the fast one)
  foreach(c "default|" "accurate|--accurate" "trades|--depth;16;--depth-mapping;reversed;--lighting;pixel;--subpixel-bits;4")
    string(REPLACE "|" ";" parts "${c}")
    list(GET parts 0 cname)
    list(SUBLIST parts 1 -1 copts)
    delta_add_mpi_test(NAME render.mpi.check_${cname} NP 2 TIMEOUT 60
                       COMMAND ${DR} --scene lattice --size-factor 4 --res 128 --frames 3 --check ${copts})
    set_tests_properties(render.mpi.check_${cname} PROPERTIES PASS_REGULAR_EXPRESSION
                         "scheme dpfsl.*frame  3  check: identical to the one-node render.*summary: 3 frames")
  endforeach()
  # what only the one-node run writes is refused on N nodes, with a message and no hang
  delta_add_mpi_test(NAME render.mpi.view_json_refused NP 2 TIMEOUT 60
                     COMMAND ${DR} --scene tetra --size-factor 3 --frames 1 --view-json ${RENDER_TMP}/np2-view.json)
  set_tests_properties(render.mpi.view_json_refused PROPERTIES
                       PASS_REGULAR_EXPRESSION "--view-json is written by the one-node run only")
endif()
