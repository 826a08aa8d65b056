/* spd_bench: generation speed and peak memory of the five SPD scenes at the paper's sizes
 * (§5 Table 2), plus .tri write/read. Prints figures; never fails on speed.
 * usage: spd_bench [--repeat N] [--quick] [--dir DIR]
 *   --quick uses small size factors (to check the benchmark itself runs). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "spd_generators.h"
#include "tri_format.h"

static double now_s(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

static int cmp_double(const void* a, const void* b) {
  double x = *(const double*)a, y = *(const double*)b;
  return x < y ? -1 : x > y;
}

/* Peak resident memory (KiB) of a child that generates the scene once and exits. */
static long child_peak_kib(const char* scene, int sf, int generate) {
  pid_t pid = fork();
  if (pid == 0) {
    if (generate) {
      Scene s;
      scene_init(&s);
      char err[256];
      if (spd_generate(scene, sf, NULL, &s, err, sizeof err) != 0) _exit(1);
      scene_free(&s);
    }
    _exit(0);
  }
  int status;
  struct rusage ru;
  if (pid < 0 || wait4(pid, &status, 0, &ru) != pid || !WIFEXITED(status) || WEXITSTATUS(status))
    return -1;
  return ru.ru_maxrss;
}

int main(int argc, char** argv) {
  int repeat = 5, quick = 0;
  const char* dir = "/tmp";
  for (int i = 1; i < argc; i++) {
    if (!strcmp(argv[i], "--repeat") && i + 1 < argc) repeat = atoi(argv[++i]);
    else if (!strcmp(argv[i], "--quick")) quick = 1;
    else if (!strcmp(argv[i], "--dir") && i + 1 < argc) dir = argv[++i];
    else {
      fprintf(stderr, "usage: spd_bench [--repeat N] [--quick] [--dir DIR]\n");
      return 2;
    }
  }
  if (repeat < 1 || repeat > 100) repeat = 5;
  long idle_kib = child_peak_kib("tetra", 1, 0);
  printf("# SPD scene generation, best and median of %d runs; peak RSS of a child that generates\n"
         "# once, minus an idle child's (%ld KiB); records = 48 B x triangles\n",
         repeat, idle_kib);
  printf("%-9s %3s %9s %10s %10s %10s %10s %6s %10s %10s\n", "scene", "SF", "triangles",
         "records", "gen best", "gen median", "peak RSS", "xout", "tri write", "tri read");
  printf("%-9s %3s %9s %10s %10s %10s %10s %6s %10s %10s\n", "", "", "", "MiB", "s", "s", "MiB", "",
         "s", "s");
  char err[512];
  /* all peaks first, while this process has allocated nothing a child would inherit */
  long peaks[8];
  for (const char* const* name = spd_scene_names(); *name; name++) {
    int sf = quick ? (!strcmp(*name, "teapot") ? 8 : 3) : spd_default_size_factor(*name);
    peaks[name - spd_scene_names()] = child_peak_kib(*name, sf, 1);
  }
  for (const char* const* name = spd_scene_names(); *name; name++) {
    int sf = quick ? (!strcmp(*name, "teapot") ? 8 : 3) : spd_default_size_factor(*name);
    long peak = peaks[name - spd_scene_names()];
    double* t = (double*)malloc(sizeof(double) * (size_t)repeat);
    Scene s;
    scene_init(&s);
    for (int r = 0; r < repeat; r++) {
      scene_free(&s);
      double t0 = now_s();
      if (spd_generate(*name, sf, NULL, &s, err, sizeof err) != 0) {
        fprintf(stderr, "spd_bench: %s\n", err);
        return 1;
      }
      t[r] = now_s() - t0;
    }
    qsort(t, (size_t)repeat, sizeof *t, cmp_double);
    double records_mib = s.num_triangles * 48.0 / (1024.0 * 1024.0);
    double peak_mib = (peak - idle_kib) / 1024.0;
    char path[1024];
    snprintf(path, sizeof path, "%s/spd_bench_%d_%s.tri", dir, (int)getpid(), *name);
    double t0 = now_s();
    int ok = tri_write(path, &s, err, sizeof err) == 0;
    double t_write = now_s() - t0;
    Scene back;
    scene_init(&back);
    t0 = now_s();
    ok = ok && tri_read(path, &back, err, sizeof err) == 0;
    double t_read = now_s() - t0;
    if (!ok) fprintf(stderr, "spd_bench: %s\n", err);
    remove(path);
    printf("%-9s %3d %9lld %10.2f %10.4f %10.4f %10.1f %6.2f %10.4f %10.4f\n", *name, sf,
           (long long)s.num_triangles, records_mib, t[0], t[repeat / 2], peak_mib,
           records_mib > 0 ? peak_mib / records_mib : 0.0, t_write, t_read);
    scene_free(&back);
    scene_free(&s);
    free(t);
  }
  return 0;
}
