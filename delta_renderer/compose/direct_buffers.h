/* direct_buffers.h: direct send (compose_direct.cpp, IceT's DIRECT) straight from a renderer's
 * depth and RGBA buffers: the compositor library's way for `direct` (delta_compose.h), which
 * makes no key image of any sub-image.
 *
 * A node other than 0 packs its drawn pixels as runs from its buffers (span_pack_buffers) and
 * sends them to node 0 once. Node 0 paints its own image into the picture as it checks it,
 * composites each message but the last against its own buffers into a key image that is empty
 * outside the pixels the messages reach (span_composite_buffers), the last one straight into the
 * picture (span_composite_final), then writes the colours of the pixels still held into the
 * picture and empties them again. Every pixel is the minimum of the same keys as on the key
 * images, so the picture is the same bits as every other scheme's. */
#ifndef DELTA_DIRECT_BUFFERS_H
#define DELTA_DIRECT_BUFFERS_H

#include "compose.h"

/* SpanHeader.spans of the message a node whose image is bad sends instead of its image. */
#define DIRECT_REFUSED 0xFFFFFFFFu

/* Local, the first step: the image checked and packed into ctx->span_send (not node 0; *bytes
 * gets the message's length; a bad image packs a header of DIRECT_REFUSED instead) or painted
 * into picture (node 0: width * height * 3 bytes, the background where it drew nothing).
 * Returns -1, or the first pixel whose depth is bad. */
int64_t direct_buffers_prepare(ComposeContext* ctx, const float* depth, const uint8_t* rgba,
                               const uint8_t background[3], uint8_t* picture, int64_t* bytes);

/* Collective, right after the first step (no agreement between: a bad image is known at the end,
 * compose.h's callers agree then): the message to node 0 (the others), or every other node's
 * message taken (node 0), and, if its own image was good, composited: all but the last into
 * zbuf, their runs held in ctx (direct_held), the last straight into the picture
 * (span_composite_final). A refused image is taken and skipped. */
void direct_buffers_exchange(ComposeContext* ctx, int64_t bytes, pixel_t* zbuf, const float* depth,
                             const uint8_t* rgba, const uint8_t background[3], uint8_t* picture, int own_good);

/* Node 0's own image into the picture (width * height * 3 bytes): a block with nothing drawn is
 * 16 background pixels, the others a colour or the background by a mask, four pixels to three
 * words. Returns -1, or the first pixel whose depth is bad. */
int64_t direct_paint_picture(const float* depth, const uint8_t* rgba, int64_t pixels, const uint8_t background[3],
                             uint8_t* picture);

/* Node 0, the last step: the colours of the held runs' pixels that the last message did not
 * reach into the picture, and zbuf empty again. */
void direct_buffers_finish(ComposeContext* ctx, pixel_t* zbuf, uint8_t* picture);

#endif
