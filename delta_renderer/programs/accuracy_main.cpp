/* accuracy_main.cpp: delta_accuracy, speed against accuracy (issue 7, docs/ACCURACY.md).
 *
 *   delta_accuracy [--scene NAME]... [--frame K]... [--res N] [--repeat R] [--csv FILE]
 *                  [--plot PREFIX] [--extremes]
 *
 * Trades mode (default): for each scene and frame of the 20-frame zoom-in, the accurate reference
 * render, then each trade alone (the reference with one knob at its cheaper value), the fast
 * pipeline with its defaults, and the tessellation levels; per row the CPU time of a frame and
 * the picture's error against the reference: differing pixels (%), max and mean channel error,
 * PSNR; and the fast pipeline with the scene's first light against all its lights (rate relative
 * to all lights, error against the all-lights picture). A table on stdout, every row as CSV (--csv), and per trade the mean over scenes and frames
 * as a gnuplot data file, script and PNG (--plot PREFIX; gnuplot is run when found).
 * Extremes mode (--extremes): the z-fighting probe (accuracy_extremes.h) at each extreme, the
 * share of pixels with a wrong visible surface for the fast pipeline's trades and for the remedy.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "accuracy_extremes.h"
#include "accuracy_render.h"
#include "spd_generators.h"

#define MAX_SCENES 8
#define MAX_FRAMES 20
#define NUM_FRAMES 20
#define MAX_SUMMARY 64

static double thread_ms(void) {
  struct timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

struct ImageError {
  double differing_pct, max_err, mean_err, psnr;
};

static ImageError compare_rgb(const uint8_t* a, const uint8_t* b, int pixels) {
  ImageError e = {0, 0, 0, INFINITY};
  long differing = 0;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < pixels; i++) {
    int diff_here = 0;
    for (int c = 0; c < 3; c++) {
      int d = abs((int)a[3 * i + c] - (int)b[3 * i + c]);
      diff_here |= d;
      sum += d;
      sum2 += (double)d * d;
      if (d > e.max_err) e.max_err = d;
    }
    differing += diff_here != 0;
  }
  e.differing_pct = 100.0 * differing / pixels;
  e.mean_err = sum / (3.0 * pixels);
  const double mse = sum2 / (3.0 * pixels);
  e.psnr = mse > 0 ? 10.0 * log10(255.0 * 255.0 / mse) : INFINITY;
  return e;
}

struct Summary {
  char trade[32], setting[32];
  double ms_sum, speedup_sum, differing_sum, psnr_sum;
  int n, psnr_n;
};

struct Run {
  int res, repeat;
  FILE* csv;
  Summary summary[MAX_SUMMARY];
  int num_summary;
};

static void record(Run* run, const char* scene, int frame, const char* trade, const char* setting,
                   double ms, double ref_ms, const ImageError* e) {
  char psnr[16];
  if (isinf(e->psnr))
    snprintf(psnr, sizeof psnr, "inf");
  else
    snprintf(psnr, sizeof psnr, "%.2f", e->psnr);
  printf("%-8s %5d  %-12s %-22s %9.2f %7.2fx %9.3f %4.0f %8.4f %7s\n", scene, frame, trade, setting, ms,
         ref_ms / ms, e->differing_pct, e->max_err, e->mean_err, psnr);
  if (run->csv)
    fprintf(run->csv, "%s,%d,%s,%s,%.4f,%.4f,%.4f,%.0f,%.5f,%s\n", scene, frame, trade, setting, ms,
            ref_ms / ms, e->differing_pct, e->max_err, e->mean_err, psnr);
  Summary* s = 0;
  for (int i = 0; i < run->num_summary; i++)
    if (!strcmp(run->summary[i].trade, trade) && !strcmp(run->summary[i].setting, setting)) s = &run->summary[i];
  if (!s && run->num_summary < MAX_SUMMARY) {
    s = &run->summary[run->num_summary++];
    memset(s, 0, sizeof *s);
    snprintf(s->trade, sizeof s->trade, "%s", trade);
    snprintf(s->setting, sizeof s->setting, "%s", setting);
  }
  if (!s) return;
  s->ms_sum += ms;
  s->speedup_sum += ref_ms / ms;
  s->differing_sum += e->differing_pct;
  if (!isinf(e->psnr)) {
    s->psnr_sum += e->psnr;
    s->psnr_n++;
  }
  s->n++;
}

/* Best CPU time of repeat renders with the configurable pipeline; the picture into rgb. */
static double time_accuracy(const Run* run, const FrameSetup* setup, const AccuracyConfig* cf, const Scene* scene,
                            AccBuffer* buf, uint8_t* rgb) {
  double best = INFINITY;
  for (int r = 0; r < run->repeat; r++) {
    RenderStats stats;
    render_stats_clear(&stats);
    const double t0 = thread_ms();
    acc_buffer_clear(buf);
    accuracy_render(setup, cf, scene->tris, (long)scene->num_triangles, 0, buf, &stats);
    const double t = thread_ms() - t0;
    best = t < best ? t : best;
  }
  acc_buffer_resolve(buf, setup->background, rgb);
  return best;
}

