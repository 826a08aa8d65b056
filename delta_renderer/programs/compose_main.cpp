/* compose_main.cpp: delta_compose, the compositor on its own: every rank reads its sub-image from
 * a file (DIR/rank-NNN.zc, as --dump-subimages writes and IceT's raw dumps are: float32 depth
 * then RGBA8, depth 1.0 where nothing was drawn), the ranks compose them with one of the schemes
 * (delta_compose.h), and rank 0 writes the picture and the times.
 *
 *   mpirun -np N delta_compose --input DIR --scheme S --png OUT.png [--repeat K] [--report F.json]
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <unistd.h>

#include "delta_compose.h"
#include "image_io.h"
#include "logical_mesh.h"
#include "nx.h"
#include "nx_sim.h"
#include "json_text.h"
#include "safe_output.h"
#include "subimage_file.h"

#define PATH_LEN 1024
#define MAX_REPEAT 1000000

struct ComposeRunOptions {
  char input[PATH_LEN];
  char scheme[16];
  char collect[16];
  char mesh[64];
  char png[PATH_LEN];
  char report[PATH_LEN];
  int repeat;
  int width, height;  /* --size, 0 = from DIR/subimages.txt or the file's size */
  int background[3];  /* --background, -1 = from DIR/subimages.txt, else black */
  int quiet;
};

static void usage(FILE* f) {
  fprintf(f,
          "usage: mpirun -np N delta_compose --input DIR [options]\n"
          "Composes the N sub-images DIR/rank-000.zc ... (float32 depth, then RGBA8, top row first;\n"
          "depth 1.0 where nothing was drawn), one per rank, and brings the picture to rank 0.\n"
          "  --input DIR          the rank files (delta_render --dump-subimages DIR writes them)\n"
          "  --scheme S           bs, pp, ppb, dpf, dpfl, dpfs, dpfsl, direct, radixk, swap23\n"
          "                       (default dpfl)\n"
          "  --mesh RxC           logical mesh, R * C = N (default: the most square)\n"
          "  --collect full|runs  the picture to rank 0 as every pixel's colour (the paper's gather,\n"
          "                       section 5; default) or as runs of drawn pixels\n"
          "  --png FILE           rank 0 writes the composed picture\n"
          "  --repeat K           compose K times, report the median (default 1)\n"
          "  --report FILE.json   the times of every repeat, maximum over ranks\n"
          "  --size WxH           the picture's size (default: DIR/subimages.txt, else a square\n"
          "                       from the file's size)\n"
          "  --background R,G,B   bytes where no rank drew (default: DIR/subimages.txt, else 0,0,0)\n"
          "  --quiet              no line per repeat\n");
}

static int parse_long(const char* text, long lo, long hi, long* out) {
  char* end = NULL;
  errno = 0;
  long v = strtol(text, &end, 10);
  if (errno || end == text || *end || v < lo || v > hi) return -1;
  *out = v;
  return 0;
}

static int copy_text(const char* option, const char* v, char* out, size_t outlen, char* err, size_t errlen) {
  if (!v || !*v) {
    snprintf(err, errlen, "%s needs a value", option);
    return -1;
  }
  if (strlen(v) >= outlen) {
    snprintf(err, errlen, "%s: value longer than %zu characters", option, outlen - 1);
    return -1;
  }
  strcpy(out, v);
  return 0;
}

