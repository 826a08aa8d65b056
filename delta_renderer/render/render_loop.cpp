/* render_loop.cpp: §3.2, the rendering loop, steps 1-7 for a range of triangles.
 *
 * The steps are those of the paper; the order in which a triangle pays for them is chosen so that
 * it pays only for what it needs (about 98% of the scenes' triangles are under one pixel):
 *   1. face normal (object = world space)           -- every triangle
 *   2. back-face culling: n . (eye - v0) <= 0        -- half of a closed object stops here
 *   4. perspective transformation to clip space
 *   5. classification against the view volume: wholly outside one plane -> rejected; inside the
 *      guard band and between near and far -> trivially accepted; otherwise clipped (clip.cpp)
 *      then the snap to fixed point, the subpixel rule, and the test "the pixel-centre box is
 *      empty" (the triangle can produce no fragment)
 *   3. per-vertex lighting (lighting.h) -- only for triangles that will produce fragments; it
 *      depends on world positions only, so doing it after 4-5 gives the same picture
 *   6-7. scan conversion and Z-buffer (raster.h).
 * Clipped triangles are lit before clipping (new vertices interpolate the lit colours, as
 * OpenGL does).
 *
 * Subpixel triangles (§5): a triangle is subpixel when its snapped screen-space area is below one
 * pixel (area2 < 2 * 2^16 fixed-point units). SUBPIXEL_DISCARD drops them as the paper did;
 * SUBPIXEL_KEEP (the default) rasterises them like any other triangle.
 *
 * Culling off (RenderSettings::cull_backfaces = 0): clockwise triangles are drawn too, with their
 * vertices swapped to counter-clockwise for the rasteriser; lighting stays one-sided.
 */
#include <math.h>
#include <string.h>

#include "clip.h"
#include "lighting.h"
#include "raster.h"
#include "render.h"

#define SUBPIXEL_AREA2 (2 * RASTER_ONE * RASTER_ONE) /* area2 of one pixel */

struct WindowMap {
  float scale_x, offset_x, scale_y, offset_y; /* ndc -> window, in fixed-point units */
};

static inline void window_map_init(const FrameSetup* setup, WindowMap* map) {
  map->scale_x = setup->viewport[2] * 0.5f * (float)RASTER_ONE;
  map->offset_x = (setup->viewport[0] + setup->viewport[2] * 0.5f) * (float)RASTER_ONE;
  map->scale_y = setup->viewport[3] * 0.5f * (float)RASTER_ONE;
  map->offset_y = (setup->viewport[1] + setup->viewport[3] * 0.5f) * (float)RASTER_ONE;
}

/* Rounding to the nearest integer (ties to even) by adding and subtracting 1.5 * 2^23: exact for
 * |x| < 2^22, which the guard band guarantees (raster.h), and the same in scalar and vector code. */
#define SNAP_ROUND_MAGIC 12582912.0f

typedef float v4f __attribute__((vector_size(16)));
typedef int32_t v4i __attribute__((vector_size(16)));

/* Perspective divide, viewport, snap; z to window depth with glDepthRange(0, 1). The same
 * operations in the same order as the vector snap of the rendering loop, so a vertex shared by a
 * clipped and an unclipped triangle lands on the same fixed-point position. */
static inline void snap_vertex(const WindowMap* map, float x, float y, float z, float w,
                               int32_t* xi, int32_t* yi, float* zw) {
  const float inv_w = 1.0f / w;
  const float wx = x * inv_w * map->scale_x + map->offset_x;
  const float wy = y * inv_w * map->scale_y + map->offset_y;
  *xi = (int32_t)((wx + SNAP_ROUND_MAGIC) - SNAP_ROUND_MAGIC);
  *yi = (int32_t)((wy + SNAP_ROUND_MAGIC) - SNAP_ROUND_MAGIC);
  *zw = z * inv_w * 0.5f + 0.5f;
}

