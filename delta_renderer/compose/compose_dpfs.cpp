/* compose_dpfs.cpp: §4.7 DPF with task scheduling between rendering and communication (DPFS)
 * and its interleaved-scanline variant DPFSL (the region map differs, as DPF/DPFL).
 *
 * While rendering, a fragment at a pixel another node owns goes to one of r - 1 A-type buffers
 * (its final owner is in another row: phase 1, along y, to the node of this column in that
 * row) or c - 1 B-type buffers (same row, another column: phase 2, along x). A full buffer is
 * sent at once with isend; every poll_every triangles the node checks for incoming messages
 * with msgdone: an A-type message's pixels are Z-buffered when they are this node's, else
 * unpacked into the B-type buffers; a B-type message's are all Z-buffered. Then the three loops
 * of the §4.7 pseudo-code: flush the A-type buffers (last-message flag) in DPF's phase-1 order,
 * take A-type messages until all r - 1 last ones came, flush the B-type buffers in phase-2
 * order, take B-type messages until all c - 1 last ones came, and the pseudo-code's closing
 * "synchronize" (gsync), so a frame ends on every node together.
 *
 * What the composition writes into the local image is its final region alone (the rendering
 * writes every fragment it draws, the remote ones too, for the local depth test), so a tracked
 * Z-buffer is cleared by the renderer's list and that region (compose_dpfs_clear_written).
 *
 * No wait can deadlock: NX completes a send whether or not its receiver has posted a receive
 * (DESIGN.md, nx_shim), as long as the receiver is inside some NX call, and every wait here is
 * one. So a node blocks in msgwait wherever the pseudo-code waits, and polls with msgdone
 * only in the first loop, between chunks of triangles.
 */
#include "compose.h"
#include "compose_msg_types.h"
#include "nx.h"

#include <stdio.h>
#include <stdlib.h>

#define DPFS_RECV_A 0
#define DPFS_RECV_B 1


static void dpfs_post(ComposeContext* ctx, int kind) {
  PixelMsgBuffer* b = &ctx->msg_recv[kind];
  ctx->dpfs.rmid[kind] = irecv(kind == DPFS_RECV_A ? MSG_DPFS_A : MSG_DPFS_B, b->bytes, b->capacity);
}

/* Waits for the oldest buffer in flight to o. */
static void dpfs_wait_oldest(ComposeContext* ctx, DpfsOutBuffer* o) {
  int oldest = (o->fill - o->in_flight + DPFS_RING) % DPFS_RING;
  msgwait(o->mid[oldest]);
  o->mid[oldest] = -1;
  o->in_flight--;
  ctx->dpfs_in_flight--;
}


static void dpfs_send(ComposeContext* ctx, DpfsOutBuffer* o, int phase, int last) {
  PixelMsgBuffer* b = &o->buf[o->fill];
  if (last) pmb_header(b)->flags |= PIXEL_MSG_LAST;
  long bytes = pmb_message_bytes(b);
  pixel_wire_check_exact(b->inexact, b->layout, phase == 0 ? MSG_DPFS_A : MSG_DPFS_B, o->node);
  compose_charge(ctx); /* what filled the buffer, before it leaves */
  o->mid[o->fill] = isend(phase == 0 ? MSG_DPFS_A : MSG_DPFS_B, b->bytes, bytes, o->node, 0);
  ComposeCounters* c = &ctx->counters;
  c->messages_sent[phase]++;
  c->bytes_sent[phase] += bytes;
  c->pixels_sent[phase] += pmb_header(b)->count;
  o->in_flight++;
  ctx->dpfs_in_flight++;
  o->fill = (o->fill + 1) % DPFS_RING;
  /* only a full ring (or the message ids running short) waits, for the oldest send, which is
   * normally long complete: a test of a send still in flight would cost a trip through the
   * message layer (a sched_yield under mpi_yield_when_idle) for every message */
  if (o->in_flight == DPFS_RING || ctx->dpfs_in_flight >= DPFS_MAX_IN_FLIGHT) dpfs_wait_oldest(ctx, o);
  if (!o->buf[o->fill].bytes && pmb_alloc_layout(&o->buf[o->fill], ctx->opt.buffer_bytes, ctx->opt.pixel_layout) != 0) {
    compose_fatal(-1, -1, "out of memory for a %d-byte DPFS buffer", ctx->opt.buffer_bytes);
  }
  pmb_reset(&o->buf[o->fill]);
}

