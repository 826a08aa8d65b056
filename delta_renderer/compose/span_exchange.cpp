/* span_exchange.cpp: one step of radix-k or 2-3 swap (span_exchange.h). */
#include "span_exchange.h"
#include "span_image.h"
#include "nx.h"

void span_exchange(ComposeContext* ctx, pixel_t* zbuf, long type, const SpanPiece* sends, int nsends,
                   const SpanPiece* recvs, int nrecvs) {
  ComposeCounters* c = &ctx->counters;
  /* the receives first, so the first two pieces land in place */
  long rmid[2] = {-1, -1};
  for (int k = 0; k < 2 && k < nrecvs; k++) rmid[k] = irecv(type, ctx->span_recv[k], (long)ctx->span_capacity);
  for (int m = 0; m < nrecvs; m++) ctx->span_slot[recvs[m].node] = m;
  for (int s = 0; s < nsends; s++) {
    int64_t active = 0;
    const int64_t bytes = span_pack(zbuf, sends[s].begin, sends[s].end, ctx->span_send, ctx->span_runs, &active);
    c->pixels_scanned += sends[s].end - sends[s].begin;
    c->bytes_packed += bytes;
    compose_charge(ctx); /* the packing, before the message leaves */
    csend(type, ctx->span_send, (long)bytes, sends[s].node, 0);
    c->messages_sent[0]++;
    c->bytes_sent[0] += bytes;
    c->pixels_sent[0] += active;
  }
  for (int m = 0; m < nrecvs; m++) {
    const int k = m & 1;
    msgwait(rmid[k]);
    const long bytes = infocount(), from = infonode();
    const int32_t slot = from >= 0 && from < ctx->num_nodes ? ctx->span_slot[from] : -1;
    if (slot < 0)
      compose_fatal(type, from, "no piece of this step comes from that node, or it sent one already");
    ctx->span_slot[from] = -1;
    const SpanPiece* p = &recvs[slot];
    const int64_t pixels = span_check(ctx->span_recv[k], bytes, p->begin, p->end, from, type);
    span_composite(zbuf, ctx->span_recv[k]);
    c->messages_received[0]++;
    c->pixels_composed += pixels;
    c->bytes_unpacked += bytes;
    compose_charge(ctx); /* this node's composition of that piece */
    rmid[k] = m + 2 < nrecvs ? irecv(type, ctx->span_recv[k], (long)ctx->span_capacity) : -1;
  }
}
