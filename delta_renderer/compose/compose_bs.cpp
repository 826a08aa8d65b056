/* compose_bs.cpp: §4.1 composition by binary swap (BS, sort-last-full).
 *
 * log2 N stages; in stage s a node and its partner (node XOR 2^s) share the same current range
 * of pixel indices, each sends the half it gives up (all of it: sort-last-full) and composes the
 * half it keeps. The ranges are region_map.h's REGION_HALVING, so node n ends with its 1/N.
 * Stage 0 pairs nodes of a row (x) first, as Fig. 3 does.
 * The swap goes one direction at a time in the paper's renderer (BS_EXCHANGE_ORDERED, compose.h,
 * delta_sortlast's default): the lower node's half travels, then the higher node's, so a stage
 * costs two messages' time, which is what §4.3's Table 1 measured against PP.
 * BS_EXCHANGE_BOTH (the compositor's default) has both halves in flight at once. */
#include "compose.h"
#include "compose_msg_types.h"
#include "nx.h"

void compose_bs(ComposeContext* ctx, pixel_t* zbuf) {
  const int me = ctx->my_node;
  int64_t lo = 0, hi = ctx->screen_pixels;
  int stage = 0;
  for (int bit = 1; bit < ctx->num_nodes; bit <<= 1, stage++) {
    const int partner = me ^ bit;
    const int64_t mid = lo + (hi - lo) / 2;
    int64_t keep_lo = lo, keep_hi = mid, send_lo = mid, send_hi = hi;
    if (me & bit) {
      keep_lo = mid; keep_hi = hi; send_lo = lo; send_hi = mid;
    }
    const long type = MSG_BS_STAGE + stage;
    const int64_t keep_n = keep_hi - keep_lo, send_n = send_hi - send_lo;
    const long keep_bytes = (long)(keep_n * sizeof(pixel_t)), send_bytes = (long)(send_n * sizeof(pixel_t));
    long smid = -1;
    if (ctx->opt.bs_exchange == BS_EXCHANGE_BOTH) {
      long rmid = irecv(type, ctx->recv_pixels, keep_bytes);
      smid = isend(type, zbuf + send_lo, send_bytes, partner, 0);
      msgwait(rmid);
      portion_msg_check(type, infocount(), infonode(), keep_bytes, partner);
    } else if (me < partner) {
      csend(type, zbuf + send_lo, send_bytes, partner, 0);
      crecv(type, ctx->recv_pixels, keep_bytes);
      portion_msg_check(type, infocount(), infonode(), keep_bytes, partner);
    } else {
      crecv(type, ctx->recv_pixels, keep_bytes);
      portion_msg_check(type, infocount(), infonode(), keep_bytes, partner);
      csend(type, zbuf + send_lo, send_bytes, partner, 0);
    }
    pixel_t* dst = zbuf + keep_lo;
    const pixel_t* in = ctx->recv_pixels;
    for (int64_t t = 0; t < keep_n; t++) dst[t] = pixel_min(dst[t], in[t]);
    ComposeCounters* c = &ctx->counters;
    c->messages_sent[0]++;
    c->bytes_sent[0] += send_n * (int64_t)sizeof(pixel_t);
    c->pixels_sent[0] += send_n;
    c->messages_received[0]++;
    c->pixels_composed += keep_n;
    c->bytes_unpacked += keep_n * (int64_t)sizeof(pixel_t);
    compose_charge(ctx); /* the composition before the next stage's send */
    if (smid >= 0) msgwait(smid);
    lo = keep_lo;
    hi = keep_hi;
  }
}
