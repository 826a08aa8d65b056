/* span_image.cpp: active pixels as runs (span_image.h). */
#include "span_image.h"
#include "compose_fatal.h"
#include "depth_keys.h"

#include <string.h>

/* The header and the runs after the keys; returns the message's length. */
static int64_t span_finish(unsigned char* msg, const SpanRun* runs, uint32_t spans, int64_t pixels) {
  const SpanHeader h = {spans, (uint32_t)pixels};
  memcpy(msg, &h, sizeof h);
  memcpy(msg + sizeof h + 8 * (size_t)pixels, runs, sizeof(SpanRun) * spans);
  return (int64_t)sizeof h + 8 * pixels + (int64_t)sizeof(SpanRun) * spans;
}

int64_t span_pack(const pixel_t* zbuf, int64_t begin, int64_t end, unsigned char* msg, SpanRun* runs,
                  int64_t* active) {
  /* one pass: each run's keys copied as it is found, its place noted for the tail */
  unsigned char* keys = msg + sizeof(SpanHeader);
  uint32_t spans = 0;
  int64_t pixels = 0;
  int64_t t = begin;
  while (t < end) {
    while (t + 4 <= end && (zbuf[t] & zbuf[t + 1] & zbuf[t + 2] & zbuf[t + 3]) == PIXEL_EMPTY) t += 4;
    while (t < end && zbuf[t] == PIXEL_EMPTY) t++;
    if (t == end) break;
    const int64_t start = t;
    while (t < end && zbuf[t] != PIXEL_EMPTY) t++;
    memcpy(keys + 8 * (size_t)pixels, zbuf + start, 8 * (size_t)(t - start));
    runs[spans].start = (uint32_t)start;
    runs[spans].length = (uint32_t)(t - start);
    spans++;
    pixels += t - start;
  }
  *active = pixels;
  return span_finish(msg, runs, spans, pixels);
}

PIXEL_SCREEN_LOOP int64_t span_pack_buffers(const float* depth, const uint8_t* rgba, int64_t begin, int64_t end,
                                            unsigned char* msg, SpanRun* runs, int64_t* active, int64_t* bad) {
  /* Blocks with nothing drawn are skipped on one integer OR. A drawn block: its keys and a mask
   * of its drawn pixels in one pass that vectorises; then, whole, its 16 keys copied at once, or
   * else each key stored always and counted only if drawn (tiny scattered triangles mispredict
   * a branch); its runs open where the mask goes from 0 to 1. A run's length is known only at
   * its end, so each holds its first key's index until then. */
  unsigned char* keys = msg + sizeof(SpanHeader);
  int64_t n = 0, r = 0;
  uint32_t prev = 0, bad_seen = 0; /* prev: the last pixel before the block was drawn */
  for (int64_t t0 = begin; t0 < end; t0 += KEY_BLOCK) {
    const int len = end - t0 < KEY_BLOCK ? (int)(end - t0) : KEY_BLOCK;
    if (len == KEY_BLOCK && !block_drawn(depth + t0)) {
      prev = 0;
      continue;
    }
    pixel_t block[KEY_BLOCK];
    uint32_t bad_here;
    const uint32_t mask = len == KEY_BLOCK ? block_keys(depth, rgba, t0, KEY_BLOCK, block, &bad_here)
                                           : block_keys(depth, rgba, t0, len, block, &bad_here);
    bad_seen |= bad_here;
    uint32_t starts = mask & ~((mask << 1) | prev);
    const int64_t first = n;
    if (mask == 0xFFFFu) {
      memcpy(keys + 8 * (size_t)n, block, sizeof block);
      n += KEY_BLOCK;
    } else {
      for (int i = 0; i < len; i++) {
        memcpy(keys + 8 * (size_t)n, &block[i], 8);
        n += (mask >> i) & 1;
      }
    }
    for (; starts; starts &= starts - 1) {
      const int i = __builtin_ctz(starts);
      runs[r].start = (uint32_t)(t0 + i);
      runs[r].length = (uint32_t)(first + __builtin_popcount(mask & ((1u << i) - 1)));
      r++;
    }
    prev = (mask >> (len - 1)) & 1;
  }
  if (bad_seen && (*bad = depth_first_bad(depth, begin, end)) >= 0) return -1;
  for (int64_t k = 0; k < r; k++) runs[k].length = (uint32_t)((k + 1 < r ? runs[k + 1].length : n) - runs[k].length);
  *active = n;
  return span_finish(msg, runs, (uint32_t)r, n);
}