/* All lanes -1 when |x| <= G w, |y| <= G w, |z| <= w and w > 0 (|w| <= inf * w); NaN fails. */
static inline v4i v4_inside(v4f c, v4f limit) {
  const v4f w = {c[3], c[3], c[3], c[3]};
  const v4i abs_mask = {0x7fffffff, 0x7fffffff, 0x7fffffff, 0x7fffffff};
  const v4f magnitude = (v4f)((v4i)c & abs_mask);
  return (v4i)(magnitude <= w * limit);
}

#define CLIP_REJECT 0xFFFFFFFFu

/* For a triangle that is not inside the guard band: CLIP_REJECT when it is wholly outside one
 * plane of the view volume (or has a NaN), otherwise the planes it must be clipped against. */
static unsigned classify(const float clip[3][4]) {
  unsigned out_all = 63u, guard_any = 0u;
  for (int k = 0; k < 3; k++) {
    const float x = clip[k][0], y = clip[k][1], z = clip[k][2], w = clip[k][3];
    const float gw = CLIP_GUARD_BAND * w;
    if (!(x == x && y == y && z == z && w == w)) return CLIP_REJECT;
    /* bits as CLIP_LEFT .. CLIP_FAR; out: beyond the screen, guard: beyond the guard band */
    unsigned out = (x < -w ? 1u : 0u) | (x > w ? 2u : 0u) | (y < -w ? 4u : 0u) |
                   (y > w ? 8u : 0u) | (z < -w ? 16u : 0u) | (z > w ? 32u : 0u);
    unsigned guard = (x < -gw ? 1u : 0u) | (x > gw ? 2u : 0u) | (y < -gw ? 4u : 0u) |
                     (y > gw ? 8u : 0u) | (out & 48u);
    out_all &= out;
    guard_any |= guard;
  }
  return out_all ? CLIP_REJECT : guard_any;
}


/* Step 1: the face normal (v1 - v0) x (v2 - v0), not normalised. */
static inline void face_normal(const Triangle* tri, float normal[3]) {
  const float* p0 = tri->v[0];
  const float* p1 = tri->v[1];
  const float* p2 = tri->v[2];
  const float ax = p1[0] - p0[0], ay = p1[1] - p0[1], az = p1[2] - p0[2];
  const float bx = p2[0] - p0[0], by = p2[1] - p0[1], bz = p2[2] - p0[2];
  normal[0] = ay * bz - az * by;
  normal[1] = az * bx - ax * bz;
  normal[2] = ax * by - ay * bx;
}

