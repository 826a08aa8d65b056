/* bbox.cpp: bounding boxes per portion and packed strips for PPB (§4.4). */
#include "bbox.h"

#include <string.h>

void bbox_scan_parts(const pixel_t* zbuf, const RegionMap* map, BBox* boxes) {
  int nodes = map->rows * map->cols;
  for (int n = 0; n < nodes; n++) boxes[n] = bbox_empty();
  const int w = map->width;
  for (int y = 0; y < map->height; y++) {
    const pixel_t* line = zbuf + (int64_t)y * w;
    const int32_t* own = map->owner + (int64_t)y * w;
    for (int x = 0; x < w; x++) {
      if (line[x] == PIXEL_EMPTY) continue;
      BBox* b = &boxes[own[x]];
      if (x < b->x0) b->x0 = x;
      if (x > b->x1) b->x1 = x;
      if (y < b->y0) b->y0 = y;
      b->y1 = y; /* rows arrive in increasing order */
    }
  }
}

int bbox_list_parts(const uint32_t* active, int64_t count, const RegionMap* map, BBox* boxes) {
  int nodes = map->rows * map->cols;
  for (int n = 0; n < nodes; n++) boxes[n] = bbox_empty();
  const uint32_t screen = (uint32_t)((int64_t)map->width * map->height);
  /* the row without a division: (t + 1/2) / w lies at least 1/(2w) from an integer, and the
   * double product's rounding, below 2^-52 t / w <= 2^-52 h, is less while w h < 2^51 */
  const double inv_w = 1.0 / map->width;
  const int32_t w = map->width;
  for (int64_t k = 0; k < count; k++) {
    const uint32_t t = active[k];
    if (t >= screen) return -1;
    if (k + 16 < count) __builtin_prefetch(map->owner + active[k + 16]); /* the map is cold after rendering */
    const int32_t y = (int32_t)(((double)t + 0.5) * inv_w);
    const int32_t x = (int32_t)t - y * w;
    BBox* b = &boxes[map->owner[t]];
    b->x0 = x < b->x0 ? x : b->x0;
    b->x1 = x > b->x1 ? x : b->x1;
    b->y0 = y < b->y0 ? y : b->y0;
    b->y1 = y > b->y1 ? y : b->y1;
  }
  return 0;
}

BBox bbox_of_runs(const PixelRun* runs, int32_t count, int width) {
  BBox b = bbox_empty();
  for (int32_t k = 0; k < count; k++) {
    int32_t y0 = runs[k].begin / width, y1 = (runs[k].end - 1) / width;
    BBox r;
    r.y0 = y0;
    r.y1 = y1;
    if (y0 == y1) {
      r.x0 = runs[k].begin % width;
      r.x1 = (runs[k].end - 1) % width;
    } else {
      r.x0 = 0;
      r.x1 = width - 1;
    }
    b = bbox_hull(b, r);
  }
  return b;
}

enum StripMode { STRIP_COUNT, STRIP_PACK, STRIP_UNPACK_MIN, STRIP_CLEAR };

/* Walks the strips of box inside runs in order; one walker, so sender and receiver agree. */
static int64_t strip_walk(const PixelRun* runs, int32_t count, int width, BBox box, int mode,
                          const pixel_t* src_image, pixel_t* dst_image, pixel_t* out,
                          const pixel_t* in) {
  int64_t n = 0;
  if (bbox_is_empty(box)) return 0;
  for (int32_t k = 0; k < count; k++) {
    int32_t rb = runs[k].begin, re = runs[k].end;
    int32_t ya = rb / width, yb = (re - 1) / width;
    if (ya < box.y0) ya = box.y0;
    if (yb > box.y1) yb = box.y1;
    for (int32_t y = ya; y <= yb; y++) {
      int32_t a = y * width + box.x0, b = y * width + box.x1 + 1;
      if (a < rb) a = rb;
      if (b > re) b = re;
      if (a >= b) continue;
      if (mode == STRIP_PACK) {
        memcpy(out + n, src_image + a, (size_t)(b - a) * sizeof(pixel_t));
      } else if (mode == STRIP_UNPACK_MIN) {
        const pixel_t* s = in + n - a;
        for (int32_t t = a; t < b; t++) dst_image[t] = pixel_min(dst_image[t], s[t]);
      } else if (mode == STRIP_CLEAR) {
        for (int32_t t = a; t < b; t++) dst_image[t] = PIXEL_EMPTY;
      }
      n += b - a;
    }
  }
  return n;
}

int64_t bbox_strip_pixels(const PixelRun* runs, int32_t count, int width, BBox box) {
  return strip_walk(runs, count, width, box, STRIP_COUNT, 0, 0, 0, 0);
}

int64_t bbox_pack_strips(const pixel_t* zbuf, const PixelRun* runs, int32_t count, int width,
                         BBox box, pixel_t* out) {
  return strip_walk(runs, count, width, box, STRIP_PACK, zbuf, 0, out, 0);
}

int64_t bbox_unpack_strips_min(pixel_t* zbuf, const PixelRun* runs, int32_t count, int width,
                               BBox box, const pixel_t* in) {
  return strip_walk(runs, count, width, box, STRIP_UNPACK_MIN, 0, zbuf, 0, in);
}

int64_t bbox_clear_strips(pixel_t* zbuf, const PixelRun* runs, int32_t count, int width, BBox box) {
  return strip_walk(runs, count, width, box, STRIP_CLEAR, 0, zbuf, 0, 0);
}
