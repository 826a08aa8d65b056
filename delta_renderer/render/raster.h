/* raster.h: §3.2 steps 6-7, scan conversion with Gouraud interpolation into the Z-buffer.
 *
 * Inline so that the rendering loop (render_loop.cpp) and the clipper's pieces (clip.cpp) share
 * one definition and the compiler can specialise the PixelSink / no-sink paths.
 *
 * Watertightness. Vertex positions are snapped to fixed point with RASTER_SUBPIXEL_BITS = 8
 * fractional bits (1/256 pixel). Every triangle that reaches here lies inside the guard band
 * (|x|, |y| <= RENDER_GUARD_BAND * w in clip space, see render_loop.cpp), so at 2048 x 2048 a
 * snapped coordinate is within +-(GUARD_BAND + 1) * 1024 * 256 = +-1.3 * 2^20, an edge vector
 * component within 2^22, and an edge function value (two products of such numbers, plus a sum)
 * within 2^46: it is computed exactly in int64, so coverage is decided exactly.
 * A pixel (column i, window row j, y up) is covered when its centre (i + 1/2, j + 1/2) is strictly
 * inside all three edges, or exactly on an edge that is a top or left edge (top-left rule for
 * counter-clockwise triangles in y-up window coordinates: an edge going down, or a horizontal
 * edge going left). Two triangles sharing an edge traverse it in opposite directions, so exactly
 * one of them owns each pixel centre on it: no pixel drawn twice, none missed.
 *
 * Interpolation. Depth and colour are interpolated linearly in screen space with the barycentric
 * weights e_k / area taken from the exact edge functions: window depth is affine in screen space,
 * so this is the true depth of the snapped triangle; on a shared edge the weight of the opposite
 * vertex is exactly 0, so the depth there depends only on the edge's two endpoints.
 * (Colour is screen-linear, i.e. classic Gouraud; an OpenGL that interpolates colour
 * perspective-correctly differs by at most a unit or so on these small triangles.)
 * The depth test is the order-independent pixel_min of pixel.h; fragments with window depth
 * outside [0, 1) are never written.
 */
#ifndef DELTA_RASTER_H
#define DELTA_RASTER_H

#include <stdint.h>

#include "pixel.h"
#include "render.h"

#define RASTER_SUBPIXEL_BITS 8
#define RASTER_ONE (1 << RASTER_SUBPIXEL_BITS)
#define RASTER_HALF (RASTER_ONE / 2)

/* A triangle ready for scan conversion: snapped, counter-clockwise (area2 > 0). */
struct RasterTriangle {
  int32_t x[3], y[3]; /* window coordinates, RASTER_SUBPIXEL_BITS fraction, y up */
  float z[3];         /* window depth */
  float rgb[3][3];    /* vertex colours scaled to 0..255 */
  int64_t area2;      /* twice the signed area in fixed-point units (> 0) */
};

/* Twice the signed area, fixed-point units: > 0 for counter-clockwise in y-up window space. */
static inline int64_t raster_area2(const int32_t x[3], const int32_t y[3]) {
  return (int64_t)(x[1] - x[0]) * (y[2] - y[0]) - (int64_t)(y[1] - y[0]) * (x[2] - x[0]);
}

/* Pixel-centre bounding box of the snapped triangle, clamped to the screen. 0 when it holds no
 * pixel centre (the triangle then can produce no fragment). The fixed-point box goes to
 * xmin..ymax. Branch-free, so that it can run for every triangle. */
static inline int raster_bbox(const int32_t x[3], const int32_t y[3], int width, int height,
                              int32_t* i0, int32_t* i1, int32_t* j0, int32_t* j1, int32_t* xmin_out,
                              int32_t* xmax_out, int32_t* ymin_out, int32_t* ymax_out) {
  int32_t xmin = x[0], xmax = x[0], ymin = y[0], ymax = y[0];
  xmin = x[1] < xmin ? x[1] : xmin; xmax = x[1] > xmax ? x[1] : xmax;
  xmin = x[2] < xmin ? x[2] : xmin; xmax = x[2] > xmax ? x[2] : xmax;
  ymin = y[1] < ymin ? y[1] : ymin; ymax = y[1] > ymax ? y[1] : ymax;
  ymin = y[2] < ymin ? y[2] : ymin; ymax = y[2] > ymax ? y[2] : ymax;
  /* first centre i*ONE + HALF >= min, last centre <= max (arithmetic shifts floor) */
  int a = (xmin - RASTER_HALF + RASTER_ONE - 1) >> RASTER_SUBPIXEL_BITS;
  int b = (xmax - RASTER_HALF) >> RASTER_SUBPIXEL_BITS;
  int c = (ymin - RASTER_HALF + RASTER_ONE - 1) >> RASTER_SUBPIXEL_BITS;
  int d = (ymax - RASTER_HALF) >> RASTER_SUBPIXEL_BITS;
  a = a < 0 ? 0 : a;
  c = c < 0 ? 0 : c;
  b = b > width - 1 ? width - 1 : b;
  d = d > height - 1 ? height - 1 : d;
  *i0 = a; *i1 = b; *j0 = c; *j1 = d;
  *xmin_out = xmin; *xmax_out = xmax; *ymin_out = ymin; *ymax_out = ymax;
  return (a <= b) & (c <= d);
}

