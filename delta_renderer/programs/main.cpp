/* main.cpp: delta_render, the renderer of §3.2 running the 20-frame zoom-in of §5 on one node.
 *
 * Per frame: frame_setup (step 0), zbuf_clear (step 9), render_triangles (steps 1-7), timed with
 * NX's dclock(); the counters and Table 3's statistics are printed per frame; the picture is
 * written to PNG if asked. Rendering rate = triangles x frames / the sum of the render times
 * (setup, clear and output not counted, as in the paper). On more than one node, or given any
 * sort-last option (--scheme, --mesh, --distribute, --report, --check, ...), it runs the N-node
 * renderer instead (sortlast.h: distribution, composition, gather), with its defaults (DPFSL,
 * group interleaving) for what is not given; there node 0 alone reads the scene.
 *
 * The accuracy options (--accurate, --subpixel-bits, --depth, ...; options.cpp) set
 * RenderSettings::trades; when they differ from the fast pipeline's, render_fn is the
 * configurable renderer (accuracy_render.h), which render_triangles then calls: the same on one
 * node, on N nodes and in --check. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "nx.h"
#include "options.h"
#include "image_io.h"
#include "render.h"
#include "safe_output.h"
#include "scene_load.h"
#include "spd_generators.h"
#include "spd_util.h"
#include "sortlast.h"
#include "view_json.h"
#if DELTA_CONFIGURABLE_RENDERER
#include "accuracy_render.h"
#endif

/* Whether the launcher started more than one process (Open MPI's mpirun, and the PMI of MPICH,
 * Intel MPI and Slurm say so in the environment): then NX starts before the scene is read, so that
 * node 0 alone reads it. Otherwise bad input is reported before NX (and MPI) start, and a launcher
 * not known here is found out after the one-node checks. The SMPI build always asks NX (a
 * simulated node count; no MPI job to abort). */
static int launched_on_many_nodes(void);

/* Bad options: every node sees the same ones, so on N nodes node 0 alone says so, and the
 * others wait for its message to be out before the job ends. One node starts no MPI for it. */
static int refuse_options(const char* err) {
  const int many = launched_on_many_nodes();
  if (!many || mynode() == 0) fprintf(stderr, "delta_render: %s\n", err);
  if (many) {
    fflush(stderr);
    gsync();
  }
  return 2;
}

/* Whether any launcher started this process (mpirun, mpiexec, srun, smpirun...): without one it
 * is one node, and MPI is never started for it (a singleton MPI start is a server of its own, and
 * where it fails, out of address space say, it prints its own pages and no word of ours). */
