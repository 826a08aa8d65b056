/* icet_bench.c: IceT 2.2's icetCompositeImage timed on this project's sub-images, as
 * delta_compose times this project's schemes on them (docs/COMPOSITION.md, "Against IceT").
 *
 *   mpirun -np N icet_bench --input DIR --strategy direct|sequential|split|reduce|vtree
 *          [--single-image auto|bswap|radixk|radixkr|tree|bswap_folding] [--repeat K]
 *          [--ppm OUT.ppm] [--heap-pad MIB] [--ordered] [--quiet]
 *
 * Built by bench/icet_fetch.sh against IceT's public headers (IceT.h, IceTMPI.h) and the
 * libvtkIceTCore / libvtkIceTMPI libraries of Debian 12's paraview package.
 *
 * Every rank reads its sub-image DIR/rank-NNN.zc, as delta_render --dump-subimages writes it
 * (delta_renderer/io/subimage_file.h): no header, width * height little-endian float32 window
 * depths (1.0 where the rank drew nothing), then width * height RGBA8 colours (0 where empty,
 * alpha 255 where drawn), both top row first. The size and the background come from
 * DIR/subimages.txt ("delta-subimages 1", "width W", "height H", "background R G B", "ranks N");
 * without it, a square picture from the file's size and a black background. The job refuses on
 * every rank, before any IceT call, when a rank file is missing or of the wrong size, a depth is
 * NaN or outside [0, 1], or the job's rank count is not the number of rank files.
 *
 * IceT's set-up: one tile, the whole picture, displayed by rank 0; RGBA8 colour and float depth;
 * Z-buffer composition; the chosen strategy and single-image strategy (which only sequential and
 * reduce use); a bounding box of the whole normalised device cube with identity projection and
 * modelview matrices, so that nothing is culled and every pixel takes part; background black
 * with alpha 0. Everything else keeps IceT's defaults (image compression, interlacing, the
 * collect to the display rank, one buffer composited). IceT takes the first row of its buffers
 * as the bottom one; with one tile of the whole picture, a Z-buffer composition and nothing
 * culled, every pixel is composed with the same pixel of the other ranks wherever it sits, so
 * the files' rows go in as they are and the picture comes out in the same order, top row first.
 *
 * Timing, as delta_compose's total: each repeat starts with the ranks in step (MPI_Barrier,
 * untimed), then the whole icetCompositeImage call is timed with MPI_Wtime on every rank, the
 * maximum over ranks goes to rank 0 (MPI_Reduce MAX), and rank 0 prints the median over the
 * repeats as "... total X.XXX ms per picture (median of the maximum over ranks)".
 *
 * --ppm: rank 0 writes the composed picture (binary PPM, RGB, top row first, as delta_compose
 * --png writes it): a pixel where no rank drew (alpha 0: IceT's background there) takes the
 * background of DIR/subimages.txt, as delta_compose's picture does; the others their colour.
 *
 * IceT 2.2.0's direct send, unordered (its default), hands the receive handler a wrong source
 * rank: the value of its iteration state (0x1102) instead of the rank. On the display rank the
 * handler then reads its process-order table 17 KB past its end (--strategy direct, every
 * picture, as the other rank's image comes in). That read only decides which image counts as in
 * front, which a Z-buffer composition does not depend on (icetCompositeOrder(3)), and in a big
 * program such as ParaView it most likely lands inside the heap. In this small one the table can
 * sit within 17 KB of the heap's top, and rank 0 then dies of SIGSEGV in
 * icetSendRecvLargeMessages: on 2 ranks with glibc's own heap settings (--heap-pad 0), now and
 * then while another job ran (once 4 runs in a row), 9 or 10 runs in 10 with both ranks on one
 * core (taskset -c 0). So, before MPI_Init allocates anything, icet_bench sets glibc's M_TOP_PAD
 * to --heap-pad MiB (default 64): every growth of the heap takes that much room above what was
 * asked, the read lands in the heap, and IceT's code runs as it is, defaults and all (0 runs in
 * 10 crashed on one core). --ordered (ICET_ORDERED_COMPOSITE on, the ranks in order 0 ... N-1)
 * is another way round, a path where the rank is right, but not IceT's default;
 * bench/compose_icet.py also runs a crashed icet_bench again.
 *
 * Exit 0; 2 on bad options or input (every rank); 1 when IceT reports an error.
 */
#include <dirent.h>
#include <errno.h>
#include <malloc.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include <mpi.h>

