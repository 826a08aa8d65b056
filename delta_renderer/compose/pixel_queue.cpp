/* pixel_queue.cpp: fixed-capacity active-pixel messages (§4.5, §4.7). */
#include "pixel_queue.h"
#include "compose_fatal.h"
#include "sparse_buffer.h"
#include "nx.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int pmb_alloc_layout(PixelMsgBuffer* b, int32_t capacity_bytes, int layout) {
  memset(b, 0, sizeof *b);
  if (layout < 0 || layout >= PIXEL_WIRE_COUNT) return -1;
  const int32_t pb = pixel_wire_bytes(layout);
  if (capacity_bytes < (int32_t)sizeof(PixelMsgHeader) + pb) return -1;
  b->layout = layout;
  b->pixel_bytes = pb;
  b->max_count = (int32_t)((capacity_bytes - (int32_t)sizeof(PixelMsgHeader)) / pb);
  b->capacity = (int32_t)(sizeof(PixelMsgHeader) + (size_t)b->max_count * (size_t)pb);
  b->bytes = (unsigned char*)sparse_buffer_alloc((size_t)b->capacity);
  if (!b->bytes) return -1;
  pmb_reset(b);
  return 0;
}

void pmb_free(PixelMsgBuffer* b) {
  sparse_buffer_free(b->bytes, (size_t)b->capacity);
  memset(b, 0, sizeof *b);
}

uint32_t pixel_msg_count(const void* msg, long bytes, long node, long type) {
  PixelMsgHeader h;
  if (bytes < (long)sizeof h) compose_fatal(type, node, "%ld bytes, shorter than its header", bytes);
  memcpy(&h, msg, sizeof h);
  if (h.layout >= (uint32_t)PIXEL_WIRE_COUNT)
    compose_fatal(type, node, "names pixel layout %u; known are 0 to %d", h.layout, PIXEL_WIRE_COUNT - 1);
  if ((long)(sizeof h + (size_t)h.count * (size_t)pixel_wire_bytes((int)h.layout)) != bytes)
    compose_fatal(type, node, "%u pixels do not fill its %ld bytes", h.count, bytes);
  return h.count;
}

void pixel_msg_require_layout(const void* msg, long node, long type, int want_layout) {
  const int layout = pixel_msg_layout(msg);
  if (layout != want_layout)
    compose_fatal(type, node, "carries pixels with %s; this run composes %s", pixel_wire_name(layout),
                  pixel_wire_name(want_layout));
}

uint32_t pixel_msg_count_layout(const void* msg, long bytes, long node, long type, int want_layout) {
  const uint32_t count = pixel_msg_count(msg, bytes, node, type);
  pixel_msg_require_layout(msg, node, type, want_layout);
  return count;
}

/* The index of the first pixel off the screen, or count. */
PIXEL_WIRE_INLINE uint32_t first_off_screen(const unsigned char* p, uint32_t count, int layout, int64_t screen_pixels,
                                            uint32_t* pos) {
  const int pb = pixel_wire_bytes(layout);
  for (uint32_t k = 0; k < count; k++, p += pb) {
    pixel_wire_get(p, layout, pos);
    if ((int64_t)*pos >= screen_pixels) return k;
  }
  return count;
}

uint32_t pixel_msg_check(const void* msg, long bytes, int64_t screen_pixels, long node, long type) {
  const uint32_t count = pixel_msg_count(msg, bytes, node, type); /* header and length checked */
  const unsigned char* p = pixel_msg_pixels(msg);
  uint32_t pos = 0, k;
  switch (pixel_msg_layout(msg)) { /* one loop per layout */
    case PIXEL_WIRE_Q24: k = first_off_screen(p, count, PIXEL_WIRE_Q24, screen_pixels, &pos); break;
    case PIXEL_WIRE_Q16: k = first_off_screen(p, count, PIXEL_WIRE_Q16, screen_pixels, &pos); break;
    default: k = first_off_screen(p, count, PIXEL_WIRE_F32, screen_pixels, &pos); break;
  }
  if (k < count) compose_fatal(type, node, "pixel %u at index %u is off screen", k, pos);
  return count;
}

/* The composite loop of one layout; called with a constant layout, so each is its own loop
 * (the float32 one is the loop this file had before the compact layouts). */
PIXEL_WIRE_INLINE uint32_t compose_pixels(pixel_t* zbuf, const unsigned char* p, uint32_t count, int layout,
                                      int64_t screen_pixels) {
  const int pb = pixel_wire_bytes(layout);
  uint32_t bad = 0;
  for (uint32_t k = 0; k < count; k++, p += pb) {
    uint32_t pos;
    const pixel_t key = pixel_wire_get(p, layout, &pos);
    bad |= (uint32_t)((int64_t)pos >= screen_pixels);
    pos = (int64_t)pos < screen_pixels ? pos : 0; /* never write off the screen */
    zbuf[pos] = pixel_min(zbuf[pos], key);
  }
  return bad;
}

static uint32_t compose_message(pixel_t* zbuf, const void* msg, uint32_t count, int64_t screen_pixels) {
  const unsigned char* p = pixel_msg_pixels(msg);
  switch (pixel_msg_layout(msg)) {
    case PIXEL_WIRE_Q24: return compose_pixels(zbuf, p, count, PIXEL_WIRE_Q24, screen_pixels);
    case PIXEL_WIRE_Q16: return compose_pixels(zbuf, p, count, PIXEL_WIRE_Q16, screen_pixels);
    default: return compose_pixels(zbuf, p, count, PIXEL_WIRE_F32, screen_pixels);
  }
}

int64_t pixel_msg_compose(pixel_t* zbuf, const void* msg) {
  PixelMsgHeader h;
  memcpy(&h, msg, sizeof h);
  compose_message(zbuf, msg, h.count, INT64_MAX); /* a checked message: every position on screen */
  return h.count;
}

int64_t pixel_msg_compose_checked(pixel_t* zbuf, const void* msg, long bytes, int64_t screen_pixels,
                                  long node, long type) {
  const uint32_t count = pixel_msg_count(msg, bytes, node, type); /* header and length checked */
  if (compose_message(zbuf, msg, count, screen_pixels)) compose_fatal(type, node, "holds a pixel off the screen");
  return count;
}

void pixel_wire_inexact_fail(int layout, long type, long node) {
  compose_fatal(type, -1,
                "a pixel for node %ld has a depth or alpha that %s cannot carry: the renderer wrote no"
                " quantised depth (--depth 24 and 16 need the configurable renderer of delta_render)",
                node, pixel_wire_name(layout));
}

void portion_msg_check(long type, long bytes, long node, long want_bytes, long want_node) {
  if (bytes == want_bytes && node == want_node) return;
  if (want_bytes < 0)
    compose_fatal(type, node, "%ld bytes with a header no message of this step has (expected from node %ld)", bytes,
                  want_node);
  compose_fatal(type, node, "%ld bytes; expected %ld bytes from node %ld", bytes, want_bytes, want_node);
}

void pixel_msg_check_sender(long type, long node, long want_node) {
  if (node == want_node) return;
  compose_fatal(type, node, "this step's sender is node %ld", want_node);
}

int compose_leftover_check(int frame, char* err, size_t errlen) {
  if (!iprobe(-1)) return 0;
  snprintf(err, errlen, "node %ld: a stray message after frame %d: type %ld from node %ld, %ld bytes",
           (long)mynode(), frame, infotype(), infonode(), infocount());
  return -1;
}