static double time_fast(const Run* run, const FrameSetup* setup, const Scene* scene, ZBuffer* zbuf, uint8_t* rgb) {
  double best = INFINITY;
  for (int r = 0; r < run->repeat; r++) {
    RenderStats stats;
    render_stats_clear(&stats);
    const double t0 = thread_ms();
    zbuf_clear(zbuf);
    render_triangles(setup, scene->tris, (long)scene->num_triangles, zbuf, 0, &stats);
    const double t = thread_ms() - t0;
    best = t < best ? t : best;
  }
  image_resolve(zbuf, setup->background, 3, rgb);
  return best;
}

struct Tessellation {
  char setting[32];
  int size_factor;
  SpdOptions opts;
};

/* The tessellation levels of a scene, coarsest first, the finest (the reference) last; 0 for
 * scenes without tessellated primitives or patches (mountain, tetra). */
static int tessellations(const char* name, Tessellation* out) {
  int n = 0;
  if (!strcmp(name, "teapot")) {
    const int sf[] = {12, 25, 50, 100};
    for (int i = 0; i < 4; i++, n++) {
      memset(&out[n], 0, sizeof out[n]);
      out[n].size_factor = sf[i];
      snprintf(out[n].setting, sizeof out[n].setting, "patch sf %d%s", sf[i], sf[i] == 50 ? " (def)" : "");
    }
  } else if (!strcmp(name, "lattice") || !strcmp(name, "tree")) {
    const int res[] = {2, 4, 8, 16};
    for (int i = 0; i < 4; i++, n++) {
      memset(&out[n], 0, sizeof out[n]);
      out[n].opts.sphere_resolution = out[n].opts.cone_resolution = res[i];
      snprintf(out[n].setting, sizeof out[n].setting, "sph/cone %d%s", res[i], res[i] == 4 ? " (def)" : "");
    }
  }
  return n;
}

/* One scene's inputs and buffers: the scene at its default tessellation, its other
 * tessellation levels, the settings every frame is set up with, and the pictures compared. */
struct SceneRun {
  const char* name;
  Scene scene;
  Tessellation tess[4];
  Scene tess_scene[4];
  int num_tess;
  RenderSettings settings;
  int pixels;
  ZBuffer zbuf;
  AccBuffer buf;
  uint8_t* ref;      /* the accurate reference */
  uint8_t* img;      /* the row's picture */
  uint8_t* tess_ref; /* the finest tessellation, or all lights */
};

/* Generate the scene and its tessellations, allocate the buffers. 0, or -1 with the message
 * printed (what was made is left to the exit). */