#include <IceT.h>
#include <IceTMPI.h>

#define PATH_LEN 1024
#define MAX_REPEAT 1000000
#define MAX_SIDE 16384
#define HEAP_PAD_MIB 64 /* --heap-pad's default: see the note on IceT 2.2.0's direct send above */

typedef struct {
  const char* name;
  IceTEnum value;
} Named;

static const Named STRATEGIES[] = {
    {"direct", ICET_STRATEGY_DIRECT}, {"sequential", ICET_STRATEGY_SEQUENTIAL}, {"split", ICET_STRATEGY_SPLIT},
    {"reduce", ICET_STRATEGY_REDUCE}, {"vtree", ICET_STRATEGY_VTREE},       {NULL, 0}};
static const Named SINGLE_IMAGE[] = {{"auto", ICET_SINGLE_IMAGE_STRATEGY_AUTOMATIC},
                                     {"bswap", ICET_SINGLE_IMAGE_STRATEGY_BSWAP},
                                     {"radixk", ICET_SINGLE_IMAGE_STRATEGY_RADIXK},
                                     {"radixkr", ICET_SINGLE_IMAGE_STRATEGY_RADIXKR},
                                     {"tree", ICET_SINGLE_IMAGE_STRATEGY_TREE},
                                     {"bswap_folding", ICET_SINGLE_IMAGE_STRATEGY_BSWAP_FOLDING},
                                     {NULL, 0}};

typedef struct {
  const char* input;
  const char* strategy;
  const char* single_image;
  const char* ppm;
  int repeat;
  int quiet;
  int ordered;
  int heap_pad_mib;
} Options;

static void usage(FILE* f) {
  fprintf(f,
          "usage: mpirun -np N icet_bench --input DIR --strategy S [options]\n"
          "IceT 2.2's icetCompositeImage on the N sub-images DIR/rank-000.zc ... (float32 depth, then\n"
          "RGBA8, top row first; depth 1.0 where nothing was drawn), one per rank, the picture to rank 0.\n"
          "  --input DIR          the rank files (delta_render --dump-subimages DIR writes them)\n"
          "  --strategy S         direct, sequential, split, reduce, vtree\n"
          "  --single-image S     auto (default), bswap, radixk, radixkr, tree, bswap_folding\n"
          "                       (used by sequential and reduce)\n"
          "  --repeat K           composite K times, report the median (default 100)\n"
          "  --ppm FILE           rank 0 writes the composed picture (RGB, top row first)\n"
          "  --ordered            ICET_ORDERED_COMPOSITE on, ranks in order 0 ... N-1 (not IceT's\n"
          "                       default; another way round that crash)\n"
          "  --heap-pad MIB       glibc's M_TOP_PAD, the heap's room above its top (default 64; 0:\n"
          "                       glibc's own, with which IceT 2.2.0's direct send crashes now and then)\n"
          "  --quiet              no line per repeat\n");
}

static int lookup(const Named* table, const char* name, IceTEnum* out) {
  for (int k = 0; table[k].name; k++)
    if (!strcmp(table[k].name, name)) {
      *out = table[k].value;
      return 0;
    }
  return -1;
}

