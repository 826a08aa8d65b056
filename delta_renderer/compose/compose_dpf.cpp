/* compose_dpf.cpp: §4.5 direct pixel forwarding (DPF, sort-last-sparse) and §4.6 DPFL.
 *
 * DPF and DPFL share this mechanism and differ only in the region map: coherent portions for
 * DPF, scanlines interleaved among a column's nodes in phase 1 for DPFL (region_map.h).
 *
 * Before composition each node puts its active pixels that it does not own into active-pixel
 * queues (pixel_queue.h): one per other row of its column (phase 1) and one per other node of
 * its row (phase 2). §5 counts this pre-processing in Rend. §4.5's renderer puts a pixel into
 * its owner's queue as it is rendered; here the rasteriser lists each pixel it draws first
 * (render.h's ZBuffer::active) and the queues are built from that list once the frame is drawn,
 * in O(active pixels) and in the order drawn (the composition is the unsigned minimum, so no
 * order changes a bit). An image that comes without a list (sub-images from files, a caller's
 * buffers) is scanned instead: every pixel this node does not own. So is the sort-last
 * renderer's with --dpf-queues scan (DPF_QUEUES_SCAN, compose.h), once the composition has begun,
 * in Comp (compose_frame.cpp).
 * What the composition writes into the local image is its final region and, in phase 1, the
 * positions of row neighbours' parts where nothing was drawn (listed as they fill), so a
 * tracked Z-buffer is cleared by those and the renderer's list (compose_dpf_clear_written).
 * Phase 1 (y, within the column, r - 1 steps): in step j a node sends its queue for the node j
 * rows below (wrapping) straight to it and receives from the node j rows above, so every step
 * is a shift of the sub-ring and no two messages of a step share a link (§4.5's contention-free
 * order). Received pixels are Z-buffered at once (the intermediate Z-buffering of Fig. 8); one
 * that lands on a position of a row neighbour's part where this node had nothing joins that
 * neighbour's phase-2 queue, so phase 2 forwards each position once, with the value Z-buffering
 * left there (the queue's values are read afresh from the Z-buffer when phase 2 starts).
 * Phase 2 (x, within the row, c - 1 steps) sends those queues the same way.
 * A queue goes as bounded messages, the last one flagged, in the run's pixel layout (pixel.h:
 * 12 bytes a pixel with the paper's float depth, 9 or 8 with a quantised one; pixel_queue.h). No wait can deadlock: NX completes a
 * send whether or not its receiver has posted a receive, as long as the receiver is inside an
 * NX call, and every wait here is one. */
#include "compose.h"
#include "compose_msg_types.h"
#include "depth_keys.h"
#include "nx.h"

#include <stdio.h>
#include <stdlib.h>

#define DPF_SENDS_IN_FLIGHT 8

struct DpfStream {
  ComposeContext* ctx;
  pixel_t* zbuf;
  long type;
  long src;    /* the one node that sends on type in this step */
  int phase;
  long rmid;   /* posted receive, or -1 once the last message arrived */
  int rbuf;    /* which of ctx->msg_recv it is posted into */
  long smid[DPF_SENDS_IN_FLIGHT];
  int sends;   /* isends started */
  int oldest;  /* isends completed */
};

static void dpf_post_receive(DpfStream* s) {
  PixelMsgBuffer* b = &s->ctx->msg_recv[s->rbuf];
  s->rmid = irecv(s->type, b->bytes, b->capacity);
}

/* Phase 1's receive: Z-buffer, and queue for phase 2 what lands fresh on a neighbour's part. */
PIXEL_WIRE_INLINE int64_t dpf_take_phase1_pixels(ComposeContext* ctx, pixel_t* zbuf, const unsigned char* p,
                                            uint32_t n, int layout, long node, long type) {
  const int pb = pixel_wire_bytes(layout);
  const int me = ctx->my_node;
  const int32_t* owner = ctx->map.owner;
  int64_t queued = 0;
  for (uint32_t k = 0; k < n; k++, p += pb) {
    uint32_t t;
    const pixel_t key = pixel_wire_get(p, layout, &t);
    if ((int64_t)t >= ctx->screen_pixels) compose_fatal(type, node, "holds a pixel off the screen");
    int o = owner[t];
    if (o != me) {
      if (ctx->node_row[o] != ctx->my_row)
        compose_fatal(type, node, "pixel %u is node %d's, in another mesh row: no phase-1 pixel of this node", t, o);
      if (zbuf[t] == PIXEL_EMPTY) {
        /* an empty key would leave the position empty, to be queued again past the queue's room */
        if (key == PIXEL_EMPTY) compose_fatal(type, node, "pixel %u is empty: no active pixel", t);
        pixel_queue_append(&ctx->queue_phase2[ctx->node_col[o]], t, key);
        ctx->dpf_fresh[ctx->dpf_fresh_count++] = t;
        queued++;
      }
    }
    zbuf[t] = pixel_min(zbuf[t], key);
  }
  return queued;
}