static inline uint32_t raster_channel(float v) {
  v = v > 0.0f ? v : 0.0f; /* the forms of maxss / minss */
  v = v < 255.0f ? v : 255.0f;
  return (uint32_t)(v + 0.5f);
}

/* The three edge functions at the centre of pixel (i0, j0) and their steps per pixel. Edge k runs
 * from vertex k+1 to k+2 (opposite vertex k) and is >= 0 inside a counter-clockwise triangle. */
struct EdgeSetup {
  int64_t value[3];          /* at the centre of (i0, j0) */
  int64_t step_x[3], step_y[3];
  int64_t bias[3];           /* 0 for a top-left edge (keeps centres on it), -1 otherwise */
};

static inline void raster_edge(const RasterTriangle* t, int k, int a, int b, int32_t px0,
                               int32_t py0, EdgeSetup* es) {
  const int64_t dx = (int64_t)t->x[b] - t->x[a], dy = (int64_t)t->y[b] - t->y[a];
  es->step_x[k] = -dy * RASTER_ONE;
  es->step_y[k] = dx * RASTER_ONE;
  es->value[k] = dx * (py0 - t->y[a]) - dy * (px0 - t->x[a]);
  es->bias[k] = -(int64_t)!((dy < 0) | ((dy == 0) & (dx < 0))); /* top-left: going down, or left */
}

static inline void raster_edges(const RasterTriangle* t, int i0, int j0, EdgeSetup* es) {
  const int32_t px0 = i0 * RASTER_ONE + RASTER_HALF, py0 = j0 * RASTER_ONE + RASTER_HALF;
  raster_edge(t, 0, 1, 2, px0, py0, es);
  raster_edge(t, 1, 2, 0, px0, py0, es);
  raster_edge(t, 2, 0, 1, px0, py0, es);
}

/* Boxes of at most RASTER_SMALL x RASTER_SMALL pixel centres take the small path: their
 * coverage is worked out for all 16 centres at once, without a branch. Such a triangle spans
 * less than 5 pixels = 1280 fixed-point units each way, so its edge functions at those centres
 * are below 2 * 1280^2 < 2^22 in magnitude and 32-bit lanes hold them exactly. */
#define RASTER_SMALL 4

typedef int32_t raster_v4i __attribute__((vector_size(16)));
typedef float raster_v4f __attribute__((vector_size(16)));

/* Which centres of the box are covered: bit dj * 4 + di for pixel (i0 + di, j0 + dj), only within
 * the box (nx, ny = its width and height, 1 to 4). */
static inline unsigned raster_cover_small(const EdgeSetup* es, int nx, int ny) {
  const raster_v4i column = {0, 1, 2, 3};
#if !defined(__SSE2__)
  const raster_v4i lane_bit = {1, 2, 4, 8};
#endif
  raster_v4i e0 = (int32_t)(es->value[0] + es->bias[0]) + column * (int32_t)es->step_x[0];
  raster_v4i e1 = (int32_t)(es->value[1] + es->bias[1]) + column * (int32_t)es->step_x[1];
  raster_v4i e2 = (int32_t)(es->value[2] + es->bias[2]) + column * (int32_t)es->step_x[2];
  const int32_t sy0 = (int32_t)es->step_y[0], sy1 = (int32_t)es->step_y[1], sy2 = (int32_t)es->step_y[2];
  unsigned mask = 0;
  for (int dj = 0; dj < RASTER_SMALL; dj++) {
    /* a centre is covered when no edge function is negative: the sign bits of e0 | e1 | e2 */
#if defined(__SSE2__)
    const unsigned outside = (unsigned)__builtin_ia32_movmskps((raster_v4f)(e0 | e1 | e2));
#else
    const raster_v4i signs = ((e0 | e1 | e2) < 0) & lane_bit;
    const unsigned outside = (unsigned)(signs[0] | signs[1] | signs[2] | signs[3]);
#endif
    mask |= (~outside & 15u) << (4 * dj);
    e0 += sy0;
    e1 += sy1;
    e2 += sy2;
  }
  /* only the box's nx x ny centres (the others may lie off the screen) */
  const unsigned box = ((1u << nx) - 1u) * (0x1111u & ((1u << (4 * ny)) - 1u));
  return mask & box;
}

/* One covered fragment at column i, window row j, edge values e: depth test and write. With
 * with_list (a compile-time constant, as with_sink) a write onto an empty pixel also lists it
 * in list[*listed] (ZBuffer::active): the index is stored at every write, the count advanced
 * only on the first, so the list costs no branch. */