/* 0 to run, 1 after --help, -1 with a message in err. */
static int parse_options(int argc, char** argv, Options* o, char* err, size_t errlen) {
  memset(o, 0, sizeof *o);
  o->single_image = "auto";
  o->repeat = 100;
  o->heap_pad_mib = HEAP_PAD_MIB;
  for (int i = 1; i < argc; i++) {
    const char* a = argv[i];
    const char* v = i + 1 < argc ? argv[i + 1] : NULL;
    if (!strcmp(a, "--help") || !strcmp(a, "-h")) return 1;
    if (!strcmp(a, "--quiet")) {
      o->quiet = 1;
      continue;
    }
    if (!strcmp(a, "--ordered")) {
      o->ordered = 1;
      continue;
    }
    if (!v || !*v) {
      snprintf(err, errlen, "%s needs a value (see --help)", a);
      return -1;
    }
    if (!strcmp(a, "--input")) {
      o->input = v;
    } else if (!strcmp(a, "--strategy")) {
      o->strategy = v;
    } else if (!strcmp(a, "--single-image")) {
      o->single_image = v;
    } else if (!strcmp(a, "--ppm")) {
      o->ppm = v;
    } else if (!strcmp(a, "--repeat")) {
      char* end = NULL;
      errno = 0;
      long n = strtol(v, &end, 10);
      if (errno || end == v || *end || n < 1 || n > MAX_REPEAT) {
        snprintf(err, errlen, "--repeat: '%s' is not a whole number from 1 to %d", v, MAX_REPEAT);
        return -1;
      }
      o->repeat = (int)n;
    } else if (!strcmp(a, "--heap-pad")) {
      char* end = NULL;
      errno = 0;
      long n = strtol(v, &end, 10);
      if (errno || end == v || *end || n < 0 || n > 1024) {
        snprintf(err, errlen, "--heap-pad: '%s' is not a whole number of MiB from 0 to 1024", v);
        return -1;
      }
      o->heap_pad_mib = (int)n;
    } else {
      snprintf(err, errlen, "unknown option '%s' (see --help)", a);
      return -1;
    }
    i++;
  }
  IceTEnum e;
  if (!o->input) {
    snprintf(err, errlen, "no input: --input DIR is required (see --help)");
    return -1;
  }
  if (strlen(o->input) > PATH_LEN - 32) {
    snprintf(err, errlen, "--input: longer than %d characters", PATH_LEN - 32);
    return -1;
  }
  if (!o->strategy || lookup(STRATEGIES, o->strategy, &e)) {
    snprintf(err, errlen, "--strategy: '%s' is not direct, sequential, split, reduce or vtree",
             o->strategy ? o->strategy : "(none given)");
    return -1;
  }
  if (lookup(SINGLE_IMAGE, o->single_image, &e)) {
    snprintf(err, errlen, "--single-image: '%s' is not auto, bswap, radixk, radixkr, tree or bswap_folding",
             o->single_image);
    return -1;
  }
  return 0;
}

/* The picture's description, the same on every rank for the same files. */
typedef struct {
  int width, height;
  int background[3];
} Picture;

/* How many rank files DIR holds (rank-000.zc ... without a gap). 0, or -1 with a message. */
static int count_rank_files(const char* dir, int* count, char* err, size_t errlen) {
  DIR* d = opendir(dir);
  if (!d) {
    snprintf(err, errlen, "%s: %s", dir, strerror(errno));
    return -1;
  }
  int files = 0;
  long highest = -1;
  struct dirent* e;
  while ((e = readdir(d)) != NULL) {
    const char* name = e->d_name;
    const size_t len = strlen(name);
    if (strncmp(name, "rank-", 5) || len < 9 || strcmp(name + len - 3, ".zc")) continue;
    char* end = NULL;
    long r = strtol(name + 5, &end, 10);
    if (end != name + len - 3 || r < 0 || r > 1000000) {
      snprintf(err, errlen, "%s/%s: not a rank file name (rank-NNN.zc)", dir, name);
      closedir(d);
      return -1;
    }
    files++;
    if (r > highest) highest = r;
  }
  closedir(d);
  if (files == 0) {
    snprintf(err, errlen, "%s holds no rank files (rank-000.zc ...)", dir);
    return -1;
  }
  if (files != highest + 1) {
    snprintf(err, errlen, "%s: %d rank files, but the highest is rank-%03ld.zc: a rank is missing", dir, files,
             highest);
    return -1;
  }
  *count = files;
  return 0;
}

/* DIR/subimages.txt into p: 1 when read, 0 when there is none, -1 with a message when broken;
 * *ranks gets its rank count. */
static int read_meta(const char* dir, Picture* p, int* ranks, char* err, size_t errlen) {
  char path[PATH_LEN];
  snprintf(path, sizeof path, "%s/subimages.txt", dir);
  struct stat st;
  if (stat(path, &st) != 0) {
    if (errno == ENOENT) return 0;
    snprintf(err, errlen, "%s: %s", path, strerror(errno));
    return -1;
  }
  FILE* f = S_ISREG(st.st_mode) ? fopen(path, "r") : NULL;
  if (!f) {
    snprintf(err, errlen, "%s: %s", path, S_ISREG(st.st_mode) ? strerror(errno) : "not a regular file");
    return -1;
  }
  int version = 0;
  const int n = fscanf(f, "delta-subimages %d width %d height %d background %d %d %d ranks %d", &version, &p->width,
                       &p->height, &p->background[0], &p->background[1], &p->background[2], ranks);
  fclose(f);
  int ok = n == 7 && version == 1 && p->width > 0 && p->height > 0 && p->width <= MAX_SIDE &&
           p->height <= MAX_SIDE && *ranks > 0;
  for (int k = 0; k < 3; k++) ok = ok && p->background[k] >= 0 && p->background[k] <= 255;
  if (!ok) {
    snprintf(err, errlen, "%s: not a delta-subimages 1 description (width, height, background R G B, ranks)", path);
    return -1;
  }
  return 1;
}

