/* pixel.h: the 8-byte pixel of §4.3 (float z + RGBA8), as one 64-bit key.
 *
 * The key holds the IEEE bits of the window depth z (in [0, 1)) in its high 32 bits and the
 * packed colour in its low 32 bits. For non-negative floats the bit pattern orders like the
 * value, so "the nearer pixel wins, ties go to the smaller packed colour" -- the
 * order-independent depth rule of DESIGN.md -- is simply the unsigned minimum of two keys.
 * Every Z-buffer write and every composition step uses pixel_min(), so any drawing order and
 * any composition order give the same bits.
 *
 * An empty pixel is PIXEL_EMPTY (all ones: above every valid key, since z < 1 is required of
 * every fragment); the background colour is put in only when an image is written out.
 */
#ifndef DELTA_PIXEL_H
#define DELTA_PIXEL_H

#include <stdint.h>
#include <string.h>

typedef uint64_t pixel_t;

#define PIXEL_EMPTY ((pixel_t)~(uint64_t)0)

static inline uint32_t pack_rgba8(uint32_t r, uint32_t g, uint32_t b, uint32_t a) {
  return r | (g << 8) | (b << 16) | (a << 24); /* bytes R,G,B,A in memory order (little-endian) */
}

static inline pixel_t pixel_make(float z, uint32_t rgba) {
  uint32_t zbits;
  memcpy(&zbits, &z, sizeof zbits);
  return ((pixel_t)zbits << 32) | rgba;
}

static inline float pixel_depth(pixel_t p) {
  uint32_t zbits = (uint32_t)(p >> 32);
  float z;
  memcpy(&z, &zbits, sizeof z);
  return z;
}

static inline uint32_t pixel_rgba(pixel_t p) { return (uint32_t)p; }

static inline pixel_t pixel_min(pixel_t a, pixel_t b) { return a < b ? a : b; }

#endif