/* 0 to run, 1 after --help, -1 with a message. */
static int parse_options(int argc, char** argv, ComposeRunOptions* o, char* err, size_t errlen) {
  memset(o, 0, sizeof *o);
  strcpy(o->scheme, "dpfl");
  strcpy(o->collect, "full");
  o->repeat = 1;
  o->background[0] = o->background[1] = o->background[2] = -1;
  for (int i = 1; i < argc; i++) {
    const char* a = argv[i];
    const char* v = i + 1 < argc ? argv[i + 1] : NULL;
    long n;
    if (!strcmp(a, "--help") || !strcmp(a, "-h")) return 1;
    if (!strcmp(a, "--quiet")) {
      o->quiet = 1;
      continue;
    }
    if (!strcmp(a, "--input")) {
      if (copy_text(a, v, o->input, sizeof o->input, err, errlen)) return -1;
    } else if (!strcmp(a, "--scheme")) {
      if (copy_text(a, v, o->scheme, sizeof o->scheme, err, errlen)) return -1;
    } else if (!strcmp(a, "--collect")) {
      if (copy_text(a, v, o->collect, sizeof o->collect, err, errlen)) return -1;
      if (strcmp(o->collect, "runs") && strcmp(o->collect, "full")) {
        snprintf(err, errlen, "--collect: '%s' is not runs or full", o->collect);
        return -1;
      }
    } else if (!strcmp(a, "--mesh")) {
      if (copy_text(a, v, o->mesh, sizeof o->mesh, err, errlen)) return -1;
    } else if (!strcmp(a, "--png")) {
      if (copy_text(a, v, o->png, sizeof o->png, err, errlen)) return -1;
    } else if (!strcmp(a, "--report")) {
      if (copy_text(a, v, o->report, sizeof o->report, err, errlen)) return -1;
    } else if (!strcmp(a, "--repeat")) {
      if (!v || parse_long(v, 1, MAX_REPEAT, &n)) {
        snprintf(err, errlen, "--repeat: '%s' is not a whole number from 1 to %d", v ? v : "", MAX_REPEAT);
        return -1;
      }
      o->repeat = (int)n;
    } else if (!strcmp(a, "--size")) {
      int w = 0, h = 0;
      char tail = 0;
      if (!v || sscanf(v, "%dx%d%c", &w, &h, &tail) != 2 || w < 1 || h < 1 || w > 16384 || h > 16384) {
        snprintf(err, errlen, "--size: '%s' is not WIDTHxHEIGHT (1 to 16384 each)", v ? v : "");
        return -1;
      }
      o->width = w;
      o->height = h;
    } else if (!strcmp(a, "--background")) {
      int c[3];
      char tail = 0;
      if (!v || sscanf(v, "%d,%d,%d%c", &c[0], &c[1], &c[2], &tail) != 3 || c[0] < 0 || c[0] > 255 || c[1] < 0 ||
          c[1] > 255 || c[2] < 0 || c[2] > 255) {
        snprintf(err, errlen, "--background: '%s' is not R,G,B (bytes 0 to 255)", v ? v : "");
        return -1;
      }
      memcpy(o->background, c, sizeof c);
    } else {
      snprintf(err, errlen, "unknown option '%s' (see --help)", a);
      return -1;
    }
    i++;
  }
  if (!o->input[0]) {
    snprintf(err, errlen, "no input: --input DIR is required (see --help)");
    return -1;
  }
  return 0;
}

/* Every rank learns the highest of the ranks' codes. */
static long agree(long code) {
  long x[1] = {code}, work[1];
  gihigh(x, 1, work);
  return x[0];
}

/* Every rank ends with status, rank 0's message out first. */
static int leave(int status) {
  fflush(stdout);
  fflush(stderr);
  if (status != 0) gsync();
  return status;
}

/* The picture's size and background: --size and --background, else DIR/subimages.txt, else a
 * square from this rank's file and black. The same answer on every rank for the same files; a
 * problem is 2 (the files and the job disagree) with a message. */
