/* compositor.cpp: the library face of the composition (delta_compose.h): any renderer's depth and
 * RGBA buffers into pixel keys, the scheme of compose.h, the gather of gather.h, and the times.
 * Direct send takes no key image: it works from the buffers themselves (direct_buffers.h). */
#include "delta_compose.h"
#include "compose.h"
#include "direct_buffers.h"
#include "gather.h"
#include "logical_mesh.h"
#include "nx.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

struct DeltaCompositor {
  ComposeContext ctx;
  GatherContext gather;
  pixel_t* zbuf; /* this rank's image as keys, composed in place */
  /* a scheme that names what its composition wrote (compose_scheme_clears_written) keeps zbuf
   * empty between pictures: only the drawn pixels become keys, listed in active for its queues
   * and boxes (§4.5's way, as the renderer's tracked Z-buffer), and are reset afterwards; the
   * other schemes have no list (NULL) and get every pixel as a key */
  uint32_t* active;
  int64_t active_count;
  /* direct send, and radix-k's single round (spread), work from the buffers (direct_buffers.h):
   * zbuf is empty but where other ranks' pixels land; own_picture is rank 0's picture when the
   * caller passes none, and every other rank's finished part under spread */
  int direct, spread;
  uint8_t* own_picture;
};

/* Empties zbuf again after a sparse picture: what the composition wrote and this rank's own. */
static void reset_sparse(DeltaCompositor* c) {
  compose_clear_written(&c->ctx, c->zbuf);
  for (int64_t k = 0; k < c->active_count; k++) c->zbuf[c->active[k]] = PIXEL_EMPTY;
  c->active_count = 0;
}

DeltaCompositor* delta_compositor_create(int width, int height, const char* scheme, int rows, int cols,
                                         char* err, size_t errlen) {
  const long nodes = numnodes();
  const int me = (int)mynode();
  if (width < 1 || height < 1 || (int64_t)width * height > ((int64_t)1 << 30)) {
    snprintf(err, errlen, "compose: a %d x %d picture; each side at least 1, at most 2^30 pixels", width, height);
    return NULL;
  }
  ComposeOptions opt;
  compose_options_default(&opt);
  opt.scheme = scheme ? compose_scheme_parse(scheme) : -1;
  if (opt.scheme < 0) {
    snprintf(err, errlen, "compose: scheme '%s' is not one of %s", scheme ? scheme : "(null)", compose_scheme_list());
    return NULL;
  }
  if (rows == 0 && cols == 0) {
    LogicalMesh mesh = mesh_default_shape(nodes);
    rows = (int)mesh.rows;
    cols = (int)mesh.columns;
  }
  opt.width = width;
  opt.height = height;
  opt.rows = rows;
  opt.cols = cols;
  DeltaCompositor* c = (DeltaCompositor*)calloc(1, sizeof *c);
  if (!c) {
    snprintf(err, errlen, "compose: out of memory for the compositor");
    return NULL;
  }
  if (compose_init(&c->ctx, &opt, (int)nodes, me, err, errlen) != 0) {
    free(c);
    return NULL;
  }
  const int64_t pixels = (int64_t)width * height;
  c->direct = opt.scheme == SCHEME_DIRECT;
  c->spread = opt.scheme == SCHEME_RADIXK && direct_spread_nodes((int)nodes);
  const int sparse = compose_scheme_clears_written(opt.scheme) && !c->spread;
  const int own_picture = (c->direct && me == 0) || c->spread;
  c->zbuf = (pixel_t*)malloc(sizeof(pixel_t) * (size_t)pixels);
  if (sparse) c->active = (uint32_t*)malloc(sizeof(uint32_t) * (size_t)pixels);
  if (own_picture) c->own_picture = (uint8_t*)malloc(3 * (size_t)pixels);
  const int no_memory = !c->zbuf || (sparse && !c->active) || (own_picture && !c->own_picture);
  if (no_memory || gather_init(&c->gather, &c->ctx.map, me, GATHER_FULL, err, errlen) != 0) {
    if (no_memory) snprintf(err, errlen, "compose: out of memory for a %d x %d image", width, height);
    delta_compositor_destroy(c);
    return NULL;
  }
  if (c->active || c->direct || c->spread)
    for (int64_t t = 0; t < pixels; t++) c->zbuf[t] = PIXEL_EMPTY;
  return c;
}

int delta_compositor_set_collect(DeltaCompositor* c, const char* collect, char* err, size_t errlen) {
  const int how = !collect ? -1 : !strcmp(collect, "runs") ? GATHER_RUNS : !strcmp(collect, "full") ? GATHER_FULL : -1;
  if (how < 0) {
    snprintf(err, errlen, "compose: collect '%s' is not runs or full", collect ? collect : "(null)");
    return -1;
  }
  if (how == c->gather.collect) return 0;
  gather_free(&c->gather);
  return gather_init(&c->gather, &c->ctx.map, c->ctx.my_node, how, err, errlen);
}

