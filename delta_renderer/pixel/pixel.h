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

/* The per-pixel loops over a whole screen: a clone for AVX2 beside the baseline, chosen when the
 * program loads (GCC's target_clones), so one binary runs everywhere and vectorises where it can.
 * The results are the same bits either way: integer work and IEEE comparisons only. */
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && !defined(__SANITIZE_ADDRESS__)
#define PIXEL_SCREEN_LOOP __attribute__((target_clones("avx2", "default")))
#else
#define PIXEL_SCREEN_LOOP
#endif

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

/* A 3-byte colour as the low three bytes of a packed colour. */
static inline uint32_t rgb8_word(const uint8_t colour[3]) {
  return (uint32_t)colour[0] | (uint32_t)colour[1] << 8 | (uint32_t)colour[2] << 16;
}

/* 16 pixels of one 3-byte colour (48 bytes): what a run of empty pixels becomes, a copy at a time. */
static inline void rgb8_fill16(uint8_t out[48], const uint8_t colour[3]) {
  for (int j = 0; j < 16; j++) memcpy(out + 3 * j, colour, 3);
}

/* Four packed colours' low three bytes (R, G, B) as 12 bytes of a picture: three 32-bit stores,
 * so loops over many pixels vectorise. */
static inline void rgb8_store4(const uint32_t colour[4], uint8_t* out) {
  const uint32_t w0 = (colour[0] & 0xFFFFFFu) | colour[1] << 24, w1 = (colour[1] >> 8 & 0xFFFFu) | colour[2] << 16,
                 w2 = (colour[2] >> 16 & 0xFFu) | colour[3] << 8;
  memcpy(out, &w0, 4);
  memcpy(out + 4, &w1, 4);
  memcpy(out + 8, &w2, 4);
}

/* The pixel's 24-bit colour as the picture shows it: background (3 bytes) where empty. */
static inline void pixel_to_rgb8(pixel_t p, const uint8_t background[3], uint8_t* out) {
  if (p == PIXEL_EMPTY) {
    out[0] = background[0];
    out[1] = background[1];
    out[2] = background[2];
  } else {
    out[0] = (uint8_t)p;
    out[1] = (uint8_t)(p >> 8);
    out[2] = (uint8_t)(p >> 16);
  }
}

/* ---- An active pixel on the wire (DPF/DPFL/DPFS/DPFSL messages, §4.5 and §4.7) ----
 *
 * What a pixel must carry: its position (an index below width * height: 2048 x 2048 = 2^22 at
 * most in delta_render), its depth, and its colour. The alpha byte is not information: every
 * renderer writes 255 (raster.h, accuracy_render.cpp), so the compact layouts leave it out and
 * put 255 back. The depth needs what the depth test compares:
 *   PIXEL_WIRE_F32 (the paper's format, the default): position 32 bits, then the 8-byte pixel
 *     (float z bits, RGBA) -- 12 bytes, as before the compact layouts existed (QueuedPixel);
 *   PIXEL_WIRE_Q24 (--depth 24): position 24 bits, depth 24 bits, RGB -- 9 bytes;
 *   PIXEL_WIRE_Q16 (--depth 16): position 24 bits, depth 16 bits, RGB -- 8 bytes.
 * A quantised depth is the integer m of the key's depth m / 2^bits (the configurable renderer
 * writes exactly such floats for --depth 24 and 16, in either depth mapping; accuracy_render.cpp),
 * so packing and unpacking give back the same key bits: the compact layouts change how many
 * bytes go, never the composed picture. A key that a layout cannot carry exactly (a float depth
 * from the fast pipeline, an alpha other than 255) is reported by pixel_wire_put, and the
 * composition ends the job rather than send a changed pixel (pixel_queue.h). The compact layouts are little-endian byte strings,
 * stored as one 64-bit word (and Q24's ninth byte), so the position needs no alignment. */
enum PixelWireLayout { PIXEL_WIRE_F32 = 0, PIXEL_WIRE_Q24 = 1, PIXEL_WIRE_Q16 = 2, PIXEL_WIRE_COUNT };

/* The per-pixel loops call put/get with a constant layout from a switch outside the loop; forced
 * inlining makes each its own loop, so the float32 one costs what it did before the layouts. */
