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

/* Perspective divide, viewport, snap; z to window depth with glDepthRange(0, 1). */
static inline void snap_vertex(const WindowMap* map, float x, float y, float z, float w,
                               int32_t* xi, int32_t* yi, float* zw) {
  const float inv_w = 1.0f / w;
  *xi = (int32_t)lrintf(x * inv_w * map->scale_x + map->offset_x);
  *yi = (int32_t)lrintf(y * inv_w * map->scale_y + map->offset_y);
  *zw = z * inv_w * 0.5f + 0.5f;
}

/* A triangle that needed clipping: light, clip, then each piece of the fan like any triangle. */
static void render_clipped(const FrameSetup* setup, const WindowMap* map, const Triangle* tri,
                           const float normal[3], const float clip_xyzw[3][4], unsigned planes,
                           ZBuffer* zbuf, PixelSink* sink, RenderStats* s) {
  ClipVertex in[3], poly[CLIP_MAX_VERTICES];
  float len = sqrtf(normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2]);
  float unit[3] = {normal[0] / len, normal[1] / len, normal[2] / len};
  for (int k = 0; k < 3; k++) {
    in[k].x = clip_xyzw[k][0];
    in[k].y = clip_xyzw[k][1];
    in[k].z = clip_xyzw[k][2];
    in[k].w = clip_xyzw[k][3];
    light_vertex(setup, unit, tri->v[k], tri->rgb, in[k].rgb);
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
  for (int p = 0; p < num_pieces; p++) {
    int i0, i1, j0, j1;
    if (!raster_bbox(pieces[p].x, pieces[p].y, zbuf->width, zbuf->height, &i0, &i1, &j0, &j1)) continue;
    drew = 1;
    if (sink)
      raster_scan(&pieces[p], i0, i1, j0, j1, zbuf, sink, 1, &s->fragments, &s->fragments_written,
                  &s->fragments_emitted);
    else
      raster_scan(&pieces[p], i0, i1, j0, j1, zbuf, sink, 0, &s->fragments, &s->fragments_written,
                  &s->fragments_emitted);
  }
  if (drew)
    s->rasterised++;
  else
    s->no_pixel++;
}