static int under_a_launcher(void) {
#if DELTA_RENDER_SMPI
  return 1;
#else
  const char* names[] = {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE", "SLURM_PROCID", "MPI_LOCALNRANKS"};
  for (int k = 0; k < 6; k++)
    if (getenv(names[k])) return 1;
  return 0;
#endif
}

/* The one-node loop's clock: NX's dclock under a launcher (the simulated Delta's clock under
 * SMPI), else the same monotonic clock without starting MPI for it. */
static double now_seconds(void) {
  if (under_a_launcher()) return dclock();
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int launched_on_many_nodes(void) {
#if DELTA_RENDER_SMPI
  return numnodes() > 1;
#else
  const char* names[] = {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"};
  for (int k = 0; k < 2; k++) {
    const char* v = getenv(names[k]);
    if (v && atol(v) > 1) return 1;
  }
  return 0;
#endif
}

/* Who draws: the fast pipeline (render_fn NULL) or the configurable renderer with the trades the
 * options chose. 0, or -1 with a message (a build without the configurable renderer). */
static int choose_renderer(RenderOptions* opts, char* err, size_t errlen) {
  RenderSettings* settings = &opts->settings;
#if DELTA_CONFIGURABLE_RENDERER
  settings->render_fn = accuracy_render_fn(settings);
  (void)err;
  (void)errlen;
  return 0;
#else
  if (options_need_configurable(settings)) {
    snprintf(err, errlen, "%s: this build of delta_render has no configurable renderer (accuracy_render.cpp"
             " is not linked in, as in Makefile.legacy); build it with CMake", opts->trade_option);
    return -1;
  }
  return 0;
#endif
}

/* On N nodes: what only the one-node program does. 0, or -1 with a message. */
static int check_sortlast_use(const RenderOptions* opts, char* err, size_t errlen) {
  if (opts->view_json[0]) {
    snprintf(err, errlen, "--view-json is written by the one-node run only: run delta_render on one node with"
             " the same options for the views (they are the same on N nodes)");
    return -1;
  }
  return 0;
}

/* The N-node renderer, after the checks above; every node returns the same status. */
static int run_sortlast(const RenderOptions* opts, const SortlastOptions* so) {
  char err[1024];
  if (check_sortlast_use(opts, err, sizeof err) != 0) {
    if (mynode() == 0) {
      fprintf(stderr, "delta_render: %s\n", err);
      fflush(stderr);
    }
    gsync(); /* the message is out before any node ends the job */
    return 2;
  }
  if (opts->settings.render_fn && mynode() == 0) {
    char trades[256];
    options_describe_trades(&opts->settings, trades, sizeof trades);
    printf("renderer: %s (%s)\n", opts->settings.accurate ? "the accurate reference" : "configurable", trades);
  }
  return sortlast_run(opts, so, "delta_render");
}

/* The directory an output file goes to must exist and be writable: checked before any rendering
 * (and before NX starts), so that a typo costs no frames. 0, or -1 with a message. */
/* An output path writable as safe_output_open will write it (spd_tools/safe_output.h). */
static int check_output(const char* option, const char* path, char* err, size_t errlen) {
  char why[900];
  if (safe_output_probe(path, why, sizeof why) == 0) return 0;
  snprintf(err, errlen, "%s: %s", option, why);
  return -1;
}

/* Table 3's statistics: avg-size is the pixels drawn per triangle reaching scan conversion,
 * avg-area the mean snapped area with what lies beyond the screen (docs/RENDERER.md, Table 3). */
static void print_frame(const FrameSetup* setup, const RenderStats* s, double render_s) {
  printf("frame %2d  tris %lld  culled %lld  rejected %lld  accepted %lld  clipped %lld  subpixel %lld"
         " (discarded %lld)  no-pixel %lld  rasterised %lld  fragments %lld  written %lld"
         "  avg-size %.3f  depth-complexity %.3f  render %.3f ms  avg-area %.3f\n",
         setup->frame, (long long)s->triangles_in, (long long)s->culled, (long long)s->rejected,
         (long long)s->trivially_accepted, (long long)s->clipped, (long long)s->subpixel,
         (long long)s->subpixel_discarded, (long long)s->no_pixel, (long long)s->rasterised,
         (long long)s->fragments, (long long)s->fragments_written, render_stats_avg_triangle_pixels(s),
         render_stats_depth_complexity(s, setup->width, setup->height), render_s * 1e3,
         render_stats_avg_triangle_size(s));
}

/* The one-node run's scene, read and with its bounding box in the settings (every frame is
 * fitted to it). 0, or 1 with the message printed. */
static int load_scene(RenderOptions* opts, Scene* scene) {
  char err[1024];
  scene_init(scene);
  if (scene_load(opts->scene, opts->size_factor, scene, err, sizeof err) != 0) {
    fprintf(stderr, "delta_render: %s\n", err);
    scene_free(scene);
    return 1;
  }
  RenderSettings* settings = &opts->settings;
  scene_bounds(scene->tris, (long)scene->num_triangles, settings->bounds_lo, settings->bounds_hi);
  settings->have_bounds = 1;
  return 0;
}

/* Before any frame is drawn: the PNG name has a frame number when there are several frames,
 * the output directories are writable, every frame's view is valid. 0, or the exit status
 * with the message printed (the scene is then freed). */
static int check_input(const RenderOptions* opts, Scene* scene, int first, int last) {
  char err[1024];
  int png_numbered = 0;
  char png_name[OPTIONS_PATH_LEN]; /* the first frame's */
  if (opts->png_pattern[0]) {
    options_png_name(opts->png_pattern, first, png_name, sizeof png_name, &png_numbered, err, sizeof err);
    if (!png_numbered && last > first) {
      fprintf(stderr, "delta_render: --png '%s' has no frame number (%%d) but %d frames are rendered\n",
              opts->png_pattern, last - first + 1);
      scene_free(scene);
      return 2;
    }
  }
  char last_name[OPTIONS_PATH_LEN]; /* the last frame's: the most digits, the longest name */
  if (opts->png_pattern[0])
    options_png_name(opts->png_pattern, last, last_name, sizeof last_name, &png_numbered, err, sizeof err);
  if ((opts->png_pattern[0] && (check_output("--png", png_name, err, sizeof err) != 0 ||
                                check_output("--png", last_name, err, sizeof err) != 0)) ||
      (opts->view_json[0] && check_output("--view-json", opts->view_json, err, sizeof err) != 0)) {
    fprintf(stderr, "delta_render: %s\n", err);
    scene_free(scene);
    return 1;
  }
  /* check every frame's view before drawing anything */
  FrameSetup setup;
  for (int f = first; f <= last; f++)
    if (frame_setup(scene, f, opts->frames, &opts->settings, &setup, err, sizeof err) != 0) {
      /* the file's name first: the scene's own name is only its base name */
      const int generated = spd_is_scene(opts->scene);
      fprintf(stderr, "delta_render: %s%s%s\n", generated ? "" : opts->scene, generated ? "" : ": ", err);
      scene_free(scene);
      return 1;
    }
  return 0;
}

static void print_header(const RenderOptions* opts, const Scene* scene, int first, int last) {
  const RenderSettings* settings = &opts->settings;
  char name[3 * SCENE_NAME_LEN];
  printf("scene %s: %lld triangles, %d x %d, frames %d..%d of %d, subpixel %s, culling %s\n",
         spd_printable(scene->name, name, sizeof name),
         (long long)scene->num_triangles, settings->width, settings->height, first, last, opts->frames,
         settings->subpixel_mode == SUBPIXEL_DISCARD ? "discard" : "keep",
         settings->cull_backfaces ? "on" : "off");
  if (settings->render_fn) {
    char trades[256];
    options_describe_trades(settings, trades, sizeof trades);
    printf("renderer: %s (%s)\n", settings->accurate ? "the accurate reference" : "configurable", trades);
  }
}

/* What the summary line reports over the frames. */
struct RunTotals {
  double render_total; /* seconds in render_triangles */
  double size_min, size_max, dc_min, dc_max;
};

/* The frames first..last: set up, clear, render (timed), print, write the PNG when asked. 0, or 1
 * after a PNG could not be written (the message printed; no frame after it). */
static int render_frames(const RenderOptions* opts, const Scene* scene, int first, int last, ZBuffer* zbuf,
                         uint8_t* picture, ViewJson* view_json, RunTotals* tot) {
  char err[1024];
  char png_name[OPTIONS_PATH_LEN];
  int png_numbered = 0;
  const RenderSettings* settings = &opts->settings;
  tot->render_total = 0.0;
  tot->size_min = 1e300;
  tot->size_max = 0.0;
  tot->dc_min = 1e300;
  tot->dc_max = 0.0;
  int status = 0;
  for (int f = first; f <= last && status == 0; f++) {
    FrameSetup setup;
    frame_setup(scene, f, opts->frames, settings, &setup, err, sizeof err);
    view_json_add_frame(view_json, &setup);
    RenderStats stats;
    render_stats_clear(&stats);
    stats.pixels_cleared = zbuf_clear(zbuf);
    double t0 = now_seconds();
    render_triangles(&setup, scene->tris, (long)scene->num_triangles, zbuf, NULL, &stats);
    double t1 = now_seconds();
    tot->render_total += t1 - t0;
    double size = render_stats_avg_triangle_pixels(&stats);
    double dc = render_stats_depth_complexity(&stats, setup.width, setup.height);
    tot->size_min = size < tot->size_min ? size : tot->size_min;
    tot->size_max = size > tot->size_max ? size : tot->size_max;
    tot->dc_min = dc < tot->dc_min ? dc : tot->dc_min;
    tot->dc_max = dc > tot->dc_max ? dc : tot->dc_max;
    if (!opts->quiet) print_frame(&setup, &stats, t1 - t0);
    if (picture) {
      options_png_name(opts->png_pattern, f, png_name, sizeof png_name, &png_numbered, err, sizeof err);
      image_resolve(zbuf, scene->background, opts->png_channels, picture);
      if (image_write_png(png_name, picture, setup.width, setup.height, opts->png_channels, err, sizeof err) != 0) {
        fprintf(stderr, "delta_render: %s\n", err);
        status = 1;
      }
    }
  }
  return status;
}

/* The one-node run after the checks: the frames, the views (--view-json), the summary. The exit
 * status; the scene is freed. */
static int run_one_node(const RenderOptions* opts, Scene* scene, int first, int last) {
  char err[1024];
  const RenderSettings* settings = &opts->settings;
  ZBuffer zbuf;
  if (zbuf_alloc(&zbuf, settings->width, settings->height, err, sizeof err) != 0) {
    fprintf(stderr, "delta_render: %s\n", err);
    scene_free(scene);
    return 1;
  }
  uint8_t* picture = opts->png_pattern[0]
                         ? (uint8_t*)malloc((size_t)settings->width * settings->height * opts->png_channels)
                         : NULL;
  if (opts->png_pattern[0] && !picture) {
    fprintf(stderr, "delta_render: out of memory for the picture\n");
    return 1;
  }
  ViewJson view_json;
  view_json_begin(&view_json, scene, settings);
  print_header(opts, scene, first, last);
  RunTotals tot;
  int status = render_frames(opts, scene, first, last, &zbuf, picture, &view_json, &tot);
  if (status == 0 && opts->view_json[0] && view_json_write(&view_json, opts->view_json, err, sizeof err) != 0) {
    fprintf(stderr, "delta_render: %s\n", err);
    status = 1;
  }
  if (status == 0) {
    int frames = last - first + 1;
    printf("summary: %d frames, render %.3f s, %.2f M triangles/s; avg triangle size %.3f to %.3f pixels;"
           " depth complexity %.3f to %.3f\n",
           frames, tot.render_total,
           tot.render_total > 0 ? (double)scene->num_triangles * frames / tot.render_total / 1e6 : 0.0,
           tot.size_min, tot.size_max, tot.dc_min, tot.dc_max);
  }
  view_json_free(&view_json);
  free(picture);
  zbuf_free(&zbuf);
  scene_free(scene);
  return status;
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
  if (r < 0 || choose_renderer(&opts, err, sizeof err) != 0) return refuse_options(err);
  /* any sort-last option (--scheme, --mesh, ...), or more than one node: the N-node renderer of
   * §3-§5 (sortlast.h), in which node 0 alone reads the scene */
  if (so.any_given || launched_on_many_nodes()) return run_sortlast(&opts, &so);
  Scene scene;
  if (load_scene(&opts, &scene) != 0) return 1;
  int first = opts.frame_only ? opts.frame_only : 1;
  int last = opts.frame_only ? opts.frame_only : opts.frames;
  int status = check_input(&opts, &scene, first, last);
  if (status != 0) return status;
  /* NX (and so MPI) starts only now, once the input has been checked: bad input is reported
   * without an MPI job around it */
  if (under_a_launcher() && numnodes() > 1) {
    /* a launcher that launched_on_many_nodes does not know: every node has read the scene once;
     * the N-node renderer reads it on node 0 again */
    scene_free(&scene);
    return run_sortlast(&opts, &so);
  }
  return run_one_node(&opts, &scene, first, last);
}
