/* render_bench.cpp: the one-node rendering rate of §3.2 over the 20-frame zoom-in of §5, per
 * scene, with the split between geometry (steps 1-5, with the lighting of step 3) and
 * rasterisation (steps 6-7), and the peak memory. Prints figures; never fails on speed.
 *
 *   render_bench [--scene NAME]... [--res N] [--repeat R] [--subpixel keep|discard] [--track]
 *                [--chunk N] [--sink]
 *
 * --track renders into a tracked Z-buffer (zbuf_track: the rasteriser lists each pixel it draws
 * first, as DPF's and PPB's nodes do), whose clear resets only the listed pixels. The clear is
 * not timed either way. --chunk N renders each frame in calls of N triangles, as DPFS's first loop
 * does between its checks for messages (§4.7); --sink gives the renderer a PixelSink for every
 * other scanline (DPFSL's remote pixels on two nodes, with its table of whole rows), whose take
 * only copies the staged fragments into a ring:
 * what DPFS's rendering costs beyond the renderer's own, without the message layer.
 * Each scene runs in its own child process, so its peak resident memory is its own. Each of the
 * R repeats renders all 20 frames twice: once in full, once with geometry only; the best repeat
 * is kept (the machine is shared). Rasterisation time = full - geometry only. Times are the CPU
 * time of the rendering thread. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "render.h"
#include "scene_load.h"

/* CPU time of this thread: the machine is shared (2 cores, several users), and wall-clock time
 * would count the time other processes held the core. */
static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + ts.tv_nsec * 1e-9;
}

/* --sink: the fragments emitted, copied into a ring (their values are not looked at) */
struct BenchSink {
  PixelSink sink;
  uint32_t at[4096];
  pixel_t key[4096];
  unsigned count;
};
static void bench_take(PixelSink* sink, const uint32_t* index, const pixel_t* key, int n) {
  BenchSink* b = (BenchSink*)sink->user;
  for (int k = 0; k < n; k++) {
    b->at[b->count & 4095u] = index[k];
    b->key[b->count & 4095u] = key[k];
    b->count++;
  }
}

static long g_chunk = 0;   /* --chunk */
static PixelSink* g_sink;  /* --sink */

/* 20 frames; returns the seconds spent in render_triangles */
static double run_frames_with(const Scene* scene, RenderSettings* settings, ZBuffer* zbuf, int frames,
                              RenderStats* total, long chunk_size, PixelSink* sink) {
  char err[512];
  double sum = 0.0;
  for (int f = 1; f <= frames; f++) {
    FrameSetup setup;
    if (frame_setup(scene, f, frames, settings, &setup, err, sizeof err) != 0) {
      fprintf(stderr, "render_bench: %s\n", err);
      exit(1);
    }
    zbuf_clear(zbuf);
    RenderStats stats;
    render_stats_clear(&stats);
    double t0 = now();
    const long n = (long)scene->num_triangles, chunk = chunk_size > 0 ? chunk_size : n;
    for (long first = 0; first < n; first += chunk)
      render_triangles(&setup, scene->tris + first, n - first < chunk ? n - first : chunk, zbuf, sink, &stats);
    sum += now() - t0;
    if (total) render_stats_add(total, &stats);
  }
  return sum;
}

static double run_frames(const Scene* scene, RenderSettings* settings, ZBuffer* zbuf, int frames,
                         RenderStats* total) {
  return run_frames_with(scene, settings, zbuf, frames, total, g_chunk, g_sink);
}

