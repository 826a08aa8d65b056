/* sortlast.cpp: the N-node frame driver (§3.1 distribution, §3.2 rendering, §4 composition, §5
 * gather and timing). See sortlast.h. */
#include "sortlast.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>

#include "distribute.h"
#include "gather.h"
#include "sortlast_msg_types.h"
#include "output_file.h"
#include "pixel_queue.h"
#include "image_io.h"
#include "render.h"
#include "sim_cost.h"
#include "logical_mesh.h"
#include "nx.h"
#include "scene_load.h"

void sortlast_options_default(SortlastOptions* so) {
  memset(so, 0, sizeof *so);
  so->scheme = SCHEME_DPFSL;
  so->distribute = DIST_GROUP_INTERLEAVE;
  so->buffer_bytes = COMPOSE_DEFAULT_BUFFER_BYTES;
  so->poll_every = COMPOSE_DEFAULT_POLL_EVERY;
}

void sortlast_usage(FILE* f) {
  fprintf(f,
          "on N nodes (mpirun -np N), the sort-last options (sections 3.1, 4, 5):\n"
          "  --scheme bs|pp|ppb|dpf|dpfl|dpfs|dpfsl  image composition scheme (default dpfsl)\n"
          "  --mesh RxC            logical mesh, R * C = N (default: the most square, 16x32 for 512)\n"
          "  --distribute interleave|group|group-interleave  (default group-interleave)\n"
          "  --buffer-bytes N      DPFS/DPFSL A- and B-type buffer size (default %d)\n"
          "  --poll-every N        DPFS/DPFSL: check for messages every N triangles (default %d)\n"
          "  --report FILE.json    per frame and node: Rend, Comp, messages, bytes, pixels\n"
          "  --check               render each frame on node 0 alone too; exit 1 on any difference\n"
          "  --dump-subimages DIR  each node's Z-buffer before composition as DIR/rank-NNN.zc\n"
          "  --cost-scales T,F     simulated Delta only: the i860 cost model's per-triangle and\n"
          "                        per-fragment factors instead of the calibrated ones\n"
          "                        (bench/calibrate_i860.py; docs/COST_MODEL.md)\n",
          COMPOSE_DEFAULT_BUFFER_BYTES, COMPOSE_DEFAULT_POLL_EVERY);
}

static int hook_int(const char* option, const char* value, long lo, long hi, int* out, char* err,
                    size_t errlen) {
  if (!value) {
    snprintf(err, errlen, "%s needs a value", option);
    return -1;
  }
  char* end = NULL;
  errno = 0;
  long v = strtol(value, &end, 10);
  if (errno || end == value || *end) {
    snprintf(err, errlen, "%s: '%s' is not an integer", option, value);
    return -1;
  }
  if (v < lo || v > hi) {
    snprintf(err, errlen, "%s: %ld out of range (%ld to %ld)", option, v, lo, hi);
    return -1;
  }
  *out = (int)v;
  return 2;
}

static int hook_text(const char* option, const char* value, char* out, size_t outlen, char* err,
                     size_t errlen) {
  if (!value || !*value) {
    snprintf(err, errlen, "%s needs a value", option);
    return -1;
  }
  if (strlen(value) >= outlen) {
    snprintf(err, errlen, "%s: value longer than %zu characters", option, outlen - 1);
    return -1;
  }
  strcpy(out, value);
  return 2;
}

