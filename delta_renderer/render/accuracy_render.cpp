/* accuracy_render.cpp: §3.2 steps 1-7 with switchable accuracy trades (accuracy_render.h).
 *
 * The order of the steps is the paper's: face normal and culling (world space, double), lighting
 * at the vertices (or, per pixel, at the perspective-correct world position of each fragment),
 * transformation to clip space, clipping against near and far in homogeneous coordinates, divide
 * and viewport, optional snap, subpixel rule, scan conversion with the top-left rule and the
 * depth test. Interpolation as in raster.h: screen-space barycentrics (window depth and the
 * reversed depth near/w are affine in screen space, so this is exact for the triangle).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "accuracy_render.h"

void accuracy_config_reference(AccuracyConfig* c) {
  memset(c, 0, sizeof *c);
  c->subpixel_bits = 0;
  c->depth_format = ACC_DEPTH_DOUBLE;
  c->per_pixel_lighting = 1;
}

void accuracy_config_fast(AccuracyConfig* c) {
  memset(c, 0, sizeof *c);
  c->subpixel_bits = 8;
  c->depth_format = ACC_DEPTH_FLOAT32;
  c->float_transform = 1;
}

int acc_buffer_alloc(AccBuffer* buf, int width, int height, char* err, size_t errlen) {
  memset(buf, 0, sizeof *buf);
  if (width < RENDER_MIN_RES || width > RENDER_MAX_RES || height < RENDER_MIN_RES || height > RENDER_MAX_RES) {
    snprintf(err, errlen, "resolution %d x %d out of range (%d to %d)", width, height, RENDER_MIN_RES, RENDER_MAX_RES);
    return -1;
  }
  size_t n = (size_t)width * height;
  buf->depth = (double*)malloc(n * sizeof(double));
  buf->rgba = (uint32_t*)malloc(n * sizeof(uint32_t));
  buf->tri_id = (int64_t*)malloc(n * sizeof(int64_t));
  if (!buf->depth || !buf->rgba || !buf->tri_id) {
    acc_buffer_free(buf);
    snprintf(err, errlen, "out of memory for a %d x %d accuracy buffer", width, height);
    return -1;
  }
  buf->width = width;
  buf->height = height;
  acc_buffer_clear(buf);
  return 0;
}

void acc_buffer_clear(AccBuffer* buf) {
  size_t n = (size_t)buf->width * buf->height;
  for (size_t i = 0; i < n; i++) {
    buf->depth[i] = INFINITY;
    buf->rgba[i] = 0;
    buf->tri_id[i] = -1;
  }
}

void acc_buffer_free(AccBuffer* buf) {
  free(buf->depth);
  free(buf->rgba);
  free(buf->tri_id);
  memset(buf, 0, sizeof *buf);
}

static uint8_t background_channel(float v) {
  v = v < 0.0f ? 0.0f : (v > 1.0f ? 1.0f : v);
  return (uint8_t)(v * 255.0f + 0.5f);
}

void acc_buffer_resolve(const AccBuffer* buf, const float background[3], uint8_t* rgb) {
  size_t n = (size_t)buf->width * buf->height;
  for (size_t i = 0; i < n; i++) {
    if (buf->tri_id[i] < 0) {
      for (int c = 0; c < 3; c++) rgb[3 * i + c] = background_channel(background[c]);
    } else {
      for (int c = 0; c < 3; c++) rgb[3 * i + c] = (uint8_t)(buf->rgba[i] >> (8 * c));
    }
  }
}

/* Where the fragments go: an AccBuffer (with ids) or the 8-byte pixels of a ZBuffer. */
struct AccTarget {
  AccBuffer* buf;
  ZBuffer* zbuf;
  PixelSink* sink;
  int width, height;
};

struct AccVertex {
  double clip[4];
  double world[3];
  double rgb[3]; /* Gouraud: lit colour 0..255 */
};

struct AccContext {
  const FrameSetup* setup;
  const AccuracyConfig* config;
  AccTarget* target;
  RenderStats* stats;
  double near_z, far_z;
};

