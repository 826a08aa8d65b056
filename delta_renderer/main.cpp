/* main.cpp: delta_render, the renderer of §3.2 running the 20-frame zoom-in of §5 on one node.
 *
 * Per frame: frame_setup (step 0), zbuf_clear (step 9), render_triangles (steps 1-7), timed with
 * NX's dclock(); the counters and Table 3's statistics are printed per frame; the picture is
 * written to PNG if asked. Rendering rate = triangles x frames / the sum of the render times
 * (setup, clear and output not counted, as in the paper). Given any sort-last option (--scheme,
 * --mesh, --distribute, --report, --check, ...) it runs the N-node renderer instead
 * (sortlast.h: distribution, composition, gather); without one it refuses to run on more than
 * one node. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "nx.h"
#include "options.h"
#include "render.h"
#include "scene_load.h"
#include "sortlast.h"
#include "view_json.h"

/* The directory an output file goes to must exist and be writable: checked before any rendering
 * (and before NX starts), so that a typo costs no frames. 0, or -1 with a message. */
static int check_output_dir(const char* option, const char* path, char* err, size_t errlen) {
  char dir[OPTIONS_PATH_LEN];
  snprintf(dir, sizeof dir, "%s", path);
  char* slash = strrchr(dir, '/');
  if (!slash)
    strcpy(dir, ".");
  else if (slash == dir)
    dir[1] = '\0';
  else
    *slash = '\0';
  if (access(dir, W_OK | X_OK) != 0) {
    snprintf(err, errlen, "%s %s: cannot create a temporary file beside it: directory '%s': %s", option, path, dir,
             strerror(errno));
    return -1;
  }
  return 0;
}

static void print_frame(const FrameSetup* setup, const RenderStats* s, double render_s) {
  printf("frame %2d  tris %lld  culled %lld  rejected %lld  accepted %lld  clipped %lld  subpixel %lld"
         " (discarded %lld)  no-pixel %lld  rasterised %lld  fragments %lld  written %lld"
         "  avg-size %.3f  depth-complexity %.3f  render %.3f ms\n",
         setup->frame, (long long)s->triangles_in, (long long)s->culled, (long long)s->rejected,
         (long long)s->trivially_accepted, (long long)s->clipped, (long long)s->subpixel,
         (long long)s->subpixel_discarded, (long long)s->no_pixel, (long long)s->rasterised,
         (long long)s->fragments, (long long)s->fragments_written, render_stats_avg_triangle_size(s),
         render_stats_depth_complexity(s, setup->width, setup->height), render_s * 1e3);
}

