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

/* AccDepthFormat and AccuracyConfig are in render.h (RenderSettings carries the trades). */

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

/* render_triangles's contract with the trades of setup->trades (RenderSettings::trades). The
 * compared depth goes into the 8-byte key so that the key order is the compared order: float32
 * and double as the float window depth; 24- and 16-bit as the quantum q / 2^bits (exact in a
 * float); reversed depth, nearer is larger, as the float whose bits are bits(1.0f) - bits(d) (in
 * [0, 1), decreasing in d). So sub-images of any trades compose to the one-node picture. */
void accuracy_render_configured(const FrameSetup* setup, const Triangle* tris, long count,
                                ZBuffer* zbuf, PixelSink* sink, RenderStats* stats);

/* The RenderSettings::render_fn for settings->trades: accuracy_render_triangles for the
 * reference's trades, NULL (the fast pipeline) for the fast pipeline's (with subpixel discard as
 * settings->subpixel_mode says), accuracy_render_configured for any other. */
RenderTrianglesFn accuracy_render_fn(const RenderSettings* settings);

/* render_triangles, or accuracy_render_triangles when setup->accurate (RenderSettings::accurate),
 * or setup->render_fn when it is set */
RenderTrianglesFn render_path(const FrameSetup* setup);

#endif