/* A triangle that needed clipping: light, clip, then each piece of the fan like any triangle. */
static void render_clipped(const FrameSetup* setup, const WindowMap* map, const Triangle* tri,
                           const float normal[3], const float clip_xyzw[3][4], unsigned planes,
                           ZBuffer* zbuf, PixelSink* sink, RenderStats* s) {
  ClipVertex in[3], poly[CLIP_MAX_VERTICES];
  float rgb[3][3];
  light_triangle(setup, normal, tri->v[0], tri->v[1], tri->v[2], tri->rgb, rgb);
  s->lit++;
  for (int k = 0; k < 3; k++) {
    in[k].x = clip_xyzw[k][0];
    in[k].y = clip_xyzw[k][1];
    in[k].z = clip_xyzw[k][2];
    in[k].w = clip_xyzw[k][3];
    memcpy(in[k].rgb, rgb[k], sizeof rgb[k]);
  }
  int n = clip_triangle(in, planes, poly);
  if (n < 3) return;
  RasterTriangle pieces[CLIP_MAX_VERTICES - 2];
  int num_pieces = 0;
  int64_t total_area2 = 0;
  int32_t xs[CLIP_MAX_VERTICES], ys[CLIP_MAX_VERTICES];
  float zs[CLIP_MAX_VERTICES];
  for (int k = 0; k < n; k++) {
    /* after the guard-band planes |x/w|, |y/w| <= G up to rounding; anything else (an overflow
     * to infinity in the clipper) is dropped rather than converted */
    const float limit = 2.0f * CLIP_GUARD_BAND;
    if (!(poly[k].w > 0.0f) || !(fabsf(poly[k].x) <= limit * poly[k].w) ||
        !(fabsf(poly[k].y) <= limit * poly[k].w))
      return;
    snap_vertex(map, poly[k].x, poly[k].y, poly[k].z, poly[k].w, &xs[k], &ys[k], &zs[k]);
  }
  for (int k = 1; k + 1 < n; k++) {
    const int idx[3] = {0, k, k + 1};
    RasterTriangle* t = &pieces[num_pieces];
    for (int v = 0; v < 3; v++) {
      t->x[v] = xs[idx[v]];
      t->y[v] = ys[idx[v]];
      t->z[v] = zs[idx[v]];
      memcpy(t->rgb[v], poly[idx[v]].rgb, sizeof t->rgb[v]);
    }
    t->area2 = raster_area2(t->x, t->y);
    if (t->area2 < 0 && !setup->cull_backfaces) {
      RasterTriangle u = *t;
      t->x[1] = u.x[2]; t->y[1] = u.y[2]; t->z[1] = u.z[2]; memcpy(t->rgb[1], u.rgb[2], sizeof t->rgb[1]);
      t->x[2] = u.x[1]; t->y[2] = u.y[1]; t->z[2] = u.z[1]; memcpy(t->rgb[2], u.rgb[1], sizeof t->rgb[2]);
      t->area2 = -u.area2;
    }
    if (t->area2 <= 0) continue;
    total_area2 += t->area2;
    num_pieces++;
  }
  if (num_pieces == 0) return;
  s->area_sum += (double)total_area2 / (double)SUBPIXEL_AREA2;
  s->area_count++;
  if (total_area2 < SUBPIXEL_AREA2) {
    s->subpixel++;
    if (setup->subpixel_mode == SUBPIXEL_DISCARD) {
      s->subpixel_discarded++;
      return;
    }
  }
  if (setup->geometry_only) return;
  int drew = 0;
  uint32_t* list = zbuf->active;
  int64_t* listed = &zbuf->active_count;
  for (int p = 0; p < num_pieces; p++) {
    int i0, i1, j0, j1;
    int32_t xmin, xmax, ymin, ymax;
    if (!raster_bbox(pieces[p].x, pieces[p].y, zbuf->width, zbuf->height, &i0, &i1, &j0, &j1, &xmin,
                     &xmax, &ymin, &ymax))
      continue;
    drew = 1;
    const RasterTriangle* t = &pieces[p];
    int64_t *fr = &s->fragments, *wr = &s->fragments_written, *em = &s->fragments_emitted;
    if (sink && list) raster_scan(t, i0, i1, j0, j1, zbuf, sink, 1, fr, wr, em, 1, list, listed);
    else if (sink) raster_scan(t, i0, i1, j0, j1, zbuf, sink, 1, fr, wr, em, 0, 0, 0);
    else if (list) raster_scan(t, i0, i1, j0, j1, zbuf, sink, 0, fr, wr, em, 1, list, listed);
    else raster_scan(t, i0, i1, j0, j1, zbuf, sink, 0, fr, wr, em, 0, 0, 0);
  }
  if (drew)
    s->rasterised++;
  else
    s->no_pixel++;
}

/* Triangles are taken in blocks: each pass over a block keeps the survivors of its test in a
 * compacted list without a branch (the index is always written, the count advanced by 0 or 1),
 * so the outcomes of the back-face and "covers a pixel centre" tests, which no branch predictor
 * can guess, cost no mispredicted branches. */
#define RENDER_BLOCK 128

/* A triangle that will produce fragments, between the snap and the lighting. */
struct Candidate {
  RasterTriangle tri;     /* snapped, counter-clockwise; colours filled by the lighting */
  EdgeSetup edges;        /* at the centre of (i0, j0) */
  int32_t i0, i1, j0, j1; /* pixel-centre box */
  int32_t index;          /* in the block */
  int32_t v1;             /* scene vertex at raster vertex 1 (2 when the order was flipped) */
  int32_t small;          /* box of at most RASTER_SMALL x RASTER_SMALL pixels */
  uint32_t mask;          /* then: its covered centres (raster_cover_small) */
};

