/* compose_direct.cpp: direct send to the display node, as IceT's DIRECT strategy composes a
 * single tile (K. Moreland et al., "An Image Compositing Solution at Scale", SC 2011; IceT's
 * documentation of ICET_STRATEGY_DIRECT). Not a scheme of the paper: beside its seven, to compare.
 *
 * Every node but 0 sends its whole sub-image once, compressed to the runs of its active pixels
 * (span_image.h), straight to node 0, which composites each as it arrives into its own image.
 * Node 0's final region is the whole screen (REGION_DISPLAY), so there is nothing to gather
 * afterwards. One message per node: the fewest there can be, but node 0 takes all N - 1, so it
 * suits few nodes and sparse images. */
#include "compose.h"
#include "compose_msg_types.h"
#include "nx.h"
#include "span_image.h"

void compose_direct(ComposeContext* ctx, pixel_t* zbuf) {
  ComposeCounters* c = &ctx->counters;
  const int64_t z = ctx->screen_pixels;
  if (ctx->my_node != 0) {
    int64_t active = 0;
    const int64_t bytes = span_pack(zbuf, 0, z, ctx->span_send, &active);
    c->pixels_scanned += z;
    c->bytes_packed += bytes;
    compose_charge(ctx); /* the packing, before the message leaves */
    csend(MSG_DIRECT, ctx->span_send, (long)bytes, 0, 0);
    c->messages_sent[0]++;
    c->bytes_sent[0] += bytes;
    c->pixels_sent[0] += active;
    return;
  }
  /* node 0: two receives posted, taken in arrival order, each composited while the other fills */
  const int others = ctx->num_nodes - 1;
  long rmid[2] = {-1, -1};
  for (int k = 0; k < 2 && k < others; k++) rmid[k] = irecv(MSG_DIRECT, ctx->span_recv[k], (long)ctx->span_capacity);
  for (int m = 0; m < others; m++) {
    const int k = m & 1;
    msgwait(rmid[k]);
    const long bytes = infocount(), from = infonode();
    const int64_t pixels = span_check(ctx->span_recv[k], bytes, 0, z, from, MSG_DIRECT);
    span_composite(zbuf, ctx->span_recv[k]);
    c->messages_received[0]++;
    c->pixels_composed += pixels;
    c->bytes_unpacked += bytes;
    compose_charge(ctx); /* this node's composition of that message */
    rmid[k] = m + 2 < others ? irecv(MSG_DIRECT, ctx->span_recv[k], (long)ctx->span_capacity) : -1;
  }
}