int main(int argc, char** argv) {
  char err[1024];
  RenderOptions opts;
  SortlastOptions so;
  sortlast_options_default(&so);
  int r = options_parse(argc, argv, &opts, sortlast_option_hook, &so, err, sizeof err);
  if (r == 1) {
    sortlast_usage(stdout);
    return 0;
  }
  if (r < 0) {
    fprintf(stderr, "delta_render: %s\n", err);
    return 2;
  }
  /* any sort-last option (--scheme, --mesh, ...): the N-node renderer of §3-§5 (sortlast.h),
   * in which node 0 alone reads the scene */
  if (so.any_given) return sortlast_run(&opts, &so, "delta_render");
  Scene scene;
  scene_init(&scene);
  if (scene_load(opts.scene, opts.size_factor, &scene, err, sizeof err) != 0) {
    fprintf(stderr, "delta_render: %s\n", err);
    scene_free(&scene);
    return 1;
  }
  RenderSettings* settings = &opts.settings;
  scene_bounds(scene.tris, (long)scene.num_triangles, settings->bounds_lo, settings->bounds_hi);
  settings->have_bounds = 1;

  int first = opts.frame_only ? opts.frame_only : 1;
  int last = opts.frame_only ? opts.frame_only : opts.frames;
  int png_numbered = 0;
  char png_name[OPTIONS_PATH_LEN];
  if (opts.png_pattern[0]) {
    options_png_name(opts.png_pattern, first, png_name, sizeof png_name, &png_numbered, err, sizeof err);
    if (!png_numbered && last > first) {
      fprintf(stderr, "delta_render: --png '%s' has no frame number (%%d) but %d frames are rendered\n",
              opts.png_pattern, last - first + 1);
      scene_free(&scene);
      return 2;
    }
  }
  if ((opts.png_pattern[0] && check_output_dir("--png", png_name, err, sizeof err) != 0) ||
      (opts.view_json[0] && check_output_dir("--view-json", opts.view_json, err, sizeof err) != 0)) {
    fprintf(stderr, "delta_render: %s\n", err);
    scene_free(&scene);
    return 1;
  }
  /* check every frame's view before drawing anything */
  FrameSetup setup;
  for (int f = first; f <= last; f++)
    if (frame_setup(&scene, f, opts.frames, settings, &setup, err, sizeof err) != 0) {
      fprintf(stderr, "delta_render: %s\n", err);
      scene_free(&scene);
      return 1;
    }

  /* NX (and so MPI) starts only now, once the input has been checked: bad input is reported
   * without an MPI job around it */
  if (numnodes() > 1) {
    if (mynode() == 0) {
      fprintf(stderr, "delta_render: running on %ld nodes, but this program renders on one node only"
                      " unless a sort-last option (--scheme, --mesh, --distribute, ...) is given\n", numnodes());
      fflush(stderr);
    }
    gsync(); /* the message is out before any node ends the job */
    scene_free(&scene);
    return 2;
  }
  ZBuffer zbuf;
  if (zbuf_alloc(&zbuf, settings->width, settings->height, err, sizeof err) != 0) {
    fprintf(stderr, "delta_render: %s\n", err);
    scene_free(&scene);
    return 1;
  }
  uint8_t* picture = opts.png_pattern[0]
                         ? (uint8_t*)malloc((size_t)settings->width * settings->height * opts.png_channels)
                         : NULL;
  if (opts.png_pattern[0] && !picture) {
    fprintf(stderr, "delta_render: out of memory for the picture\n");
    return 1;
  }
  ViewJson view_json;
  view_json_begin(&view_json, &scene, settings);

  printf("scene %s: %lld triangles, %d x %d, frames %d..%d of %d, subpixel %s, culling %s\n", scene.name,
         (long long)scene.num_triangles, settings->width, settings->height, first, last, opts.frames,
         settings->subpixel_mode == SUBPIXEL_DISCARD ? "discard" : "keep",
         settings->cull_backfaces ? "on" : "off");
  double render_total = 0.0;
  double size_min = 1e300, size_max = 0.0, dc_min = 1e300, dc_max = 0.0;
  int status = 0;
  for (int f = first; f <= last && status == 0; f++) {
    frame_setup(&scene, f, opts.frames, settings, &setup, err, sizeof err);
    view_json_add_frame(&view_json, &setup);
    zbuf_clear(&zbuf);
    RenderStats stats;
    render_stats_clear(&stats);
    double t0 = dclock();
    render_triangles(&setup, scene.tris, (long)scene.num_triangles, &zbuf, NULL, &stats);
    double t1 = dclock();
    render_total += t1 - t0;
    double size = render_stats_avg_triangle_size(&stats);
    double dc = render_stats_depth_complexity(&stats, setup.width, setup.height);
    size_min = size < size_min ? size : size_min;
    size_max = size > size_max ? size : size_max;
    dc_min = dc < dc_min ? dc : dc_min;
    dc_max = dc > dc_max ? dc : dc_max;
    if (!opts.quiet) print_frame(&setup, &stats, t1 - t0);
    if (picture) {
      options_png_name(opts.png_pattern, f, png_name, sizeof png_name, &png_numbered, err, sizeof err);
      image_resolve(&zbuf, scene.background, opts.png_channels, picture);
      if (image_write_png(png_name, picture, setup.width, setup.height, opts.png_channels, err, sizeof err) != 0) {
        fprintf(stderr, "delta_render: %s\n", err);
        status = 1;
      }
    }
  }
  if (status == 0 && opts.view_json[0] && view_json_write(&view_json, opts.view_json, err, sizeof err) != 0) {
    fprintf(stderr, "delta_render: %s\n", err);
    status = 1;
  }
  if (status == 0) {
    int frames = last - first + 1;
    printf("summary: %d frames, render %.3f s, %.2f M triangles/s; avg triangle size %.3f to %.3f pixels;"
           " depth complexity %.3f to %.3f\n",
           frames, render_total, render_total > 0 ? (double)scene.num_triangles * frames / render_total / 1e6 : 0.0,
           size_min, size_max, dc_min, dc_max);
  }
  view_json_free(&view_json);
  free(picture);
  zbuf_free(&zbuf);
  scene_free(&scene);
  return status;
}