static void light_point(const FrameSetup* setup, const double n[3], const double p[3], const float kd[3],
                        double out[3]) {
  double sum[3] = {setup->ambient, setup->ambient, setup->ambient};
  for (int l = 0; l < setup->num_lights; l++) {
    double L[3] = {setup->light_world[l][0] - p[0], setup->light_world[l][1] - p[1], setup->light_world[l][2] - p[2]};
    double len = sqrt(L[0] * L[0] + L[1] * L[1] + L[2] * L[2]);
    double n_dot_l = n[0] * L[0] + n[1] * L[1] + n[2] * L[2];
    if (!(n_dot_l > 0.0) || !(len > 0.0)) continue;
    for (int c = 0; c < 3; c++) sum[c] += setup->light_rgb[l][c] * (n_dot_l / len);
  }
  for (int c = 0; c < 3; c++) {
    double v = kd[c] * sum[c];
    out[c] = (v > 1.0 ? 1.0 : v) * 255.0;
  }
}

static uint32_t channel(double v) {
  v = v > 0.0 ? v : 0.0;
  v = v < 255.0 ? v : 255.0;
  return (uint32_t)(v + 0.5);
}

/* A quantised depth is an integer below 2^bits: v = 1 (only the reversed depth on the near
 * plane reaches it) joins the top step, so that every quantised key is m / 2^bits with a
 * bits-wide m, which DPF's compact pixels carry exactly (pixel.h). */
static double quantise(double v, int format) {
  switch (format) {
    case ACC_DEPTH_FLOAT32: return (double)(float)v;
    case ACC_DEPTH_Q24: return fmin(floor(v * 16777216.0), 16777215.0);
    case ACC_DEPTH_Q16: return fmin(floor(v * 65536.0), 65535.0);
    default: return v;
  }
}

/* The depth of the 8-byte key for a compared depth (accuracy_render.h): the key order is the
 * order of the compared depths, so that a ZBuffer of any trades composes like any other. */
static float zbuffer_key_depth(double depth, const AccuracyConfig* cf) {
  if (!cf->depth_reversed) {
    switch (cf->depth_format) {
      case ACC_DEPTH_Q24: return (float)(quantise(depth, ACC_DEPTH_Q24) * (1.0 / 16777216.0));
      case ACC_DEPTH_Q16: return (float)(quantise(depth, ACC_DEPTH_Q16) * (1.0 / 65536.0));
      default: return (float)depth;
    }
  }
  /* reversed: d in (0, 1], nearer is larger; the key must be smaller for nearer: the step
   * (2^bits - 1) - q, as m / 2^bits like the standard mapping's */
  switch (cf->depth_format) {
    case ACC_DEPTH_Q24: return (float)((16777215.0 - quantise(depth, ACC_DEPTH_Q24)) * (1.0 / 16777216.0));
    case ACC_DEPTH_Q16: return (float)((65535.0 - quantise(depth, ACC_DEPTH_Q16)) * (1.0 / 65536.0));
    default: {
      const float d = (float)depth;
      uint32_t bits;
      memcpy(&bits, &d, sizeof bits);
      const uint32_t one = 0x3F800000u; /* bits of 1.0f */
      bits = bits > one ? 0u : one - bits;
      float key;
      memcpy(&key, &bits, sizeof key);
      return key;
    }
  }
}

/* A screen-space triangle ready for scan conversion (counter-clockwise, y up). */
struct AccTri {
  double x[3], y[3];
  double depth[3];    /* standard window depth, or near / w (reversed) */
  double inv_w[3];
  double world[3][3];
  double rgb[3][3];
  double area2;
};