static int plan_inputs(ComposeRunOptions* o, int ranks, int me, char* err, size_t errlen) {
  int count = 0;
  if (subimage_count(o->input, &count, err, errlen) != 0) return 2;
  if (count != ranks) {
    snprintf(err, errlen, "%s holds %d rank files (rank-000.zc ...) for a job of %d ranks", o->input, count, ranks);
    return 2;
  }
  SubimageMeta meta;
  const int have_meta = subimage_meta_read(o->input, &meta, err, errlen);
  if (have_meta < 0) return 2;
  if (have_meta && meta.ranks != ranks) {
    snprintf(err, errlen, "%s/subimages.txt describes %d ranks; the job has %d", o->input, meta.ranks, ranks);
    return 2;
  }
  if (!o->width && have_meta) {
    o->width = meta.width;
    o->height = meta.height;
  }
  if (o->background[0] < 0) {
    for (int k = 0; k < 3; k++) o->background[k] = have_meta ? meta.background[k] : 0;
  }
  if (!o->width) {
    const int64_t bytes = subimage_file_bytes(o->input, me, err, errlen);
    if (bytes < 0) return 2;
    const int64_t side = (int64_t)llround(sqrt((double)bytes / 8.0));
    if (side < 1 || side * side * 8 != bytes) {
      snprintf(err, errlen, "%s/rank-%03d.zc: %lld bytes is no square picture (8 bytes a pixel); give --size WxH",
               o->input, me, (long long)bytes);
      return 2;
    }
    o->width = o->height = (int)side;
  }
  return 0;
}

/* This rank's sub-image into depth and rgba (malloc'd). 0, or the status with the message printed. */
static int load_input(ComposeRunOptions* o, int ranks, int me, float** depth, unsigned char** rgba) {
  char err[2048];
  int status = plan_inputs(o, ranks, me, err, sizeof err);
  if (status == 0) {
    const int64_t pixels = (int64_t)o->width * o->height;
    *depth = (float*)malloc(sizeof(float) * (size_t)pixels);
    *rgba = (unsigned char*)malloc(4 * (size_t)pixels);
    if (!*depth || !*rgba) {
      snprintf(err, sizeof err, "out of memory for a %d x %d sub-image", o->width, o->height);
      status = 1;
    } else if (subimage_read(o->input, me, o->width, o->height, *depth, *rgba, err, sizeof err) != 0) {
      status = 2;
    }
  }
  if (status) fprintf(stderr, "delta_compose: rank %d: %s\n", me, err);
  return status;
}

static int cmp_double(const void* a, const void* b) {
  const double x = *(const double*)a, y = *(const double*)b;
  return x < y ? -1 : x > y;
}

static double median(const double* v, int n, double* scratch) {
  memcpy(scratch, v, sizeof(double) * (size_t)n);
  qsort(scratch, (size_t)n, sizeof(double), cmp_double);
  return n % 2 ? scratch[n / 2] : 0.5 * (scratch[n / 2 - 1] + scratch[n / 2]);
}

static int write_report(const char* path, const ComposeRunOptions* o, int ranks, int rows, int cols,
                        const DeltaComposeTimes* t, const double* med, const long* peaks, char* err,
                        size_t errlen) {
  SafeOutput out;
  if (safe_output_open(&out, path, "w", err, errlen) != 0) return -1;
  FILE* f = out.f;
  {
    fprintf(f, "{\n  \"program\": \"delta_compose\", \"input\": ");
    json_put_string(f, o->input);
    fprintf(f, ", \"scheme\": \"%s\", \"collect\": \"%s\", \"ranks\": %d, \"mesh\": [%d, %d], \"width\": %d, \"height\": %d,"
               " \"repeat\": %d,\n",
            o->scheme, o->collect, ranks, rows, cols, o->width, o->height, o->repeat);
    fprintf(f, "  \"clock\": \"%s\", \"times_note\": \"seconds, each the maximum over ranks (total_s: the whole call)\",\n",
            nx_is_simulated() ? "simulated" : "host");
    fprintf(f, "  \"median\": {\"prepare_s\": %.9f, \"compose_s\": %.9f, \"collect_s\": %.9f, \"total_s\": %.9f},\n",
            med[0], med[1], med[2], med[3]);
    fprintf(f, "  \"repeats\": [\n");
    for (int k = 0; k < o->repeat; k++)
      fprintf(f, "    {\"prepare_s\": %.9f, \"compose_s\": %.9f, \"collect_s\": %.9f, \"total_s\": %.9f}%s\n",
              t[k].prepare_s, t[k].compose_s, t[k].collect_s, t[k].total_s, k + 1 < o->repeat ? "," : "");
    fprintf(f, "  ],\n  \"peak_memory_bytes\": [");
    for (int n = 0; n < ranks; n++) fprintf(f, "%s%ld", n ? ", " : "", peaks[n]);
    fprintf(f, "]\n}\n");
  }
  return safe_output_close(&out, 1, err, errlen);
}

