/* clip.cpp: §3.2 step 5, Sutherland-Hodgman clipping of one triangle in homogeneous coordinates. */
#include "clip.h"

static float plane_distance(const ClipVertex* v, unsigned plane) {
  const float gw = CLIP_GUARD_BAND * v->w;
  switch (plane) {
    case CLIP_LEFT: return v->x + gw;
    case CLIP_RIGHT: return gw - v->x;
    case CLIP_BOTTOM: return v->y + gw;
    case CLIP_TOP: return gw - v->y;
    case CLIP_NEAR: return v->z + v->w;
    default: return v->w - v->z; /* CLIP_FAR */
  }
}

/* The point where edge inside -> outside crosses the plane. Always computed from the inside end,
 * so two triangles sharing the edge get the same bits and no crack opens along it. */
static ClipVertex intersect(const ClipVertex* inside, float d_inside, const ClipVertex* outside,
                            float d_outside) {
  float t = d_inside / (d_inside - d_outside);
  ClipVertex r;
  r.x = inside->x + t * (outside->x - inside->x);
  r.y = inside->y + t * (outside->y - inside->y);
  r.z = inside->z + t * (outside->z - inside->z);
  r.w = inside->w + t * (outside->w - inside->w);
  for (int c = 0; c < 3; c++) r.rgb[c] = inside->rgb[c] + t * (outside->rgb[c] - inside->rgb[c]);
  return r;
}

int clip_triangle(const ClipVertex in[3], unsigned planes, ClipVertex out[CLIP_MAX_VERTICES]) {
  ClipVertex buf_a[CLIP_MAX_VERTICES], buf_b[CLIP_MAX_VERTICES];
  ClipVertex* src = buf_a;
  ClipVertex* dst = buf_b;
  int n = 3;
  for (int k = 0; k < 3; k++) src[k] = in[k];
  /* near first: once it is done every vertex has w > 0 */
  static const unsigned order[6] = {CLIP_NEAR, CLIP_FAR, CLIP_LEFT, CLIP_RIGHT, CLIP_BOTTOM, CLIP_TOP};
  for (int p = 0; p < 6 && n > 0; p++) {
    const unsigned plane = order[p];
    if (!(planes & plane)) continue;
    int m = 0;
    for (int k = 0; k < n; k++) {
      const ClipVertex* a = &src[k];
      const ClipVertex* b = &src[(k + 1) % n];
      float da = plane_distance(a, plane), db = plane_distance(b, plane);
      int a_in = da >= 0.0f, b_in = db >= 0.0f;
      if (m + 2 > CLIP_MAX_VERTICES) break; /* only rounding on a sliver could get here: drop the rest */
      if (a_in) dst[m++] = *a;
      if (a_in != b_in) dst[m++] = a_in ? intersect(a, da, b, db) : intersect(b, db, a, da);
    }
    n = m < 3 ? 0 : m;
    ClipVertex* t = src;
    src = dst;
    dst = t;
  }
  for (int k = 0; k < n; k++) out[k] = src[k];
  return n;
}
