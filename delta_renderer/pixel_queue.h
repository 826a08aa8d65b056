/* pixel_queue.h: active-pixel queues of DPF (§4.5) and the A-/B-type buffers of DPFS (§4.7).
 *
 * An active pixel travels as its position and its 8-byte pixel (§4.5: x, y, colour, z), 12
 * bytes. A message is a header (how many pixels, flags) then the pixels; its buffer has a fixed
 * capacity set once, so no queue grows with the picture. PIXEL_MSG_LAST marks a sender's last
 * message of a phase to a receiver (§4.7's last-message flag).
 */
#ifndef DELTA_PIXEL_QUEUE_H
#define DELTA_PIXEL_QUEUE_H

#include <stdint.h>

#include "pixel.h"

#define PIXEL_MSG_LAST 1u

struct PixelMsgHeader {
  uint32_t count;
  uint32_t flags;
};

struct QueuedPixel {
  uint32_t pos;    /* pixel index */
  uint32_t z_bits; /* high half of the key */
  uint32_t rgba;   /* low half */
};

static_assert(sizeof(QueuedPixel) == 12, "an active pixel travels as 12 bytes");

struct PixelMsgBuffer {
  unsigned char* bytes; /* header then max_count QueuedPixels */
  int32_t capacity;     /* bytes */
  int32_t max_count;
};

/* 0, or -1 (capacity below one pixel, no memory). */
int pmb_alloc(PixelMsgBuffer* b, int32_t capacity_bytes);
void pmb_free(PixelMsgBuffer* b);

static inline PixelMsgHeader* pmb_header(PixelMsgBuffer* b) { return (PixelMsgHeader*)b->bytes; }
static inline QueuedPixel* pmb_pixels(PixelMsgBuffer* b) {
  return (QueuedPixel*)(b->bytes + sizeof(PixelMsgHeader));
}
static inline void pmb_reset(PixelMsgBuffer* b) {
  pmb_header(b)->count = 0;
  pmb_header(b)->flags = 0;
}
static inline int pmb_full(PixelMsgBuffer* b) { return pmb_header(b)->count >= (uint32_t)b->max_count; }
static inline long pmb_message_bytes(PixelMsgBuffer* b) {
  return (long)(sizeof(PixelMsgHeader) + pmb_header(b)->count * sizeof(QueuedPixel));
}
/* Appends; the caller sends the buffer when pmb_full. */
static inline void pmb_append(PixelMsgBuffer* b, uint32_t pos, pixel_t key) {
  QueuedPixel* q = pmb_pixels(b) + pmb_header(b)->count++;
  q->pos = pos;
  q->z_bits = (uint32_t)(key >> 32);
  q->rgba = (uint32_t)key;
}
static inline pixel_t queued_key(const QueuedPixel* q) {
  return ((pixel_t)q->z_bits << 32) | q->rgba;
}

/* Checks a received message (bytes long, from node) against the screen; on a malformed one
 * ends the job with a message. Returns its pixel count. */
uint32_t pixel_msg_check(const void* msg, long bytes, int64_t screen_pixels, long node, long type);

/* Depth-composite every pixel of a checked message into zbuf; returns pixels composed. */
int64_t pixel_msg_compose(pixel_t* zbuf, const void* msg);

#endif