/* msg's header was checked by dpf_take_message: n pixels of the run's layout */
static int64_t dpf_take_phase1(ComposeContext* ctx, pixel_t* zbuf, const void* msg, uint32_t n, long node,
                               long type) {
  const unsigned char* p = pixel_msg_pixels(msg);
  const int layout = ctx->opt.pixel_layout;
  int64_t queued;
  switch (layout) { /* one loop per layout */
    case PIXEL_WIRE_Q24: queued = dpf_take_phase1_pixels(ctx, zbuf, p, n, PIXEL_WIRE_Q24, node, type); break;
    case PIXEL_WIRE_Q16: queued = dpf_take_phase1_pixels(ctx, zbuf, p, n, PIXEL_WIRE_Q16, node, type); break;
    default: queued = dpf_take_phase1_pixels(ctx, zbuf, p, n, PIXEL_WIRE_F32, node, type); break;
  }
  ctx->counters.bytes_packed += queued * (int64_t)pixel_wire_bytes(layout);
  if (layout != PIXEL_WIRE_F32) ctx->counters.pixels_converted += queued;
  return n;
}

static void dpf_take_message(DpfStream* s) {
  ComposeContext* ctx = s->ctx;
  PixelMsgBuffer* b = &ctx->msg_recv[s->rbuf];
  const long bytes = infocount(), node = infonode();
  pixel_msg_check_sender(s->type, node, s->src);
  const uint32_t count = pixel_msg_count_layout(b->bytes, bytes, node, s->type, ctx->opt.pixel_layout);
  int last = (pmb_header(b)->flags & PIXEL_MSG_LAST) != 0;
  s->rbuf ^= 1;
  if (last) s->rmid = -1;
  else dpf_post_receive(s); /* the next one may land while this one composes */
  int64_t n = s->phase == 0 ? dpf_take_phase1(ctx, s->zbuf, b->bytes, count, node, s->type)
                            : pixel_msg_compose_checked(s->zbuf, b->bytes, bytes, ctx->screen_pixels, node, s->type);
  ctx->counters.pixels_composed += n;
  ctx->counters.bytes_unpacked += n * (int64_t)pixel_wire_bytes(ctx->opt.pixel_layout);
  if (ctx->opt.pixel_layout != PIXEL_WIRE_F32) ctx->counters.pixels_converted += n;
  ctx->counters.messages_received[s->phase]++;
  compose_charge(ctx); /* the composition of this message */
}

static void dpf_poll_receive(DpfStream* s) {
  while (s->rmid >= 0 && msgdone(s->rmid)) dpf_take_message(s);
}

static void dpf_wait_oldest_send(DpfStream* s) {
  long* mid = &s->smid[s->oldest % DPF_SENDS_IN_FLIGHT];
  msgwait(*mid);
  *mid = -1;
  s->oldest++;
}

/* One step: queue q to dest, while composing what comes in on type. */
static void dpf_step(ComposeContext* ctx, pixel_t* zbuf, PixelQueue* q, long dest, long src, long type,
                     int phase) {
  DpfStream s;
  s.ctx = ctx;
  s.src = src;
  s.zbuf = zbuf;
  s.type = type;
  s.phase = phase;
  s.rbuf = 0;
  s.sends = s.oldest = 0;
  dpf_post_receive(&s);
  pixel_queue_close(q);
  pixel_wire_check_exact(q->inexact, q->layout, type, dest);
  for (int64_t at = 0; at < q->used; at = pixel_queue_next(q, at)) {
    PixelMsgHeader* h = pixel_queue_header(q, at);
    long bytes = pixel_queue_message_bytes(q, at);
    if (s.sends - s.oldest == DPF_SENDS_IN_FLIGHT) dpf_wait_oldest_send(&s);
    s.smid[s.sends++ % DPF_SENDS_IN_FLIGHT] = isend(type, h, bytes, dest, 0);
    ctx->counters.messages_sent[phase]++;
    ctx->counters.bytes_sent[phase] += bytes;
    ctx->counters.pixels_sent[phase] += h->count;
    dpf_poll_receive(&s);
  }
  while (s.rmid >= 0) {
    msgwait(s.rmid);
    dpf_take_message(&s);
  }
  while (s.oldest < s.sends) dpf_wait_oldest_send(&s);
}