/* Places the n pixels of a checked message of kind in layout. */
PIXEL_WIRE_INLINE void dpfs_place(ComposeContext* ctx, int kind, const unsigned char* p, uint32_t n, int layout) {
  ComposeCounters* c = &ctx->counters;
  const int pb = pixel_wire_bytes(layout);
  const int me = ctx->my_node;
  pixel_t* zbuf = ctx->dpfs.zbuf;
  for (uint32_t k = 0; k < n; k++, p += pb) {
    uint32_t t;
    const pixel_t key = pixel_wire_get(p, layout, &t);
    int owner = ctx->map.owner[t];
    if (owner == me) {
      zbuf[t] = pixel_min(zbuf[t], key);
      c->pixels_composed++;
    } else if (kind == DPFS_RECV_A && ctx->dpfs_route_phase[owner] == 1) { /* this row: on along x */
      DpfsOutBuffer* o = ctx->dpfs_route[owner];
      pmb_append(&o->buf[o->fill], t, key);
      c->pixels_queued++;
      c->bytes_packed += pb;
      c->pixels_converted += layout != PIXEL_WIRE_F32;
      if (pmb_full(&o->buf[o->fill])) dpfs_send(ctx, o, 1, 0);
    } else {
      compose_fatal(kind == DPFS_RECV_A ? MSG_DPFS_A : MSG_DPFS_B, infonode(),
                    "pixel %u (owner %d) in a %s-type message this node cannot place", t, owner,
                    kind == DPFS_RECV_A ? "A" : "B");
    }
  }
}

/* A completed receive of kind: place its pixels, post the next unless it was the last. */
static void dpfs_take(ComposeContext* ctx, int kind) {
  PixelMsgBuffer* b = &ctx->msg_recv[kind];
  long type = kind == DPFS_RECV_A ? MSG_DPFS_A : MSG_DPFS_B;
  const int layout = ctx->opt.pixel_layout;
  uint32_t n = pixel_msg_check(b->bytes, infocount(), ctx->screen_pixels, infonode(), type); /* header, length, screen */
  pixel_msg_require_layout(b->bytes, infonode(), type, layout);
  ComposeCounters* c = &ctx->counters;
  c->messages_received[kind]++;
  c->bytes_unpacked += (int64_t)n * pixel_wire_bytes(layout);
  if (layout != PIXEL_WIRE_F32) c->pixels_converted += n;
  const unsigned char* p = pixel_msg_pixels(b->bytes);
  switch (layout) { /* one loop per layout */
    case PIXEL_WIRE_Q24: dpfs_place(ctx, kind, p, n, PIXEL_WIRE_Q24); break;
    case PIXEL_WIRE_Q16: dpfs_place(ctx, kind, p, n, PIXEL_WIRE_Q16); break;
    default: dpfs_place(ctx, kind, p, n, PIXEL_WIRE_F32); break;
  }
  compose_charge(ctx); /* placing this message's pixels */
  if (pmb_header(b)->flags & PIXEL_MSG_LAST) ctx->dpfs.lasts[kind]++;
  if (ctx->dpfs.lasts[kind] < ctx->dpfs.expect[kind]) dpfs_post(ctx, kind);
  else ctx->dpfs.rmid[kind] = -1;
}

/* The counts of n queued pixels, added before a buffer leaves (so the simulated machines charge
 * what filled it, as when each pixel was counted on its own). */
static void dpfs_count_queued(ComposeContext* ctx, int64_t n) {
  ComposeCounters* c = &ctx->counters;
  c->active_pixels += n;
  c->pixels_queued += n; /* into its owner's buffer as it is drawn, as DPF's queues (§4.5) */
  if (ctx->opt.pixel_layout == PIXEL_WIRE_F32) {
    c->bytes_packed += n * (int64_t)sizeof(QueuedPixel);
  } else {
    c->bytes_packed += n * pixel_wire_bytes(ctx->opt.pixel_layout);
    c->pixels_converted += n;
  }
}

void compose_dpfs_emit_many(ComposeContext* ctx, const uint32_t* at, const pixel_t* key, int count) {
  const int32_t *owner = ctx->map.owner, *row_owner = ctx->dpfs_row_owner;
  const uint64_t magic = ctx->dpfs_row_magic;
  int counted = 0;
  for (int k = 0; k < count; k++) {
    const int o_node = compose_dpfs_owner_of(row_owner, magic, owner, at[k]);
    DpfsOutBuffer* o = ctx->dpfs_route[o_node];
    PixelMsgBuffer* b = &o->buf[o->fill];
    pmb_append(b, at[k], key[k]);
    if (pmb_full(b)) {
      dpfs_count_queued(ctx, k + 1 - counted);
      counted = k + 1;
      dpfs_send(ctx, o, ctx->dpfs_route_phase[o_node], 0);
    }
  }
  dpfs_count_queued(ctx, count - counted);
}

void compose_dpfs_emit(ComposeContext* ctx, uint32_t t, pixel_t key) { compose_dpfs_emit_many(ctx, &t, &key, 1); }

int64_t compose_poll_auto_next(int64_t n, int64_t num_items, double rendering, double empty_checks,
                               int64_t num_empty) {
  if (num_items <= 0 || num_empty <= 0 || rendering <= 0) return n;
  const double per_item = rendering / (double)num_items, per_check = empty_checks / (double)num_empty;
  double want = per_check / (COMPOSE_POLL_AUTO_SHARE * per_item);
  if (want < (double)n / 8) want = (double)n / 8;
  if (want > (double)n * 8) want = (double)n * 8;
  int64_t next = (int64_t)(want + 0.5);
  if (next > num_items) next = num_items;
  return next < 1 ? 1 : next;
}