int sortlast_option_hook(const char* o, const char* v, void* user, char* err, size_t errlen) {
  SortlastOptions* so = (SortlastOptions*)user;
  int used = 0;
  if (strcmp(o, "--scheme") == 0) {
    if (!v) {
      snprintf(err, errlen, "--scheme needs a value");
      return -1;
    }
    so->scheme = compose_scheme_parse(v);
    if (so->scheme < 0) {
      snprintf(err, errlen, "--scheme: '%s' is not one of bs, pp, ppb, dpf, dpfl, dpfs, dpfsl", v);
      return -1;
    }
    used = 2;
  } else if (strcmp(o, "--mesh") == 0) {
    used = hook_text(o, v, so->mesh, sizeof so->mesh, err, errlen);
  } else if (strcmp(o, "--distribute") == 0) {
    if (!v) {
      snprintf(err, errlen, "--distribute needs a value");
      return -1;
    }
    so->distribute = distribute_mode_parse(v);
    if (so->distribute < 0) {
      snprintf(err, errlen, "--distribute: '%s' is not one of interleave, group, group-interleave", v);
      return -1;
    }
    used = 2;
  } else if (strcmp(o, "--buffer-bytes") == 0) {
    used = hook_int(o, v, COMPOSE_MIN_BUFFER_BYTES, COMPOSE_MAX_BUFFER_BYTES, &so->buffer_bytes, err, errlen);
  } else if (strcmp(o, "--poll-every") == 0) {
    used = hook_int(o, v, 1, 1000000000L, &so->poll_every, err, errlen);
  } else if (strcmp(o, "--report") == 0) {
    used = hook_text(o, v, so->report, sizeof so->report, err, errlen);
  } else if (strcmp(o, "--dump-subimages") == 0) {
    used = hook_text(o, v, so->dump_dir, sizeof so->dump_dir, err, errlen);
  } else if (strcmp(o, "--cost-scales") == 0) {
    if (!v) {
      snprintf(err, errlen, "--cost-scales needs a value (T,F)");
      return -1;
    }
    char* end = NULL;
    errno = 0;
    double t = strtod(v, &end);
    double f = -1;
    if (!errno && end != v && *end == ',') {
      const char* second = end + 1;
      f = strtod(second, &end);
      if (errno || end == second || *end) f = -1;
    } else {
      t = -1;
    }
    if (!(t > 0 && t < 1e6 && f > 0 && f < 1e6)) {
      snprintf(err, errlen, "--cost-scales: '%s' is not two positive numbers T,F", v);
      return -1;
    }
    so->cost_scales[0] = t;
    so->cost_scales[1] = f;
    used = 2;
  } else if (strcmp(o, "--check") == 0) {
    so->check = 1;
    used = 1;
  }
  if (used > 0) so->any_given = 1;
  return used;
}

/* One node's figures for one frame, gathered on node 0 for the report. */
struct NodeFrameRecord {
  double rend, comp, gather;
  int64_t triangles;
  ComposeCounters counters;
  RenderStats render;
  /* the simulated Delta's charges (sim_cost.h), 0 under a real MPI */
  double charged_render_s, charged_compose_s, triangle_cycles, fragment_cycles;
};

struct DpfsRenderUser {
  const FrameSetup* setup;
  const Triangle* tris;
  ZBuffer* zbuf;
  PixelSink sink;
  RenderStats* stats;
};

static void emit_to_compose(PixelSink* sink, uint32_t index, pixel_t key) {
  compose_dpfs_emit((ComposeContext*)sink->user, index, key);
}

static void render_chunk(void* user, int64_t first, int64_t count, pixel_t*) {
  DpfsRenderUser* u = (DpfsRenderUser*)user;
  render_triangles(u->setup, u->tris + first, (long)count, u->zbuf, &u->sink, u->stats);
}

/* DIR/rank-NNN.zc: float32 window depth (1.0 where empty), then RGBA8, both top row first,
 * little-endian; via a temporary renamed into place. */
static int dump_subimage(const char* dir, int rank, const ZBuffer* z, char* err, size_t errlen) {
  char path[OPTIONS_PATH_LEN + 32], tmp[OPTIONS_PATH_LEN + 48];
  snprintf(path, sizeof path, "%s/rank-%03d.zc", dir, rank);
  snprintf(tmp, sizeof tmp, "%s.tmp%d", path, rank);
  FILE* f = fopen(tmp, "wb");
  if (!f) {
    snprintf(err, errlen, "--dump-subimages: cannot write %s: %s", tmp, strerror(errno));
    return -1;
  }
  const int64_t n = (int64_t)z->width * z->height;
  int ok = 1;
  for (int64_t t = 0; t < n && ok; t++) {
    float d = z->pixels[t] == PIXEL_EMPTY ? 1.0f : pixel_depth(z->pixels[t]);
    unsigned char b[4];
    uint32_t bits;
    memcpy(&bits, &d, 4);
    for (int k = 0; k < 4; k++) b[k] = (unsigned char)(bits >> (8 * k));
    ok = fwrite(b, 1, 4, f) == 4;
  }
  for (int64_t t = 0; t < n && ok; t++) {
    uint32_t c = z->pixels[t] == PIXEL_EMPTY ? 0u : pixel_rgba(z->pixels[t]);
    unsigned char b[4] = {(unsigned char)c, (unsigned char)(c >> 8), (unsigned char)(c >> 16),
                          (unsigned char)(c >> 24)};
    ok = fwrite(b, 1, 4, f) == 4;
  }
  if (fclose(f) != 0) ok = 0;
  if (!ok || rename(tmp, path) != 0) {
    remove(tmp);
    snprintf(err, errlen, "--dump-subimages: writing %s failed", path);
    return -1;
  }
  return 0;
}