/* Appends the active pixels of runs to q. */
static void dpf_queue_runs(ComposeContext* ctx, const pixel_t* zbuf, const PixelRun* runs, int32_t nruns,
                           PixelQueue* q, int phase) {
  const uint32_t stamp = ctx->audit_epoch;
  int64_t packed = 0;
  for (int32_t k = 0; k < nruns; k++) {
    ctx->counters.pixels_scanned += runs[k].end - runs[k].begin;
    for (int32_t t = runs[k].begin; t < runs[k].end; t++) {
      pixel_t key = zbuf[t];
      if (key == PIXEL_EMPTY) continue;
      if (ctx->audit_stamp && phase == 0) { /* phase 2's queues are audited when they go */
        if (ctx->audit_stamp[t] == stamp) ctx->counters.duplicate_pixels[phase]++;
        ctx->audit_stamp[t] = stamp;
      }
      pixel_queue_append(q, (uint32_t)t, key);
      packed++;
    }
  }
  ctx->counters.bytes_packed += packed * (int64_t)q->pixel_bytes;
  if (q->layout != PIXEL_WIRE_F32) ctx->counters.pixels_converted += packed;
}

/* Appends each listed active pixel to its owner's queue: phase 1's for another mesh row, phase
 * 2's for another node of this row, none for this node's own. The list is in index order and the
 * regions are runs, so the pixels go a run of one owner at a time. */
static void dpf_queue_listed(ComposeContext* ctx, const pixel_t* zbuf, const uint32_t* active, int64_t count) {
  const uint32_t stamp = ctx->audit_epoch;
  const int me = ctx->my_node, my_row = ctx->my_row;
  const int32_t* owner = ctx->map.owner;
  const uint32_t screen = (uint32_t)ctx->screen_pixels;
  int64_t packed = 0;
  for (int64_t k = 0; k < count;) {
    const uint32_t t = active[k];
    if (t >= screen) compose_fatal(-1, -1, "active pixel %u is off the %u-pixel screen", t, screen);
    const int o = owner[t];
    int64_t j = k + 1;
    for (; j < count && active[j] < screen; j++) {
      if (j + 16 < count) __builtin_prefetch(owner + active[j + 16]); /* the map is cold after rendering */
      if (owner[active[j]] != o) break;
    }
    if (o != me) {
      const int row = ctx->node_row[o];
      PixelQueue* q = row != my_row ? &ctx->queue_phase1[row] : &ctx->queue_phase2[ctx->node_col[o]];
      if (row != my_row && ctx->audit_stamp) /* phase 2's queues are audited when they go */
        for (int64_t i = k; i < j; i++) {
          if (ctx->audit_stamp[active[i]] == stamp) ctx->counters.duplicate_pixels[0]++;
          ctx->audit_stamp[active[i]] = stamp;
        }
      pixel_queue_append_listed(q, active + k, j - k, zbuf);
      packed += j - k;
    }
    k = j;
  }
  ctx->counters.pixels_queued += count;
  ctx->counters.bytes_packed += packed * (int64_t)pixel_wire_bytes(ctx->opt.pixel_layout);
  if (ctx->opt.pixel_layout != PIXEL_WIRE_F32) ctx->counters.pixels_converted += packed;
}

static void dpf_reset_queues(ComposeContext* ctx) {
  const int r = ctx->opt.rows, c = ctx->opt.cols, i = ctx->my_row, jc = ctx->my_col;
  ctx->dpf_fresh_count = 0;
  for (int k = 0; k < r; k++)
    if (k != i) pixel_queue_reset(&ctx->queue_phase1[k]);
  for (int j = 0; j < c; j++)
    if (j != jc) pixel_queue_reset(&ctx->queue_phase2[j]);
}

