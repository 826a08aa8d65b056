/* clip.h: §3.2 step 5, clipping in homogeneous clip coordinates.
 *
 * Only triangles that need it come here (render_loop.cpp classifies every triangle first): those
 * crossing the near or far plane, or reaching beyond the guard band |x|, |y| <= CLIP_GUARD_BAND * w.
 * Inside the guard band the rasteriser's bounding box does the screen-edge clipping exactly (and
 * its fixed-point arithmetic cannot overflow, raster.h); beyond it the triangle is really cut.
 */
#ifndef DELTA_CLIP_H
#define DELTA_CLIP_H

#define CLIP_GUARD_BAND 4.0f

/* Plane bits, the same bits the rendering loop's outcodes use (a vertex outside the plane). */
#define CLIP_LEFT 1u   /* x >= -G w */
#define CLIP_RIGHT 2u  /* x <=  G w */
#define CLIP_BOTTOM 4u /* y >= -G w */
#define CLIP_TOP 8u    /* y <=  G w */
#define CLIP_NEAR 16u  /* z >= -w   */
#define CLIP_FAR 32u   /* z <=  w   */

/* each plane adds at most one vertex to the polygon */
#define CLIP_MAX_VERTICES (3 + 6)

struct ClipVertex {
  float x, y, z, w; /* clip coordinates */
  float rgb[3];     /* lit colour, 0..255 */
};

/* Clip the triangle against the planes in the mask; the convex polygon (same winding) goes to
 * out. Returns its vertex count, 0 when nothing is left. */
int clip_triangle(const ClipVertex in[3], unsigned planes, ClipVertex out[CLIP_MAX_VERTICES]);

#endif