static void scan(AccContext* ctx, const AccTri* t, const double normal[3], const float kd[3], int64_t id) {
  const AccuracyConfig* cf = ctx->config;
  AccTarget* tg = ctx->target;
  double xmin = fmin(t->x[0], fmin(t->x[1], t->x[2])), xmax = fmax(t->x[0], fmax(t->x[1], t->x[2]));
  double ymin = fmin(t->y[0], fmin(t->y[1], t->y[2])), ymax = fmax(t->y[0], fmax(t->y[1], t->y[2]));
  double a = ceil(xmin - 0.5), b = floor(xmax - 0.5), c = ceil(ymin - 0.5), d = floor(ymax - 0.5);
  a = a < 0 ? 0 : a;
  c = c < 0 ? 0 : c;
  b = b > tg->width - 1 ? tg->width - 1 : b;
  d = d > tg->height - 1 ? tg->height - 1 : d;
  if (!(a <= b && c <= d)) return;
  int bias[3];
  for (int k = 0; k < 3; k++) {
    int p = (k + 1) % 3, q = (k + 2) % 3;
    double dx = t->x[q] - t->x[p], dy = t->y[q] - t->y[p];
    bias[k] = (dy < 0) || (dy == 0 && dx < 0); /* top-left edge keeps centres on it */
  }
  const double inv_area = 1.0 / t->area2;
  for (int j = (int)c; j <= (int)d; j++) {
    const double py = j + 0.5;
    for (int i = (int)a; i <= (int)b; i++) {
      const double px = i + 0.5;
      double e[3];
      int inside = 1;
      for (int k = 0; k < 3; k++) {
        int p = (k + 1) % 3, q = (k + 2) % 3;
        e[k] = (t->x[q] - t->x[p]) * (py - t->y[p]) - (t->y[q] - t->y[p]) * (px - t->x[p]);
        inside &= e[k] > 0.0 || (e[k] == 0.0 && bias[k]);
      }
      if (!inside) continue;
      ctx->stats->fragments++;
      const double b0 = e[0] * inv_area, b1 = e[1] * inv_area, b2 = e[2] * inv_area;
      const double depth = t->depth[0] * b0 + t->depth[1] * b1 + t->depth[2] * b2;
      double key;
      if (cf->depth_reversed) {
        if (!(depth > 0.0 && depth <= 1.0)) continue;
        key = -quantise(depth, cf->depth_format);
      } else {
        if (!(depth >= 0.0 && depth < 1.0)) continue;
        key = quantise(depth, cf->depth_format);
      }
      double rgb[3];
      if (cf->per_pixel_lighting) {
        const double w0 = b0 * t->inv_w[0], w1 = b1 * t->inv_w[1], w2 = b2 * t->inv_w[2];
        const double inv = 1.0 / (w0 + w1 + w2);
        double p[3];
        for (int k = 0; k < 3; k++) p[k] = (w0 * t->world[0][k] + w1 * t->world[1][k] + w2 * t->world[2][k]) * inv;
        light_point(ctx->setup, normal, p, kd, rgb);
      } else {
        for (int k = 0; k < 3; k++) rgb[k] = t->rgb[0][k] * b0 + t->rgb[1][k] * b1 + t->rgb[2][k] * b2;
      }
      const uint32_t colour = pack_rgba8(channel(rgb[0]), channel(rgb[1]), channel(rgb[2]), 255);
      const size_t index = (size_t)(tg->height - 1 - j) * tg->width + i;
      if (tg->buf) {
        AccBuffer* buf = tg->buf;
        const int wins = key < buf->depth[index] ||
                         (key == buf->depth[index] &&
                          (colour < buf->rgba[index] || (colour == buf->rgba[index] && id < buf->tri_id[index])));
        if (wins) {
          buf->depth[index] = key;
          buf->rgba[index] = colour;
          buf->tri_id[index] = id;
          ctx->stats->fragments_written++;
        }
      } else {
        const float kd = zbuffer_key_depth(depth, cf);
        const pixel_t k = pixel_make(kd, colour);
        ZBuffer* zb = tg->zbuf;
        if (kd < 1.0f && k < zb->pixels[index]) {
          if (zb->active && zb->pixels[index] == PIXEL_EMPTY) zb->active[zb->active_count++] = (uint32_t)index;
          zb->pixels[index] = k;
          ctx->stats->fragments_written++;
          if (tg->sink && tg->sink->remote_mask[index]) {
            /* at once: this renderer counts as it draws, so a later hand-over would find the
             * counts of fragments drawn after this one (the simulated clocks charge them) */
            pixel_sink_put(tg->sink, (uint32_t)index, k);
            pixel_sink_flush(tg->sink);
            ctx->stats->fragments_emitted++;
          }
        }
      }
    }
  }
}