void compose_dpf_prepare(ComposeContext* ctx, const pixel_t* zbuf, const uint32_t* active, int64_t count) {
  const int r = ctx->opt.rows, c = ctx->opt.cols, i = ctx->my_row, jc = ctx->my_col;
  dpf_reset_queues(ctx);
  if (active) {
    dpf_queue_listed(ctx, zbuf, active, count);
    return;
  }
  for (int k = 0; k < r; k++)
    if (k != i) dpf_queue_runs(ctx, zbuf, region_row_runs(&ctx->map, k), ctx->map.row_sets[k].count, &ctx->queue_phase1[k], 0);
  for (int j = 0; j < c; j++) {
    if (j == jc) continue;
    const int node = i * c + j;
    dpf_queue_runs(ctx, zbuf, region_node_runs(&ctx->map, node), ctx->map.node_sets[node].count, &ctx->queue_phase2[j], 1);
  }
}

/* The drawn pixels of the buffers over runs[0, nruns) straight into q, a block of 16 at a time;
 * -1, or 0 when a depth was bad (the caller finds which). *packed counts the pixels queued. */
static inline __attribute__((always_inline)) int64_t dpf_queue_buffer_runs(const float* depth, const uint8_t* rgba,
                                                                           const PixelRun* runs, int32_t nruns,
                                                                           PixelQueue* q, int64_t* packed) {
  for (int32_t k = 0; k < nruns; k++) {
    const int64_t end = runs[k].end;
    for (int64_t t0 = runs[k].begin; t0 < end; t0 += KEY_BLOCK) {
      const int len = end - t0 >= KEY_BLOCK ? (int)KEY_BLOCK : (int)(end - t0);
      if (len == KEY_BLOCK && !block_drawn(depth + t0)) continue;
      pixel_t block[KEY_BLOCK];
      uint32_t bad;
      const uint32_t mask = len == KEY_BLOCK ? block_keys(depth, rgba, t0, KEY_BLOCK, block, &bad)
                                             : block_keys(depth, rgba, t0, len, block, &bad);
      if (bad) return 0;
      *packed += pixel_queue_append_block(q, (uint32_t)t0, len, block, mask);
    }
  }
  return -1;
}

PIXEL_SCREEN_LOOP int64_t compose_dpf_prepare_buffers(ComposeContext* ctx, const float* depth, const uint8_t* rgba,
                                                      pixel_t* zbuf, uint32_t* active, int64_t* count) {
  const int me = ctx->my_node, my_row = ctx->my_row, one_row = ctx->opt.rows == 1;
  /* on one mesh row with others, nothing but this node's own pixels becomes a key, and its region
   * is cleared whole after composing (compose_dpf_clear_written): they need no list */
  const int own_unlisted = one_row && ctx->num_nodes > 1;
  const PixelRun* own_runs = region_node_runs(&ctx->map, me);
  const int32_t own_nruns = ctx->map.node_sets[me].count;
  dpf_reset_queues(ctx);
  *count = 0;
  int64_t bad = -1, packed = 0;
  for (int n = 0; n < ctx->num_nodes && bad < 0; n++) {
    const PixelRun* runs = region_node_runs(&ctx->map, n);
    const int32_t nruns = ctx->map.node_sets[n].count;
    const int row = ctx->node_row[n];
    if (n != me && (row != my_row || one_row)) {
      PixelQueue* q = row != my_row ? &ctx->queue_phase1[row] : &ctx->queue_phase2[ctx->node_col[n]];
      bad = dpf_queue_buffer_runs(depth, rgba, runs, nruns, q, &packed);
    } else if (n == me && own_unlisted) {
      bad = compose_keys_runs(depth, rgba, runs, nruns, zbuf);
    } else {
      bad = compose_keys_listed_runs(depth, rgba, runs, nruns, zbuf, active, count);
    }
  }
  if (bad >= 0) { /* the image takes part as nothing drawn */
    dpf_reset_queues(ctx);
    for (int64_t k = 0; k < *count; k++) zbuf[active[k]] = PIXEL_EMPTY;
    if (own_unlisted) compose_clear_runs(zbuf, own_runs, own_nruns);
    *count = 0;
    return depth_first_bad(depth, 0, ctx->screen_pixels);
  }
  ctx->counters.pixels_queued += packed;
  ctx->counters.bytes_packed += packed * (int64_t)pixel_wire_bytes(ctx->opt.pixel_layout);
  if (ctx->opt.pixel_layout != PIXEL_WIRE_F32) ctx->counters.pixels_converted += packed;
  if (!one_row) dpf_queue_listed(ctx, zbuf, active, *count); /* the row neighbours' from the list */
  return -1;
}