int64_t span_check(const unsigned char* msg, long bytes, int64_t begin, int64_t end, long node, long type) {
  SpanHeader h;
  if (bytes < (long)sizeof h) compose_fatal(type, node, "%ld bytes, shorter than a span header", bytes);
  memcpy(&h, msg, sizeof h);
  if ((int64_t)bytes != (int64_t)sizeof h + (int64_t)sizeof(SpanRun) * h.spans + 8 * (int64_t)h.pixels)
    compose_fatal(type, node, "%u spans of %u pixels do not fill its %ld bytes", h.spans, h.pixels, bytes);
  const SpanRun* runs = (const SpanRun*)(msg + sizeof h + 8 * (size_t)h.pixels); /* as span_parts places them */
  int64_t at = begin, pixels = 0;
  for (uint32_t k = 0; k < h.spans; k++) {
    SpanRun r;
    memcpy(&r, runs + k, sizeof r);
    if ((int64_t)r.start < at || r.length == 0 || (int64_t)r.start + r.length > end)
      compose_fatal(type, node, "span %u (%u pixels at %u) lies outside [%lld, %lld) or before the span before it",
                    k, r.length, r.start, (long long)at, (long long)end);
    at = (int64_t)r.start + r.length;
    pixels += r.length;
  }
  if (pixels != (int64_t)h.pixels) compose_fatal(type, node, "its spans hold %lld pixels; its header says %u",
                                                 (long long)pixels, h.pixels);
  return pixels;
}

int64_t span_composite(pixel_t* zbuf, const unsigned char* msg) {
  SpanHeader h;
  const unsigned char* keys;
  const SpanRun* runs = span_parts(msg, &h, &keys);
  for (uint32_t k = 0; k < h.spans; k++) {
    SpanRun r;
    memcpy(&r, runs + k, sizeof r);
    pixel_t* dst = zbuf + r.start;
    for (uint32_t i = 0; i < r.length; i++) {
      pixel_t key;
      memcpy(&key, keys + 8 * (size_t)i, 8);
      dst[i] = pixel_min(dst[i], key);
    }
    keys += 8 * (size_t)r.length;
  }
  return h.pixels;
}

/* Pixel t's minimum of this node's own key (from its buffers) and the received key at key_bytes. */
static inline pixel_t min_with_own(int64_t t, const float* depth, const uint8_t* rgba, const unsigned char* key_bytes) {
  uint32_t drawn, bad;
  const pixel_t own = key_at(depth, rgba, t, &bad, &drawn);
  pixel_t key;
  memcpy(&key, key_bytes, 8);
  return pixel_min(own, key);
}

/* One run of a message into zbuf. fresh (a constant where inlined): nothing has landed in the
 * run's pixels yet, so zbuf there is empty and is not read. */
static inline void buffers_run(pixel_t* zbuf, SpanRun r, const unsigned char* keys, const float* depth,
                               const uint8_t* rgba, const int fresh) {
  for (uint32_t i = 0; i < r.length; i++) {
    const int64_t t = (int64_t)r.start + i;
    const pixel_t now = min_with_own(t, depth, rgba, keys + 8 * (size_t)i);
    zbuf[t] = fresh ? now : pixel_min(now, zbuf[t]);
  }
}

int64_t span_composite_buffers(pixel_t* zbuf, const unsigned char* msg, const float* depth, const uint8_t* rgba,
                               int fresh) {
  SpanHeader h;
  const unsigned char* keys;
  const SpanRun* runs = span_parts(msg, &h, &keys);
  for (uint32_t k = 0; k < h.spans; k++) {
    SpanRun r;
    memcpy(&r, runs + k, sizeof r);
    if (fresh)
      buffers_run(zbuf, r, keys, depth, rgba, 1);
    else
      buffers_run(zbuf, r, keys, depth, rgba, 0);
    keys += 8 * (size_t)r.length;
  }
  return h.pixels;
}

/* One run of the last message into the picture, its place in zbuf emptied; fresh as for
 * buffers_run: zbuf neither read nor written. Four bytes a pixel go into the picture, the fourth
 * overwritten by the next pixel's; three for the run's last. */
static inline void final_run(pixel_t* zbuf, SpanRun r, const unsigned char* keys, const float* depth,
                             const uint8_t* rgba, uint32_t bg, uint8_t* picture, const int fresh) {
  uint32_t colour = 0;
  for (uint32_t i = 0; i < r.length; i++) {
    const int64_t t = (int64_t)r.start + i;
    pixel_t now = min_with_own(t, depth, rgba, keys + 8 * (size_t)i);
    if (!fresh) {
      now = pixel_min(now, zbuf[t]);
      zbuf[t] = PIXEL_EMPTY;
    }
    colour = now == PIXEL_EMPTY ? bg : (uint32_t)now;
    if (i + 1 < r.length) memcpy(picture + 3 * (size_t)t, &colour, 4);
  }
  memcpy(picture + 3 * ((size_t)r.start + r.length - 1), &colour, 3);
}

int64_t span_composite_final(pixel_t* zbuf, const unsigned char* msg, const float* depth, const uint8_t* rgba,
                             const uint8_t background[3], uint8_t* picture, int fresh) {
  SpanHeader h;
  const unsigned char* keys;
  const SpanRun* runs = span_parts(msg, &h, &keys);
  const uint32_t bg = rgb8_word(background);
  for (uint32_t k = 0; k < h.spans; k++) {
    SpanRun r;
    memcpy(&r, runs + k, sizeof r);
    if (fresh)
      final_run(zbuf, r, keys, depth, rgba, bg, picture, 1);
    else
      final_run(zbuf, r, keys, depth, rgba, bg, picture, 0);
    keys += 8 * (size_t)r.length;
  }
  return h.pixels;
}
