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
#include "safe_output.h"
#include "pixel_queue.h"
#include "image_io.h"
#include "render.h"
#include "sim_cost.h"
#include "sortlast_report.h"
#include "subimage_file.h"
#include "logical_mesh.h"
#include "nx.h"
#include "scene_load.h"
#include "spd_generators.h"
#include "spd_util.h"

struct DpfsRenderUser {
  const FrameSetup* setup;
  const Triangle* tris;
  ZBuffer* zbuf;
  PixelSink sink;
  RenderStats* stats;
};

static void emit_to_compose(PixelSink* sink, const uint32_t* index, const pixel_t* key, int count) {
  compose_dpfs_emit_many((ComposeContext*)sink->user, index, key, count);
}

static void render_chunk(void* user, int64_t first, int64_t count, pixel_t*) {
  DpfsRenderUser* u = (DpfsRenderUser*)user;
  render_triangles(u->setup, u->tris + first, (long)count, u->zbuf, &u->sink, u->stats);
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

/* Everything one run holds, so that its phases below can be named functions. */
struct SortlastRun {
  const RenderOptions* ropts;
  const SortlastOptions* so;
  const char* program;
  int nodes, me;
  char err[4096];
  RenderSettings settings;
  LogicalMesh mesh;
  ComposeContext ctx;
  int first, last, frames;
  int png_numbered;
  char png_name[OPTIONS_PATH_LEN];
  Scene local;                 /* this node's share */
  Scene full;                  /* node 0 with --check: the whole scene */
  DistributeStats dstats;
  FrameSetup setup;
  ZBuffer zbuf, aux;           /* aux: --dump-subimages' and --check's own renders */
  GatherContext gather;
  uint8_t* picture;            /* node 0 with --png: the frame's picture */
  uint8_t remote_rows[RENDER_MAX_RES]; /* DPFS/DPFSL: ctx.remote_mask's rows (PixelSink) */
  uint8_t* reference;          /* node 0 with --check: the one-node render's picture */
  int want_report;
  NodeFrameRecord* records;    /* node 0: every node's, frame-major (collect_records) */
  NodeFrameRecord* my_records; /* this node's, until the run ends */
  double* frame_max;           /* per frame (SORTLAST_FRAME_FIGURES): Rend, Comp, Total as the mean
                                  over nodes, the gather's maximum, the maxima of Rend and Total */
  double sum[SORTLAST_FRAME_FIGURES];
  SimCostModel model;
  SimCharge sim;
  int png_pending;             /* node 0: picture holds the last frame's PNG, not yet written */
  int list_failed;             /* --check: the frame's active-pixel list missed a drawn pixel */
  uint8_t background[3];       /* the scene's, as the gathered picture's bytes */
};

static void run_free(SortlastRun* r) {
  free(r->picture);
  free(r->reference);
  free(r->records);
  free(r->my_records);
  free(r->frame_max);
  gather_free(&r->gather);
  if (r->zbuf.pixels) zbuf_free(&r->zbuf);
  if (r->aux.pixels) zbuf_free(&r->aux);
  scene_free(&r->full);
  scene_free(&r->local);
  compose_free(&r->ctx);
}

/* The mesh, the composition and the frames to render: decided alike on every node, so a refusal
 * needs no message. 0, or the status to leave with. */
static int run_plan(SortlastRun* r) {
  const RenderOptions* ropts = r->ropts;
  const SortlastOptions* so = r->so;
  if (so->mesh[0]) {
    char why[256];
    if (!mesh_parse_shape(so->mesh, r->nodes, &r->mesh, why, sizeof why)) {
      if (r->me == 0) fprintf(stderr, "%s: --mesh %s: %s\n", r->program, so->mesh, why);
      return 2;
    }
  } else {
    r->mesh = mesh_default_shape(r->nodes);
  }
  ComposeOptions copt;
  compose_options_default(&copt);
  copt.scheme = so->scheme;
  copt.width = r->settings.width;
  copt.height = r->settings.height;
  copt.rows = (int)r->mesh.rows;
  copt.cols = (int)r->mesh.columns;
  copt.buffer_bytes = so->buffer_bytes;
  copt.poll_every = so->poll_every;
  copt.bs_exchange = so->bs_exchange;
  copt.ppb_boxes = so->ppb_boxes;
  copt.dpf_queues = so->dpf_queues;
  copt.sync_prepared = so->sync_after_render;
  copt.pixel_layout = options_pixel_layout(&ropts->settings); /* the depth it renders */
  if (compose_init(&r->ctx, &copt, r->nodes, r->me, r->err, sizeof r->err) != 0) {
    if (r->me == 0) fprintf(stderr, "%s: %s\n", r->program, r->err);
    return 2;
  }
  if (compose_scheme_overlaps_rendering(so->scheme))
    pixel_sink_rows(r->ctx.remote_mask, copt.width, copt.height, r->remote_rows);
  r->first = ropts->frame_only ? ropts->frame_only : 1;
  r->last = ropts->frame_only ? ropts->frame_only : ropts->frames;
  r->frames = r->last - r->first + 1;
  if (ropts->png_pattern[0]) {
    options_png_name(ropts->png_pattern, r->first, r->png_name, sizeof r->png_name, &r->png_numbered, r->err,
                     sizeof r->err);
    if (!r->png_numbered && r->last > r->first) {
      if (r->me == 0)
        fprintf(stderr, "%s: --png '%s' has no frame number (%%d) but %d frames are rendered\n", r->program,
                ropts->png_pattern, r->frames);
      return 2;
    }
  }
  return 0;
}

/* §3.1: node 0 reads, everybody gets a share; the whole scene's bounds fit near and far, so
 * every node renders the same depths; every frame's view is checked before any is drawn.
 * 0, or the status to leave with. */
static int run_distribute(SortlastRun* r) {
  const RenderOptions* ropts = r->ropts;
  if (distribute_scene(r->so->distribute, ropts->scene, ropts->size_factor, &r->local, &r->dstats, r->err,
                       sizeof r->err) != 0) {
    if (r->me == 0) fprintf(stderr, "%s: %s\n", r->program, r->err);
    return 1;
  }
  float lo[3], hi[3], work[3];
  scene_bounds(r->local.tris, (long)r->local.num_triangles, lo, hi);
  gslow(lo, 3, work);
  gshigh(hi, 3, work);
  memcpy(r->settings.bounds_lo, lo, sizeof lo);
  memcpy(r->settings.bounds_hi, hi, sizeof hi);
  r->settings.have_bounds = 1;
  for (int f = r->first; f <= r->last; f++)
    if (frame_setup(&r->local, f, ropts->frames, &r->settings, &r->setup, r->err, sizeof r->err) != 0) {
      const int generated = spd_is_scene(ropts->scene); /* else the file's name first */
      if (r->me == 0)
        fprintf(stderr, "%s: %s%s%s\n", r->program, generated ? "" : ropts->scene, generated ? "" : ": ", r->err);
      return 1;
    }
  return 0;
}

/* Every buffer of the run, and the outputs node 0 will write probed: all found wanting before
 * any frame, not after the last. Collective (every node learns whether any failed). 0 or 1. */
static int run_allocate(SortlastRun* r) {
  const RenderOptions* ropts = r->ropts;
  const SortlastOptions* so = r->so;
  const int me = r->me, nodes = r->nodes, frames = r->frames;
  char* err = r->err;
  const size_t errlen = sizeof r->err;
  int failed = 0;
  if (so->check && me == 0 && scene_load(ropts->scene, ropts->size_factor, &r->full, err, errlen) != 0) {
    fprintf(stderr, "%s: --check: %s\n", r->program, err);
    failed = 1;
  }
  const RenderSettings* settings = &r->settings;
  if (!failed && zbuf_alloc(&r->zbuf, settings->width, settings->height, err, errlen) != 0) failed = 1;
  /* the schemes that name what they write get the rasteriser's list of what it drew: their
   * pre-processing takes it instead of a scan, and the clear resets only those (frame_clear) */
  if (!failed && compose_scheme_clears_written(so->scheme) && zbuf_track(&r->zbuf, err, errlen) != 0) failed = 1;
  if (!failed && (so->dump_dir[0] || (so->check && me == 0)) &&
      zbuf_alloc(&r->aux, settings->width, settings->height, err, errlen) != 0)
    failed = 1;
  if (!failed && gather_init(&r->gather, &r->ctx.map, me, GATHER_FULL, err, errlen) != 0) failed = 1;
  if (!failed && so->dump_dir[0] && mkdir(so->dump_dir, 0777) != 0 && errno != EEXIST) {
    snprintf(err, errlen, "--dump-subimages: cannot create %s: %s", so->dump_dir, strerror(errno));
    failed = 1;
  }
  if (!failed && so->dump_dir[0] && me == 0) { /* what the rank files do not say (delta_compose reads it) */
    SubimageMeta meta;
    meta.width = settings->width;
    meta.height = settings->height;
    uint8_t bg[3];
    image_background_rgb8(r->local.background, bg);
    for (int k = 0; k < 3; k++) meta.background[k] = bg[k];
    meta.ranks = nodes;
    if (subimage_meta_write(so->dump_dir, &meta, err, errlen) != 0) failed = 1;
  }
  if (!failed && me == 0 && so->report[0] && safe_output_probe(so->report, err, errlen) != 0) {
    fprintf(stderr, "%s: --report: %s\n", r->program, err);
    failed = 2;
  }
  if (!failed && me == 0 && ropts->png_pattern[0] && safe_output_probe(r->png_name, err, errlen) != 0) {
    fprintf(stderr, "%s: --png: %s\n", r->program, err);
    failed = 2;
  }
  if (failed == 1) fprintf(stderr, "%s: node %d: %s\n", r->program, me, err);
  const size_t picture_bytes = (size_t)settings->width * settings->height * ropts->png_channels;
  r->picture = (me == 0 && ropts->png_pattern[0]) ? (uint8_t*)malloc(picture_bytes) : NULL;
  r->reference = (me == 0 && so->check) ? (uint8_t*)malloc((size_t)settings->width * settings->height * 3) : NULL;
  r->want_report = so->report[0] != 0;
  r->records = (me == 0 && r->want_report)
                   ? (NodeFrameRecord*)malloc(sizeof(NodeFrameRecord) * (size_t)frames * nodes)
                   : NULL;
  r->my_records = r->want_report ? (NodeFrameRecord*)calloc((size_t)frames, sizeof(NodeFrameRecord)) : NULL;
  r->frame_max = (double*)calloc((size_t)frames * SORTLAST_FRAME_FIGURES, sizeof(double));
  if ((me == 0 && ropts->png_pattern[0] && !r->picture) || (me == 0 && so->check && !r->reference) ||
      (me == 0 && r->want_report && !r->records) || (r->want_report && !r->my_records) || !r->frame_max) {
    fprintf(stderr, "%s: node %d: out of memory for the run's records\n", r->program, me);
    failed = 1;
  }
  if (r->records) memset(r->records, 0, sizeof(NodeFrameRecord) * (size_t)frames * nodes);
  return any_failed(failed) ? 1 : 0;
}

/* The simulated Delta's clock: computation charged from counts (sim_cost.h); the composition
 * reaches it through its cost hook, which real runs leave NULL. */
static void run_install_cost_model(SortlastRun* r) {
  sim_cost_calibrated(&r->model);
  if (r->so->cost_scales[0] > 0) {
    r->model.triangle = r->so->cost_scales[0];
    r->model.fragment = r->so->cost_scales[1];
  }
  if (r->so->sim_cost[0]) sim_cost_parse(r->so->sim_cost, &r->model, r->err, sizeof r->err); /* checked when parsed */
  sim_charge_init(&r->sim, &r->model);
  if (r->sim.active) {
    r->ctx.cost_hook = sim_charge_compose_hook;
    r->ctx.cost_user = &r->sim;
  }
}

/* §3.2 then §4 on this node's share: the frame's Rend (rendering, and the scheme's pre-processing)
 * and Comp. Returns the active pixels of the local image. */
static int64_t frame_render_compose(SortlastRun* r, RenderStats* stats, double t0, double* rend, double* comp) {
  ComposeContext* ctx = &r->ctx;
  if (compose_scheme_overlaps_rendering(r->so->scheme)) {
    DpfsRenderUser u;
    u.setup = &r->setup;
    u.tris = r->local.tris;
    u.zbuf = &r->zbuf;
    pixel_sink_init(&u.sink, ctx->remote_mask, emit_to_compose, ctx);
    u.sink.remote_rows = r->remote_rows;
    u.stats = stats;
    compose_counters_clear(&ctx->counters);
    double rendering, started = dclock();
    compose_dpfs_frame(ctx, r->zbuf.pixels, r->local.num_triangles, render_chunk, &u, &rendering);
    double t2 = dclock();
    /* Rend: the clear and the chunks of rendering; the messages taken between them are Comp's */
    *rend = (started - t0) + rendering;
    *comp = (t2 - t0) - *rend;
    return ctx->counters.active_pixels;
  }
  render_triangles(&r->setup, r->local.tris, (long)r->local.num_triangles, &r->zbuf, NULL, stats);
  sim_charge(&r->sim);
  double t1 = dclock();
  /* counting active pixels is bookkeeping, kept out of both figures; a tracked buffer's list has
   * the count (--check makes sure: a pixel drawn but not listed would be lost to DPF's queues) */
  const ZBuffer* z = &r->zbuf;
  int64_t active = z->active ? z->active_count : compose_count_active(z->pixels, (int64_t)z->width * z->height);
  if (z->active && r->so->check) {
    const int64_t drawn = compose_count_active(z->pixels, (int64_t)z->width * z->height);
    if (drawn != active) {
      fprintf(stderr, "%s: --check: node %d: the Z-buffer holds %lld drawn pixels, its active-pixel list %lld\n",
              r->program, r->me, (long long)drawn, (long long)active);
      r->list_failed = 1;
    }
  }
  double t1b = dclock(), prepared;
  compose_frame_listed(ctx, r->zbuf.pixels, z->active, z->active ? z->active_count : 0, &prepared);
  double t2 = dclock();
  *rend = (t1 - t0) + (prepared - t1b);
  *comp = t2 - prepared;
  return active;
}

/* After the gather: this node's untimed extras. The sub-image as it stood before composition,
 * drawn again apart (--dump-subimages), and the stray check: every message of the frame is
 * taken by now (the gather's maximum brought every node past it), so one still waiting is a
 * stray. 0, or 1 when the frame failed here. */
static int frame_dump_and_stray(SortlastRun* r, int f) {
  int frame_failed = 0;
  if (r->so->dump_dir[0]) {
    RenderStats ds;
    render_stats_clear(&ds);
    zbuf_clear(&r->aux);
    render_triangles(&r->setup, r->local.tris, (long)r->local.num_triangles, &r->aux, NULL, &ds);
    if (subimage_write(r->so->dump_dir, r->me, &r->aux, r->err, sizeof r->err) != 0) {
      fprintf(stderr, "%s: node %d: %s\n", r->program, r->me, r->err);
      frame_failed = 1;
    }
  }
  if (compose_leftover_check(f, r->err, sizeof r->err) != 0) {
    fprintf(stderr, "%s: %s\n", r->program, r->err);
    frame_failed = 1;
  }
  return frame_failed;
}

static void frame_record(SortlastRun* r, int f, double rend, double comp, double g, const RenderStats* stats) {
  NodeFrameRecord rec;
  memset(&rec, 0, sizeof rec);
  rec.rend = rend;
  rec.comp = comp;
  rec.gather = g;
  rec.triangles = r->local.num_triangles;
  rec.counters = r->ctx.counters;
  rec.render = *stats;
  rec.charged_render_s = r->sim.render_s;
  rec.charged_compose_s = r->sim.compose_s;
  memcpy(rec.quantity_rend, r->sim.quantity_rend, sizeof rec.quantity_rend);
  memcpy(rec.quantity, r->sim.quantity, sizeof rec.quantity);
  rec.triangle_cycles = r->sim.triangle_cycles;
  rec.fragment_cycles = r->sim.fragment_cycles;
  r->my_records[f - r->first] = rec;
}

/* --check on node 0: the frame rendered alone against the gathered picture. 0, or 1. */
static int frame_check(SortlastRun* r, int f, const uint8_t* gathered) {
  RenderStats cs;
  render_stats_clear(&cs);
  zbuf_clear(&r->aux);
  render_triangles(&r->setup, r->full.tris, (long)r->full.num_triangles, &r->aux, NULL, &cs);
  image_resolve(&r->aux, r->local.background, 3, r->reference);
  int64_t differ = 0, first_diff = -1;
  const int64_t z = (int64_t)r->settings.width * r->settings.height;
  for (int64_t t = 0; t < z; t++)
    if (memcmp(r->reference + 3 * t, gathered + 3 * t, 3) != 0) {
      if (first_diff < 0) first_diff = t;
      differ++;
    }
  if (differ) {
    fprintf(stderr, "%s: --check: frame %d: %lld pixels differ from the one-node render (first at row %lld,"
                    " column %lld)\n",
            r->program, f, (long long)differ, (long long)(first_diff / r->settings.width),
            (long long)(first_diff % r->settings.width));
    return 1;
  }
  if (!r->ropts->quiet) printf("frame %2d  check: identical to the one-node render\n", f);
  return 0;
}

/* Node 0's part of a frame: its line, --check, and the picture kept for --png. 0, or 1. */
static int frame_node0_output(SortlastRun* r, int f, const double* fm, const uint8_t* gathered, int frame_failed) {
  const RenderOptions* ropts = r->ropts;
  const ComposeCounters* c = &r->ctx.counters;
  if (!ropts->quiet)
    printf("frame %2d  rend %.3f ms  comp %.3f ms  total %.3f ms  gather %.3f ms  node 0: active %lld"
           "  sent %lld + %lld pixels in %lld + %lld messages\n",
           f, fm[0] * 1e3, fm[1] * 1e3, fm[2] * 1e3, fm[3] * 1e3, (long long)c->active_pixels,
           (long long)c->pixels_sent[0], (long long)c->pixels_sent[1], (long long)c->messages_sent[0],
           (long long)c->messages_sent[1]);
  if (r->so->check && frame_check(r, f, gathered) != 0) frame_failed = 1;
  if (r->picture && !frame_failed) {
    /* written once every node has agreed that the frame went well (write_pending_png) */
    options_png_name(ropts->png_pattern, f, r->png_name, sizeof r->png_name, &r->png_numbered, r->err,
                     sizeof r->err);
    image_rgb_to_channels(gathered, (int64_t)r->settings.width * r->settings.height, ropts->png_channels,
                          r->picture);
    r->png_pending = 1;
  }
  return frame_failed;
}

/* Step 9 for the last frame: a tracked buffer resets what the rasteriser listed and what the
 * composition wrote (compose_clear_written), an untracked one every pixel; returns the pixels
 * reset. With --check every pixel must be empty after it: *stale gets those that are not. */
static int64_t frame_clear(SortlastRun* r, int64_t* stale) {
  int64_t n = zbuf_clear(&r->zbuf);
  if (r->zbuf.active) n += compose_clear_written(&r->ctx, r->zbuf.pixels);
  *stale = 0;
  if (r->so->check) *stale = compose_count_active(r->zbuf.pixels, (int64_t)r->zbuf.width * r->zbuf.height);
  return n;
}

/* One frame: every node starts together (the barrier of the frame's timing) and stops here
 * together if anything failed since the last frame (carried_failure). Returns -1 to stop the
 * run, else 0 or 1: whether this frame failed after its last collective (a stray message, a
 * dump, node 0's --check or --png), which ends the run at the next frame's start, the one
 * collective that frame begins with anyway. */
static int run_frame(SortlastRun* r, int f, int carried_failure) {
  frame_setup(&r->local, f, r->ropts->frames, &r->settings, &r->setup, r->err, sizeof r->err);
  int frame_failed = 0;
  RenderStats stats;
  render_stats_clear(&stats);
  compose_counters_clear(&r->ctx.counters);
  sim_charge_frame(&r->sim, &stats, &r->ctx.counters, r->setup.num_lights);
  /* counted after sim_charge_frame, so that a charge for the clear falls in this frame's Rend */
  int64_t stale;
  stats.pixels_cleared = frame_clear(r, &stale);
  if (stale)
    fprintf(stderr, "%s: --check: node %d: frame %d: %lld pixels of the last frame left by the Z-buffer's clear\n",
            r->program, r->me, f, (long long)stale);
  if (any_failed(carried_failure || stale)) return -1;
  double rend, comp;
  /* the clear above is the last frame's step 9: the simulated Delta charges it in this Rend (it is
   * counted in stats), a real run leaves it out of the timing */
  r->ctx.counters.active_pixels = frame_render_compose(r, &stats, dclock(), &rend, &comp);
  if (r->list_failed) frame_failed = 1; /* the next frame's start ends the run */
  /* §5 divides each node's total into Rend and Comp (Total = Rend + Comp in every row of its
   * tables): the figures are the mean over nodes; the slowest node's Rend and Total go into the
   * report beside them. As reductions they also bring every node to the gather together. */
  double m[3] = {rend, comp, rend + comp}, work[3];
  gdsum(m, 3, work);
  for (int k = 0; k < 3; k++) m[k] /= r->nodes;
  double mx[2] = {rend, rend + comp}, mxwork[2];
  gdhigh(mx, 2, mxwork);
  double g0 = dclock();
  const uint8_t* gathered = gather_to_node0(&r->gather, &r->ctx.map, r->me, r->zbuf.pixels, r->background, NULL);
  double g = dclock() - g0, gmax[1] = {g}, gwork[1];
  gdhigh(gmax, 1, gwork);
  /* the previous frame's picture, which this frame's start agreed on, written outside the
   * timed part as before */
  if (write_pending_png(&r->png_pending, r->png_name, r->picture, &r->settings, r->ropts->png_channels,
                        r->program) != 0)
    frame_failed = 1; /* node 0's: the next frame's start ends the run */
  if (frame_dump_and_stray(r, f)) frame_failed = 1;
  double* fm = r->frame_max + SORTLAST_FRAME_FIGURES * (f - r->first);
  fm[0] = m[0];
  fm[1] = m[1];
  fm[2] = m[2];
  fm[3] = gmax[0];
  fm[4] = mx[0];
  fm[5] = mx[1];
  for (int k = 0; k < SORTLAST_FRAME_FIGURES; k++) r->sum[k] += fm[k];
  if (r->want_report) frame_record(r, f, rend, comp, g, &stats);
  if (r->me == 0) frame_failed = frame_node0_output(r, f, fm, gathered, frame_failed);
  return frame_failed;
}

/* Node 0: the summary line and the report. 0, or 1. */
static int run_summary(SortlastRun* r, const long* peaks) {
  const SortlastOptions* so = r->so;
  RunSummary s;
  s.scene = r->local.name;
  s.triangles = r->dstats.total_triangles;
  s.nodes = r->nodes;
  s.rows = (int)r->mesh.rows;
  s.cols = (int)r->mesh.columns;
  s.scheme = so->scheme;
  s.distribute = so->distribute;
  s.width = r->settings.width;
  s.height = r->settings.height;
  s.buffer_bytes = so->buffer_bytes;
  s.poll_every = so->poll_every;
  s.first = r->first;
  s.frames = r->frames;
  s.avg_rend = r->sum[0] / r->frames;
  s.avg_comp = r->sum[1] / r->frames;
  s.avg_total = r->sum[2] / r->frames;
  s.avg_gather = r->sum[3] / r->frames;
  s.avg_rend_max = r->sum[4] / r->frames;
  s.avg_total_max = r->sum[5] / r->frames;
  s.distribution_s = r->dstats.seconds;
  s.rate = s.avg_total > 0 ? (double)r->dstats.total_triangles / s.avg_total : 0.0;
  s.simulated = r->sim.active;
  s.lights = r->setup.num_lights;
  s.model = r->model;
  long peak_max = 0;
  for (int n = 0; n < r->nodes; n++) peak_max = peaks[n] > peak_max ? peaks[n] : peak_max;
  /* simulated, every node is a thread of one host process: its peak is all nodes' together */
  printf("summary: %d frames, rend %.3f ms, comp %.3f ms, total %.3f ms per frame (mean over nodes, averaged;"
         " the slowest node's total %.3f ms), gather %.3f ms (maximum)%s; %.3f M triangles/s; %s %.1f MiB\n",
         r->frames, s.avg_rend * 1e3, s.avg_comp * 1e3, s.avg_total * 1e3, s.avg_total_max * 1e3,
         s.avg_gather * 1e3, r->sim.active ? ", simulated Delta" : "", s.rate / 1e6,
         r->sim.active ? "peak memory of the simulating process (all nodes)" : "peak memory per node up to",
         peak_max / 1048576.0);
  if (r->want_report && write_report(so->report, &s, r->frame_max, r->records, peaks, r->err, sizeof r->err) != 0) {
    fprintf(stderr, "%s: %s\n", r->program, r->err);
    return 1;
  }
  return 0;
}

/* After the last frame: the last picture, every node's peak memory and records to node 0, the
 * summary and the report. Collective. Returns the run's status, agreed by every node. */
static int run_finish(SortlastRun* r, int status) {
  if (status == 0 && write_pending_png(&r->png_pending, r->png_name, r->picture, &r->settings,
                                       r->ropts->png_channels, r->program) != 0)
    status = 1; /* node 0's: the run's last agreement below ends it */
  /* Simulated, all nodes share one process and must report its one peak: every node reads it
   * before any node sends its records (the copies of messages in flight would raise it), so the
   * collection waits for a barrier. Node 0's records are resident from the start (memset). */
  long peak[1] = {(long)peak_memory_bytes()};
  if (status == 0 && r->want_report) {
    gsync();
    collect_records(r->my_records, r->frames, r->records);
  }
  long* peaks = (long*)malloc(sizeof(long) * (size_t)r->nodes);
  long* plens = (long*)malloc(sizeof(long) * (size_t)r->nodes);
  for (int n = 0; n < r->nodes; n++) plens[n] = sizeof(long);
  gcolx(peak, plens, peaks);
  if (r->me == 0 && status == 0 && run_summary(r, peaks) != 0) status = 1;
  if (any_failed(status)) status = 1;
  free(peaks);
  free(plens);
  return status;
}

int sortlast_run(const RenderOptions* ropts, const SortlastOptions* so, const char* program) {
  SortlastRun* r = (SortlastRun*)calloc(1, sizeof(SortlastRun));
  if (!r) {
    fprintf(stderr, "%s: node %ld: out of memory for the run\n", program, (long)mynode());
    exit(1);
  }
  r->ropts = ropts;
  r->so = so;
  r->program = program;
  r->nodes = (int)numnodes();
  r->me = (int)mynode();
  r->settings = ropts->settings;
  scene_init(&r->local);
  scene_init(&r->full);
  int status = run_plan(r);
  if (status == 0) status = run_distribute(r);
  if (status == 0) status = run_allocate(r);
  if (status == 0) {
    const int me = r->me;
    char name[3 * SCENE_NAME_LEN];
    if (me == 0)
      printf("sort-last: scene %s, %lld triangles on %d nodes (mesh %ld x %ld), scheme %s, distribution %s"
             " (%.3f s), %d x %d, frames %d..%d of %d\n",
             spd_printable(r->local.name, name, sizeof name), (long long)r->dstats.total_triangles, r->nodes, r->mesh.rows, r->mesh.columns,
             compose_scheme_name(so->scheme), distribute_mode_name(so->distribute), r->dstats.seconds,
             r->settings.width, r->settings.height, r->first, r->last, ropts->frames);
    run_install_cost_model(r);
    image_background_rgb8(r->local.background, r->background);
    int carried_failure = 0;
    for (int f = r->first; f <= r->last && status == 0; f++) {
      const int frame = run_frame(r, f, carried_failure);
      if (frame < 0) status = 1;
      else carried_failure = frame;
    }
    if (status == 0 && any_failed(carried_failure)) status = 1;
    status = run_finish(r, status);
  }
  run_free(r);
  free(r);
  return leave(status);
}