/* This rank's file: its size checked against the picture (or the picture's size taken from it,
 * when no subimages.txt gave one), then read into *depth and *rgba (malloc'd). 0, or -1 with a
 * message. */
static int read_rank_file(const char* dir, int rank, Picture* p, float** depth, unsigned char** rgba, char* err,
                          size_t errlen) {
  char path[PATH_LEN];
  snprintf(path, sizeof path, "%s/rank-%03d.zc", dir, rank);
  struct stat st;
  if (stat(path, &st) != 0) {
    snprintf(err, errlen, "%s: %s", path, strerror(errno));
    return -1;
  }
  if (!S_ISREG(st.st_mode)) { /* never opened: a FIFO or a device could block the read */
    snprintf(err, errlen, "%s: not a regular file", path);
    return -1;
  }
  const long long bytes = (long long)st.st_size;
  if (!p->width) { /* no subimages.txt: a square */
    const long long side = llround(sqrt((double)bytes / 8.0));
    if (side < 1 || side > MAX_SIDE || side * side * 8 != bytes) {
      snprintf(err, errlen, "%s: %lld bytes is no square picture (8 bytes a pixel) and %s/subimages.txt is missing",
               path, bytes, dir);
      return -1;
    }
    p->width = p->height = (int)side;
  }
  const size_t n = (size_t)p->width * (size_t)p->height;
  if (bytes != 8 * (long long)n) {
    snprintf(err, errlen, "%s: %lld bytes; a %d x %d sub-image is %lld (4 bytes of depth and 4 of RGBA a pixel)",
             path, bytes, p->width, p->height, 8 * (long long)n);
    return -1;
  }
  *depth = (float*)malloc(4 * n);
  *rgba = (unsigned char*)malloc(4 * n); /* malloc's alignment: IceT may read the colours as 32-bit words */
  if (!*depth || !*rgba) {
    snprintf(err, errlen, "out of memory for a %d x %d sub-image", p->width, p->height);
    return -1;
  }
  FILE* f = fopen(path, "rb");
  if (!f) {
    snprintf(err, errlen, "%s: %s", path, strerror(errno));
    return -1;
  }
  const int ok = fread(*depth, 4, n, f) == n && fread(*rgba, 4, n, f) == n;
  fclose(f);
  if (!ok) {
    snprintf(err, errlen, "%s: read failed", path);
    return -1;
  }
  const uint32_t probe = 1;
  if (*(const unsigned char*)&probe != 1) /* a big-endian host: the file's floats are little-endian */
    for (size_t t = 0; t < n; t++) {
      uint32_t b;
      memcpy(&b, *depth + t, 4);
      b = (b >> 24) | ((b >> 8) & 0xFF00u) | ((b << 8) & 0xFF0000u) | (b << 24);
      memcpy(*depth + t, &b, 4);
    }
  for (size_t t = 0; t < n; t++) {
    const float z = (*depth)[t];
    if (!(z >= 0.0f && z <= 1.0f)) { /* NaN fails both */
      snprintf(err, errlen, "%s: pixel (row %zu, column %zu) has depth %g, not in [0, 1]", path,
               t / (size_t)p->width, t % (size_t)p->width, (double)z);
      return -1;
    }
  }
  return 0;
}

/* The whole input step on this rank: 0, or -1 with a message. */
static int load_input(const Options* o, int ranks, int rank, Picture* p, float** depth, unsigned char** rgba,
                      char* err, size_t errlen) {
  memset(p, 0, sizeof *p);
  int count = 0, meta_ranks = 0;
  if (count_rank_files(o->input, &count, err, errlen)) return -1;
  if (count != ranks) {
    snprintf(err, errlen, "%s holds %d rank files (rank-000.zc ...) for a job of %d ranks", o->input, count, ranks);
    return -1;
  }
  const int have_meta = read_meta(o->input, p, &meta_ranks, err, errlen);
  if (have_meta < 0) return -1;
  if (have_meta && meta_ranks != ranks) {
    snprintf(err, errlen, "%s/subimages.txt describes %d ranks; the job has %d", o->input, meta_ranks, ranks);
    return -1;
  }
  return read_rank_file(o->input, rank, p, depth, rgba, err, errlen);
}

