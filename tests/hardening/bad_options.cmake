# Bad options of delta_render and delta_sortlast on one node (issue 8 items 1 and 4;
# docs/BAD_INPUT.md, "delta_render and delta_sortlast options"): exit 2, one line naming the
# option and the value, nothing on stdout, no output file. Uses hard_fail of CMakeLists.txt.
# No MPI job: the options are refused before NX starts. About 0.1 s each.
if(NOT TARGET delta_render OR NOT TARGET delta_sortlast)
  return()
endif()
set(DR $<TARGET_FILE:delta_render>)
set(SL $<TARGET_FILE:delta_sortlast>)
set(OPT_TMP ${CMAKE_CURRENT_BINARY_DIR}/tmp_options)
file(MAKE_DIRECTORY ${OPT_TMP})
string(REPEAT "a" 1030 long_name)

hard_fail(opt_unknown 2 "^delta_render: unknown option '--fast' \\(see --help\\)" CMD ${DR} --scene teapot --fast)
hard_fail(opt_no_scene 2 "^delta_render: no scene: --scene FILE\\|NAME is required \\(see --help\\)"
          CMD ${DR} --res 128)
hard_fail(opt_scene_missing 2 "^delta_render: --scene needs a value" CMD ${DR} --scene)
hard_fail(opt_scene_too_long 2 "^delta_render: --scene: value longer than 1023 characters"
          CMD ${DR} --scene ${long_name})
hard_fail(opt_size_factor_text 2 "^delta_render: --size-factor: '3x' is not an integer"
          CMD ${DR} --scene teapot --size-factor 3x)
hard_fail(opt_size_factor_zero 2 "^delta_render: --size-factor: 0 out of range \\(1 to 1000\\)"
          CMD ${DR} --scene teapot --size-factor 0)
hard_fail(opt_frames_zero 2 "^delta_render: --frames: 0 out of range \\(1 to 100000\\)" CMD ${DR} --scene teapot --frames 0)
hard_fail(opt_frames_huge 2 "^delta_render: --frames: '99999999999999999999' is not an integer"
          CMD ${DR} --scene teapot --frames 99999999999999999999)
hard_fail(opt_frame_beyond 2 "^delta_render: --frame 5 is beyond --frames 3"
          CMD ${DR} --scene teapot --frames 3 --frame 5)
hard_fail(opt_res_small 2 "^delta_render: --res: 63 out of range \\(64 to 2048\\)" CMD ${DR} --scene teapot --res 63)
hard_fail(opt_res_large 2 "^delta_render: --res: 2049 out of range \\(64 to 2048\\)" CMD ${DR} --scene teapot --res 2049)
hard_fail(opt_res_fraction 2 "^delta_render: --res: '64.5' is not an integer" CMD ${DR} --scene teapot --res 64.5)
hard_fail(opt_res_missing 2 "^delta_render: --res needs a value" CMD ${DR} --scene teapot --res)
hard_fail(opt_png_conversion 2 "^delta_render: --png '.*/f%s.png': only an integer conversion such as %d or %02d is allowed \\(at character [0-9]+\\)"
          ABSENT ${OPT_TMP}/f%s.png CMD ${DR} --scene teapot --png ${OPT_TMP}/f%s.png)
hard_fail(opt_png_two_numbers 2 "^delta_render: --png '.*/f%d-%d.png': more than one frame-number conversion"
          CMD ${DR} --scene teapot --png ${OPT_TMP}/f%d-%d.png)
hard_fail(opt_png_width 2 "^delta_render: --png '.*/f%01234d.png': field width too large"
          CMD ${DR} --scene teapot --png ${OPT_TMP}/f%01234d.png)
hard_fail(opt_png_channels 2 "^delta_render: --png-channels: 5 out of range \\(3 to 4\\)"
          CMD ${DR} --scene teapot --png-channels 5)
hard_fail(opt_subpixel 2 "^delta_render: --subpixel: 'drop' is not keep or discard" CMD ${DR} --scene teapot --subpixel drop)
hard_fail(opt_cull 2 "^delta_render: --cull: 'yes' is not on or off" CMD ${DR} --scene teapot --cull yes)
hard_fail(opt_lights_zero 2 "^delta_render: --lights: 0 out of range \\(1 to 8\\)" CMD ${DR} --scene teapot --lights 0)
hard_fail(opt_lights_word 2 "^delta_render: --lights: 'some' is not an integer" CMD ${DR} --scene teapot --lights some)
hard_fail(opt_zoom_range 2 "^delta_render: --zoom-start: 65 out of range \\(1/64 to 64\\)"
          CMD ${DR} --scene teapot --zoom-start 65)
hard_fail(opt_zoom_nan 2 "^delta_render: --zoom-end: 'nan' is not a finite number" CMD ${DR} --scene teapot --zoom-end nan)
hard_fail(opt_zoom_inf 2 "^delta_render: --zoom-start: '1e999' is not a finite number"
          CMD ${DR} --scene teapot --zoom-start 1e999)
# issue 16, item 11: a finite number beyond a float's range is out of the option's range, not "not
# finite" (1e99 and 1e-310 were both called "not a finite number")
hard_fail(opt_zoom_huge 2 "^delta_render: --zoom-start: 1e99 out of range \\(1/64 to 64\\)"
          CMD ${DR} --scene teapot --zoom-start 1e99)