/* Signed distance to a depth plane, >= 0 inside. OpenGL's planes are z >= -w (near) and
 * z <= w (far); with reversed depth they are w >= near and w <= far, tested on w alone, since
 * clip z carries the cancellation of the projection (-(f+n)/(f-n) z - 2fn/(f-n)) that
 * reversed depth avoids. */
static double plane_distance(const double clip[4], int far_plane, int reversed, double near_z, double far_z) {
  if (reversed) return far_plane ? far_z - clip[3] : clip[3] - near_z;
  return far_plane ? clip[3] - clip[2] : clip[3] + clip[2];
}

/* Clip a polygon against the near (far_plane 0) or far plane (Sutherland-Hodgman). */
static int clip_plane(const AccVertex* in, int n, int far_plane, int reversed, double near_z, double far_z,
                      AccVertex* out) {
  int m = 0;
  for (int k = 0; k < n; k++) {
    const AccVertex* p = &in[k];
    const AccVertex* q = &in[(k + 1) % n];
    const double dp = plane_distance(p->clip, far_plane, reversed, near_z, far_z);
    const double dq = plane_distance(q->clip, far_plane, reversed, near_z, far_z);
    if (dp >= 0) out[m++] = *p;
    if ((dp >= 0) != (dq >= 0)) {
      /* from the inside end, so that neighbours get the same point */
      const AccVertex* a = dp >= 0 ? p : q;
      const AccVertex* b = dp >= 0 ? q : p;
      const double da = dp >= 0 ? dp : dq, db = dp >= 0 ? dq : dp;
      const double t = da / (da - db);
      AccVertex* v = &out[m++];
      for (int c = 0; c < 4; c++) v->clip[c] = a->clip[c] + t * (b->clip[c] - a->clip[c]);
      for (int c = 0; c < 3; c++) v->world[c] = a->world[c] + t * (b->world[c] - a->world[c]);
      for (int c = 0; c < 3; c++) v->rgb[c] = a->rgb[c] + t * (b->rgb[c] - a->rgb[c]);
    }
  }
  return m;
}

/* Face normal and culling, in double in world space. The unit normal into unit; 0 when the
 * triangle stops here (back-facing, or no normal: counted). */
static int facing_normal(AccContext* ctx, const double p[3][3], double unit[3]) {
  const FrameSetup* setup = ctx->setup;
  RenderStats* st = ctx->stats;
  double u[3], v[3], n[3];
  for (int c = 0; c < 3; c++) {
    u[c] = p[1][c] - p[0][c];
    v[c] = p[2][c] - p[0][c];
  }
  n[0] = u[1] * v[2] - u[2] * v[1];
  n[1] = u[2] * v[0] - u[0] * v[2];
  n[2] = u[0] * v[1] - u[1] * v[0];
  const double facing = n[0] * (setup->eye_double[0] - p[0][0]) + n[1] * (setup->eye_double[1] - p[0][1]) +
                        n[2] * (setup->eye_double[2] - p[0][2]);
  if (setup->cull_backfaces && !(facing > 0.0)) {
    st->culled++;
    return 0;
  }
  const double len = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (!(len > 0.0) || !isfinite(len)) {
    st->no_pixel++;
    return 0;
  }
  for (int c = 0; c < 3; c++) unit[c] = n[c] / len;
  return 1;
}

/* The three vertices to clip space (float as the fast path, or double) and, per vertex lighting,
 * their lit colours. */