static int cmp_double(const void* a, const void* b) {
  const double x = *(const double*)a, y = *(const double*)b;
  return x < y ? -1 : x > y;
}

/* Binary PPM of the composed colours: alpha 0 (no rank drew) takes the background. 0, or -1. */
static int write_ppm(const char* path, const unsigned char* rgba, int width, int height, const int background[3]) {
  FILE* f = fopen(path, "wb");
  if (!f) {
    fprintf(stderr, "icet_bench: --ppm %s: %s\n", path, strerror(errno));
    return -1;
  }
  unsigned char* row = (unsigned char*)malloc(3 * (size_t)width);
  int ok = row != NULL && fprintf(f, "P6\n%d %d\n255\n", width, height) > 0;
  for (int y = 0; y < height && ok; y++) {
    const unsigned char* in = rgba + 4 * (size_t)y * (size_t)width;
    for (int x = 0; x < width; x++) {
      const int empty = in[4 * x + 3] == 0;
      for (int c = 0; c < 3; c++) row[3 * x + c] = empty ? (unsigned char)background[c] : in[4 * x + c];
    }
    ok = fwrite(row, 3, (size_t)width, f) == (size_t)width;
  }
  free(row);
  ok = fclose(f) == 0 && ok;
  if (!ok) fprintf(stderr, "icet_bench: --ppm %s: write failed\n", path);
  return ok ? 0 : -1;
}

static const char* icet_error_name(IceTEnum e) {
  switch (e) {
    case ICET_NO_ERROR: return "no error";
    case ICET_SANITY_CHECK_FAIL: return "ICET_SANITY_CHECK_FAIL";
    case ICET_INVALID_ENUM: return "ICET_INVALID_ENUM";
    case ICET_BAD_CAST: return "ICET_BAD_CAST";
    case ICET_OUT_OF_MEMORY: return "ICET_OUT_OF_MEMORY";
    case ICET_INVALID_OPERATION: return "ICET_INVALID_OPERATION";
    case ICET_INVALID_VALUE: return "ICET_INVALID_VALUE";
    default: return "an unknown IceT error";
  }
}