static int scene_run_open(const Run* run, const char* name, SceneRun* sr) {
  char err[256];
  sr->name = name;
  scene_init(&sr->scene);
  if (spd_generate(name, 0, NULL, &sr->scene, err, sizeof err)) {
    fprintf(stderr, "delta_accuracy: %s\n", err);
    return -1;
  }
  sr->num_tess = tessellations(name, sr->tess);
  for (int i = 0; i < sr->num_tess; i++) {
    scene_init(&sr->tess_scene[i]);
    if (spd_generate(name, sr->tess[i].size_factor, &sr->tess[i].opts, &sr->tess_scene[i], err, sizeof err)) {
      fprintf(stderr, "delta_accuracy: %s\n", err);
      return -1;
    }
  }
  render_settings_default(&sr->settings);
  sr->settings.width = sr->settings.height = run->res;
  /* every tessellation seen from the same view: the bounds of the default scene */
  sr->settings.have_bounds = 1;
  scene_bounds(sr->scene.tris, (long)sr->scene.num_triangles, sr->settings.bounds_lo, sr->settings.bounds_hi);
  sr->pixels = run->res * run->res;
  if (zbuf_alloc(&sr->zbuf, run->res, run->res, err, sizeof err) ||
      acc_buffer_alloc(&sr->buf, run->res, run->res, err, sizeof err)) {
    fprintf(stderr, "delta_accuracy: %s\n", err);
    return -1;
  }
  sr->ref = (uint8_t*)malloc(3 * (size_t)sr->pixels);
  sr->img = (uint8_t*)malloc(3 * (size_t)sr->pixels);
  sr->tess_ref = (uint8_t*)malloc(3 * (size_t)sr->pixels);
  if (!sr->ref || !sr->img || !sr->tess_ref) {
    fprintf(stderr, "delta_accuracy: out of memory\n");
    return -1;
  }
  return 0;
}

static void scene_run_close(SceneRun* sr) {
  free(sr->ref);
  free(sr->img);
  free(sr->tess_ref);
  zbuf_free(&sr->zbuf);
  acc_buffer_free(&sr->buf);
  for (int i = 0; i < sr->num_tess; i++) scene_free(&sr->tess_scene[i]);
  scene_free(&sr->scene);
}

/* One row: the configurable pipeline with cf, against the reference picture. */
static void trade_row(Run* run, SceneRun* sr, const FrameSetup* setup, int frame, const AccuracyConfig* cf,
                      const char* trade, const char* setting, double ref_ms) {
  const double ms = time_accuracy(run, setup, cf, &sr->scene, &sr->buf, sr->img);
  const ImageError e = compare_rgb(sr->ref, sr->img, sr->pixels);
  record(run, sr->name, frame, trade, setting, ms, ref_ms, &e);
}

/* The fast pipeline as it is and with subpixel triangles discarded, against the reference. */
static void fast_rows(Run* run, SceneRun* sr, const FrameSetup* setup, int frame, double ref_ms) {
  double ms = time_fast(run, setup, &sr->scene, &sr->zbuf, sr->img);
  ImageError e = compare_rgb(sr->ref, sr->img, sr->pixels);
  record(run, sr->name, frame, "fast", "defaults", ms, ref_ms, &e);
  FrameSetup discard_setup = *setup;
  discard_setup.subpixel_mode = SUBPIXEL_DISCARD;
  ms = time_fast(run, &discard_setup, &sr->scene, &sr->zbuf, sr->img);
  e = compare_rgb(sr->ref, sr->img, sr->pixels);
  record(run, sr->name, frame, "fast", "subpixel discard", ms, ref_ms, &e);
}

/* All the fast pipeline's trades in the configurable renderer, then each trade alone: the
 * reference with one knob at its cheaper value. */
static void trade_rows(Run* run, SceneRun* sr, const FrameSetup* setup, int frame, const AccuracyConfig* reference,
                       double ref_ms) {
  AccuracyConfig cf;
  accuracy_config_fast(&cf);
  trade_row(run, sr, setup, frame, &cf, "all trades", "fast's (this renderer)", ref_ms);

  cf = *reference;
  cf.subpixel_discard = 1;
  trade_row(run, sr, setup, frame, &cf, "subpixel", "discard", ref_ms);

  const int bits[] = {2, 4, 6, 8, 12};
  for (int b = 0; b < 5; b++) {
    cf = *reference;
    cf.subpixel_bits = bits[b];
    char setting[32];
    snprintf(setting, sizeof setting, "%d bits%s", bits[b], bits[b] == 8 ? " (def)" : "");
    trade_row(run, sr, setup, frame, &cf, "snap", setting, ref_ms);
  }
  const int formats[] = {ACC_DEPTH_FLOAT32, ACC_DEPTH_Q24, ACC_DEPTH_Q16};
  const char* format_names[] = {"float32 (def)", "24-bit", "16-bit"};
  for (int d = 0; d < 3; d++) {
    cf = *reference;
    cf.depth_format = formats[d];
    trade_row(run, sr, setup, frame, &cf, "depth", format_names[d], ref_ms);
  }
  cf = *reference;
  cf.float_transform = 1;
  trade_row(run, sr, setup, frame, &cf, "transform", "float (def)", ref_ms);

  cf = *reference;
  cf.per_pixel_lighting = 0;
  trade_row(run, sr, setup, frame, &cf, "lighting", "Gouraud (def)", ref_ms);
}

