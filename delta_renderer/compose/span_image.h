/* span_image.h: a sub-image (or part of one) as the runs of its active pixels, the compressed
 * form that the modern schemes send (direct send, compose_direct.cpp; IceT compresses the same
 * way, as runs of active pixels). Written once here, so every scheme that sends spans packs,
 * checks and composites them alike.
 *
 * A message: SpanHeader, then `spans` runs (start pixel index, length), then the runs' pixel
 * keys in order, 8 bytes each: 8 + 8 * spans + 8 * pixels bytes. A run holds consecutive active
 * pixels of the index range packed (row * width + column, so a run may continue onto the next
 * row); an empty image is a header alone. */
#ifndef DELTA_SPAN_IMAGE_H
#define DELTA_SPAN_IMAGE_H

#include <stddef.h>
#include <stdint.h>

#include "pixel.h"

struct SpanHeader {
  uint32_t spans;
  uint32_t pixels;
};

struct SpanRun {
  uint32_t start;
  uint32_t length;
};

static_assert(sizeof(SpanHeader) == 8 && sizeof(SpanRun) == 8, "8-byte header and runs");

/* The largest message of an index range of `pixels` pixels: every other pixel active. */
static inline int64_t span_message_capacity(int64_t pixels) {
  return (int64_t)sizeof(SpanHeader) + (int64_t)sizeof(SpanRun) * (pixels / 2 + 1) + 8 * pixels;
}

/* Packs the active pixels of zbuf[begin, end) into msg (span_message_capacity(end - begin)
 * bytes). Returns the message's length in bytes; *active gets its pixels. */
int64_t span_pack(const pixel_t* zbuf, int64_t begin, int64_t end, unsigned char* msg, int64_t* active);

/* Checks a received message of `bytes` bytes from node against an image of screen_pixels: its
 * length, its runs inside [begin, end) in increasing order, their pixels adding up. Ends the job
 * through compose_fatal on any fault. Returns its pixel count. */
int64_t span_check(const unsigned char* msg, long bytes, int64_t begin, int64_t end, long node, long type);

/* Composites a checked message into zbuf (the unsigned minimum per pixel). Returns the pixels. */
int64_t span_composite(pixel_t* zbuf, const unsigned char* msg);

#endif