/* The frame's constants of the passes below, set once per call: the columns of mvp, the guard
 * band and the window mapping as vectors, the eye, and the settings the passes branch on. */
struct LoopFrame {
  v4f col0, col1, col2, col3;
  v4f guard_limit, window_scale, window_offset, round_magic, one;
  float ex, ey, ez;
  int cull, discard, geometry_only;
  int width, height;
  int32_t screen_x, screen_y;
};

/* The counts of the unclipped path over a call. The passes count in their own locals (registers
 * in their loops: measured, a struct counted into inside the loops was slower) and add to these
 * once per block; the clipped path counts into a RenderStats, whose address it takes. */
struct LoopCounts {
  int64_t culled, rejected, subpixel, subpixel_discarded, no_pixel;
  int64_t rasterised, fragments, written, emitted, area_count;
  int64_t area_fixed; /* sum of area2, exact */
  int64_t lit;
};

#define RENDER_INLINE static inline __attribute__((always_inline))

RENDER_INLINE void loop_frame_init(const FrameSetup* setup, const WindowMap* map, const ZBuffer* zbuf,
                                   LoopFrame* lf) {
  const float* m = setup->mvp;
  lf->col0 = (v4f){m[0], m[1], m[2], m[3]};
  lf->col1 = (v4f){m[4], m[5], m[6], m[7]};
  lf->col2 = (v4f){m[8], m[9], m[10], m[11]};
  lf->col3 = (v4f){m[12], m[13], m[14], m[15]};
  lf->guard_limit = (v4f){CLIP_GUARD_BAND, CLIP_GUARD_BAND, 1.0f, INFINITY};
  lf->window_scale = (v4f){map->scale_x, map->scale_y, 0.5f, 0.0f};
  lf->window_offset = (v4f){map->offset_x, map->offset_y, 0.5f, 0.0f};
  lf->round_magic = (v4f){SNAP_ROUND_MAGIC, SNAP_ROUND_MAGIC, 0.0f, 0.0f};
  lf->one = (v4f){1.0f, 1.0f, 1.0f, 1.0f};
  lf->ex = setup->eye_world[0];
  lf->ey = setup->eye_world[1];
  lf->ez = setup->eye_world[2];
  lf->cull = setup->cull_backfaces != 0;
  lf->discard = setup->subpixel_mode == SUBPIXEL_DISCARD;
  lf->geometry_only = setup->geometry_only;
  lf->width = zbuf->width;
  lf->height = zbuf->height;
  lf->screen_x = lf->width * RASTER_ONE;
  lf->screen_y = lf->height * RASTER_ONE;
}

/* 1-2: face normal, back-face culling seen from the eye (exact for perspective); the indices of
 * the front faces into front. */
RENDER_INLINE int cull_block(const LoopFrame* lf, const Triangle* block, int n, int32_t front[]) {
  int num_front = 0;
  for (int i = 0; i < n; i++) {
    const float* p0 = block[i].v[0];
    const float* p1 = block[i].v[1];
    const float* p2 = block[i].v[2];
    const float ax = p1[0] - p0[0], ay = p1[1] - p0[1], az = p1[2] - p0[2];
    const float bx = p2[0] - p0[0], by = p2[1] - p0[1], bz = p2[2] - p0[2];
    const float nx = ay * bz - az * by, ny = az * bx - ax * bz, nz = ax * by - ay * bx;
    const float facing = nx * (lf->ex - p0[0]) + ny * (lf->ey - p0[1]) + nz * (lf->ez - p0[2]);
    front[num_front] = i;
    num_front += (!lf->cull) | (facing > 0.0f);
  }
  return num_front;
}

/* 4-5: transformation, classification, snap, subpixel rule, pixel-centre box, for the front
 * faces of a block. The triangles that will produce fragments into cand; those not inside the
 * guard band go the clipped path (counted in s). The counters are the function's own locals
 * (registers in the loop), added to n once per block. */
