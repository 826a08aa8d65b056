/* span_image.h: a sub-image (or part of one) as the runs of its active pixels, the compressed
 * form that the modern schemes send (direct send, compose_direct.cpp; IceT compresses the same
 * way, as runs of active pixels). Written once here, so every scheme that sends spans packs,
 * checks and composites them alike.
 *
 * A message: SpanHeader, then the runs' pixel keys in order, 8 bytes each, then `spans` runs
 * (start pixel index, length): 8 + 8 * pixels + 8 * spans bytes, so a packer writes the keys as
 * it finds them and appends the runs. A run holds consecutive active pixels of the index range
 * packed (row * width + column, so a run may continue onto the next row); an empty image is a
 * header alone. */
#ifndef DELTA_SPAN_IMAGE_H
#define DELTA_SPAN_IMAGE_H

#include <stddef.h>
#include <stdint.h>
#include <string.h>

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
 * bytes), its runs gathered in runs (room for (end - begin) / 2 + 1) first. Returns the
 * message's length in bytes; *active gets its pixels. */
int64_t span_pack(const pixel_t* zbuf, int64_t begin, int64_t end, unsigned char* msg, SpanRun* runs,
                  int64_t* active);

/* The same message straight from a renderer's buffers (depth_keys.h: drawn where the depth is not
 * 1.0), without a key image: what the compositor's direct send packs. Returns the length, or -1
 * with *bad the first pixel whose depth is bad (then msg holds nothing usable). */
int64_t span_pack_buffers(const float* depth, const uint8_t* rgba, int64_t begin, int64_t end, unsigned char* msg,
                          SpanRun* runs, int64_t* active, int64_t* bad);

/* Checks a received message of `bytes` bytes from node against an image of screen_pixels: its
 * length, its runs inside [begin, end) in increasing order, their pixels adding up. Ends the job
 * through compose_fatal on any fault. Returns its pixel count. */
int64_t span_check(const unsigned char* msg, long bytes, int64_t begin, int64_t end, long node, long type);

/* Composites a checked message into zbuf (the unsigned minimum per pixel). Returns the pixels. */
int64_t span_composite(pixel_t* zbuf, const unsigned char* msg);

/* Composites a checked message into zbuf, an image kept empty but where earlier messages of this
 * picture landed, with this node's own image still in its buffers (depth, rgba): each pixel takes
 * the minimum of the three. The message's runs say where it wrote. fresh: no earlier message
 * landed in its rows, so zbuf there is empty and is not read (a dense band's 8 bytes a pixel).
 * Returns the pixels. */
int64_t span_composite_buffers(pixel_t* zbuf, const unsigned char* msg, const float* depth, const uint8_t* rgba,
                               int fresh);

/* A message's parts as the layout above places them: *h its header, *keys its first key; returns
 * its runs (h->spans of them; for a checked message, or one whose header fits its length). */
static inline const SpanRun* span_parts(const unsigned char* msg, SpanHeader* h, const unsigned char** keys) {
  memcpy(h, msg, sizeof *h);
  *keys = msg + sizeof *h;
  return (const SpanRun*)(*keys + 8 * (size_t)h->pixels);
}

/* The runs of a checked message, and how many. */
static inline const SpanRun* span_runs_of(const unsigned char* msg, uint32_t* spans) {
  SpanHeader h;
  const unsigned char* keys;
  const SpanRun* runs = span_parts(msg, &h, &keys);
  *spans = h.spans;
  return runs;
}
/* The same for the picture's last message: each of its pixels' colour goes straight into the
 * picture (3 bytes a pixel; background where still empty) and its place in zbuf is emptied, so
 * only the pixels of earlier messages it does not reach are left for the caller to resolve
 * (those still holding a key). fresh: no earlier message landed in its rows (every message on 2
 * nodes), so zbuf is neither read nor written. Returns the pixels. */
int64_t span_composite_final(pixel_t* zbuf, const unsigned char* msg, const float* depth, const uint8_t* rgba,
                             const uint8_t background[3], uint8_t* picture, int fresh);

#endif