/* --lights: the paper's one light against all of the scene's, in the fast pipeline (when the
 * scene has more than one). 0, or -1 with the message printed. */
static int lights_row(Run* run, SceneRun* sr, const FrameSetup* setup, int frame) {
  if (sr->scene.num_lights <= 1) return 0;
  char err[256];
  RenderSettings all_lights = sr->settings;
  all_lights.lights = RENDER_LIGHTS_ALL;
  FrameSetup all_setup;
  if (frame_setup(&sr->scene, frame, NUM_FRAMES, &all_lights, &all_setup, err, sizeof err)) {
    fprintf(stderr, "delta_accuracy: %s\n", err);
    return -1;
  }
  const double all_ms = time_fast(run, &all_setup, &sr->scene, &sr->zbuf, sr->tess_ref);
  const double ms = time_fast(run, setup, &sr->scene, &sr->zbuf, sr->img);
  const ImageError e = compare_rgb(sr->tess_ref, sr->img, sr->pixels);
  record(run, sr->name, frame, "lights", "first (def) vs all", ms, all_ms, &e);
  return 0;
}

/* The coarser tessellation levels against the finest, all in the reference renderer. */
static void tessellation_rows(Run* run, SceneRun* sr, const FrameSetup* setup, int frame,
                              const AccuracyConfig* reference) {
  if (sr->num_tess == 0) return;
  const Scene* finest = &sr->tess_scene[sr->num_tess - 1];
  const double tess_ref_ms = time_accuracy(run, setup, reference, finest, &sr->buf, sr->tess_ref);
  for (int t = 0; t < sr->num_tess - 1; t++) {
    const double ms = time_accuracy(run, setup, reference, &sr->tess_scene[t], &sr->buf, sr->img);
    const ImageError e = compare_rgb(sr->tess_ref, sr->img, sr->pixels);
    record(run, sr->name, frame, strcmp(sr->name, "teapot") ? "tess spheres" : "tess patches",
           sr->tess[t].setting, ms, tess_ref_ms, &e);
  }
}

/* Every row of one frame. 0, or -1 with the message printed. */
static int run_frame(Run* run, SceneRun* sr, int frame) {
  char err[256];
  FrameSetup setup;
  if (frame_setup(&sr->scene, frame, NUM_FRAMES, &sr->settings, &setup, err, sizeof err)) {
    fprintf(stderr, "delta_accuracy: %s\n", err);
    return -1;
  }
  AccuracyConfig reference;
  accuracy_config_reference(&reference);
  const double ref_ms = time_accuracy(run, &setup, &reference, &sr->scene, &sr->buf, sr->ref);
  ImageError none = compare_rgb(sr->ref, sr->ref, sr->pixels);
  record(run, sr->name, frame, "reference", "accurate", ref_ms, ref_ms, &none);
  fast_rows(run, sr, &setup, frame, ref_ms);
  trade_rows(run, sr, &setup, frame, &reference, ref_ms);
  if (lights_row(run, sr, &setup, frame)) return -1;
  tessellation_rows(run, sr, &setup, frame, &reference);
  fflush(stdout);
  return 0;
}

static int run_scene(Run* run, const char* name, const int* frames, int num_frames) {
  SceneRun sr;
  if (scene_run_open(run, name, &sr)) return -1;
  for (int f = 0; f < num_frames; f++)
    if (run_frame(run, &sr, frames[f])) return -1;
  scene_run_close(&sr);
  return 0;
}

/* Write path via a temporary renamed into place. */
static FILE* open_temp(const char* path, char* tmp, size_t tmplen) {
  snprintf(tmp, tmplen, "%s.tmp.%d", path, (int)getpid());
  FILE* f = fopen(tmp, "w");
  if (!f) fprintf(stderr, "delta_accuracy: cannot create '%s'\n", tmp);
  return f;
}

