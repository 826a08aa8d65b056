/* span_exchange.h: one step of the modern schemes: direct send's only one (compose_direct.cpp),
 * radix-k's round (compose_radixk.cpp), 2-3 swap's stage (compose_swap23.cpp): this node sends
 * pieces of its image, each an index range, to some nodes, and takes one piece from each of a
 * known set of nodes, every piece as the runs of its active pixels (span_image.h).
 *
 * Both sides derive the same list from the same options (setup is local), so a receiver knows
 * which nodes send to it in the step and which range each one's piece covers; a message from
 * another node, a second one from the same node, or a piece outside its range ends the job
 * through compose_fatal. Pieces of an empty index range are not sent (both sides skip them). */
#ifndef DELTA_SPAN_EXCHANGE_H
#define DELTA_SPAN_EXCHANGE_H

#include "compose.h"

/* The step's lists live in the context (ctx->span_pieces, 2 * num_nodes of them): sends first,
 * then receives. */
static inline SpanPiece* span_step_sends(ComposeContext* ctx) { return ctx->span_pieces; }
static inline SpanPiece* span_step_recvs(ComposeContext* ctx) { return ctx->span_pieces + ctx->num_nodes; }

/* Sends sends[0, nsends) (zbuf[begin, end) to node, each packed then sent: csend returns at
 * once), then composites the nrecvs pieces of recvs as they arrive, two receives posted. All on
 * message type `type`, counted in phase 0 of the counters. */
void span_exchange(ComposeContext* ctx, pixel_t* zbuf, long type, const SpanPiece* sends, int nsends,
                   const SpanPiece* recvs, int nrecvs);

#endif