static void transform_and_light(const AccContext* ctx, const Triangle* tri, const double p[3][3],
                                const double unit[3], AccVertex poly[3]) {
  const FrameSetup* setup = ctx->setup;
  const AccuracyConfig* cf = ctx->config;
  for (int k = 0; k < 3; k++) {
    AccVertex* vx = &poly[k];
    memcpy(vx->world, p[k], sizeof vx->world);
    if (cf->float_transform) {
      const float* m = setup->mvp;
      float q[3] = {tri->v[k][0], tri->v[k][1], tri->v[k][2]};
      float col3[4] = {m[12], m[13], m[14], m[15]};
      if (cf->eye_relative) {
        /* the eye's translation folded into the matrix in double, the vertex taken relative to
         * the (float) eye: q - eye is exact (Sterbenz) for what is near the eye, where depth
         * needs the precision; far from the origin the float transform otherwise cancels */
        float cen[3] = {setup->eye_world[0], setup->eye_world[1], setup->eye_world[2]};
        for (int r = 0; r < 4; r++) {
          const double* md = setup->mvp_double;
          col3[r] = (float)(md[r] * cen[0] + md[4 + r] * cen[1] + md[8 + r] * cen[2] + md[12 + r]);
        }
        for (int c = 0; c < 3; c++) q[c] = q[c] - cen[c];
      }
      for (int r = 0; r < 4; r++) vx->clip[r] = (double)(m[r] * q[0] + m[4 + r] * q[1] + m[8 + r] * q[2] + col3[r]);
    } else {
      const double* m = setup->mvp_double;
      for (int r = 0; r < 4; r++) vx->clip[r] = m[r] * p[k][0] + m[4 + r] * p[k][1] + m[8 + r] * p[k][2] + m[12 + r];
    }
    if (!cf->per_pixel_lighting) light_point(setup, unit, p[k], tri->rgb, vx->rgb);
  }
}

/* Classification against the view volume, then clipping against near and far when needed (poly
 * in and out, tmp between the two planes). The vertex count, or 0 when rejected (counted). */
static int reject_or_clip(AccContext* ctx, AccVertex poly[8], AccVertex tmp[8]) {
  const AccuracyConfig* cf = ctx->config;
  RenderStats* st = ctx->stats;
  /* wholly outside one plane of the view volume: rejected */
  unsigned out_all = 63u, out_any = 0u;
  for (int k = 0; k < 3; k++) {
    const double* c = poly[k].clip;
    if (!(isfinite(c[0]) && isfinite(c[1]) && isfinite(c[2]) && isfinite(c[3]))) {
      st->rejected++;
      return 0;
    }
    const int rev = cf->depth_reversed;
    unsigned o = (c[0] < -c[3]) | (c[0] > c[3]) << 1 | (c[1] < -c[3]) << 2 | (c[1] > c[3]) << 3 |
                 (plane_distance(c, 0, rev, ctx->near_z, ctx->far_z) < 0) << 4 |
                 (plane_distance(c, 1, rev, ctx->near_z, ctx->far_z) < 0) << 5;
    out_all &= o;
    out_any |= o;
  }
  if (out_all) {
    st->rejected++;
    return 0;
  }
  int count = 3;
  if (out_any & 48u) {
    st->clipped++;
    count = clip_plane(poly, count, 0, cf->depth_reversed, ctx->near_z, ctx->far_z, tmp);
    count = clip_plane(tmp, count, 1, cf->depth_reversed, ctx->near_z, ctx->far_z, poly);
    if (count < 3) {
      st->rejected++;
      return 0;
    }
  } else {
    st->trivially_accepted++;
  }
  return count;
}

/* The polygon's vertices in window space. */
struct AccScreen {
  double x[8], y[8], depth[8], inv_w[8];
};