static int close_rename(FILE* f, const char* tmp, const char* path) {
  if (fclose(f) != 0 || rename(tmp, path) != 0) {
    fprintf(stderr, "delta_accuracy: cannot write '%s'\n", path);
    remove(tmp);
    return -1;
  }
  return 0;
}

/* Per trade a gnuplot data block (mean over scenes and frames per setting), a script and, when
 * gnuplot is there, the PNG: rate relative to the reference against differing pixels. */
static int write_plot(const Run* run, const char* prefix) {
  const char* trades[] = {"fast", "all trades", "subpixel", "snap", "depth", "transform", "lighting", "tess spheres",
                          "tess patches", "lights"};
  const int num_trades = 10;
  char path[512], tmp[600];
  snprintf(path, sizeof path, "%s.dat", prefix);
  FILE* f = open_temp(path, tmp, sizeof tmp);
  if (!f) return -1;
  for (int t = 0; t < num_trades; t++) {
    fprintf(f, "# %s: setting, mean frame ms, mean rate vs reference, mean differing %%, mean PSNR\n", trades[t]);
    int rows = 0;
    for (int i = 0; i < run->num_summary; i++) {
      const Summary* s = &run->summary[i];
      if (strcmp(s->trade, trades[t])) continue;
      fprintf(f, "\"%s\" %.4f %.4f %.5f %.3f\n", s->setting, s->ms_sum / s->n, s->speedup_sum / s->n,
              s->differing_sum / s->n, s->psnr_n ? s->psnr_sum / s->psnr_n : 99.0);
      rows++;
    }
    if (!rows) fprintf(f, "\"none\" NaN NaN NaN NaN\n");
    fprintf(f, "\n\n");
  }
  if (close_rename(f, tmp, path)) return -1;
  char gp[512];
  snprintf(gp, sizeof gp, "%s.gp", prefix);
  f = open_temp(gp, tmp, sizeof tmp);
  if (!f) return -1;
  fprintf(f, "set terminal pngcairo size 1000,650 noenhanced\nset output '%s.png'\n", prefix);
  fprintf(f, "set title 'speed against accuracy: mean over scenes and frames, %d x %d'\n", run->res, run->res);
  fprintf(f, "set xlabel 'rendering rate relative to the accurate reference (x)'\n");
  fprintf(f, "set ylabel 'differing pixels against the reference (%%), 0 drawn at 0.001'\n");
  fprintf(f, "set logscale xy\nset yrange [0.0005:100]\nset key outside right\n");
  fprintf(f, "names = \"");
  for (int t = 0; t < num_trades; t++) {
    char name[32];
    snprintf(name, sizeof name, "%s", trades[t]);
    for (char* c = name; *c; c++)
      if (*c == ' ') *c = '_';
    fprintf(f, "%s%s", t ? " " : "", name);
  }
  fprintf(f, "\"\nplot for [i=0:%d] '%s' index i using 3:($4 > 0.001 ? $4 : 0.001) with linespoints "
             "title word(names, i + 1), '' index 0:%d using 3:($4 > 0.001 ? $4 : 0.001):1 with labels "
             "font ',7' offset 0,0.7 notitle\n", num_trades - 1, path, num_trades - 1);
  if (close_rename(f, tmp, gp)) return -1;
  return 0;
}