static int64_t peak_memory_bytes(void) {
  struct rusage ru;
  getrusage(RUSAGE_SELF, &ru);
  return (int64_t)ru.ru_maxrss * 1024;
}

static void json_counters(FILE* f, const ComposeCounters* c) {
  fprintf(f,
          "\"active_pixels\": %lld, \"pixels_composed\": %lld, \"bytes_packed\": %lld, \"bytes_unpacked\": %lld, "
          "\"messages_sent\": [%lld, %lld], \"bytes_sent\": [%lld, %lld], \"pixels_sent\": [%lld, %lld], "
          "\"messages_received\": [%lld, %lld], \"polls\": %lld, \"pixels_scanned\": %lld",
          (long long)c->active_pixels, (long long)c->pixels_composed, (long long)c->bytes_packed,
          (long long)c->bytes_unpacked, (long long)c->messages_sent[0], (long long)c->messages_sent[1],
          (long long)c->bytes_sent[0], (long long)c->bytes_sent[1], (long long)c->pixels_sent[0],
          (long long)c->pixels_sent[1], (long long)c->messages_received[0], (long long)c->messages_received[1],
          (long long)c->polls, (long long)c->pixels_scanned);
}

/* The rendering counts the cost model charges (sim_cost.cpp), and what it charged. */
static void json_render_and_charges(FILE* f, const NodeFrameRecord* r) {
  const RenderStats* s = &r->render;
  fprintf(f,
          ", \"render\": {\"triangles_in\": %lld, \"culled\": %lld, \"rejected\": %lld, \"clipped\": %lld,"
          " \"subpixel_discarded\": %lld, \"fragments\": %lld, \"fragments_written\": %lld, \"fragments_emitted\": %lld}",
          (long long)s->triangles_in, (long long)s->culled, (long long)s->rejected, (long long)s->clipped,
          (long long)s->subpixel_discarded, (long long)s->fragments, (long long)s->fragments_written,
          (long long)s->fragments_emitted);
  fprintf(f,
          ", \"charged\": {\"render_s\": %.9f, \"compose_s\": %.9f, \"triangle_cycles\": %.1f,"
          " \"fragment_cycles\": %.1f}",
          r->charged_render_s, r->charged_compose_s, r->triangle_cycles, r->fragment_cycles);
}

struct RunSummary {
  const char* scene;
  int64_t triangles;
  int nodes, rows, cols, scheme, distribute, width, height, buffer_bytes, poll_every;
  int first, frames;
  double avg_rend, avg_comp, avg_total, avg_gather, distribution_s, rate;
  int simulated, lights;
  SimCostScales scales;
};