RENDER_INLINE int snap_block(const FrameSetup* setup, const WindowMap* map, const LoopFrame* lf,
                             const Triangle* block, const int32_t front[], int num_front, ZBuffer* zbuf,
                             PixelSink* sink, RenderStats* s, LoopCounts* n, Candidate cand[]) {
  int64_t n_rejected = 0, n_subpixel = 0, n_subpixel_discarded = 0, n_no_pixel = 0, area_count = 0;
  int64_t area_fixed = 0;
  int num_cand = 0;
  for (int f = 0; f < num_front; f++) {
    const int i = front[f];
    const Triangle* tri = &block[i];
    v4f clip[3];
    for (int k = 0; k < 3; k++) {
      const float* p = tri->v[k];
      clip[k] = lf->col0 * p[0] + lf->col1 * p[1] + lf->col2 * p[2] + lf->col3;
    }
    /* inside the guard band and between near and far (which implies w > 0) -> accepted */
    v4i inside = v4_inside(clip[0], lf->guard_limit) & v4_inside(clip[1], lf->guard_limit) &
                 v4_inside(clip[2], lf->guard_limit);
    if (!(inside[0] & inside[1] & inside[2] & inside[3])) {
      float clip_xyzw[3][4];
      memcpy(clip_xyzw, clip, sizeof clip_xyzw);
      unsigned planes = classify(clip_xyzw);
      if (planes == CLIP_REJECT) {
        s->rejected++;
      } else {
        s->clipped++;
        float normal[3];
        face_normal(tri, normal);
        render_clipped(setup, map, tri, normal, clip_xyzw, planes, zbuf, sink, s);
      }
      continue;
    }
    /* the snap: perspective divide, viewport, round to fixed point; window depth */
    int32_t sx[3], sy[3];
    float sz[3];
    const v4f w = {clip[0][3], clip[1][3], clip[2][3], 1.0f};
    const v4f inv_w = lf->one / w; /* the three divisions in one */
    for (int k = 0; k < 3; k++) {
      const v4f window = clip[k] * inv_w[k] * lf->window_scale + lf->window_offset;
      const v4f rounded = (window + lf->round_magic) - lf->round_magic;
      sx[k] = (int32_t)rounded[0];
      sy[k] = (int32_t)rounded[1];
      sz[k] = window[2];
    }
    const int64_t area2 = raster_area2(sx, sy);
    /* culling on: only counter-clockwise survives the snap; off: clockwise is flipped */
    const int flip = area2 < 0;
    const int64_t area_abs = flip ? -area2 : area2;
    int keep = lf->cull ? area2 > 0 : area2 != 0;
    area_fixed += keep ? area_abs : 0;
    area_count += keep;
    const int subpixel = keep & (area_abs < SUBPIXEL_AREA2);
    n_subpixel += subpixel;
    const int dropped = subpixel & lf->discard;
    n_subpixel_discarded += dropped;
    n_no_pixel += !keep;
    keep &= !dropped;
    const int v1 = flip ? 2 : 1, v2 = 3 - v1;
    Candidate* c = &cand[num_cand];
    RasterTriangle* rt = &c->tri;
    rt->x[0] = sx[0]; rt->y[0] = sy[0]; rt->z[0] = sz[0];
    rt->x[1] = sx[v1]; rt->y[1] = sy[v1]; rt->z[1] = sz[v1];
    rt->x[2] = sx[v2]; rt->y[2] = sy[v2]; rt->z[2] = sz[v2];
    rt->area2 = area_abs;
    c->index = i;
    c->v1 = v1;
    int32_t xmin, xmax, ymin, ymax;
    const int has_pixel = raster_bbox(rt->x, rt->y, lf->width, lf->height, &c->i0, &c->i1, &c->j0, &c->j1,
                                      &xmin, &xmax, &ymin, &ymax);
    const int off = (xmax < 0) | (xmin > lf->screen_x) | (ymax < 0) | (ymin > lf->screen_y);
    const int beyond = (!has_pixel) & off;
    n_rejected += keep & beyond;
    n_no_pixel += keep & (!has_pixel) & !beyond;
    num_cand += keep & has_pixel;
  }
  n->rejected += n_rejected;
  n->subpixel += n_subpixel;
  n->subpixel_discarded += n_subpixel_discarded;
  n->no_pixel += n_no_pixel;
  n->area_count += area_count;
  n->area_fixed += area_fixed;
  return num_cand;
}