void compose_dpfs_frame(ComposeContext* ctx, pixel_t* zbuf, int64_t num_items,
                        ComposeRenderChunk render_chunk, void* user, double* render_seconds) {
  const int r = ctx->opt.rows, c = ctx->opt.cols;
  const int i = ctx->my_row, jc = ctx->my_col;
  ctx->dpfs.zbuf = zbuf;
  ctx->wrote_own = ctx->num_nodes > 1; /* alone, nothing comes in */
  ctx->dpfs.expect[DPFS_RECV_A] = r - 1;
  ctx->dpfs.expect[DPFS_RECV_B] = c - 1;
  ctx->dpfs.lasts[0] = ctx->dpfs.lasts[1] = 0;
  ctx->dpfs.rmid[0] = ctx->dpfs.rmid[1] = -1;
  ctx->dpfs_in_flight = 0;
  for (int k = 0; k < r; k++)
    if (k != i) pmb_reset(&ctx->dpfs_out_a[k].buf[ctx->dpfs_out_a[k].fill]);
  for (int k = 0; k < c; k++)
    if (k != jc) pmb_reset(&ctx->dpfs_out_b[k].buf[ctx->dpfs_out_b[k].fill]);
  if (r > 1) dpfs_post(ctx, DPFS_RECV_A);
  if (c > 1) dpfs_post(ctx, DPFS_RECV_B);

  /* first loop: render, forwarding remote fragments, checking for messages in between */
  const int auto_poll = ctx->opt.poll_every == COMPOSE_POLL_AUTO;
  const int64_t n = auto_poll ? ctx->dpfs.auto_every : ctx->opt.poll_every;
  double rendering = 0, empty_checks = 0;
  int64_t num_empty = 0;
  for (int64_t first = 0; first < num_items; first += n) {
    int64_t count = num_items - first < n ? num_items - first : n;
    if (ctx->cost_hook) ctx->cost_hook(ctx->cost_user, COMPOSE_COST_CHUNK_BEGIN);
    double began = dclock();
    render_chunk(user, first, count, zbuf);
    compose_charge(ctx); /* the chunk's rendering (and its packing) */
    const double rendered = dclock();
    rendering += rendered - began;
    if (ctx->cost_hook) ctx->cost_hook(ctx->cost_user, COMPOSE_COST_CHUNK_END);
    /* one msgdone per check, A and B in turn: a call that finds nothing costs a trip through
     * the message layer's progress engine */
    int kind = (int)(ctx->counters.polls++ & 1);
    if (ctx->dpfs.rmid[kind] < 0) kind ^= 1;
    int took = 0;
    while (ctx->dpfs.rmid[kind] >= 0 && msgdone(ctx->dpfs.rmid[kind])) {
      dpfs_take(ctx, kind);
      took = 1;
    }
    if (auto_poll && !took) { /* what a check that finds nothing costs, for the next frame's n */
      empty_checks += dclock() - rendered;
      num_empty++;
    }
  }
  compose_charge(ctx); /* the last polls */
  *render_seconds = rendering;
  if (auto_poll) ctx->dpfs.auto_every = compose_poll_auto_next(n, num_items, rendering, empty_checks, num_empty);

  /* flush the A-type buffers in the order of DPF's phase 1; second loop: until every last
   * A-type message is in (B-type ones that come meanwhile are taken too) */
  for (int j = 1; j < r; j++) dpfs_send(ctx, &ctx->dpfs_out_a[(i + j) % r], 0, 1);
  while (ctx->dpfs.rmid[DPFS_RECV_A] >= 0) {
    if (ctx->dpfs.rmid[DPFS_RECV_B] >= 0 && msgdone(ctx->dpfs.rmid[DPFS_RECV_B])) {
      dpfs_take(ctx, DPFS_RECV_B);
      continue;
    }
    msgwait(ctx->dpfs.rmid[DPFS_RECV_A]);
    dpfs_take(ctx, DPFS_RECV_A);
  }

  /* flush the B-type buffers in the order of phase 2; third loop: until every last B-type */
  for (int j = 1; j < c; j++) dpfs_send(ctx, &ctx->dpfs_out_b[(jc + j) % c], 1, 1);
  while (ctx->dpfs.rmid[DPFS_RECV_B] >= 0) {
    msgwait(ctx->dpfs.rmid[DPFS_RECV_B]);
    dpfs_take(ctx, DPFS_RECV_B);
  }

  for (int k = 0; k < r; k++)
    while (k != i && ctx->dpfs_out_a[k].in_flight > 0) dpfs_wait_oldest(ctx, &ctx->dpfs_out_a[k]);
  for (int k = 0; k < c; k++)
    while (k != jc && ctx->dpfs_out_b[k].in_flight > 0) dpfs_wait_oldest(ctx, &ctx->dpfs_out_b[k]);
  gsync(); /* §4.7's last line: "synchronize; make sure all processors finish this frame" */
}

int64_t compose_dpfs_clear_written(ComposeContext* ctx, pixel_t* zbuf) {
  const int me = ctx->my_node;
  const int64_t n = ctx->wrote_own ? compose_clear_runs(zbuf, region_node_runs(&ctx->map, me), ctx->map.node_sets[me].count) : 0;
  ctx->wrote_own = 0;
  return n;
}