/* Divide, viewport, snap. 0 when a vertex is not in front of the eye (rejected: counted). */
static int snap_polygon(AccContext* ctx, const AccVertex* poly, int count, AccScreen* sc) {
  const FrameSetup* setup = ctx->setup;
  const AccuracyConfig* cf = ctx->config;
  const double scale = cf->subpixel_bits > 0 ? ldexp(1.0, cf->subpixel_bits) : 0.0;
  for (int k = 0; k < count; k++) {
    const double* c = poly[k].clip;
    if (!(c[3] > 0.0)) {
      ctx->stats->rejected++;
      return 0;
    }
    double wx, wy, wz, inv_w;
    if (cf->float_transform) {
      /* as the fast path: float divide and viewport */
      const float fw = (float)c[3], fi = 1.0f / fw;
      wx = (float)((float)c[0] * fi * (setup->viewport[2] * 0.5f) + (setup->viewport[0] + setup->viewport[2] * 0.5f));
      wy = (float)((float)c[1] * fi * (setup->viewport[3] * 0.5f) + (setup->viewport[1] + setup->viewport[3] * 0.5f));
      wz = cf->depth_reversed ? (double)((float)ctx->near_z * fi) : (double)((float)c[2] * fi * 0.5f + 0.5f);
      inv_w = fi;
    } else {
      inv_w = 1.0 / c[3];
      wx = c[0] * inv_w * (setup->viewport[2] * 0.5) + (setup->viewport[0] + setup->viewport[2] * 0.5);
      wy = c[1] * inv_w * (setup->viewport[3] * 0.5) + (setup->viewport[1] + setup->viewport[3] * 0.5);
      wz = cf->depth_reversed ? ctx->near_z * inv_w : c[2] * inv_w * 0.5 + 0.5;
    }
    if (scale > 0.0) {
      wx = nearbyint(wx * scale) / scale;
      wy = nearbyint(wy * scale) / scale;
    }
    sc->x[k] = wx;
    sc->y[k] = wy;
    sc->depth[k] = wz;
    sc->inv_w[k] = inv_w;
  }
  return 1;
}

/* The polygon as a fan from vertex 0, each piece counter-clockwise (clockwise ones flipped when
 * culling is off, dropped when on) and of positive area. The number of pieces; their summed area2
 * into total_area2. */
static int fan_pieces(const FrameSetup* setup, const AccVertex* poly, int count, const AccScreen* sc,
                      AccTri pieces[6], double* total_area2) {
  int num_pieces = 0;
  *total_area2 = 0.0;
  for (int k = 1; k + 1 < count; k++) {
    int idx[3] = {0, k, k + 1};
    AccTri* t = &pieces[num_pieces];
    for (int q = 0; q < 3; q++) {
      t->x[q] = sc->x[idx[q]];
      t->y[q] = sc->y[idx[q]];
      t->depth[q] = sc->depth[idx[q]];
      t->inv_w[q] = sc->inv_w[idx[q]];
      memcpy(t->world[q], poly[idx[q]].world, sizeof t->world[q]);
      memcpy(t->rgb[q], poly[idx[q]].rgb, sizeof t->rgb[q]);
    }
    t->area2 = (t->x[1] - t->x[0]) * (t->y[2] - t->y[0]) - (t->y[1] - t->y[0]) * (t->x[2] - t->x[0]);
    if (t->area2 < 0 && !setup->cull_backfaces) {
      AccTri s = *t;
      for (int q = 1; q < 3; q++) {
        t->x[q] = s.x[3 - q];
        t->y[q] = s.y[3 - q];
        t->depth[q] = s.depth[3 - q];
        t->inv_w[q] = s.inv_w[3 - q];
        memcpy(t->world[q], s.world[3 - q], sizeof t->world[q]);
        memcpy(t->rgb[q], s.rgb[3 - q], sizeof t->rgb[q]);
      }
      t->area2 = -s.area2;
    }
    if (!(t->area2 > 0.0)) continue;
    *total_area2 += t->area2;
    num_pieces++;
  }
  return num_pieces;
}

