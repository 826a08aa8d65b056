/* compose_dpf.cpp: §4.5 direct pixel forwarding (DPF, sort-last-sparse) and §4.6 DPFL.
 *
 * DPF and DPFL share this mechanism and differ only in the region map: coherent portions for
 * DPF, scanlines interleaved among a column's nodes in phase 1 for DPFL (region_map.h).
 *
 * Phase 1 (y, within the column, r - 1 steps): in step j a node sends the active pixels of the
 * portion of the node j rows below (wrapping) straight to it and receives from the node j rows
 * above, so every step is a shift of the sub-ring and no two messages of a step share a link
 * (§4.5's contention-free order). Received pixels are Z-buffered into the local image at once
 * (the intermediate Z-buffering of Fig. 8), so phase 2 forwards each position once however many
 * nodes contributed to it. Phase 2 (x, within the row, c - 1 steps) does the same with the
 * final parts. Active pixels travel as 12-byte (position, pixel) entries in bounded messages
 * (pixel_queue.h), the last one flagged; a node keeps draining its incoming stream while it
 * waits for its own sends, so no send order can deadlock. */
#include "compose.h"
#include "msg_types.h"
#include "../nx_shim/nx.h"

struct DpfStream {
  ComposeContext* ctx;
  pixel_t* zbuf;
  long type;
  int phase;
  long src_node;
  long rmid;     /* posted receive, or -1 once the last message arrived */
  int rbuf;      /* which of ctx->msg_recv it is posted into */
  long smid[2];  /* isends in flight from ctx->msg_send[k] */
  int sbuf;      /* the buffer being filled */
  long dest_node;
};

static void dpf_post_receive(DpfStream* s) {
  PixelMsgBuffer* b = &s->ctx->msg_recv[s->rbuf];
  s->rmid = irecv(s->type, b->bytes, b->capacity);
}

/* Composes a completed receive and posts the next unless it was the last. */
static void dpf_take_message(DpfStream* s) {
  ComposeContext* ctx = s->ctx;
  PixelMsgBuffer* b = &ctx->msg_recv[s->rbuf];
  uint32_t n = pixel_msg_check(b->bytes, infocount(), ctx->screen_pixels, infonode(), s->type);
  int last = (pmb_header(b)->flags & PIXEL_MSG_LAST) != 0;
  s->rbuf ^= 1;
  if (last) s->rmid = -1;
  else dpf_post_receive(s); /* the next one may land while this one composes */
  ctx->counters.pixels_composed += pixel_msg_compose(s->zbuf, b->bytes);
  ctx->counters.bytes_unpacked += (int64_t)n * sizeof(QueuedPixel);
  ctx->counters.messages_received[s->phase]++;
}

static void dpf_poll_receive(DpfStream* s) {
  while (s->rmid >= 0 && msgdone(s->rmid)) dpf_take_message(s);
}

/* Waits for a send to complete while draining the incoming stream. */
static void dpf_wait_send(DpfStream* s, long* mid) {
  if (*mid < 0) return;
  while (!msgdone(*mid)) dpf_poll_receive(s);
  *mid = -1;
}

static void dpf_send_buffer(DpfStream* s, int last) {
  ComposeContext* ctx = s->ctx;
  PixelMsgBuffer* b = &ctx->msg_send[s->sbuf];
  if (last) pmb_header(b)->flags |= PIXEL_MSG_LAST;
  long bytes = pmb_message_bytes(b);
  s->smid[s->sbuf] = isend(s->type, b->bytes, bytes, s->dest_node, 0);
  ctx->counters.messages_sent[s->phase]++;
  ctx->counters.bytes_sent[s->phase] += bytes;
  ctx->counters.pixels_sent[s->phase] += pmb_header(b)->count;
  ctx->counters.bytes_packed += (int64_t)pmb_header(b)->count * sizeof(QueuedPixel);
  s->sbuf ^= 1;
  dpf_wait_send(s, &s->smid[s->sbuf]);
  pmb_reset(&ctx->msg_send[s->sbuf]);
  dpf_poll_receive(s);
}

/* One step: the active pixels of runs to dest, while composing what src sends. */
static void dpf_step(ComposeContext* ctx, pixel_t* zbuf, const PixelRun* runs, int32_t nruns,
                     long dest, long src, long type, int phase) {
  DpfStream s;
  s.ctx = ctx;
  s.zbuf = zbuf;
  s.type = type;
  s.phase = phase;
  s.src_node = src;
  s.dest_node = dest;
  s.rbuf = 0;
  s.sbuf = 0;
  s.smid[0] = s.smid[1] = -1;
  dpf_post_receive(&s);
  PixelMsgBuffer* b = &ctx->msg_send[0];
  pmb_reset(b);
  const uint32_t stamp = ctx->audit_epoch + (uint32_t)phase;
  for (int32_t k = 0; k < nruns; k++) {
    for (int32_t t = runs[k].begin; t < runs[k].end; t++) {
      pixel_t key = zbuf[t];
      if (key == PIXEL_EMPTY) continue;
      if (ctx->audit_stamp) {
        if (ctx->audit_stamp[t] == stamp) ctx->counters.duplicate_pixels[phase]++;
        ctx->audit_stamp[t] = stamp;
      }
      pmb_append(b, (uint32_t)t, key);
      if (pmb_full(b)) {
        dpf_send_buffer(&s, 0);
        b = &ctx->msg_send[s.sbuf];
      }
    }
  }
  dpf_send_buffer(&s, 1);
  while (s.rmid >= 0) {
    msgwait(s.rmid);
    dpf_take_message(&s);
  }
  dpf_wait_send(&s, &s.smid[0]);
  dpf_wait_send(&s, &s.smid[1]);
}

void compose_dpf(ComposeContext* ctx, pixel_t* zbuf) {
  const int r = ctx->opt.rows, c = ctx->opt.cols;
  const int i = ctx->my_row, jc = ctx->my_col;
  for (int j = 1; j < r; j++) {
    int dest_row = (i + j) % r, src_row = (i - j + r) % r;
    const RunSet* set = &ctx->map.row_sets[dest_row];
    dpf_step(ctx, zbuf, ctx->map.row_runs + set->first, set->count, (long)dest_row * c + jc,
             (long)src_row * c + jc, MSG_DPF_PHASE1 + j, 0);
  }
  for (int j = 1; j < c; j++) {
    int dest_col = (jc + j) % c, src_col = (jc - j + c) % c;
    const RunSet* set = &ctx->map.node_sets[i * c + dest_col];
    dpf_step(ctx, zbuf, ctx->map.node_runs + set->first, set->count, (long)i * c + dest_col,
             (long)i * c + src_col, MSG_DPF_PHASE2 + j, 1);
  }
}