/* Rank 0, after the last repeat: the line of medians, the picture and the report. 0, or 1. */
static int write_outputs(const ComposeRunOptions* o, int ranks, int rows, int cols, const DeltaComposeTimes* times,
                         const unsigned char* picture, const long* peaks) {
  char err[2048];
  double* v = (double*)malloc(sizeof(double) * 2 * (size_t)o->repeat);
  double med[4] = {0, 0, 0, 0}; /* prepare, compose, collect, the whole call */
  if (v) {
    for (int part = 0; part < 4; part++) {
      for (int k = 0; k < o->repeat; k++) {
        const DeltaComposeTimes* t = &times[k];
        v[k] = part == 0 ? t->prepare_s : part == 1 ? t->compose_s : part == 2 ? t->collect_s : t->total_s;
      }
      med[part] = median(v, o->repeat, v + o->repeat);
    }
    free(v);
  }
  long peak_max = 0;
  for (int n = 0; n < ranks; n++) peak_max = peaks[n] > peak_max ? peaks[n] : peak_max;
  /* simulated, every rank is a thread of one host process: its peak is all ranks' together */
  printf("delta_compose: %s, %d ranks (mesh %d x %d), scheme %s, collect %s, %d x %d, %d repeats: prepare %.3f ms,"
         " compose %.3f ms, collect %.3f ms, total %.3f ms per picture (medians of the maximum over ranks%s);"
         " %s %.1f MiB\n",
         o->input, ranks, rows, cols, o->scheme, o->collect, o->width, o->height, o->repeat, med[0] * 1e3, med[1] * 1e3,
         med[2] * 1e3, med[3] * 1e3, nx_is_simulated() ? ", simulated" : "",
         nx_is_simulated() ? "peak memory of the simulating process (all ranks)" : "peak memory per rank up to",
         peak_max / 1048576.0);
  if (o->png[0] && image_write_png(o->png, picture, o->width, o->height, 3, err, sizeof err) != 0) {
    fprintf(stderr, "delta_compose: %s\n", err);
    return 1;
  }
  if (o->report[0] && write_report(o->report, o, ranks, rows, cols, times, med, peaks, err, sizeof err) != 0) {
    fprintf(stderr, "delta_compose: %s\n", err);
    return 1;
  }
  return 0;
}