static int write_report(const char* path, const RunSummary* s, const double* frame_max,
                        const NodeFrameRecord* records, const long* peak, char* err, size_t errlen) {
  char tmp[OPTIONS_PATH_LEN + 16];
  snprintf(tmp, sizeof tmp, "%s.tmp", path);
  FILE* f = fopen(tmp, "w");
  if (!f) {
    snprintf(err, errlen, "--report: cannot write %s: %s", tmp, strerror(errno));
    return -1;
  }
  fprintf(f, "{\n  \"scene\": \"%s\", \"triangles\": %lld, \"nodes\": %d, \"mesh\": [%d, %d],\n", s->scene,
          (long long)s->triangles, s->nodes, s->rows, s->cols);
  fprintf(f, "  \"scheme\": \"%s\", \"distribute\": \"%s\", \"width\": %d, \"height\": %d,"
             " \"buffer_bytes\": %d, \"poll_every\": %d,\n",
          compose_scheme_name(s->scheme), distribute_mode_name(s->distribute), s->width, s->height,
          s->buffer_bytes, s->poll_every);
  if (s->simulated)
    fprintf(f, "  \"clock\": \"simulated\", \"clock_note\": \"every *_s figure and the rate are the simulated Delta's"
               " (SMPI network model plus the i860 cost model charged from the counts; distribution_s excepted, host)\",\n"
               "  \"cost_model\": {\"triangle_scale\": %.9g, \"fragment_scale\": %.9g, \"hz\": %.0f, \"lights\": %d},\n",
            s->scales.triangle, s->scales.fragment, I860_HZ, s->lights);
  else
    fprintf(f, "  \"clock\": \"host\", \"clock_note\": \"times measured on this machine; nothing charged\",\n");
  fprintf(f, "  \"frames\": [\n");
  for (int k = 0; k < s->frames; k++) {
    const double* m = frame_max + 4 * k;
    fprintf(f, "    {\"frame\": %d, \"rend_s\": %.9f, \"comp_s\": %.9f, \"total_s\": %.9f, \"gather_s\": %.9f,\n"
               "     \"nodes\": [\n",
            s->first + k, m[0], m[1], m[2], m[3]);
    for (int n = 0; n < s->nodes; n++) {
      const NodeFrameRecord* r = records + (int64_t)k * s->nodes + n;
      fprintf(f, "      {\"node\": %d, \"rend_s\": %.9f, \"comp_s\": %.9f, \"gather_s\": %.9f, \"triangles\": %lld, ",
              n, r->rend, r->comp, r->gather, (long long)r->triangles);
      json_counters(f, &r->counters);
      json_render_and_charges(f, r);
      fprintf(f, "}%s\n", n + 1 < s->nodes ? "," : "");
    }
    fprintf(f, "    ]}%s\n", k + 1 < s->frames ? "," : "");
  }
  fprintf(f, "  ],\n  \"average\": {\"rend_s\": %.9f, \"comp_s\": %.9f, \"total_s\": %.9f, \"gather_s\": %.9f},\n",
          s->avg_rend, s->avg_comp, s->avg_total, s->avg_gather);
  fprintf(f, "  \"rendering_rate_triangles_per_s\": %.1f,\n  \"distribution_s\": %.6f,\n", s->rate, s->distribution_s);
  fprintf(f, "  \"peak_memory_bytes\": [");
  for (int n = 0; n < s->nodes; n++) fprintf(f, "%s%ld", n ? ", " : "", peak[n]);
  fprintf(f, "]\n}\n");
  int ok = ferror(f) == 0;
  if (fclose(f) != 0) ok = 0;
  if (!ok || rename(tmp, path) != 0) {
    remove(tmp);
    snprintf(err, errlen, "--report: writing %s failed", path);
    return -1;
  }
  return 0;
}

/* Every node leaves with status, node 0's messages out first: a node that ends the job early
 * (the shim turns a non-zero exit into an abort) must not cut node 0's message short.
 * Collective: every node calls it on the same path. */
static int leave(int status) {
  fflush(stdout);
  fflush(stderr);
  if (status != 0) gsync();
  return status;
}

/* Node 0 writes a frame's PNG only after the next agreement of every node (the next frame's
 * start, or the run's end), so that a run that fails in a frame leaves no picture of it. */
static int write_pending_png(int* pending, const char* name, const uint8_t* picture, const RenderSettings* settings,
                             int channels, const char* program) {
  if (!*pending) return 0;
  *pending = 0;
  char err[512];
  if (image_write_png(name, picture, settings->width, settings->height, channels, err, sizeof err) != 0) {
    fprintf(stderr, "%s: %s\n", program, err);
    return -1;
  }
  return 0;
}

/* Every node learns whether any node failed. */
static int any_failed(int failed) {
  long x[1] = {failed}, work[1];
  gihigh(x, 1, work);
  return (int)x[0];
}

/* Collective, after the last frame: every node's per-frame records to node 0, which holds them
 * frame-major (records[frame * nodes + node]). Once per run rather than a collection per frame:
 * at 512 simulated nodes each frame's collective was some 4,600 messages of host time. */
static void collect_records(const NodeFrameRecord* mine, int frames, NodeFrameRecord* records) {
  const int nodes = (int)numnodes(), me = (int)mynode();
  const long bytes = (long)(sizeof(NodeFrameRecord) * (size_t)frames);
  if (me != 0) {
    csend(MSG_REPORT_RECORDS, mine, bytes, 0, 0);
    return;
  }
  NodeFrameRecord* theirs = (NodeFrameRecord*)malloc((size_t)bytes);
  if (!theirs) {
    fprintf(stderr, "sort-last: node 0: out of memory for the report's records\n");
    exit(1);
  }
  for (int f = 0; f < frames; f++) records[(int64_t)f * nodes] = mine[f];
  for (int k = 1; k < nodes; k++) {
    crecv(MSG_REPORT_RECORDS, theirs, bytes);
    const long from = infonode();
    portion_msg_check(MSG_REPORT_RECORDS, infocount(), from, bytes, from);
    for (int f = 0; f < frames; f++) records[(int64_t)f * nodes + from] = theirs[f];
  }
  free(theirs);
}