static inline __attribute__((always_inline)) void raster_fragment(
    const RasterTriangle* t, float inv_area, int64_t e0, int64_t e1, int64_t e2, int i, int j,
    ZBuffer* zbuf, PixelSink* sink, const int with_sink, int64_t* written, int64_t* emitted,
    const int with_list, uint32_t* list, int64_t* listed) {
  const float b0 = (float)e0 * inv_area, b1 = (float)e1 * inv_area, b2 = (float)e2 * inv_area;
  const float z = t->z[0] * b0 + t->z[1] * b1 + t->z[2] * b2;
  uint32_t zbits;
  memcpy(&zbits, &z, sizeof zbits);
  const size_t row = (size_t)(zbuf->height - 1 - j), index = row * zbuf->width + i;
  pixel_t* pixel = zbuf->pixels + index;
  /* 0 <= z < 1 (a negative z has the sign bit and fails too), and not behind the pixel: the
   * colour is worked out only for a fragment that can win */
  if (zbits < 0x3F800000u && zbits <= (uint32_t)(*pixel >> 32)) {
    const uint32_t r = raster_channel(t->rgb[0][0] * b0 + t->rgb[1][0] * b1 + t->rgb[2][0] * b2);
    const uint32_t g = raster_channel(t->rgb[0][1] * b0 + t->rgb[1][1] * b1 + t->rgb[2][1] * b2);
    const uint32_t bl = raster_channel(t->rgb[0][2] * b0 + t->rgb[1][2] * b1 + t->rgb[2][2] * b2);
    const pixel_t key = ((pixel_t)zbits << 32) | pack_rgba8(r, g, bl, 255);
    if (key < *pixel) {
      if (with_list) {
        list[*listed] = (uint32_t)index;
        *listed += *pixel == PIXEL_EMPTY;
      }
      *pixel = key;
      (*written)++;
      if (with_sink && pixel_sink_remote(sink, index, row)) {
        pixel_sink_put(sink, (uint32_t)index, key);
        (*emitted)++;
      }
    }
  }
}

/* A triangle whose box is at most RASTER_SMALL x RASTER_SMALL, with its covered centres in mask
 * (raster_cover_small): only those are visited. */
static inline __attribute__((always_inline)) void raster_small(
    const RasterTriangle* t, const EdgeSetup* es, unsigned mask, int i0, int j0, ZBuffer* zbuf,
    PixelSink* sink, const int with_sink, int64_t* fragments, int64_t* written, int64_t* emitted,
    const int with_list, uint32_t* list, int64_t* listed) {
  const float inv_area = 1.0f / (float)t->area2;
  while (mask) {
    const int bit = __builtin_ctz(mask);
    mask &= mask - 1;
    const int di = bit & 3, dj = bit >> 2;
    const int64_t e0 = es->value[0] + di * es->step_x[0] + dj * es->step_y[0];
    const int64_t e1 = es->value[1] + di * es->step_x[1] + dj * es->step_y[1];
    const int64_t e2 = es->value[2] + di * es->step_x[2] + dj * es->step_y[2];
    (*fragments)++;
    raster_fragment(t, inv_area, e0, e1, e2, i0 + di, j0 + dj, zbuf, sink, with_sink, written, emitted,
                    with_list, list, listed);
  }
}

/* Scan-convert t over the pixel box [i0,i1] x [j0,j1] (from raster_bbox). with_sink and
 * with_list are compile-time constants at every call site, so the path without a sink or a
 * list carries no test for either. */
static inline __attribute__((always_inline)) void raster_scan(
    const RasterTriangle* t, int i0, int i1, int j0, int j1, ZBuffer* zbuf, PixelSink* sink,
    const int with_sink, int64_t* fragments, int64_t* written, int64_t* emitted,
    const int with_list, uint32_t* list, int64_t* listed) {
  EdgeSetup es;
  raster_edges(t, i0, j0, &es);
  const float inv_area = 1.0f / (float)t->area2;
  int64_t n_frag = 0;
  for (int j = j0; j <= j1; j++) {
    int64_t e0 = es.value[0], e1 = es.value[1], e2 = es.value[2];
    for (int i = i0; i <= i1; i++) {
      if (((e0 + es.bias[0]) | (e1 + es.bias[1]) | (e2 + es.bias[2])) >= 0) {
        n_frag++;
        raster_fragment(t, inv_area, e0, e1, e2, i, j, zbuf, sink, with_sink, written, emitted, with_list,
                        list, listed);
      }
      e0 += es.step_x[0];
      e1 += es.step_x[1];
      e2 += es.step_x[2];
    }
    es.value[0] += es.step_y[0];
    es.value[1] += es.step_y[1];
    es.value[2] += es.step_y[2];
  }
  *fragments += n_frag;
}

#endif