#define PIXEL_WIRE_INLINE static inline __attribute__((always_inline))

#define PIXEL_WIRE_MAX_POSITIONS_COMPACT (1u << 24) /* positions a 24-bit field can name */

static inline int pixel_wire_bytes(int layout) { return layout == PIXEL_WIRE_Q24 ? 9 : layout == PIXEL_WIRE_Q16 ? 8 : 12; }
/* bytes of a pixel besides its position (what DPF's phase-2 refresh rewrites) */
static inline int pixel_wire_key_bytes(int layout) { return layout == PIXEL_WIRE_F32 ? 8 : pixel_wire_bytes(layout) - 3; }
static inline const char* pixel_wire_name(int layout) {
  return layout == PIXEL_WIRE_Q24 ? "24-bit depth" : layout == PIXEL_WIRE_Q16 ? "16-bit depth" : "float32 depth";
}

static inline uint64_t pixel_wire_rgb(pixel_t key) { return (uint64_t)((uint32_t)key & 0xFFFFFFu); }

/* Stores pixel (pos, key) at dst in layout. Returns 0, or non-zero when the layout does not
 * carry key exactly (the callers collect it without a branch and check it per message). */
PIXEL_WIRE_INLINE uint32_t pixel_wire_put(unsigned char* dst, int layout, uint32_t pos, pixel_t key) {
  if (layout == PIXEL_WIRE_F32) { /* pos, z bits, RGBA as three 32-bit words, in two stores */
    const uint64_t pos_z = (uint64_t)pos | (key & 0xFFFFFFFF00000000ull);
    const uint32_t rgba = (uint32_t)key;
    memcpy(dst, &pos_z, 8);
    memcpy(dst + 8, &rgba, 4);
    return 0;
  }
  const float z = pixel_depth(key);
  const float scale = layout == PIXEL_WIRE_Q24 ? 16777216.0f : 65536.0f;
  const float top = layout == PIXEL_WIRE_Q24 ? 16777215.0f : 65535.0f;
  const float zs = z * scale;                   /* m itself when z = m / 2^bits */
  const uint32_t ok_range = zs >= 0.0f && zs <= top; /* false for NaN too */
  const uint32_t m = (uint32_t)(ok_range ? zs : 0.0f);
  const uint32_t inexact = !ok_range | ((float)m != zs) | ((uint32_t)(key >> 24 & 0xFFu) != 0xFFu);
  uint64_t word;
  if (layout == PIXEL_WIRE_Q24) {
    const uint64_t rgb = pixel_wire_rgb(key);
    word = (uint64_t)pos | ((uint64_t)m << 24) | ((rgb & 0xFFFFu) << 48);
    memcpy(dst, &word, 8);
    dst[8] = (unsigned char)(rgb >> 16);
  } else {
    word = (uint64_t)pos | ((uint64_t)m << 24) | (pixel_wire_rgb(key) << 40);
    memcpy(dst, &word, 8);
  }
  return inexact;
}

/* The pixel at src in layout: its key, and its position in *pos. */
PIXEL_WIRE_INLINE pixel_t pixel_wire_get(const unsigned char* src, int layout, uint32_t* pos) {
  if (layout == PIXEL_WIRE_F32) {
    uint64_t pos_z;
    uint32_t rgba;
    memcpy(&pos_z, src, 8);
    memcpy(&rgba, src + 8, 4);
    *pos = (uint32_t)pos_z;
    return (pos_z & 0xFFFFFFFF00000000ull) | rgba;
  }
  uint64_t word;
  memcpy(&word, src, 8);
  *pos = (uint32_t)(word & 0xFFFFFFu);
  float z;
  uint32_t rgb;
  if (layout == PIXEL_WIRE_Q24) {
    z = (float)(uint32_t)((word >> 24) & 0xFFFFFFu) * (1.0f / 16777216.0f);
    rgb = (uint32_t)(word >> 48) | ((uint32_t)src[8] << 16);
  } else {
    z = (float)(uint32_t)((word >> 24) & 0xFFFFu) * (1.0f / 65536.0f);
    rgb = (uint32_t)(word >> 40);
  }
  return pixel_make(z, rgb | 0xFF000000u);
}

#endif