static int cmp_double(const void* a, const void* b) {
  const double x = *(const double*)a, y = *(const double*)b;
  return x < y ? -1 : x > y;
}
static double median(double* v, int n) {
  qsort(v, (size_t)n, sizeof *v, cmp_double);
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

static int bench_scene(const char* name, int res, int repeat, int subpixel, int track, int sink) {
  char err[512];
  Scene scene;
  scene_init(&scene);
  if (scene_load(name, 0, &scene, err, sizeof err) != 0) {
    fprintf(stderr, "render_bench: %s\n", err);
    return 1;
  }
  RenderSettings settings;
  render_settings_default(&settings);
  settings.width = settings.height = res;
  settings.subpixel_mode = subpixel;
  scene_bounds(scene.tris, (long)scene.num_triangles, settings.bounds_lo, settings.bounds_hi);
  settings.have_bounds = 1;
  ZBuffer zbuf;
  if (zbuf_alloc(&zbuf, res, res, err, sizeof err) != 0 || (track && zbuf_track(&zbuf, err, sizeof err) != 0)) {
    fprintf(stderr, "render_bench: %s\n", err);
    return 1;
  }
  static BenchSink bench_sink;
  uint8_t* remote = NULL;
  if (sink) {
    remote = (uint8_t*)malloc((size_t)res * res);
    if (!remote) {
      fprintf(stderr, "render_bench: out of memory for the sink's mask\n");
      return 1;
    }
    for (long t = 0; t < (long)res * res; t++) remote[t] = (uint8_t)((t / res) & 1);
    static uint8_t remote_rows[RENDER_MAX_RES];
    pixel_sink_rows(remote, res, res, remote_rows);
    pixel_sink_init(&bench_sink.sink, remote, bench_take, &bench_sink);
    bench_sink.sink.remote_rows = remote_rows; /* whole rows, as DPFSL's */
    g_sink = &bench_sink.sink;
  }
  const int frames = 20;
  RenderStats stats;
  render_stats_clear(&stats);
  run_frames(&scene, &settings, &zbuf, frames, &stats); /* warm-up, and the counts */
  double best_full = 1e30, best_geometry = 1e30;
  for (int r = 0; r < repeat; r++) {
    settings.geometry_only = 0;
    double full = run_frames(&scene, &settings, &zbuf, frames, NULL);
    settings.geometry_only = 1;
    double geometry = run_frames(&scene, &settings, &zbuf, frames, NULL);
    if (full < best_full) {
      best_full = full;
      best_geometry = geometry;
    }
  }
  if (g_chunk > 0 || g_sink) {
    /* the variant against the plain renderer (one call a frame, no sink, an untracked Z-buffer),
     * the two alternating in this process, so that a slow spell of the machine falls on both */
    ZBuffer plain_zbuf;
    if (zbuf_alloc(&plain_zbuf, res, res, err, sizeof err) != 0) {
      fprintf(stderr, "render_bench: %s\n", err);
      return 1;
    }
    settings.geometry_only = 0;
    double* ratio = (double*)malloc(sizeof(double) * (size_t)repeat * 3);
    double *plain_ms = ratio + repeat, *variant_ms = ratio + 2 * repeat;
    for (int r = 0; r < repeat; r++) {
      const double plain = run_frames_with(&scene, &settings, &plain_zbuf, frames, NULL, 0, NULL);
      const double variant = run_frames(&scene, &settings, &zbuf, frames, NULL);
      ratio[r] = variant / plain;
      plain_ms[r] = plain * 1e3 / frames;
      variant_ms[r] = variant * 1e3 / frames;
    }
    printf("  against the plain renderer, alternating, medians of %d: plain %.3f ms, this %.3f ms a frame, "
           "this / plain %.3f\n", repeat, median(plain_ms, repeat), median(variant_ms, repeat), median(ratio, repeat));
    free(ratio);
    zbuf_free(&plain_zbuf);
  }
  struct rusage ru;
  getrusage(RUSAGE_SELF, &ru);
  double tris = (double)scene.num_triangles * frames;
  double raster = best_full - best_geometry;
  printf("%-9s %8lld %9.2f %10.1f %10.1f %9.1f %7.1f%% %8.3f %8.2f %9.1f\n", scene.name,
         (long long)scene.num_triangles, tris / best_full / 1e6, best_full * 1e3 / frames,
         best_geometry * 1e3 / frames, raster * 1e3 / frames, 100.0 * raster / best_full,
         (double)stats.fragments / tris, 100.0 * (double)stats.subpixel / (double)(stats.area_count ? stats.area_count : 1),
         ru.ru_maxrss / 1024.0);
  fflush(stdout);
  zbuf_free(&zbuf);
  scene_free(&scene);
  free(remote);
  return 0;
}

int main(int argc, char** argv) {
  const char* scenes[16];
  int num_scenes = 0, res = 512, repeat = 3, subpixel = SUBPIXEL_KEEP, track = 0, sink = 0;
  for (int i = 1; i < argc; i++) {
    const char* v = i + 1 < argc ? argv[i + 1] : NULL;
    if (!strcmp(argv[i], "--scene") && v && num_scenes < 16) {
      scenes[num_scenes++] = v;
      i++;
    } else if (!strcmp(argv[i], "--res") && v) {
      res = atoi(v);
      i++;
    } else if (!strcmp(argv[i], "--repeat") && v && atoi(v) > 0) {
      repeat = atoi(v);
      i++;
    } else if (!strcmp(argv[i], "--track")) {
      track = 1;
    } else if (!strcmp(argv[i], "--sink")) {
      sink = 1;
    } else if (!strcmp(argv[i], "--chunk") && v && atol(v) > 0) {
      g_chunk = atol(v);
      i++;
    } else if (!strcmp(argv[i], "--subpixel") && v && (!strcmp(v, "keep") || !strcmp(v, "discard"))) {
      subpixel = !strcmp(v, "discard") ? SUBPIXEL_DISCARD : SUBPIXEL_KEEP;
      i++;
    } else {
      fprintf(stderr, "usage: render_bench [--scene NAME]... [--res N] [--repeat R] [--subpixel keep|discard] [--track] [--chunk N] [--sink]\n");
      return 2;
    }
  }
  if (num_scenes == 0) {
    static const char* all[] = {"mountain", "tree", "tetra", "lattice", "teapot"};
    for (int k = 0; k < 5; k++) scenes[num_scenes++] = all[k];
  }
  printf("one core (thread CPU time), %d x %d, 20-frame zoom-in, subpixel %s, best of %d%s%s", res, res,
         subpixel == SUBPIXEL_DISCARD ? "discard" : "keep", repeat, track ? ", tracked Z-buffer" : "",
         sink ? ", a sink for every other scanline" : "");
  if (g_chunk > 0) printf(", in calls of %ld triangles", g_chunk);
  printf("\n");
  printf("%-9s %8s %9s %10s %10s %9s %8s %8s %8s %9s\n", "scene", "tris", "Mtri/s", "frame ms",
         "geom ms", "rast ms", "rast", "frag/tri", "subpx%", "peak MiB");
  fflush(stdout);
  int status = 0;
  for (int k = 0; k < num_scenes; k++) {
    pid_t pid = fork();
    if (pid == 0) _exit(bench_scene(scenes[k], res, repeat, subpixel, track, sink));
    int ws = 0;
    if (pid < 0 || waitpid(pid, &ws, 0) < 0 || !WIFEXITED(ws) || WEXITSTATUS(ws) != 0) status = 1;
  }
  return status;
}
