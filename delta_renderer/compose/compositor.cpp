/* compositor.cpp: the library face of the composition (delta_compose.h): any renderer's depth and
 * RGBA buffers into pixel keys, the scheme of compose.h, the gather of gather.h, and the times. */
#include "delta_compose.h"
#include "compose.h"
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
};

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
  c->zbuf = (pixel_t*)malloc(sizeof(pixel_t) * (size_t)width * height);
  if (!c->zbuf || gather_init(&c->gather, &c->ctx.map, me, err, errlen) != 0) {
    if (!c->zbuf) snprintf(err, errlen, "compose: out of memory for a %d x %d image", width, height);
    delta_compositor_destroy(c);
    return NULL;
  }
  return c;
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
  free(c);
}

int delta_compositor_compose(DeltaCompositor* c, const float* depth, const unsigned char* rgba,
                             const unsigned char background[3], unsigned char* picture,
                             DeltaComposeTimes* times, char* err, size_t errlen) {
  const int64_t pixels = c->ctx.screen_pixels;
  const int me = c->ctx.my_node;
  double t0 = dclock();
  int64_t bad = compose_keys_from_depth_rgba(depth, rgba, pixels, c->zbuf);
  /* a bad image on one rank must stop every rank before any sends: one agreement */
  long failed[1] = {bad >= 0 ? me + 1 : 0}, work[1];
  gihigh(failed, 1, work);
  if (failed[0]) {
    if (bad >= 0)
      snprintf(err, errlen, "compose: rank %d: the depth at row %lld, column %lld is %g; depths must lie in [0, 1]",
               me, (long long)(bad / c->ctx.opt.width), (long long)(bad % c->ctx.opt.width), (double)depth[bad]);
    else
      snprintf(err, errlen, "compose: rank %ld's image is bad (its message says why); nothing composed",
               failed[0] - 1);
    return -1;
  }
  double t1 = dclock(), prepared;
  compose_frame_split(&c->ctx, c->zbuf, &prepared);
  double t2 = dclock();
  const uint8_t* gathered = gather_to_node0(&c->gather, &c->ctx.map, me, c->zbuf, background);
  double t3 = dclock();
  if (me == 0 && picture) memcpy(picture, gathered, (size_t)pixels * 3);
  if (times) {
    double m[3] = {(t1 - t0) + (prepared - t1), t2 - prepared, t3 - t2}, w3[3];
    gdhigh(m, 3, w3);
    times->prepare_s = m[0];
    times->compose_s = m[1];
    times->collect_s = m[2];
  }
  return 0;
}
