/* accuracy_render.h: speed against accuracy (issue 7, docs/ACCURACY.md) -- the accurate reference
 * render of the §3.2 pipeline, and the same pipeline with each accuracy trade switchable, so
 * that the error of a trade can be measured against the reference.
 *
 * The reference (accuracy_config_reference): transform, perspective divide, setup and depth in
 * double; no fixed-point snap; subpixel triangles kept; lighting evaluated per pixel. The trades
 * (the fast pipeline's choices, accuracy_config_fast): vertex transform in float, 8 subpixel
 * bits, float32 window depth, per-vertex (Gouraud) lighting; subpixel discard (§5) is the
 * paper's further trade. Each pixel also records which triangle is visible there, so that
 * z-fighting can be counted as "wrong visible surface" against the reference.
 *
 * This is a plain scalar renderer (one triangle at a time, clipping against near and far only;
 * the bounding box of the pixel centres is clamped to the screen). It is for measurement, not
 * speed: its rates compare the trades with each other; the fast pipeline is render_triangles.
 */
#ifndef DELTA_ACCURACY_RENDER_H
#define DELTA_ACCURACY_RENDER_H

#include <stddef.h>
#include <stdint.h>

#include "render.h"

enum AccDepthFormat {
  ACC_DEPTH_DOUBLE = 0,  /* the reference */
  ACC_DEPTH_FLOAT32 = 1, /* the 8-byte pixel of §4.3 */
  ACC_DEPTH_Q24 = 2,     /* quantised as a 24-bit depth in a DPF message would be */
  ACC_DEPTH_Q16 = 3
};

struct AccuracyConfig {
  int subpixel_bits;      /* 0: no snap (exact coordinates); 1..16: fixed point (fast path: 8) */
  int subpixel_discard;   /* 1: triangles of screen area below one pixel are dropped (§5) */
  int depth_format;       /* AccDepthFormat of the depth that the depth test compares */
  int depth_reversed;     /* 1: the depth is near / d (reversed: far towards 0), not OpenGL's */
  int per_pixel_lighting; /* 1: the lighting formula at every pixel; 0: per vertex (Gouraud) */
  int float_transform;    /* 1: transform and divide in float, as the fast path; 0: double */
  int eye_relative;       /* with float_transform: vertices minus the eye first */
};

void accuracy_config_reference(AccuracyConfig* config); /* every trade off */
void accuracy_config_fast(AccuracyConfig* config);      /* the fast pipeline's trades */

/* A frame buffer with the visible triangle per pixel. Row 0 is the top row, as in ZBuffer. */
struct AccBuffer {
  int width, height;
  double* depth;   /* the compared depth, smaller is nearer; +inf where empty */
  uint32_t* rgba;  /* pack_rgba8 colour */
  int64_t* tri_id; /* index of the visible triangle, -1 where empty */
};

int acc_buffer_alloc(AccBuffer* buf, int width, int height, char* err, size_t errlen);
void acc_buffer_clear(AccBuffer* buf);
void acc_buffer_free(AccBuffer* buf);
/* RGB8, top row first, the background where empty */
void acc_buffer_resolve(const AccBuffer* buf, const float background[3], uint8_t* rgb);

/* Render count triangles (ids first_id + index) into buf with the trades of config. The depth
 * test keeps the nearer fragment; equal depths go to the smaller colour, then the smaller id,
 * so any drawing order gives the same buffer. */
void accuracy_render(const FrameSetup* setup, const AccuracyConfig* config, const Triangle* tris,
                     long count, int64_t first_id, AccBuffer* buf, RenderStats* stats);

/* render_triangles's contract with the reference trades: the double depth rounded to float
 * into the 8-byte pixel key, so that an accurate picture composes like any other. */
void accuracy_render_triangles(const FrameSetup* setup, const Triangle* tris, long count,
                               ZBuffer* zbuf, PixelSink* sink, RenderStats* stats);

typedef void (*RenderTrianglesFn)(const FrameSetup* setup, const Triangle* tris, long count,
                                  ZBuffer* zbuf, PixelSink* sink, RenderStats* stats);
/* render_triangles, or accuracy_render_triangles when setup->accurate (RenderSettings::accurate) */
RenderTrianglesFn render_path(const FrameSetup* setup);

#endif
