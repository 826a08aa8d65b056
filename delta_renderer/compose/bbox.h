/* bbox.h: bounding boxes of active pixels per portion, and their packed strips (PPB, §4.4).
 *
 * A box is inclusive [x0, x1] x [y0, y1] in (column, row); empty when x0 > x1. What PPB sends
 * for a portion is the box's strips: on each scanline the box crosses, the part of [x0, x1]
 * inside the portion's runs, copied back to back. Sender and receiver walk the same runs and
 * the same box, so the strips need no per-strip header.
 */
#ifndef DELTA_BBOX_H
#define DELTA_BBOX_H

#include <stdint.h>

#include "pixel.h"
#include "region_map.h"

struct BBox {
  int32_t x0, y0, x1, y1;
};

static inline BBox bbox_empty(void) {
  BBox b = {INT32_MAX, INT32_MAX, INT32_MIN, INT32_MIN};
  return b;
}
static inline int bbox_is_empty(BBox b) { return b.x0 > b.x1 || b.y0 > b.y1; }
static inline BBox bbox_hull(BBox a, BBox b) {
  BBox h = {a.x0 < b.x0 ? a.x0 : b.x0, a.y0 < b.y0 ? a.y0 : b.y0,
            a.x1 > b.x1 ? a.x1 : b.x1, a.y1 > b.y1 ? a.y1 : b.y1};
  return h;
}
static inline BBox bbox_intersect(BBox a, BBox b) {
  BBox h = {a.x0 > b.x0 ? a.x0 : b.x0, a.y0 > b.y0 ? a.y0 : b.y0,
            a.x1 < b.x1 ? a.x1 : b.x1, a.y1 < b.y1 ? a.y1 : b.y1};
  return h;
}

/* The bounding box of each node's final part of the local image, one pass (num_nodes boxes). */
void bbox_scan_parts(const pixel_t* zbuf, const RegionMap* map, BBox* boxes);
/* The same boxes from the image's active pixels, active[0, count) (each a pixel index, any
 * order; a renderer's list): O(active). 0, or -1 when an index is off the screen. */
int bbox_list_parts(const uint32_t* active, int64_t count, const RegionMap* map, BBox* boxes);

/* The box of all pixels of runs (where a portion can have pixels at all). */
BBox bbox_of_runs(const PixelRun* runs, int32_t count, int width);

/* Pixels of box's strips inside runs. */
int64_t bbox_strip_pixels(const PixelRun* runs, int32_t count, int width, BBox box);
/* Copy box's strips inside runs into out, back to back; returns pixels copied. */
int64_t bbox_pack_strips(const pixel_t* zbuf, const PixelRun* runs, int32_t count, int width,
                         BBox box, pixel_t* out);
/* Depth-composite packed strips into zbuf; returns pixels composed. */
int64_t bbox_unpack_strips_min(pixel_t* zbuf, const PixelRun* runs, int32_t count, int width,
                               BBox box, const pixel_t* in);
/* Reset box's strips inside runs to PIXEL_EMPTY (what unpacking them wrote); returns pixels. */
int64_t bbox_clear_strips(pixel_t* zbuf, const PixelRun* runs, int32_t count, int width, BBox box);

#endif