int sortlast_run(const RenderOptions* ropts, const SortlastOptions* so, const char* program) {
  const int nodes = (int)numnodes(), me = (int)mynode();
  char err[4096];
  RenderSettings settings = ropts->settings;

  /* the mesh and the scheme: decided alike on every node, no message needed to refuse */
  LogicalMesh mesh;
  if (so->mesh[0]) {
    char why[256];
    if (!mesh_parse_shape(so->mesh, nodes, &mesh, why, sizeof why)) {
      if (me == 0) fprintf(stderr, "%s: --mesh %s: %s\n", program, so->mesh, why);
      return leave(2);
    }
  } else {
    mesh = mesh_default_shape(nodes);
  }
  ComposeOptions copt;
  compose_options_default(&copt);
  copt.scheme = so->scheme;
  copt.width = settings.width;
  copt.height = settings.height;
  copt.rows = (int)mesh.rows;
  copt.cols = (int)mesh.columns;
  copt.buffer_bytes = so->buffer_bytes;
  copt.poll_every = so->poll_every;
  copt.pixel_layout = options_pixel_layout(&ropts->settings); /* the depth it renders */
  ComposeContext ctx;
  if (compose_init(&ctx, &copt, nodes, me, err, sizeof err) != 0) {
    if (me == 0) fprintf(stderr, "%s: %s\n", program, err);
    return leave(2);
  }
  int first = ropts->frame_only ? ropts->frame_only : 1;
  int last = ropts->frame_only ? ropts->frame_only : ropts->frames;
  int png_numbered = 0;
  char png_name[OPTIONS_PATH_LEN];
  if (ropts->png_pattern[0]) {
    options_png_name(ropts->png_pattern, first, png_name, sizeof png_name, &png_numbered, err, sizeof err);
    if (!png_numbered && last > first) {
      if (me == 0)
        fprintf(stderr, "%s: --png '%s' has no frame number (%%d) but %d frames are rendered\n", program,
                ropts->png_pattern, last - first + 1);
      compose_free(&ctx);
      return leave(2);
    }
  }

  /* §3.1: node 0 reads, everybody gets a share */
  Scene local;
  DistributeStats dstats;
  if (distribute_scene(so->distribute, ropts->scene, ropts->size_factor, &local, &dstats, err, sizeof err) != 0) {
    if (me == 0) fprintf(stderr, "%s: %s\n", program, err);
    compose_free(&ctx);
    return leave(1);
  }
  /* the whole scene's bounds fit near and far: the same depths on every node */
  {
    float lo[3], hi[3], work[3];
    scene_bounds(local.tris, (long)local.num_triangles, lo, hi);
    gslow(lo, 3, work);
    gshigh(hi, 3, work);
    memcpy(settings.bounds_lo, lo, sizeof lo);
    memcpy(settings.bounds_hi, hi, sizeof hi);
    settings.have_bounds = 1;
  }
  FrameSetup setup;
  for (int f = first; f <= last; f++)
    if (frame_setup(&local, f, ropts->frames, &settings, &setup, err, sizeof err) != 0) {
      if (me == 0) fprintf(stderr, "%s: %s\n", program, err);
      scene_free(&local);
      compose_free(&ctx);
      return leave(1);
    }

  int failed = 0;
  Scene full;
  scene_init(&full);
  if (so->check && me == 0 && scene_load(ropts->scene, ropts->size_factor, &full, err, sizeof err) != 0) {
    fprintf(stderr, "%s: --check: %s\n", program, err);
    failed = 1;
  }
  ZBuffer zbuf, aux;
  memset(&aux, 0, sizeof aux);
  GatherContext gather;
  memset(&gather, 0, sizeof gather);
  if (!failed && zbuf_alloc(&zbuf, settings.width, settings.height, err, sizeof err) != 0) failed = 1;
  if (!failed && (so->dump_dir[0] || (so->check && me == 0)) &&
      zbuf_alloc(&aux, settings.width, settings.height, err, sizeof err) != 0)
    failed = 1;
  if (!failed && gather_init(&gather, &ctx.map, me, err, sizeof err) != 0) failed = 1;
  if (!failed && so->dump_dir[0] && mkdir(so->dump_dir, 0777) != 0 && errno != EEXIST) {
    snprintf(err, sizeof err, "--dump-subimages: cannot create %s: %s", so->dump_dir, strerror(errno));
    failed = 1;
  }
  /* the outputs node 0 will write: found unwritable before any frame, not after the last */
  if (!failed && me == 0 && so->report[0] && output_probe(so->report, err, sizeof err) != 0) {
    fprintf(stderr, "%s: --report: %s\n", program, err);
    failed = 2;
  }
  if (!failed && me == 0 && ropts->png_pattern[0] && output_probe(png_name, err, sizeof err) != 0) {
    fprintf(stderr, "%s: --png: %s\n", program, err);
    failed = 2;
  }
  if (failed == 1) fprintf(stderr, "%s: node %d: %s\n", program, me, err);
  const size_t picture_bytes = (size_t)settings.width * settings.height * ropts->png_channels;
  uint8_t* picture = (me == 0 && ropts->png_pattern[0]) ? (uint8_t*)malloc(picture_bytes) : NULL;
  /* --check: the one-node render's picture, to hold the gathered one against */
  uint8_t* reference = (me == 0 && so->check) ? (uint8_t*)malloc((size_t)settings.width * settings.height * 3) : NULL;
  const int frames = last - first + 1;
  const int want_report = so->report[0] != 0;
  NodeFrameRecord* records = (me == 0 && want_report)
                                 ? (NodeFrameRecord*)malloc(sizeof(NodeFrameRecord) * (size_t)frames * nodes)
                                 : NULL;
  /* a node's own records stay with it until the run ends (collect_records) */
  NodeFrameRecord* my_records =
      want_report ? (NodeFrameRecord*)calloc((size_t)frames, sizeof(NodeFrameRecord)) : NULL;
  double* frame_max = (double*)calloc((size_t)frames * 4, sizeof(double));
  if ((me == 0 && ropts->png_pattern[0] && !picture) || (me == 0 && so->check && !reference) ||
      (me == 0 && want_report && !records) ||
      (want_report && !my_records) || !frame_max) {
    fprintf(stderr, "%s: node %d: out of memory for the run's records\n", program, me);
    failed = 1;
  }
  if (records) memset(records, 0, sizeof(NodeFrameRecord) * (size_t)frames * nodes);
  if (any_failed(failed)) {
    scene_free(&local);
    scene_free(&full);
    compose_free(&ctx);
    return leave(1);
  }

  if (me == 0)
    printf("sort-last: scene %s, %lld triangles on %d nodes (mesh %ld x %ld), scheme %s, distribution %s"
           " (%.3f s), %d x %d, frames %d..%d of %d\n",
           local.name, (long long)dstats.total_triangles, nodes, mesh.rows, mesh.columns,
           compose_scheme_name(so->scheme), distribute_mode_name(so->distribute), dstats.seconds, settings.width,
           settings.height, first, last, ropts->frames);
  const int overlapped = compose_scheme_overlaps_rendering(so->scheme);
  /* the simulated Delta's clock: computation charged from counts (sim_cost.h) */
  SimCostScales scales;
  if (so->cost_scales[0] > 0) {
    scales.triangle = so->cost_scales[0];
    scales.fragment = so->cost_scales[1];
  } else {
    sim_cost_calibrated(&scales);
  }
  SimCharge sim;
  sim_charge_init(&sim, &scales);
  if (sim.active) { /* real runs leave the composition's cost hook NULL */
    ctx.cost_hook = sim_charge_compose_hook;
    ctx.cost_user = &sim;
  }
  double sum[4] = {0, 0, 0, 0};
  int status = 0;
  /* a failure found after the frame's last collective (a stray message, a dump, node 0's --check
   * or --png): it ends the run at the next frame's start, the one collective that frame begins
   * with anyway */
  int carried_failure = 0;
  int png_pending = 0; /* node 0: picture holds the last frame's PNG, not yet written */
  uint8_t background[3]; /* the scene's, as the gathered picture's bytes */
  image_background_rgb8(local.background, background);
  for (int f = first; f <= last; f++) {
    frame_setup(&local, f, ropts->frames, &settings, &setup, err, sizeof err);
    int frame_failed = 0;
    zbuf_clear(&zbuf);
    RenderStats stats;
    render_stats_clear(&stats);
    compose_counters_clear(&ctx.counters);
    sim_charge_frame(&sim, &stats, &ctx.counters, setup.num_lights);
    double rend, comp;
    int64_t active = 0;
    /* every node starts the frame together (the barrier of the frame's timing), and stops here
     * together if anything failed since the last frame */
    if (any_failed(carried_failure)) {
      status = 1;
      break;
    }
    double t0 = dclock();
    if (overlapped) {
      DpfsRenderUser u;
      u.setup = &setup;
      u.tris = local.tris;
      u.zbuf = &zbuf;
      u.sink.remote_mask = ctx.remote_mask;
      u.sink.emit = emit_to_compose;
      u.sink.user = &ctx;
      u.stats = &stats;
      compose_counters_clear(&ctx.counters);
      double t1;
      compose_dpfs_frame(&ctx, zbuf.pixels, local.num_triangles, render_chunk, &u, &t1);
      double t2 = dclock();
      rend = t1 - t0;
      comp = t2 - t1;
      active = ctx.counters.active_pixels;
    } else {
      render_triangles(&setup, local.tris, (long)local.num_triangles, &zbuf, NULL, &stats);
      sim_charge(&sim);
      double t1 = dclock();
      /* counting active pixels is bookkeeping, kept out of both figures */
      active = compose_count_active(zbuf.pixels, (int64_t)settings.width * settings.height);
      double t1b = dclock(), prepared;
      compose_frame_split(&ctx, zbuf.pixels, &prepared);
      double t2 = dclock();
      rend = (t1 - t0) + (prepared - t1b);
      comp = t2 - prepared;
    }
    ctx.counters.active_pixels = active;
    /* the maximum over nodes; as a reduction it also brings every node to the gather together */
    double m[3] = {rend, comp, rend + comp}, work[3];
    gdhigh(m, 3, work);
    double g0 = dclock();
    const uint8_t* gathered = gather_to_node0(&gather, &ctx.map, me, zbuf.pixels, background);
    double g = dclock() - g0, gmax[1] = {g}, gwork[1];
    gdhigh(gmax, 1, gwork);
    /* the previous frame's picture, which this frame's start agreed on, written outside the
     * timed part as before */
    if (write_pending_png(&png_pending, png_name, picture, &settings, ropts->png_channels, program) != 0)
      frame_failed = 1; /* node 0's: the next frame's start ends the run */
    if (so->dump_dir[0]) {
      /* the sub-image as it stood before composition, drawn again apart and untimed */
      RenderStats ds;
      render_stats_clear(&ds);
      zbuf_clear(&aux);
      render_triangles(&setup, local.tris, (long)local.num_triangles, &aux, NULL, &ds);
      if (dump_subimage(so->dump_dir, me, &aux, err, sizeof err) != 0) {
        fprintf(stderr, "%s: node %d: %s\n", program, me, err);
        frame_failed = 1;
      }
    }
    /* every message of the frame is taken by now (the gather's maximum brought every node past
     * it): one still waiting is a stray. The nodes agree on it at the next frame's start, before
     * any node sends again, or after the last frame. */
    int stray = compose_leftover_check(f, err, sizeof err) != 0;
    if (stray) {
      fprintf(stderr, "%s: %s\n", program, err);
      frame_failed = 1;
    }
    double* fm = frame_max + 4 * (f - first);
    fm[0] = m[0];
    fm[1] = m[1];
    fm[2] = m[2];
    fm[3] = gmax[0];
    for (int k = 0; k < 4; k++) sum[k] += fm[k];
    if (want_report) {
      NodeFrameRecord rec;
      memset(&rec, 0, sizeof rec);
      rec.rend = rend;
      rec.comp = comp;
      rec.gather = g;
      rec.triangles = local.num_triangles;
      rec.counters = ctx.counters;
      rec.render = stats;
      rec.charged_render_s = sim.render_s;
      rec.charged_compose_s = sim.compose_s;
      rec.triangle_cycles = sim.triangle_cycles;
      rec.fragment_cycles = sim.fragment_cycles;
      my_records[f - first] = rec;
    }
    if (me == 0) {
      const ComposeCounters* c = &ctx.counters;
      if (!ropts->quiet)
        printf("frame %2d  rend %.3f ms  comp %.3f ms  total %.3f ms  gather %.3f ms  node 0: active %lld"
               "  sent %lld + %lld pixels in %lld + %lld messages\n",
               f, fm[0] * 1e3, fm[1] * 1e3, fm[2] * 1e3, fm[3] * 1e3, (long long)c->active_pixels,
               (long long)c->pixels_sent[0], (long long)c->pixels_sent[1], (long long)c->messages_sent[0],
               (long long)c->messages_sent[1]);
      if (so->check) {
        RenderStats cs;
        render_stats_clear(&cs);
        zbuf_clear(&aux);
        render_triangles(&setup, full.tris, (long)full.num_triangles, &aux, NULL, &cs);
        image_resolve(&aux, local.background, 3, reference);
        int64_t differ = 0, first_diff = -1;
        const int64_t z = (int64_t)settings.width * settings.height;
        for (int64_t t = 0; t < z; t++)
          if (memcmp(reference + 3 * t, gathered + 3 * t, 3) != 0) {
            if (first_diff < 0) first_diff = t;
            differ++;
          }
        if (differ) {
          fprintf(stderr, "%s: --check: frame %d: %lld pixels differ from the one-node render (first at row %lld,"
                          " column %lld)\n",
                  program, f, (long long)differ, (long long)(first_diff / settings.width),
                  (long long)(first_diff % settings.width));
          frame_failed = 1;
        } else if (!ropts->quiet) {
          printf("frame %2d  check: identical to the one-node render\n", f);
        }
      }
      if (picture && !frame_failed) {
        /* written once every node has agreed that the frame went well (write_pending_png) */
        options_png_name(ropts->png_pattern, f, png_name, sizeof png_name, &png_numbered, err, sizeof err);
        image_rgb_to_channels(gathered, (int64_t)settings.width * settings.height, ropts->png_channels, picture);
        png_pending = 1;
      }
    }
    carried_failure = frame_failed;
  }
  if (status == 0 && any_failed(carried_failure)) status = 1;
  if (status == 0 && write_pending_png(&png_pending, png_name, picture, &settings, ropts->png_channels, program) != 0)
    status = 1; /* node 0's: the run's last agreement below ends it */
  /* Simulated, all nodes share one process and must report its one peak: every node reads it
   * before any node sends its records (the copies of messages in flight would raise it), so the
   * collection waits for a barrier. Node 0's records are resident from the start (memset above). */
  long peak[1] = {(long)peak_memory_bytes()};
  if (status == 0 && want_report) {
    gsync();
    collect_records(my_records, frames, records);
  }
  long* peaks = (long*)malloc(sizeof(long) * (size_t)nodes);
  long* plens = (long*)malloc(sizeof(long) * (size_t)nodes);
  for (int n = 0; n < nodes; n++) plens[n] = sizeof(long);
  gcolx(peak, plens, peaks);
  if (me == 0 && status == 0) {
    RunSummary s;
    s.scene = local.name;
    s.triangles = dstats.total_triangles;
    s.nodes = nodes;
    s.rows = (int)mesh.rows;
    s.cols = (int)mesh.columns;
    s.scheme = so->scheme;
    s.distribute = so->distribute;
    s.width = settings.width;
    s.height = settings.height;
    s.buffer_bytes = so->buffer_bytes;
    s.poll_every = so->poll_every;
    s.first = first;
    s.frames = frames;
    s.avg_rend = sum[0] / frames;
    s.avg_comp = sum[1] / frames;
    s.avg_total = sum[2] / frames;
    s.avg_gather = sum[3] / frames;
    s.distribution_s = dstats.seconds;
    s.rate = s.avg_total > 0 ? (double)dstats.total_triangles / s.avg_total : 0.0;
    s.simulated = sim.active;
    s.lights = setup.num_lights;
    s.scales = scales;
    long peak_max = 0;
    for (int n = 0; n < nodes; n++) peak_max = peaks[n] > peak_max ? peaks[n] : peak_max;
    /* simulated, every node is a thread of one host process: its peak is all nodes' together */
    printf("summary: %d frames, rend %.3f ms, comp %.3f ms, total %.3f ms, gather %.3f ms per frame (maximum over"
           " nodes, averaged%s); %.3f M triangles/s; %s %.1f MiB\n",
           frames, s.avg_rend * 1e3, s.avg_comp * 1e3, s.avg_total * 1e3, s.avg_gather * 1e3, sim.active ? ", simulated Delta" : "", s.rate / 1e6,
           sim.active ? "peak memory of the simulating process (all nodes)" : "peak memory per node up to",
           peak_max / 1048576.0);
    if (want_report && write_report(so->report, &s, frame_max, records, peaks, err, sizeof err) != 0) {
      fprintf(stderr, "%s: %s\n", program, err);
      status = 1;
    }
  }
  if (any_failed(status)) status = 1;
  free(peaks);
  free(plens);
  free(picture);
  free(reference);
  free(records);
  free(my_records);
  free(frame_max);
  gather_free(&gather);
  zbuf_free(&zbuf);
  if (aux.pixels) zbuf_free(&aux);
  scene_free(&full);
  scene_free(&local);
  compose_free(&ctx);
  return leave(status);
}
