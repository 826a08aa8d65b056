/* compose_pp.cpp: §4.2 composition by parallel pipeline (PP, sort-last-full) on an r x c mesh.
 *
 * Phase 1 runs the pipeline of §4.2 in each column (a sub-ring of r nodes, y first as §4.3
 * prefers) over the r portions of Z/r; phase 2 in each row over the c parts of Z/N of the
 * row's portion: r + c - 2 steps. A node at ring position i starts with portion i - 1, so that
 * after the last step it holds portion i, the region region_map.h gives it. The portions of the
 * coherent layout are consecutive pixel indices, so each step sends straight from the Z-buffer. */
#include "compose.h"
#include "compose_msg_types.h"
#include "nx.h"

#include <stdio.h>
#include <stdlib.h>

/* One pipeline over a ring: positions 0..ring-1, portion p = runs (at most one) of set p. */
static void pp_ring(ComposeContext* ctx, pixel_t* zbuf, int ring, int my_pos, const long* nodes,
                    const RunSet* sets, const PixelRun* runs, long type_base, int phase) {
  const long next = nodes[(my_pos + 1) % ring];
  int cur = (my_pos - 1 + ring) % ring;
  for (int j = 1; j < ring; j++) {
    const int k = ((my_pos - 1 - j) % ring + ring) % ring;
    const RunSet* out = &sets[cur];
    const RunSet* in = &sets[k];
    if (out->count > 1 || in->count > 1)
      compose_fatal(-1, -1, "PP needs consecutive portions (coherent regions)");
    const long type = type_base + j;
    long rmid = irecv(type, ctx->recv_pixels, (long)(in->pixels * sizeof(pixel_t)));
    const pixel_t* src = out->count ? zbuf + runs[out->first].begin : zbuf;
    long smid = isend(type, src, (long)(out->pixels * sizeof(pixel_t)), next, 0);
    msgwait(rmid);
    portion_msg_check(type, infocount(), infonode(), (long)(in->pixels * sizeof(pixel_t)),
                      nodes[(my_pos - 1 + ring) % ring]);
    if (in->count) {
      pixel_t* dst = zbuf + runs[in->first].begin;
      const pixel_t* rp = ctx->recv_pixels;
      for (int64_t t = 0; t < in->pixels; t++) dst[t] = pixel_min(dst[t], rp[t]);
    }
    ComposeCounters* c = &ctx->counters;
    c->messages_sent[phase]++;
    c->bytes_sent[phase] += out->pixels * (int64_t)sizeof(pixel_t);
    c->pixels_sent[phase] += out->pixels;
    c->messages_received[phase]++;
    c->pixels_composed += in->pixels;
    c->bytes_unpacked += in->pixels * (int64_t)sizeof(pixel_t);
    compose_charge(ctx); /* the composition before the next step's send */
    msgwait(smid);
    cur = k;
  }
}

void compose_pp(ComposeContext* ctx, pixel_t* zbuf) {
  const int r = ctx->opt.rows, c = ctx->opt.cols;
  long* ring_nodes = ctx->ring_nodes;
  for (int i = 0; i < r; i++) ring_nodes[i] = (long)i * c + ctx->my_col; /* this column */
  pp_ring(ctx, zbuf, r, ctx->my_row, ring_nodes, ctx->map.row_sets, ctx->map.row_runs,
          MSG_PP_PHASE1, 0);
  for (int j = 0; j < c; j++) ring_nodes[j] = (long)ctx->my_row * c + j; /* this row */
  pp_ring(ctx, zbuf, c, ctx->my_col, ring_nodes, ctx->map.node_sets + (int64_t)ctx->my_row * c,
          ctx->map.node_runs, MSG_PP_PHASE2, 1);
}