int main(int argc, char** argv) {
  nx_init(&argc, &argv);
  const int ranks = (int)numnodes(), me = (int)mynode();
  char err[2048];
  ComposeRunOptions o;
  const int parsed = parse_options(argc, argv, &o, err, sizeof err);
  if (parsed == 1) {
    if (me == 0) usage(stdout);
    return leave(0);
  }
  if (parsed < 0) {
    if (me == 0) fprintf(stderr, "delta_compose: %s\n", err);
    return leave(2);
  }
  int rows = 0, cols = 0;
  if (o.mesh[0]) {
    LogicalMesh mesh;
    char why[256];
    if (!mesh_parse_shape(o.mesh, ranks, &mesh, why, sizeof why)) {
      if (me == 0) fprintf(stderr, "delta_compose: --mesh %s: %s\n", o.mesh, why);
      return leave(2);
    }
    rows = (int)mesh.rows;
    cols = (int)mesh.columns;
  }

  /* the inputs: every rank its own file; a problem anywhere stops every rank */
  float* depth = NULL;
  unsigned char* rgba = NULL;
  int status = load_input(&o, ranks, me, &depth, &rgba);
  const int64_t pixels = (int64_t)o.width * o.height;
  const long agreed = agree(status);
  if (agreed) {
    if (!status) fprintf(stderr, "delta_compose: rank %d: another rank's input is bad (its message says why)\n", me);
    free(depth);
    free(rgba);
    return leave((int)agreed);
  }

  DeltaCompositor* c = delta_compositor_create(o.width, o.height, o.scheme, rows, cols, err, sizeof err);
  if (c && delta_compositor_set_collect(c, o.collect, err, sizeof err) != 0) {
    delta_compositor_destroy(c);
    c = NULL;
  }
  if (!c) { /* the same options on every rank: all refuse alike */
    if (me == 0) fprintf(stderr, "delta_compose: %s\n", err);
    free(depth);
    free(rgba);
    return leave(2);
  }
  delta_compositor_ranks(c, &rows, &cols);
  unsigned char* picture = me == 0 ? (unsigned char*)malloc(3 * (size_t)pixels) : NULL;
  DeltaComposeTimes* times = (DeltaComposeTimes*)calloc((size_t)o.repeat, sizeof *times);
  int failed = !times || (me == 0 && !picture);
  if (failed) fprintf(stderr, "delta_compose: rank %d: out of memory for the picture and the times\n", me);
  if (!failed && me == 0 && o.png[0] && safe_output_probe(o.png, err, sizeof err) != 0) {
    fprintf(stderr, "delta_compose: --png: %s\n", err);
    failed = 2;
  }
  if (!failed && me == 0 && o.report[0] && safe_output_probe(o.report, err, sizeof err) != 0) {
    fprintf(stderr, "delta_compose: --report: %s\n", err);
    failed = 2;
  }
  status = (int)agree(failed);
  const unsigned char background[3] = {(unsigned char)o.background[0], (unsigned char)o.background[1],
                                       (unsigned char)o.background[2]};
  for (int k = 0; k < o.repeat && status == 0; k++) {
    /* every picture starts with the ranks in step, untimed: a rank that finished the last one early
     * must not count its wait for the others as this one's */
    gsync();
    if (delta_compositor_compose(c, depth, rgba, background, picture, &times[k], err, sizeof err) != 0) {
      fprintf(stderr, "delta_compose: %s\n", err);
      status = 1;
      break;
    }
    if (me == 0 && !o.quiet)
      printf("repeat %d  prepare %.3f ms  compose %.3f ms  collect %.3f ms  total %.3f ms\n", k + 1,
             times[k].prepare_s * 1e3, times[k].compose_s * 1e3, times[k].collect_s * 1e3, times[k].total_s * 1e3);
  }
  /* every rank's peak resident memory to rank 0 (a collective: every rank, whatever its status) */
  struct rusage ru;
  getrusage(RUSAGE_SELF, &ru);
  long peak[1] = {(long)ru.ru_maxrss * 1024};
  long* peaks = (long*)malloc(sizeof(long) * (size_t)ranks);
  long* plens = (long*)malloc(sizeof(long) * (size_t)ranks);
  if (!peaks || !plens) {
    fprintf(stderr, "delta_compose: rank %d: out of memory for the ranks' peaks\n", me);
    exit(1); /* the job ends: no rank is left waiting */
  }
  for (int n = 0; n < ranks; n++) plens[n] = sizeof(long);
  gcolx(peak, plens, peaks);
  if (status == 0 && me == 0) status = write_outputs(&o, ranks, rows, cols, times, picture, peaks);
  free(peaks);
  free(plens);
  status = (int)agree(status);
  free(times);
  free(picture);
  free(depth);
  free(rgba);
  delta_compositor_destroy(c);
  return leave(status);
}