static int run_extremes(int res) {
  const ExtremeCase* cases = extreme_cases;
  const int num_cases = NUM_EXTREME_CASES;
  char err[256];
  Scene scene;
  scene_init(&scene);
  AccBuffer ref, test;
  if (acc_buffer_alloc(&ref, res, res, err, sizeof err) || acc_buffer_alloc(&test, res, res, err, sizeof err)) {
    fprintf(stderr, "delta_accuracy: %s\n", err);
    return 1;
  }
  printf("z-fighting probe (%d strips of plate pairs, relative gap %g), %d x %d: pixels with a wrong visible surface\n",
         PROBE_STRIPS, PROBE_GAP, res, res);
  printf("%-10s %-10s %-8s %14s %14s %14s %14s\n", "far/near", "translate", "scale", "fast (float)", "24-bit",
         "float+eye-rel", "remedy");
  for (int i = 0; i < num_cases; i++) {
    FrameSetup setup;
    if (probe_build(&cases[i], res, &scene, &setup, err, sizeof err)) {
      fprintf(stderr, "delta_accuracy: %s\n", err);
      return 1;
    }
    AccuracyConfig cf;
    RenderStats stats;
    render_stats_clear(&stats);
    accuracy_config_reference(&cf);
    acc_buffer_clear(&ref);
    accuracy_render(&setup, &cf, scene.tris, (long)scene.num_triangles, 0, &ref, &stats);
    double errors[4];
    for (int k = 0; k < 4; k++) {
      if (k == 3) accuracy_config_remedy(&cf);
      else accuracy_config_fast(&cf);
      if (k == 1) cf.depth_format = ACC_DEPTH_Q24;
      if (k == 2) cf.eye_relative = 1;
      acc_buffer_clear(&test);
      accuracy_render(&setup, &cf, scene.tris, (long)scene.num_triangles, 0, &test, &stats);
      errors[k] = visible_surface_error(&ref, &test);
    }
    printf("%-10g %-10g %-8g %13.3f%% %13.3f%% %13.3f%% %13.3f%%\n", cases[i].near_far_ratio, cases[i].translate,
           cases[i].scale, 100 * errors[0], 100 * errors[1], 100 * errors[2], 100 * errors[3]);
  }
  acc_buffer_free(&ref);
  acc_buffer_free(&test);
  scene_free(&scene);
  return 0;
}

static void usage(FILE* f) {
  fprintf(f, "usage: delta_accuracy [--scene NAME]... [--frame K]... [--res N] [--repeat R] [--csv FILE]\n"
             "                      [--plot PREFIX] [--extremes]\n"
             "  defaults: the five SPD scenes, frames 1 10 20 of 20, 256 x 256, best of 1\n");
}

static int parse_int(const char* opt, const char* text, int lo, int hi, int* out) {
  char* end;
  long v = strtol(text, &end, 10);
  if (*text == 0 || *end != 0 || v < lo || v > hi) {
    fprintf(stderr, "delta_accuracy: %s: '%s' is not an integer in %d..%d\n", opt, text, lo, hi);
    return -1;
  }
  *out = (int)v;
  return 0;
}

/* What the command line asks for, beyond Run's resolution and repeat count. */
struct Args {
  const char* scenes[MAX_SCENES];
  int num_scenes, frames[MAX_FRAMES], num_frames, extremes;
  const char* csv_path;
  const char* plot_prefix;
};

/* -1 to go on, or the exit status (0 after --help, 2 with the message printed). */
static int parse_args(int argc, char** argv, Run* run, Args* args) {
  for (int i = 1; i < argc; i++) {
    const char* a = argv[i];
    const int has_value = i + 1 < argc;
    if (!strcmp(a, "--help")) {
      usage(stdout);
      return 0;
    } else if (!strcmp(a, "--extremes")) {
      args->extremes = 1;
    } else if (!strcmp(a, "--scene") || !strcmp(a, "--frame") || !strcmp(a, "--res") || !strcmp(a, "--repeat") ||
               !strcmp(a, "--csv") || !strcmp(a, "--plot")) {
      if (!has_value) {
        fprintf(stderr, "delta_accuracy: %s needs a value\n", a);
        return 2;
      }
      const char* v = argv[++i];
      if (!strcmp(a, "--scene")) {
        if (!spd_is_scene(v)) {
          fprintf(stderr, "delta_accuracy: --scene: '%s' is not one of the SPD scenes\n", v);
          return 2;
        }
        if (args->num_scenes == MAX_SCENES) {
          fprintf(stderr, "delta_accuracy: at most %d --scene\n", MAX_SCENES);
          return 2;
        }
        args->scenes[args->num_scenes++] = v;
      } else if (!strcmp(a, "--frame")) {
        if (args->num_frames == MAX_FRAMES) {
          fprintf(stderr, "delta_accuracy: at most %d --frame\n", MAX_FRAMES);
          return 2;
        }
        if (parse_int(a, v, 1, NUM_FRAMES, &args->frames[args->num_frames++])) return 2;
      } else if (!strcmp(a, "--res")) {
        if (parse_int(a, v, RENDER_MIN_RES, RENDER_MAX_RES, &run->res)) return 2;
      } else if (!strcmp(a, "--repeat")) {
        if (parse_int(a, v, 1, 100, &run->repeat)) return 2;
      } else if (!strcmp(a, "--csv")) {
        args->csv_path = v;
      } else {
        args->plot_prefix = v;
      }
    } else {
      fprintf(stderr, "delta_accuracy: unknown option '%s'\n", a);
      usage(stderr);
      return 2;
    }
  }
  return -1;
}