int delta_compositor_ranks(const DeltaCompositor* c, int* rows, int* cols) {
  if (rows) *rows = c->ctx.opt.rows;
  if (cols) *cols = c->ctx.opt.cols;
  return c->ctx.num_nodes;
}

void delta_compositor_destroy(DeltaCompositor* c) {
  if (!c) return;
  gather_free(&c->gather);
  compose_free(&c->ctx);
  free(c->zbuf);
  free(c->active);
  free(c->own_picture);
  free(c);
}

/* Every rank learns whether any rank's image was bad (bad >= 0: its first bad pixel): one
 * agreement, after the exchange, a bad image having taken part as nothing drawn, so that no rank
 * waits for it before its data goes. 0 when none was, else -1 with the message in err. */
static int agree_images_good(DeltaCompositor* c, int64_t bad, const float* depth, char* err, size_t errlen) {
  const int me = c->ctx.my_node;
  long failed[1] = {bad >= 0 ? me + 1 : 0}, work[1];
  gihigh(failed, 1, work);
  if (!failed[0]) return 0;
  if (bad >= 0)
    snprintf(err, errlen, "compose: rank %d: the depth at row %lld, column %lld is %g; depths must lie in [0, 1]", me,
             (long long)(bad / c->ctx.opt.width), (long long)(bad % c->ctx.opt.width), (double)depth[bad]);
  else
    snprintf(err, errlen, "compose: rank %ld's image is bad (its message says why); the picture is not the composite",
             failed[0] - 1);
  return -1;
}

/* The parts of one picture, each the maximum over ranks (a collective: every rank, or none). */
static void report_times(DeltaComposeTimes* times, double prepare, double compose, double collect, double total) {
  double m[4] = {prepare, compose, collect, total}, w4[4];
  gdhigh(m, 4, w4);
  times->prepare_s = m[0];
  times->compose_s = m[1];
  times->collect_s = m[2];
  times->total_s = m[3];
}

/* Direct send, and radix-k's single round, from the buffers (direct_buffers.h): rank 0 paints
 * into the picture itself, and under radix-k every rank into its rows, which the collect then
 * brings to rank 0. A sender whose image is bad sends refusals instead of its parts; the
 * agreement comes at the end. */
static int compose_from_buffers(DeltaCompositor* c, const float* depth, const unsigned char* rgba,
                                const unsigned char background[3], unsigned char* picture,
                                DeltaComposeTimes* times, char* err, size_t errlen) {
  const int me = c->ctx.my_node;
  uint8_t* out = me == 0 && picture ? picture : c->own_picture;
  long collect_mids[DIRECT_MAX_SPREAD];
  double t0 = dclock();
  int64_t bad;
  if (c->spread) {
    bad = direct_spread_compose(&c->ctx, c->zbuf, depth, rgba, background, out, collect_mids);
    direct_buffers_finish(&c->ctx, c->zbuf, out); /* zbuf empty again, whatever came */
  } else if (me == 0) {
    bad = direct_buffers_receive(&c->ctx, c->zbuf, depth, rgba, background, out);
    direct_buffers_finish(&c->ctx, c->zbuf, out);
  } else {
    bad = direct_buffers_send(&c->ctx, depth, rgba);
  }
  double t2 = dclock();
  if (c->spread) direct_spread_collect(&c->ctx, out, collect_mids);
  const int failed = agree_images_good(c, bad, depth, err, errlen) != 0;
  double t3 = dclock();
  /* packing, painting and compositing overlap: all of it is compose; the move of radix-k's
   * finished parts and the agreement are collect's */
  if (times) report_times(times, 0.0, t2 - t0, t3 - t2, t3 - t0);
  return failed ? -1 : 0;
}

int delta_compositor_compose(DeltaCompositor* c, const float* depth, const unsigned char* rgba,
                             const unsigned char background[3], unsigned char* picture,
                             DeltaComposeTimes* times, char* err, size_t errlen) {
  if (c->direct || c->spread) return compose_from_buffers(c, depth, rgba, background, picture, times, err, errlen);
  const int me = c->ctx.my_node;
  double t0 = dclock(), prepared;
  /* a bad image takes part as nothing drawn */
  const int64_t bad = compose_frame_buffers(&c->ctx, depth, rgba, c->zbuf, c->active, &c->active_count, &prepared);
  double t2 = dclock();
  gather_to_node0(&c->gather, &c->ctx.map, me, c->zbuf, background, picture); /* into the caller's picture */
  if (c->active) reset_sparse(c);
  const int failed = agree_images_good(c, bad, depth, err, errlen) != 0; /* collect's */
  double t3 = dclock();
  if (times) report_times(times, prepared - t0, t2 - prepared, t3 - t2, t3 - t0);
  return failed ? -1 : 0;
}