int64_t compose_dpf_clear_written(ComposeContext* ctx, pixel_t* zbuf) {
  int64_t n = 0;
  if (ctx->wrote_own) n += compose_clear_runs(zbuf, region_node_runs(&ctx->map, ctx->my_node), ctx->map.node_sets[ctx->my_node].count);
  for (int64_t k = 0; k < ctx->dpf_fresh_count; k++) zbuf[ctx->dpf_fresh[k]] = PIXEL_EMPTY;
  n += ctx->dpf_fresh_count;
  ctx->wrote_own = 0;
  ctx->dpf_fresh_count = 0;
  return n;
}

/* The phase-2 queue's values as intermediate Z-buffering left them. */
PIXEL_WIRE_INLINE uint32_t dpf_refresh_pixels(const pixel_t* zbuf, unsigned char* p, uint32_t n, int layout) {
  const int pb = pixel_wire_bytes(layout);
  uint32_t inexact = 0;
  for (uint32_t k = 0; k < n; k++, p += pb) {
    uint32_t pos;
    pixel_wire_get(p, layout, &pos);
    inexact |= pixel_wire_put(p, layout, pos, zbuf[pos]);
  }
  return inexact;
}

static void dpf_refresh(ComposeContext* ctx, const pixel_t* zbuf, PixelQueue* q) {
  const uint32_t stamp = ctx->audit_epoch + 1;
  for (int64_t at = 0; at < q->used; at = pixel_queue_next(q, at)) {
    PixelMsgHeader* h = pixel_queue_header(q, at);
    unsigned char* p = q->bytes + at + sizeof(PixelMsgHeader);
    switch (q->layout) { /* one loop per layout */
      case PIXEL_WIRE_Q24: q->inexact |= dpf_refresh_pixels(zbuf, p, h->count, PIXEL_WIRE_Q24); break;
      case PIXEL_WIRE_Q16: q->inexact |= dpf_refresh_pixels(zbuf, p, h->count, PIXEL_WIRE_Q16); break;
      default: dpf_refresh_pixels(zbuf, p, h->count, PIXEL_WIRE_F32); break;
    }
    if (ctx->audit_stamp)
      for (uint32_t k = 0; k < h->count; k++) {
        uint32_t pos;
        pixel_wire_get(p + (size_t)k * q->pixel_bytes, q->layout, &pos);
        if (ctx->audit_stamp[pos] == stamp) ctx->counters.duplicate_pixels[1]++;
        ctx->audit_stamp[pos] = stamp;
      }
    ctx->counters.bytes_packed += (int64_t)h->count * (int64_t)pixel_wire_key_bytes(q->layout);
    if (q->layout != PIXEL_WIRE_F32) ctx->counters.pixels_converted += h->count;
  }
}

void compose_dpf(ComposeContext* ctx, pixel_t* zbuf) {
  const int r = ctx->opt.rows, c = ctx->opt.cols;
  const int i = ctx->my_row, jc = ctx->my_col;
  ctx->wrote_own = ctx->num_nodes > 1; /* alone, nothing comes in */
  for (int j = 1; j < r; j++) {
    int dest_row = (i + j) % r;
    dpf_step(ctx, zbuf, &ctx->queue_phase1[dest_row], (long)dest_row * c + jc, (long)((i - j + r) % r) * c + jc,
             MSG_DPF_PHASE1 + j, 0);
  }
  /* without a phase 1 (one mesh row) nothing changed the queued values since they were read */
  if (r > 1 || ctx->audit_stamp) /* (the audit of phase 2 is made there) */
    for (int j = 1; j < c; j++) dpf_refresh(ctx, zbuf, &ctx->queue_phase2[(jc + j) % c]);
  compose_charge(ctx);
  for (int j = 1; j < c; j++) {
    int dest_col = (jc + j) % c;
    dpf_step(ctx, zbuf, &ctx->queue_phase2[dest_col], (long)i * c + dest_col, (long)i * c + (jc - j + c) % c,
             MSG_DPF_PHASE2 + j, 1);
  }
}
