/* render_bench.cpp: the one-node rendering rate of §3.2 over the 20-frame zoom-in of §5, per
 * scene, with the split between geometry (steps 1-5, with the lighting of step 3) and
 * rasterisation (steps 6-7), and the peak memory. Prints figures; never fails on speed.
 *
 *   render_bench [--scene NAME]... [--res N] [--repeat R] [--subpixel keep|discard] [--track]
 *
 * --track renders into a tracked Z-buffer (zbuf_track: the rasteriser lists each pixel it draws
 * first, as DPF's and PPB's nodes do), whose clear resets only the listed pixels. The clear is
 * not timed either way.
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

/* 20 frames; returns the seconds spent in render_triangles */
static double run_frames(const Scene* scene, RenderSettings* settings, ZBuffer* zbuf, int frames,
                         RenderStats* total) {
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
    render_triangles(&setup, scene->tris, (long)scene->num_triangles, zbuf, NULL, &stats);
    sum += now() - t0;
    if (total) render_stats_add(total, &stats);
  }
  return sum;
}

static int bench_scene(const char* name, int res, int repeat, int subpixel, int track) {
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
  return 0;
}

int main(int argc, char** argv) {
  const char* scenes[16];
  int num_scenes = 0, res = 512, repeat = 3, subpixel = SUBPIXEL_KEEP, track = 0;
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
    } else if (!strcmp(argv[i], "--subpixel") && v && (!strcmp(v, "keep") || !strcmp(v, "discard"))) {
      subpixel = !strcmp(v, "discard") ? SUBPIXEL_DISCARD : SUBPIXEL_KEEP;
      i++;
    } else {
      fprintf(stderr, "usage: render_bench [--scene NAME]... [--res N] [--repeat R] [--subpixel keep|discard] [--track]\n");
      return 2;
    }
  }
  if (num_scenes == 0) {
    static const char* all[] = {"mountain", "tree", "tetra", "lattice", "teapot"};
    for (int k = 0; k < 5; k++) scenes[num_scenes++] = all[k];
  }
  printf("one core (thread CPU time), %d x %d, 20-frame zoom-in, subpixel %s, best of %d%s\n", res, res,
         subpixel == SUBPIXEL_DISCARD ? "discard" : "keep", repeat, track ? ", tracked Z-buffer" : "");
  printf("%-9s %8s %9s %10s %10s %9s %8s %8s %8s %9s\n", "scene", "tris", "Mtri/s", "frame ms",
         "geom ms", "rast ms", "rast", "frag/tri", "subpx%", "peak MiB");
  fflush(stdout);
  int status = 0;
  for (int k = 0; k < num_scenes; k++) {
    pid_t pid = fork();
    if (pid == 0) _exit(bench_scene(scenes[k], res, repeat, subpixel, track));
    int ws = 0;
    if (pid < 0 || waitpid(pid, &ws, 0) < 0 || !WIFEXITED(ws) || WEXITSTATUS(ws) != 0) status = 1;
  }
  return status;
}
