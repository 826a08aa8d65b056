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
#include "span_exchange.h"

void compose_direct(ComposeContext* ctx, pixel_t* zbuf) {
  /* one step: every other node sends its whole screen to node 0, node 0 takes one from each */
  SpanPiece* sends = span_step_sends(ctx);
  SpanPiece* recvs = span_step_recvs(ctx);
  int nsends = 0, nrecvs = 0;
  if (ctx->my_node != 0) {
    sends[nsends++] = {0, 0, ctx->screen_pixels};
  } else {
    for (int n = 1; n < ctx->num_nodes; n++) recvs[nrecvs++] = {n, 0, ctx->screen_pixels};
  }
  span_exchange(ctx, zbuf, MSG_DIRECT, sends, nsends, recvs, nrecvs);
}