/* A small box: which centres are really covered, before any lighting; the indices of the
 * candidates that cover one into covering. */
RENDER_INLINE int cover_block(Candidate cand[], int num_cand, int32_t covering[]) {
  int num_covering = 0;
  for (int k = 0; k < num_cand; k++) {
    Candidate* c = &cand[k];
    const int nx = c->i1 - c->i0 + 1, ny = c->j1 - c->j0 + 1;
    c->small = (nx <= RASTER_SMALL) & (ny <= RASTER_SMALL);
    int covers = 1;
    if (c->small) {
      raster_edges(&c->tri, c->i0, c->j0, &c->edges);
      c->mask = raster_cover_small(&c->edges, nx, ny);
      covers = c->mask != 0u;
    }
    covering[num_covering] = k;
    num_covering += covers;
  }
  return num_covering;
}

/* 3: lighting, only for triangles that will produce fragments; 6-7: scan conversion. With
 * with_list the list's count is a local too (in memory it could alias the pixels). */
RENDER_INLINE void light_and_scan_block(const FrameSetup* setup, const LoopFrame* lf, const Triangle* block,
                                        Candidate cand[], const int32_t covering[], int num_covering,
                                        ZBuffer* zbuf, PixelSink* sink, const int with_sink,
                                        const int with_list, LoopCounts* n) {
  int64_t n_rasterised = 0, n_fragments = 0, n_written = 0, n_emitted = 0; /* registers, as above */
  uint32_t* list = with_list ? zbuf->active : 0;
  int64_t n_listed = with_list ? zbuf->active_count : 0;
  for (int q = 0; q < num_covering; q++) {
    Candidate* c = &cand[covering[q]];
    const Triangle* tri = &block[c->index];
    float normal[3];
    face_normal(tri, normal);
    light_triangle(setup, normal, tri->v[0], tri->v[c->v1], tri->v[3 - c->v1], tri->rgb, c->tri.rgb);
    if (lf->geometry_only) continue;
    n_rasterised++;
    if (c->small)
      raster_small(&c->tri, &c->edges, c->mask, c->i0, c->j0, zbuf, sink, with_sink, &n_fragments,
                   &n_written, &n_emitted, with_list, list, &n_listed);
    else
      raster_scan(&c->tri, c->i0, c->i1, c->j0, c->j1, zbuf, sink, with_sink, &n_fragments,
                  &n_written, &n_emitted, with_list, list, &n_listed);
  }
  if (with_list) zbuf->active_count = n_listed;
  n->rasterised += n_rasterised;
  n->fragments += n_fragments;
  n->written += n_written;
  n->emitted += n_emitted;
}

/* The unclipped path's counts into s, which holds the clipped path's. */
RENDER_INLINE void add_counts(const LoopCounts* n, long count, RenderStats* s) {
  s->triangles_in = count;
  s->culled += n->culled;
  s->rejected += n->rejected;
  s->subpixel += n->subpixel;
  s->subpixel_discarded += n->subpixel_discarded;
  s->no_pixel += n->no_pixel;
  s->rasterised += n->rasterised;
  s->fragments += n->fragments;
  s->fragments_written += n->written;
  s->fragments_emitted += n->emitted;
  s->lit += n->lit;
  s->area_sum += (double)n->area_fixed / (double)SUBPIXEL_AREA2;
  s->area_count += n->area_count;
  s->trivially_accepted = s->triangles_in - s->culled - s->rejected - s->clipped;
}