/* What is not given: the five scenes in Table 2's order, frames 1, 10 and 20. */
static void default_args(Args* args) {
  if (args->num_scenes == 0) {
    const char* order[] = {"mountain", "tree", "tetra", "lattice", "teapot"}; /* Table 2's order */
    for (int i = 0; i < 5; i++) args->scenes[args->num_scenes++] = order[i];
  }
  if (args->num_frames == 0) {
    args->frames[0] = 1;
    args->frames[1] = 10;
    args->frames[2] = 20;
    args->num_frames = 3;
  }
}

/* The output files' places are tried before the long run, not after it; the CSV is opened with
 * its header. 0, or -1 with the message printed. */
static int open_outputs(Run* run, const Args* args, char* csv_tmp, size_t csv_tmplen) {
  if (args->plot_prefix) {
    char probe[512], tmp[600];
    snprintf(probe, sizeof probe, "%s.dat", args->plot_prefix);
    FILE* f = open_temp(probe, tmp, sizeof tmp);
    if (!f) return -1;
    fclose(f);
    remove(tmp);
  }
  if (args->csv_path) {
    run->csv = open_temp(args->csv_path, csv_tmp, csv_tmplen);
    if (!run->csv) return -1;
    fprintf(run->csv, "scene,frame,trade,setting,frame_ms,speedup_vs_reference,differing_pct,max_channel_error,"
                      "mean_channel_error,psnr_db\n");
  }
  return 0;
}

static void print_summary(const Run* run) {
  printf("\nmean over scenes and frames\n%-12s %-22s %9s %8s %9s %7s\n", "trade", "setting", "frame ms", "vs ref",
         "differ %", "PSNR");
  for (int i = 0; i < run->num_summary; i++) {
    const Summary* s = &run->summary[i];
    printf("%-12s %-22s %9.2f %7.2fx %9.3f %7.2f\n", s->trade, s->setting, s->ms_sum / s->n, s->speedup_sum / s->n,
           s->differing_sum / s->n, s->psnr_n ? s->psnr_sum / s->psnr_n : INFINITY);
  }
}

int main(int argc, char** argv) {
  Run run;
  memset(&run, 0, sizeof run);
  run.res = 256;
  run.repeat = 1;
  Args args;
  memset(&args, 0, sizeof args);
  const int parsed = parse_args(argc, argv, &run, &args);
  if (parsed >= 0) return parsed;
  if (args.extremes) return run_extremes(run.res);
  default_args(&args);
  char csv_tmp[600];
  if (open_outputs(&run, &args, csv_tmp, sizeof csv_tmp)) return 1;
  printf("%d x %d, CPU time of this thread, best of %d; errors against the accurate reference "
         "(tessellation: against the finest level)\n",
         run.res, run.res, run.repeat);
  printf("%-8s %5s  %-12s %-22s %9s %8s %9s %4s %8s %7s\n", "scene", "frame", "trade", "setting", "frame ms",
         "vs ref", "differ %", "max", "mean", "PSNR");
  for (int s = 0; s < args.num_scenes; s++)
    if (run_scene(&run, args.scenes[s], args.frames, args.num_frames)) {
      if (run.csv) {
        fclose(run.csv);
        remove(csv_tmp);
      }
      return 1;
    }
  if (run.csv && close_rename(run.csv, csv_tmp, args.csv_path)) return 1;
  print_summary(&run);
  if (args.plot_prefix) {
    if (write_plot(&run, args.plot_prefix)) return 1;
    char cmd[1200];
    snprintf(cmd, sizeof cmd, "command -v gnuplot >/dev/null 2>&1 && gnuplot '%s.gp'", args.plot_prefix);
    if (system(cmd) != 0)
      fprintf(stderr, "delta_accuracy: gnuplot did not run; %s.gp is there to plot\n", args.plot_prefix);
  }
  return 0;
}