static inline __attribute__((always_inline)) void render_loop(const FrameSetup* setup,
                                                              const Triangle* tris, long count,
                                                              ZBuffer* zbuf, PixelSink* sink,
                                                              RenderStats* stats,
                                                              const int with_sink) {
  RenderStats s;
  render_stats_clear(&s);
  WindowMap map;
  window_map_init(setup, &map);
  const float* m = setup->mvp;
  const float ex = setup->eye_world[0], ey = setup->eye_world[1], ez = setup->eye_world[2];
  const int cull = setup->cull_backfaces;
  const int discard = setup->subpixel_mode == SUBPIXEL_DISCARD;
  const int geometry_only = setup->geometry_only;
  const int width = zbuf->width, height = zbuf->height;
  s.triangles_in = count;

  for (long t = 0; t < count; t++) {
    const Triangle* tri = &tris[t];
    const float* p0 = tri->v[0];
    const float* p1 = tri->v[1];
    const float* p2 = tri->v[2];
    /* 1: face normal */
    const float ax = p1[0] - p0[0], ay = p1[1] - p0[1], az = p1[2] - p0[2];
    const float bx = p2[0] - p0[0], by = p2[1] - p0[1], bz = p2[2] - p0[2];
    float normal[3] = {ay * bz - az * by, az * bx - ax * bz, ax * by - ay * bx};
    /* 2: back-face culling, seen from the eye (exact for perspective) */
    const float facing = normal[0] * (ex - p0[0]) + normal[1] * (ey - p0[1]) + normal[2] * (ez - p0[2]);
    if (cull && !(facing > 0.0f)) {
      s.culled++;
      continue;
    }
    /* 4: perspective transformation */
    float clip[3][4];
    for (int k = 0; k < 3; k++) {
      const float* p = tri->v[k];
      clip[k][0] = m[0] * p[0] + m[4] * p[1] + m[8] * p[2] + m[12];
      clip[k][1] = m[1] * p[0] + m[5] * p[1] + m[9] * p[2] + m[13];
      clip[k][2] = m[2] * p[0] + m[6] * p[1] + m[10] * p[2] + m[14];
      clip[k][3] = m[3] * p[0] + m[7] * p[1] + m[11] * p[2] + m[15];
    }
    /* 5: outside one screen plane -> rejected; beyond the guard band or near/far -> clipped */
    unsigned out_all = 63u, guard_any = 0u, not_a_number = 0u;
    for (int k = 0; k < 3; k++) {
      const float x = clip[k][0], y = clip[k][1], z = clip[k][2], w = clip[k][3];
      const float gw = CLIP_GUARD_BAND * w;
      /* bits as CLIP_LEFT .. CLIP_FAR; out: beyond the screen, guard: beyond the guard band */
      unsigned out = (x < -w ? 1u : 0u) | (x > w ? 2u : 0u) | (y < -w ? 4u : 0u) |
                     (y > w ? 8u : 0u) | (z < -w ? 16u : 0u) | (z > w ? 32u : 0u);
      unsigned guard = (x < -gw ? 1u : 0u) | (x > gw ? 2u : 0u) | (y < -gw ? 4u : 0u) |
                       (y > gw ? 8u : 0u) | (out & 48u);
      not_a_number |= !(x == x && y == y && z == z && w == w);
      out_all &= out;
      guard_any |= guard;
    }
    if (out_all | not_a_number) {
      s.rejected++;
      continue;
    }
    if (guard_any) {
      s.clipped++;
      render_clipped(setup, &map, tri, normal, clip, guard_any, zbuf, with_sink ? sink : 0, &s);
      continue;
    }
    s.trivially_accepted++;
    RasterTriangle rt;
    for (int k = 0; k < 3; k++)
      snap_vertex(&map, clip[k][0], clip[k][1], clip[k][2], clip[k][3], &rt.x[k], &rt.y[k], &rt.z[k]);
    int64_t area2 = raster_area2(rt.x, rt.y);
    int v1 = 1, v2 = 2; /* which scene vertex sits at raster vertex 1 and 2 */
    if (area2 <= 0) {
      if (cull || area2 == 0) { /* snapped to a line, or flipped by the snap */
        s.no_pixel++;
        continue;
      }
      int32_t tx = rt.x[1], ty = rt.y[1];
      float tz = rt.z[1];
      rt.x[1] = rt.x[2]; rt.y[1] = rt.y[2]; rt.z[1] = rt.z[2];
      rt.x[2] = tx; rt.y[2] = ty; rt.z[2] = tz;
      area2 = -area2;
      v1 = 2;
      v2 = 1;
    }
    rt.area2 = area2;
    s.area_sum += (double)area2 * (1.0 / (double)SUBPIXEL_AREA2);
    s.area_count++;
    if (area2 < SUBPIXEL_AREA2) {
      s.subpixel++;
      if (discard) {
        s.subpixel_discarded++;
        continue;
      }
    }
    int i0, i1, j0, j1;
    if (!raster_bbox(rt.x, rt.y, width, height, &i0, &i1, &j0, &j1)) {
      s.no_pixel++;
      continue;
    }
    /* 3: lighting, only now that the triangle will produce fragments */
    const float inv_len = 1.0f / sqrtf(normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2]);
    const float unit[3] = {normal[0] * inv_len, normal[1] * inv_len, normal[2] * inv_len};
    light_vertex(setup, unit, p0, tri->rgb, rt.rgb[0]);
    light_vertex(setup, unit, tri->v[v1], tri->rgb, rt.rgb[1]);
    light_vertex(setup, unit, tri->v[v2], tri->rgb, rt.rgb[2]);
    if (geometry_only) continue;
    s.rasterised++;
    /* 6-7 */
    raster_scan(&rt, i0, i1, j0, j1, zbuf, sink, with_sink, &s.fragments, &s.fragments_written,
                &s.fragments_emitted);
  }
  render_stats_add(stats, &s);
}

void render_triangles(const FrameSetup* setup, const Triangle* tris, long count, ZBuffer* zbuf,
                      PixelSink* sink, RenderStats* stats) {
  if (count <= 0) return;
  if (sink)
    render_loop(setup, tris, count, zbuf, sink, stats, 1);
  else
    render_loop(setup, tris, count, zbuf, 0, stats, 0);
}