static void render_one(AccContext* ctx, const Triangle* tri, int64_t id) {
  const AccuracyConfig* cf = ctx->config;
  RenderStats* st = ctx->stats;
  st->triangles_in++;
  double p[3][3];
  for (int k = 0; k < 3; k++)
    for (int c = 0; c < 3; c++) p[k][c] = tri->v[k][c];
  double unit[3];
  if (!facing_normal(ctx, p, unit)) return;
  AccVertex poly[8], tmp[8];
  transform_and_light(ctx, tri, p, unit, poly);
  st->lit += !cf->per_pixel_lighting; /* per pixel: counted below, when a fragment is lit */
  const int count = reject_or_clip(ctx, poly, tmp);
  if (count == 0) return;
  AccScreen sc;
  if (!snap_polygon(ctx, poly, count, &sc)) return;
  AccTri pieces[6];
  double total_area2;
  const int num_pieces = fan_pieces(ctx->setup, poly, count, &sc, pieces, &total_area2);
  if (num_pieces == 0) {
    st->no_pixel++;
    return;
  }
  /* the subpixel rule, then scan conversion */
  st->area_sum += 0.5 * total_area2;
  st->area_count++;
  if (total_area2 < 2.0) {
    st->subpixel++;
    if (cf->subpixel_discard) {
      st->subpixel_discarded++;
      return;
    }
  }
  const int64_t before = st->fragments;
  for (int q = 0; q < num_pieces; q++) scan(ctx, &pieces[q], unit, tri->rgb, id);
  if (st->fragments > before) {
    st->rasterised++;
    st->lit += cf->per_pixel_lighting;
  } else {
    st->no_pixel++;
  }
}

static void render_range(const FrameSetup* setup, const AccuracyConfig* config, const Triangle* tris, long count,
                         int64_t first_id, AccTarget* target, RenderStats* stats) {
  RenderStats s;
  render_stats_clear(&s);
  AccContext ctx = {setup, config, target, &s, setup->near_double, setup->far_double};
  if (config->float_transform) {
    ctx.near_z = setup->near_z;
    ctx.far_z = setup->far_z;
  }
  for (long t = 0; t < count; t++) render_one(&ctx, &tris[t], first_id + t);
  render_stats_add(stats, &s);
}

void accuracy_render(const FrameSetup* setup, const AccuracyConfig* config, const Triangle* tris, long count,
                     int64_t first_id, AccBuffer* buf, RenderStats* stats) {
  AccTarget target = {buf, 0, 0, buf->width, buf->height};
  render_range(setup, config, tris, count, first_id, &target, stats);
}

void accuracy_render_triangles(const FrameSetup* setup, const Triangle* tris, long count, ZBuffer* zbuf,
                               PixelSink* sink, RenderStats* stats) {
  AccuracyConfig config;
  accuracy_config_reference(&config);
  AccTarget target = {0, zbuf, sink, zbuf->width, zbuf->height};
  render_range(setup, &config, tris, count, 0, &target, stats);
}

void accuracy_render_configured(const FrameSetup* setup, const Triangle* tris, long count, ZBuffer* zbuf,
                                PixelSink* sink, RenderStats* stats) {
  AccTarget target = {0, zbuf, sink, zbuf->width, zbuf->height};
  render_range(setup, &setup->trades, tris, count, 0, &target, stats);
}

RenderTrianglesFn accuracy_render_fn(const RenderSettings* settings) {
  AccuracyConfig reference;
  accuracy_config_reference(&reference);
  if (memcmp(&settings->trades, &reference, sizeof reference) == 0) return accuracy_render_triangles;
  AccuracyConfig fast;
  accuracy_config_fast(&fast);
  fast.subpixel_discard = settings->subpixel_mode == SUBPIXEL_DISCARD;
  if (memcmp(&settings->trades, &fast, sizeof fast) == 0) return 0;
  return accuracy_render_configured;
}

RenderTrianglesFn render_path(const FrameSetup* setup) {
  if (setup->render_fn) return setup->render_fn;
  return setup->accurate ? accuracy_render_triangles : render_triangles;
}