hard_fail(opt_zoom_tiny 2 "^delta_render: --zoom-start: 1e-310 out of range \\(1/64 to 64\\)"
          CMD ${DR} --scene teapot --zoom-start 1e-310)
# issue 16, item 11: a generated scene's size factor is a command-line value: status 2 (was 1,
# after the scene's generator refused it)
hard_fail(opt_size_factor_scene 2 "^delta_render: --size-factor 1000: scene teapot takes 2 to 400"
          CMD ${DR} --scene teapot --size-factor 1000)
# the sort-last options (sortlast_option_hook), through both programs
hard_fail(opt_scheme 2 "^delta_render: --scheme: 'bsw' is not one of bs, pp, ppb, dpf, dpfl, dpfs, dpfsl, direct, radixk, swap23"
          CMD ${DR} --scene teapot --scheme bsw)
hard_fail(opt_scheme_missing 2 "^delta_render: --scheme needs a value" CMD ${DR} --scene teapot --scheme)
hard_fail(opt_distribute 2 "^delta_render: --distribute: 'round-robin' is not one of interleave, group, group-interleave"
          CMD ${DR} --scene teapot --distribute round-robin)
hard_fail(opt_buffer_bytes 2 "^delta_render: --buffer-bytes: 67108865 out of range \\(64 to 67108864\\)"
          CMD ${DR} --scene teapot --buffer-bytes 67108865)
hard_fail(opt_poll_every 2 "^delta_render: --poll-every: 0 out of range \\(1 to 1000000000\\)"
          CMD ${DR} --scene teapot --poll-every 0)
hard_fail(opt_poll_every_word 2 "^delta_render: --poll-every: 'often' is neither an integer nor auto"
          CMD ${DR} --scene teapot --poll-every often)
hard_fail(opt_ppb_boxes 2 "^delta_render: --ppb-boxes: 'both' is not one of scan, list"
          CMD ${DR} --scene teapot --ppb-boxes both)
hard_fail(opt_dpf_queues 2 "^delta_render: --dpf-queues: 'both' is not one of scan, list"
          CMD ${DR} --scene teapot --dpf-queues both)
hard_fail(opt_mesh_too_long 2 "^delta_render: --mesh: value longer than 63 characters"
          CMD ${DR} --scene teapot --mesh 1x000000000000000000000000000000000000000000000000000000000000000001)
hard_fail(opt_report_missing 2 "^delta_render: --report needs a value" CMD ${DR} --scene teapot --report)
hard_fail(opt_dump_too_long 2 "^delta_render: --dump-subimages: value longer than 1023 characters"
          CMD ${DR} --scene teapot --dump-subimages ${long_name})
# delta_sortlast starts NX before it parses, and the sort-last path of delta_render starts it before
# the mesh is checked: there the message is followed by the NX shim's "nx: node 0: exit(2); ending
# the job" and Open MPI's MPI_Abort notice even on one node (docs/BAD_INPUT.md), so these go through
# the job checker (the message once, the status, no output) rather than the one-line check.
hard_job(NAME bad.opt_sortlast_scheme NP 1 DIRECT EXIT 2 ONCE "--scheme needs a value"
         REGEX "^delta_sortlast: --scheme needs a value\n" COMMAND ${SL} --scene teapot --scheme)
# delta_sortlast draws with the fast pipeline only: an accuracy trade is refused before anything runs
hard_job(NAME bad.opt_sortlast_trade NP 1 DIRECT EXIT 2 ONCE "fast pipeline only"
         REGEX "^delta_sortlast: --depth: delta_sortlast draws with the fast pipeline only; the accuracy trades run on N nodes through delta_render"
         ABSENT ${OPT_TMP}/trade.json COMMAND ${SL} --scene teapot --size-factor 2 --depth 24 --report ${OPT_TMP}/trade.json)
hard_job(NAME bad.opt_mesh_one_node NP 1 DIRECT EXIT 2 ONCE "has 4 nodes"
         REGEX "^delta_sortlast: --mesh 2x2: --mesh 2x2 has 4 nodes but the job has 1\n"
         ABSENT ${OPT_TMP}/mesh1.json COMMAND ${SL} --scene teapot --size-factor 2 --mesh 2x2 --report ${OPT_TMP}/mesh1.json)
hard_job(NAME bad.opt_mesh_syntax NP 1 DIRECT EXIT 2 ONCE "expected ROWSxCOLUMNS"
         REGEX "^delta_render: --mesh 1-1: --mesh '1-1': expected ROWSxCOLUMNS, e.g. 16x32\n"
         COMMAND ${DR} --scene teapot --size-factor 2 --mesh 1-1)
# a --png pattern that fits for frame 1 but not for the last frame (found with fuzz_options'
# invariant; fixed in a120932): refused before anything is rendered
string(LENGTH "${OPT_TMP}" tmp_len)
math(EXPR fill "1021 - ${tmp_len} - 8") # pattern of 1,021 characters: frame 1 fits, frame 100000 not
string(REPEAT "p" ${fill} png_fill)
hard_fail(opt_png_last_frame_too_long 2
          "^delta_render: --png: the file name of frame 100000 would be longer than 1023 characters"
          CMD ${DR} --scene teapot --frames 100000 --png ${OPT_TMP}/${png_fill}-%d.png)
