/* depth_keys.h: a renderer's depth and RGBA buffers read as pixel keys (pixel.h), shared by the
 * conversions of compose.cpp and the packing of span_image.cpp, so every reader tests "drawn"
 * and "bad" alike. A depth of exactly 1.0 means nothing was drawn there; a depth outside [0, 1]
 * (NaN too) is bad; -0 counts as +0, since the key orders by the bits. */
#ifndef DELTA_DEPTH_KEYS_H
#define DELTA_DEPTH_KEYS_H

#include <stdint.h>
#include <string.h>

#include "pixel.h"

#define DEPTH_ONE_BITS 0x3f800000u /* 1.0f */
enum { KEY_BLOCK = 16 };

/* 1 unless every depth of depth[0, KEY_BLOCK) is exactly 1.0 (nothing drawn): an integer OR over
 * the bits, which vectorises at -O2 (the float tests, NaN-aware, do not). */
static inline uint32_t block_drawn(const float* depth) {
  uint32_t other = 0;
  for (int i = 0; i < KEY_BLOCK; i++) {
    uint32_t b;
    memcpy(&b, depth + i, 4);
    other |= b ^ DEPTH_ONE_BITS;
  }
  return other != 0;
}

/* The depth's bits as the key holds them: -0 made +0 (the key orders by the bits). Integer work
 * only, so the loops that call it vectorise. */
static inline uint32_t depth_key_bits(const float* depth, int64_t t) {
  uint32_t zbits;
  memcpy(&zbits, depth + t, 4);
  return zbits == 0x80000000u ? 0u : zbits;
}

/* 1 where depth bits (depth_key_bits) are bad: outside [0, 1], NaN included. As unsigned
 * integers every negative number, NaN and infinity lies above 1.0's bits, and [0, 1] below. */
static inline uint32_t depth_bits_bad(uint32_t zbits) { return zbits > DEPTH_ONE_BITS; }

/* Pixel t's key, or PIXEL_EMPTY where nothing was drawn, by a mask (a select here becomes a
 * branch that scattered tiny triangles mispredict); *bad gets 1 where its depth is bad, *drawn
 * 1 where its depth is not 1.0. */
static inline pixel_t key_at(const float* depth, const uint8_t* rgba, int64_t t, uint32_t* bad, uint32_t* drawn) {
  const uint32_t zbits = depth_key_bits(depth, t);
  uint32_t c;
  memcpy(&c, rgba + 4 * t, 4);
  *drawn = zbits != DEPTH_ONE_BITS;
  *bad = depth_bits_bad(zbits);
  return (((pixel_t)zbits << 32) | c) | ((pixel_t)*drawn - 1); /* all ones (PIXEL_EMPTY) if not drawn */
}

/* The keys of pixels [t0, t0 + len) (len at most KEY_BLOCK; called with KEY_BLOCK itself, the
 * loop vectorises) into block; returns the mask of the drawn ones (bit i: pixel t0 + i), *bad
 * gets 1 if any depth is bad. */
static inline uint32_t block_keys(const float* depth, const uint8_t* rgba, int64_t t0, int len, pixel_t* block,
                                  uint32_t* bad) {
  uint32_t mask = 0, bad_any = 0;
  for (int i = 0; i < len; i++) {
    uint32_t drawn, bad_here;
    block[i] = key_at(depth, rgba, t0 + i, &bad_here, &drawn);
    mask |= drawn << i;
    bad_any |= bad_here;
  }
  *bad = bad_any;
  return mask;
}

/* 1 where a depth is bad: outside [0, 1], NaN included. */
static inline uint32_t depth_bad(float z) { return (uint32_t)!(z >= 0.0f && z <= 1.0f); }

/* The first bad depth of depth[begin, end), or -1: the slow search the block loops make only
 * once they have seen a bad depth somewhere. */
static inline int64_t depth_first_bad(const float* depth, int64_t begin, int64_t end) {
  for (int64_t t = begin; t < end; t++)
    if (depth_bad(depth[t])) return t;
  return -1;
}

#endif