RENDER_INLINE void render_loop(const FrameSetup* setup, const Triangle* tris, long count, ZBuffer* zbuf,
                               PixelSink* sink, RenderStats* stats, const int with_sink, const int with_list) {
  RenderStats s; /* the clipped path's counts */
  render_stats_clear(&s);
  WindowMap map;
  window_map_init(setup, &map);
  LoopFrame lf;
  loop_frame_init(setup, &map, zbuf, &lf);
  LoopCounts n;
  memset(&n, 0, sizeof n);
  int32_t front[RENDER_BLOCK], covering[RENDER_BLOCK];
  Candidate cand[RENDER_BLOCK];

  for (long base = 0; base < count; base += RENDER_BLOCK) {
    const Triangle* block = tris + base;
    const int block_n = count - base < RENDER_BLOCK ? (int)(count - base) : RENDER_BLOCK;
    const int num_front = cull_block(&lf, block, block_n, front);
    n.culled += block_n - num_front;
    const int num_cand =
        snap_block(setup, &map, &lf, block, front, num_front, zbuf, with_sink ? sink : 0, &s, &n, cand);
    const int num_covering = cover_block(cand, num_cand, covering);
    n.no_pixel += num_cand - num_covering;
    n.lit += num_covering;
    light_and_scan_block(setup, &lf, block, cand, covering, num_covering, zbuf, sink, with_sink, with_list, &n);
    if (n.area_fixed > ((int64_t)1 << 62)) { /* area2 < 2^46 (raster.h), so a block adds < 2^53 */
      s.area_sum += (double)n.area_fixed / (double)SUBPIXEL_AREA2;
      n.area_fixed = 0;
    }
  }
  /* what is staged goes before the counts: a buffer it fills leaves with the chunk's rendering
   * not yet counted, as when each fragment went at once (the simulated clocks charge so) */
  if (with_sink) pixel_sink_flush(sink);
  add_counts(&n, count, &s);
  render_stats_add(stats, &s);
}

#define RENDER_OWN static __attribute__((noinline))
RENDER_OWN void render_loop_listed(const FrameSetup* setup, const Triangle* tris, long count, ZBuffer* zbuf,
                                   RenderStats* stats) {
  render_loop(setup, tris, count, zbuf, 0, stats, 0, 1);
}
RENDER_OWN void render_loop_sink_listed(const FrameSetup* setup, const Triangle* tris, long count, ZBuffer* zbuf,
                                        PixelSink* sink, RenderStats* stats) {
  render_loop(setup, tris, count, zbuf, sink, stats, 1, 1);
}

void render_triangles(const FrameSetup* setup, const Triangle* tris, long count, ZBuffer* zbuf,
                      PixelSink* sink, RenderStats* stats) {
  if (count <= 0) return;
  if (setup->render_fn) {
    /* trades chosen by the user (RenderSettings::render_fn): the configurable renderer draws */
    setup->render_fn(setup, tris, count, zbuf, sink, stats); /* which hands over what it staged */
    return;
  }
  /* one instantiation per (sink, list); the two without a list are inlined here as they were
   * before the list existed (the one-node renderer's has neither test, and its code is the
   * same: measured as fast, where four bodies in one function or a load of the old key hoisted
   * out of the depth test cost 1-4% in render_bench), the two with a list are functions */
  if (zbuf->active) {
    if (sink) render_loop_sink_listed(setup, tris, count, zbuf, sink, stats);
    else render_loop_listed(setup, tris, count, zbuf, stats);
  } else if (sink) {
    render_loop(setup, tris, count, zbuf, sink, stats, 1, 0);
  } else {
    render_loop(setup, tris, count, zbuf, 0, stats, 0, 0);
  }
}

void pixel_sink_rows(const uint8_t* mask, int width, int height, uint8_t* rows) {
  for (int y = 0; y < height; y++) {
    const uint8_t* m = mask + (size_t)y * width;
    int any = 0, all = 1;
    for (int x = 0; x < width; x++) {
      any |= m[x] != 0;
      all &= m[x] != 0;
    }
    rows[y] = all ? 1 : any ? PIXEL_SINK_ROW_MIXED : 0;
  }
}