/* Every rank ends with the highest of the ranks' codes. */
static int agree(int code) {
  int all = code;
  MPI_Allreduce(&code, &all, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  return all;
}

static int finish(int status) {
  fflush(stdout);
  fflush(stderr);
  MPI_Finalize();
  return status;
}

int main(int argc, char** argv) {
  /* the options first (they need no MPI), so that --heap-pad holds from MPI_Init's first
   * allocations on: the heap's top then stays far above everything IceT allocates */
  char err[2048];
  Options o;
  const int parsed = parse_options(argc, argv, &o, err, sizeof err);
  if (parsed == 0 && o.heap_pad_mib > 0) mallopt(M_TOP_PAD, o.heap_pad_mib << 20);
  MPI_Init(&argc, &argv);
  int ranks = 0, rank = 0;
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (parsed == 1) { /* the same arguments everywhere: every rank decides alike */
    if (rank == 0) usage(stdout);
    return finish(0);
  }
  if (parsed < 0) {
    if (rank == 0) fprintf(stderr, "icet_bench: %s\n", err);
    return finish(2);
  }
  IceTEnum strategy = 0, single_image = 0;
  lookup(STRATEGIES, o.strategy, &strategy);
  lookup(SINGLE_IMAGE, o.single_image, &single_image);

  /* the inputs, every rank its own; a problem on any rank stops them all, before IceT starts */
  Picture pic;
  float* depth = NULL;
  unsigned char* rgba = NULL;
  int bad = load_input(&o, ranks, rank, &pic, &depth, &rgba, err, sizeof err) != 0;
  if (bad) fprintf(stderr, "icet_bench: rank %d: %s\n", rank, err);
  if (!bad && rank == 0 && o.ppm) { /* the picture's file must be writable before the timing */
    FILE* f = fopen(o.ppm, "ab");
    if (!f) {
      fprintf(stderr, "icet_bench: --ppm %s: %s\n", o.ppm, strerror(errno));
      bad = 1;
    } else {
      fclose(f);
    }
  }
  if (agree(bad)) {
    if (!bad)
      fprintf(stderr, "icet_bench: rank %d: another rank's input or output is bad (its message says why)\n", rank);
    free(depth);
    free(rgba);
    return finish(2);
  }
  int same[2] = {pic.width, -pic.width}; /* the ranks' files must agree on the size too */
  MPI_Allreduce(MPI_IN_PLACE, same, 2, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  if (same[0] != -same[1]) {
    fprintf(stderr, "icet_bench: rank %d: the rank files differ in size (no subimages.txt to say which is right)\n",
            rank);
    free(depth);
    free(rgba);
    return finish(2);
  }

  IceTCommunicator comm = icetCreateMPICommunicator(MPI_COMM_WORLD);
  IceTContext context = icetCreateContext(comm);
  icetResetTiles();
  icetAddTile(0, 0, pic.width, pic.height, 0);
  icetSetColorFormat(ICET_IMAGE_COLOR_RGBA_UBYTE);
  icetSetDepthFormat(ICET_IMAGE_DEPTH_FLOAT);
  icetCompositeMode(ICET_COMPOSITE_MODE_Z_BUFFER);
  icetStrategy(strategy);
  icetSingleImageStrategy(single_image);
  icetBoundingBoxd(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
  IceTInt* order = NULL;
  if (o.ordered) { /* not the default: see the note on IceT 2.2.0's direct send above */
    order = (IceTInt*)malloc(sizeof(IceTInt) * (size_t)ranks);
    for (int r = 0; order && r < ranks; r++) order[r] = r;
    if (order) icetCompositeOrder(order);
    icetEnable(ICET_ORDERED_COMPOSITE);
  }
  const IceTDouble identity[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  const IceTFloat background[4] = {0.0f, 0.0f, 0.0f, 0.0f};
  IceTEnum e = icetGetError();
  int failed = e != ICET_NO_ERROR;
  if (failed) fprintf(stderr, "icet_bench: rank %d: IceT set-up failed: %s\n", rank, icet_error_name(e));

  double* times = rank == 0 ? (double*)malloc(sizeof(double) * (size_t)o.repeat) : NULL;
  if (rank == 0 && !times) {
    fprintf(stderr, "icet_bench: out of memory for the times\n");
    failed = 1;
  }
  IceTImage image = icetImageNull();
  if (!agree(failed)) {
    for (int k = 0; k < o.repeat; k++) {
      /* every picture starts with the ranks in step, untimed */
      MPI_Barrier(MPI_COMM_WORLD);
      const double t0 = MPI_Wtime();
      image = icetCompositeImage(rgba, depth, NULL, identity, identity, background);
      double t = MPI_Wtime() - t0, slowest = t;
      MPI_Reduce(&t, &slowest, 1, MPI_DOUBLE, MPI_MAX, 0, MPI_COMM_WORLD);
      if (rank == 0) {
        times[k] = slowest;
        if (!o.quiet) printf("repeat %d  total %.3f ms\n", k + 1, slowest * 1e3);
      }
    }
    e = icetGetError();
    if (e != ICET_NO_ERROR) {
      fprintf(stderr, "icet_bench: rank %d: icetCompositeImage failed: %s\n", rank, icet_error_name(e));
      failed = 1;
    }
    if (!failed && rank == 0 &&
        (icetImageIsNull(image) || icetImageGetWidth(image) != pic.width || icetImageGetHeight(image) != pic.height ||
         icetImageGetColorFormat(image) != ICET_IMAGE_COLOR_RGBA_UBYTE)) {
      fprintf(stderr, "icet_bench: IceT returned no %d x %d RGBA8 picture on the display rank\n", pic.width,
              pic.height);
      failed = 1;
    }
    if (!failed && rank == 0) {
      qsort(times, (size_t)o.repeat, sizeof(double), cmp_double);
      const int n = o.repeat;
      const double med = n % 2 ? times[n / 2] : 0.5 * (times[n / 2 - 1] + times[n / 2]);
      printf("icet_bench: %s, %d ranks, strategy %s (single-image %s), %d x %d, %d repeats: total %.3f ms per picture"
             " (median of the maximum over ranks); IceT %s, %s, %s\n",
             o.input, ranks, o.strategy, o.single_image, pic.width, pic.height, o.repeat, med * 1e3, ICET_VERSION,
             icetGetStrategyName(), icetGetSingleImageStrategyName());
      if (o.ppm && write_ppm(o.ppm, icetImageGetColorcub(image), pic.width, pic.height, pic.background) != 0)
        failed = 1;
    }
  }
  failed = agree(failed);
  icetDestroyContext(context);
  icetDestroyMPICommunicator(comm);
  free(order);
  free(times);
  free(depth);
  free(rgba);
  return finish(failed ? 1 : 0);
}
