/* render_tests.cpp: tests of the one-node renderer (§3.2), one CTest per argument:
 *   fill_rule, tiling, interpolation, lighting, culling, clipping, scale, subpixel, sink, order,
 *   setup_errors, zoom, table3_stats, active_list
 * Each prints what it checked and exits non-zero on the first failure. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <vector>

#include "render.h"
#include "spd_generators.h"

static int failures = 0;
#define CHECK(cond, ...)                                  \
  do {                                                    \
    if (!(cond)) {                                        \
      fprintf(stderr, "FAIL %s:%d: ", __FILE__, __LINE__); \
      fprintf(stderr, __VA_ARGS__);                       \
      fprintf(stderr, "\n");                              \
      failures++;                                         \
      return;                                             \
    }                                                     \
  } while (0)

/* ---- helpers ---- */

/* A frame whose window coordinates are the world's x and y (orthographic, w = 1): world (x, y)
 * in [0, W] x [0, H] maps to window (x, y); window depth = (z + 1) / 2 for world z in (-1, 1).
 * The eye sits far up +z, so triangles counter-clockwise in x-y face it. */
static void ortho_setup(FrameSetup* fs, int width, int height) {
  memset(fs, 0, sizeof *fs);
  fs->width = width;
  fs->height = height;
  fs->frame = fs->num_frames = 1;
  float* m = fs->mvp;
  m[0] = 2.0f / width;
  m[5] = 2.0f / height;
  m[10] = 1.0f;
  m[12] = -1.0f;
  m[13] = -1.0f;
  m[15] = 1.0f;
  fs->viewport[2] = (float)width;
  fs->viewport[3] = (float)height;
  fs->eye_world[0] = width * 0.5f;
  fs->eye_world[1] = height * 0.5f;
  fs->eye_world[2] = 1e6f;
  fs->ambient = 1.0f; /* colour = rgb exactly */
  fs->num_lights = 0;
  fs->cull_backfaces = 1;
  fs->subpixel_mode = SUBPIXEL_KEEP;
}

static Triangle make_tri(double x0, double y0, double x1, double y1, double x2, double y2, float z,
                         float r = 0.5f, float g = 0.5f, float b = 0.5f) {
  Triangle t;
  t.v[0][0] = (float)x0; t.v[0][1] = (float)y0; t.v[0][2] = z;
  t.v[1][0] = (float)x1; t.v[1][1] = (float)y1; t.v[1][2] = z;
  t.v[2][0] = (float)x2; t.v[2][1] = (float)y2; t.v[2][2] = z;
  t.rgb[0] = r; t.rgb[1] = g; t.rgb[2] = b;
  return t;
}

/* Pixel (column i, window row j from the bottom) of a Z-buffer. */
static pixel_t zpix(const ZBuffer* zb, int i, int j) {
  return zb->pixels[(size_t)(zb->height - 1 - j) * zb->width + i];
}

/* Independent coverage rule in exact integer arithmetic: the pixel centre is inside the
 * counter-clockwise triangle, or on a top or left edge. Vertices in 1/256 pixel units. */
static int covers_exact(const long long X[3], const long long Y[3], int i, int j) {
  long long px = i * 256LL + 128, py = j * 256LL + 128;
  for (int k = 0; k < 3; k++) {
    long long ax = X[(k + 1) % 3], ay = Y[(k + 1) % 3], bx = X[(k + 2) % 3], by = Y[(k + 2) % 3];
    long long e = (bx - ax) * (py - ay) - (by - ay) * (px - ax);
    long long dx = bx - ax, dy = by - ay;
    int top_left = dy < 0 || (dy == 0 && dx < 0);
    if (e < 0 || (e == 0 && !top_left)) return 0;
  }
  return 1;
}

static Triangle tri3(double x0, double y0, double z0, double x1, double y1, double z1, double x2,
                     double y2, double z2) {
  Triangle t = make_tri(x0, y0, x1, y1, x2, y2, 0.0f, 0.6f, 0.6f, 0.6f);
  t.v[0][2] = (float)z0;
  t.v[1][2] = (float)z1;
  t.v[2][2] = (float)z2;
  return t;
}

static int load_scene(const char* name, int sf, Scene* s) {
  char err[512];
  scene_init(s);
  if (spd_generate(name, sf, NULL, s, err, sizeof err) != 0) {
    fprintf(stderr, "cannot generate %s: %s\n", name, err);
    return -1;
  }
  return 0;
}

static void render_frame(const Scene* s, int frame, RenderSettings* rs, ZBuffer* zb, RenderStats* st) {
  char err[512];
  FrameSetup fs;
  if (frame_setup(s, frame, 20, rs, &fs, err, sizeof err) != 0) {
    fprintf(stderr, "frame_setup: %s\n", err);
    exit(1);
  }
  zbuf_clear(zb);
  render_stats_clear(st);
  render_triangles(&fs, s->tris, (long)s->num_triangles, zb, NULL, st);
}

/* ---- the tests ---- */

/* One known triangle covers exactly the pixels the fill rule says: vertices on pixel centres
 * and on pixel edges, so that many centres lie exactly on its edges. */
static void test_fill_rule(void) {
  char err[256];
  ZBuffer zb;
  CHECK(zbuf_alloc(&zb, 64, 64, err, sizeof err) == 0, "%s", err);
  FrameSetup fs;
  ortho_setup(&fs, 64, 64);
  const double tris[][6] = {
      {10.5, 10.5, 40.5, 10.5, 10.5, 40.5}, /* right angle, legs through centres */
      {5.0, 5.0, 50.0, 20.0, 20.0, 55.0},   /* on pixel corners */
      {3.25, 60.5, 30.5, 2.75, 60.5, 33.5}, /* mixed */
      {20.5, 20.5, 21.5, 20.5, 20.5, 21.5}, /* one pixel's worth, centres on two edges */
  };
  for (size_t n = 0; n < sizeof tris / sizeof tris[0]; n++) {
    const double* v = tris[n];
    Triangle t = make_tri(v[0], v[1], v[2], v[3], v[4], v[5], 0.0f);
    zbuf_clear(&zb);
    RenderStats st;
    render_stats_clear(&st);
    render_triangles(&fs, &t, 1, &zb, NULL, &st);
    long long X[3], Y[3];
    for (int k = 0; k < 3; k++) {
      X[k] = llround(v[2 * k] * 256.0);
      Y[k] = llround(v[2 * k + 1] * 256.0);
    }
    long long expected = 0;
    for (int j = 0; j < 64; j++)
      for (int i = 0; i < 64; i++) {
        int want = covers_exact(X, Y, i, j);
        int got = zpix(&zb, i, j) != PIXEL_EMPTY;
        expected += want;
        CHECK(want == got, "triangle %zu: pixel (%d, %d) covered %d, the fill rule says %d", n, i, j, got, want);
      }
    CHECK(st.fragments == expected, "triangle %zu: %lld fragments counted, %lld expected", n,
          (long long)st.fragments, expected);
    printf("fill_rule: triangle %zu covers exactly its %lld pixels\n", n, expected);
  }
  zbuf_free(&zb);
}

/* A grid of triangles tiling a rectangle writes every pixel inside exactly once: each triangle is
 * drawn alone and the coverage counted. Interior grid points are jittered, some put exactly on
 * pixel centres. */
static void test_tiling(void) {
  char err[256];
  const int W = 64, H = 64, N = 8;
  ZBuffer zb;
  CHECK(zbuf_alloc(&zb, W, H, err, sizeof err) == 0, "%s", err);
  FrameSetup fs;
  ortho_setup(&fs, W, H);
  double gx[N + 1][N + 1], gy[N + 1][N + 1];
  const double x_lo = 3.3, x_hi = 60.7, y_lo = 2.6, y_hi = 61.35;
  unsigned seed = 12345;
  for (int a = 0; a <= N; a++)
    for (int b = 0; b <= N; b++) {
      gx[a][b] = x_lo + (x_hi - x_lo) * a / N;
      gy[a][b] = y_lo + (y_hi - y_lo) * b / N;
      if (a > 0 && a < N && b > 0 && b < N) {
        seed = seed * 1103515245u + 12345u;
        if ((seed >> 16) % 3 == 0) { /* exactly on a pixel centre */
          gx[a][b] = floor(gx[a][b]) + 0.5;
          gy[a][b] = floor(gy[a][b]) + 0.5;
        } else {
          gx[a][b] += ((seed >> 8) % 1000) / 1000.0 * 2.0 - 1.0;
          gy[a][b] += ((seed >> 18) % 1000) / 1000.0 * 2.0 - 1.0;
        }
      }
    }
  std::vector<int> count(W * H, 0);
  for (int a = 0; a < N; a++)
    for (int b = 0; b < N; b++) {
      Triangle t[2] = {make_tri(gx[a][b], gy[a][b], gx[a + 1][b], gy[a + 1][b], gx[a + 1][b + 1], gy[a + 1][b + 1], 0.0f),
                       make_tri(gx[a + 1][b + 1], gy[a + 1][b + 1], gx[a][b + 1], gy[a][b + 1], gx[a][b], gy[a][b], 0.0f)};
      for (int k = 0; k < 2; k++) {
        zbuf_clear(&zb);
        RenderStats st;
        render_stats_clear(&st);
        render_triangles(&fs, &t[k], 1, &zb, NULL, &st);
        for (int j = 0; j < H; j++)
          for (int i = 0; i < W; i++) count[j * W + i] += zpix(&zb, i, j) != PIXEL_EMPTY;
      }
    }
  long long inside = 0;
  for (int j = 0; j < H; j++)
    for (int i = 0; i < W; i++) {
      double cx = i + 0.5, cy = j + 0.5;
      int in = cx > x_lo && cx < x_hi && cy > y_lo && cy < y_hi;
      inside += in;
      CHECK(count[j * W + i] == in, "pixel (%d, %d) written %d times, expected %d", i, j, count[j * W + i], in);
    }
  printf("tiling: %d triangles wrote each of the %lld pixels inside once, none outside\n", 2 * N * N, inside);
  zbuf_free(&zb);
}

/* Interpolated colour and depth at known points agree with the plane through the vertices. */
static void test_interpolation(void) {
  char err[256];
  ZBuffer zb;
  CHECK(zbuf_alloc(&zb, 64, 64, err, sizeof err) == 0, "%s", err);
  FrameSetup fs;
  ortho_setup(&fs, 64, 64);
  /* depth varies across the triangle: give the vertices different z (window depth (z+1)/2) */
  Triangle t = make_tri(4.0, 4.0, 60.0, 8.0, 12.0, 58.0, 0.0f);
  const float zs[3] = {-0.5f, 0.25f, 0.75f};
  for (int k = 0; k < 3; k++) t.v[k][2] = zs[k];
  /* vertex colours come from lighting; with ambient 1 and no light all vertices get rgb, so
   * colour is tested flat here and its interpolation below with a light */
  t.rgb[0] = 0.8f; t.rgb[1] = 0.4f; t.rgb[2] = 0.2f;
  RenderStats st;
  render_stats_clear(&st);
  render_triangles(&fs, &t, 1, &zb, NULL, &st);
  double X[3] = {4, 60, 12}, Y[3] = {4, 8, 58};
  double area = (X[1] - X[0]) * (Y[2] - Y[0]) - (Y[1] - Y[0]) * (X[2] - X[0]);
  int checked = 0;
  for (int j = 0; j < 64; j += 3)
    for (int i = 0; i < 64; i += 3) {
      pixel_t p = zpix(&zb, i, j);
      if (p == PIXEL_EMPTY) continue;
      double px = i + 0.5, py = j + 0.5;
      double b1 = ((px - X[0]) * (Y[2] - Y[0]) - (py - Y[0]) * (X[2] - X[0])) / area;
      double b2 = ((X[1] - X[0]) * (py - Y[0]) - (Y[1] - Y[0]) * (px - X[0])) / area;
      double b0 = 1 - b1 - b2;
      double zw = (b0 * zs[0] + b1 * zs[1] + b2 * zs[2] + 1.0) / 2.0;
      CHECK(fabs(pixel_depth(p) - zw) < 2e-6, "depth at (%d, %d): %.9f, plane %.9f", i, j, pixel_depth(p), zw);
      uint32_t c = pixel_rgba(p);
      CHECK((c & 255) == 204 && ((c >> 8) & 255) == 102 && ((c >> 16) & 255) == 51 && (c >> 24) == 255,
            "colour at (%d, %d) is %08x, expected cc/66/33", i, j, c);
      checked++;
    }
  CHECK(checked > 50, "only %d pixels checked", checked);
  /* Gouraud: a light close to one vertex makes the vertex colours differ; the colour at a pixel
   * must be the barycentric mix of the three vertex colours of lighting.h's formula */
  fs.ambient = 0.0f;
  fs.num_lights = 1;
  fs.light_world[0][0] = 4.0f; fs.light_world[0][1] = 4.0f; fs.light_world[0][2] = 10.0f;
  fs.light_rgb[0][0] = fs.light_rgb[0][1] = fs.light_rgb[0][2] = 1.0f;
  Triangle u = make_tri(4.0, 4.0, 60.0, 8.0, 12.0, 58.0, 0.0f, 1.0f, 1.0f, 1.0f);
  zbuf_clear(&zb);
  render_triangles(&fs, &u, 1, &zb, NULL, &st);
  double vc[3];
  for (int k = 0; k < 3; k++) {
    double lx = 4 - X[k], ly = 4 - Y[k], lz = 10;
    vc[k] = 255.0 * lz / sqrt(lx * lx + ly * ly + lz * lz); /* n = +z */
  }
  checked = 0;
  for (int j = 0; j < 64; j += 2)
    for (int i = 0; i < 64; i += 2) {
      pixel_t p = zpix(&zb, i, j);
      if (p == PIXEL_EMPTY) continue;
      double px = i + 0.5, py = j + 0.5;
      double b1 = ((px - X[0]) * (Y[2] - Y[0]) - (py - Y[0]) * (X[2] - X[0])) / area;
      double b2 = ((X[1] - X[0]) * (py - Y[0]) - (Y[1] - Y[0]) * (px - X[0])) / area;
      double want = (1 - b1 - b2) * vc[0] + b1 * vc[1] + b2 * vc[2];
      int got = (int)(pixel_rgba(p) & 255);
      CHECK(fabs(got - want) <= 0.51, "Gouraud colour at (%d, %d): %d, expected %.3f", i, j, got, want);
      checked++;
    }
  CHECK(checked > 100, "only %d pixels checked", checked);
  printf("interpolation: depth and Gouraud colour match the plane through the vertices\n");
  zbuf_free(&zb);
}

/* A plane facing the light gets kd * (ambient + 1); at 60 degrees kd * (ambient + 1/2); facing
 * away, kd * ambient. Through frame_setup, from a Scene. */
static void test_lighting(void) {
  char err[256];
  ZBuffer zb;
  CHECK(zbuf_alloc(&zb, 64, 64, err, sizeof err) == 0, "%s", err);
  const float kd[3] = {0.5f, 0.25f, 0.1f};
  struct Case {
    float light[3];
    double n_dot_l;
  } cases[3] = {{{0.0f, 0.0f, 1e7f}, 1.0}, {{0.0f, 0.8660254e7f, 0.5e7f}, 0.5}, {{0.0f, 0.0f, -1e7f}, 0.0}};
  for (int c = 0; c < 3; c++) {
    Scene s;
    scene_init(&s);
    strcpy(s.name, "plane");
    Triangle t[2] = {make_tri(-1, -1, 1, -1, 1, 1, 0.0f, kd[0], kd[1], kd[2]),
                     make_tri(1, 1, -1, 1, -1, -1, 0.0f, kd[0], kd[1], kd[2])};
    s.tris = t;
    s.num_triangles = 2;
    s.view.from[2] = 3.0f;
    s.view.up[1] = 1.0f;
    s.view.angle_deg = 45.0f;
    s.num_lights = 1;
    memcpy(s.lights[0].pos, cases[c].light, sizeof s.lights[0].pos);
    s.lights[0].rgb[0] = s.lights[0].rgb[1] = s.lights[0].rgb[2] = 1.0f;
    RenderSettings rs;
    render_settings_default(&rs);
    rs.width = rs.height = 64;
    RenderStats st;
    render_frame(&s, 20, &rs, &zb, &st);
    pixel_t p = zpix(&zb, 32, 32);
    CHECK(p != PIXEL_EMPTY, "case %d: the plane does not cover the centre", c);
    uint32_t got = pixel_rgba(p);
    for (int ch = 0; ch < 3; ch++) {
      double v = kd[ch] * (0.2 + cases[c].n_dot_l);
      int want = (int)floor((v > 1 ? 1 : v) * 255.0 + 0.5);
      int have = (int)((got >> (8 * ch)) & 255);
      CHECK(abs(have - want) <= 1, "case %d channel %d: %d, expected %d", c, ch, have, want);
    }
    printf("lighting: N.L = %.1f gives %d %d %d\n", cases[c].n_dot_l, got & 255, (got >> 8) & 255, (got >> 16) & 255);
    s.tris = NULL;
    s.num_triangles = 0;
  }
  zbuf_free(&zb);
}

/* Closed objects render the same bits with culling on and off. */
static void test_culling(void) {
  char err[256];
  const char* scenes[2] = {"tetra", "lattice"};
  const int sizes[2] = {6, 3};
  for (int n = 0; n < 2; n++) {
    Scene s;
    CHECK(load_scene(scenes[n], sizes[n], &s) == 0, "scene");
    ZBuffer a, b;
    CHECK(zbuf_alloc(&a, 256, 256, err, sizeof err) == 0 && zbuf_alloc(&b, 256, 256, err, sizeof err) == 0, "%s", err);
    RenderSettings rs;
    render_settings_default(&rs);
    rs.width = rs.height = 256;
    for (int frame = 1; frame <= 20; frame += 19) {
      RenderStats sa, sb;
      rs.cull_backfaces = 1;
      render_frame(&s, frame, &rs, &a, &sa);
      rs.cull_backfaces = 0;
      render_frame(&s, frame, &rs, &b, &sb);
      long diff = 0;
      double max_dz = 0;
      for (size_t i = 0; i < (size_t)256 * 256; i++) {
        diff += a.pixels[i] != b.pixels[i];
        if (a.pixels[i] != b.pixels[i] && a.pixels[i] != PIXEL_EMPTY && b.pixels[i] != PIXEL_EMPTY) {
          double dz = fabs(pixel_depth(a.pixels[i]) - pixel_depth(b.pixels[i]));
          max_dz = dz > max_dz ? dz : max_dz;
        }
      }
      CHECK(diff == 0, "%s frame %d: %ld pixels differ between culling on and off (depth by up to %.3g)",
            scenes[n], frame, diff, max_dz);
      CHECK(sb.fragments > sa.fragments, "%s frame %d: culling off drew no more fragments (%lld, %lld)",
            scenes[n], frame, (long long)sb.fragments, (long long)sa.fragments);
      printf("culling: %s frame %d identical with culling on (%lld fragments) and off (%lld)\n", scenes[n], frame,
             (long long)sa.fragments, (long long)sb.fragments);
    }
    zbuf_free(&a);
    zbuf_free(&b);
    scene_free(&s);
  }
}

/* Ray casting in double: does the ray through the centre of pixel (i, j) hit triangle t at a
 * distance in [near, far]? margin = how far inside (in barycentric terms times the triangle's
 * size on screen, roughly pixels) the hit is; small margins may go either way. */
struct Camera {
  double eye[3], fwd[3], right[3], up[3], tan_half, near_z, far_z;
  int res;
};

static int ray_hit(const Camera* cam, const Triangle* t, int i, int j, double* margin) {
  double sx = ((i + 0.5) / cam->res * 2 - 1) * cam->tan_half, sy = ((j + 0.5) / cam->res * 2 - 1) * cam->tan_half;
  double d[3];
  for (int k = 0; k < 3; k++) d[k] = cam->fwd[k] + sx * cam->right[k] + sy * cam->up[k];
  double v0[3], e1[3], e2[3];
  for (int k = 0; k < 3; k++) {
    v0[k] = t->v[0][k];
    e1[k] = t->v[1][k] - v0[k];
    e2[k] = t->v[2][k] - v0[k];
  }
  double p[3] = {d[1] * e2[2] - d[2] * e2[1], d[2] * e2[0] - d[0] * e2[2], d[0] * e2[1] - d[1] * e2[0]};
  double det = e1[0] * p[0] + e1[1] * p[1] + e1[2] * p[2];
  if (fabs(det) < 1e-300) {
    *margin = 0;
    return 0;
  }
  double s[3] = {cam->eye[0] - v0[0], cam->eye[1] - v0[1], cam->eye[2] - v0[2]};
  double u = (s[0] * p[0] + s[1] * p[1] + s[2] * p[2]) / det;
  double q[3] = {s[1] * e1[2] - s[2] * e1[1], s[2] * e1[0] - s[0] * e1[2], s[0] * e1[1] - s[1] * e1[0]};
  double v = (d[0] * q[0] + d[1] * q[1] + d[2] * q[2]) / det;
  double tt = (e2[0] * q[0] + e2[1] * q[1] + e2[2] * q[2]) / det; /* distance along d (fwd = 1) */
  double w = 1 - u - v;
  double m = u < v ? u : v;
  m = m < w ? m : w;
  double depth_margin = fabs(tt - cam->near_z) < fabs(tt - cam->far_z) ? fabs(tt - cam->near_z) : fabs(tt - cam->far_z);
  depth_margin /= fabs(tt) > 1e-30 ? fabs(tt) : 1e-30;
  *margin = fabs(m) < depth_margin ? fabs(m) : depth_margin;
  return m >= 0 && tt >= cam->near_z && tt <= cam->far_z;
}

/* What is wrong with zb's active-pixel list, or NULL: it must be exactly the non-empty pixels,
 * each once. */
static const char* list_problem(const ZBuffer* zb, std::vector<uint8_t>& seen) {
  const int64_t z = (int64_t)zb->width * zb->height;
  seen.assign((size_t)z, 0);
  for (int64_t k = 0; k < zb->active_count; k++) {
    const uint32_t t = zb->active[k];
    if ((int64_t)t >= z) return "an index off the screen";
    if (seen[t]++) return "a pixel listed twice";
    if (zb->pixels[t] == PIXEL_EMPTY) return "an empty pixel listed";
  }
  for (int64_t t = 0; t < z; t++)
    if (zb->pixels[t] != PIXEL_EMPTY && !seen[t]) return "a drawn pixel not listed";
  return NULL;
}

/* At 128 x 128 and at the largest resolution, 2048 x 2048, where the fixed-point coordinates
 * inside the guard band are largest. */
static void clipping_at(const int R) {
  char err[256];
  /* a Z-buffer inside a larger array, canaries around it, to catch any write off the screen */
  const size_t guard = 4096;
  std::vector<pixel_t> mem((size_t)R * R + 2 * guard, (pixel_t)0x0123456789abcdefULL);
  ZBuffer zb = {};
  zb.width = zb.height = R;
  zb.pixels = mem.data() + guard;
  /* tracked: the clipped path lists the pixels it draws as the others do */
  CHECK(zbuf_track(&zb, err, sizeof err) == 0, "%s", err);
  std::vector<uint8_t> seen;
  /* the scene's only job is to give frame_setup a view and bounds; the triangles are ours */
  Scene s;
  scene_init(&s);
  strcpy(s.name, "clip");
  s.view.from[0] = 0; s.view.from[1] = -10; s.view.from[2] = 0;
  s.view.up[2] = 1.0f;
  s.view.angle_deg = 60.0f;
  s.num_lights = 1;
  s.lights[0].pos[1] = -100.0f;
  s.lights[0].rgb[0] = s.lights[0].rgb[1] = s.lights[0].rgb[2] = 1.0f;
  RenderSettings rs;
  render_settings_default(&rs);
  rs.width = rs.height = R;
  rs.cull_backfaces = 0;
  rs.have_bounds = 1;
  rs.bounds_lo[0] = -1; rs.bounds_lo[1] = -1; rs.bounds_lo[2] = -1;
  rs.bounds_hi[0] = 1; rs.bounds_hi[1] = 1; rs.bounds_hi[2] = 1;
  rs.zoom_start = rs.zoom_end = 1.0f;
  FrameSetup fs;
  CHECK(frame_setup(&s, 1, 1, &rs, &fs, err, sizeof err) == 0, "%s", err);
  Camera cam;
  for (int k = 0; k < 3; k++) cam.eye[k] = fs.eye_world[k];
  /* eye-space axes from the modelview rows */
  for (int k = 0; k < 3; k++) {
    cam.right[k] = fs.modelview[k * 4 + 0];
    cam.up[k] = fs.modelview[k * 4 + 1];
    cam.fwd[k] = -fs.modelview[k * 4 + 2];
  }
  cam.tan_half = tan(30.0 * M_PI / 180.0);
  cam.near_z = fs.near_z;
  cam.far_z = fs.far_z;
  cam.res = R;
  const double e = cam.eye[1]; /* the eye is on the -y axis looking along +y, z up; the view's
                                  half-width at depth 3 is 3 tan 30 = 1.73, the guard band 4x that */
  struct Case {
    const char* what;
    Triangle t;
  } cases[] = {
      {"crossing the near plane", tri3(-3, e - 5, -0.5, 3, e - 5, -0.5, 0, e + 4, -0.5)},
      {"wholly behind the eye", tri3(-1, e - 3, 0, 1, e - 3, 0, 0, e - 1, 1)},
      {"enormous, across the view", tri3(-1e5, e + 3, -1e5, 1e5, e + 3, -1e5, 0, e + 3, 1e5)},
      {"enormous, slanted", tri3(-1e6, e + 3, -1e6, 1e6, e + 4, -1e6, 0, e + 3.5, 1e6)},
      {"crossing the left and top edges", tri3(-2.5, e + 3, 0, 0.5, e + 3, 0.2, -2.5, e + 3, 2.5)},
      {"crossing all screen edges, inside the guard band", tri3(-3, e + 3, -3, 3, e + 3, -3, 0, e + 3, 4)},
      {"reaching the guard band's limit (largest fixed-point values)", tri3(-6.8, e + 3, -6.8, 6.8, e + 3, -6.8, 0, e + 3, 6.8)},
      {"beyond the far plane", tri3(-1, e + 1000, 0, 1, e + 1000, 0, 0, e + 1000, 1)},
  };
  for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
    zbuf_clear(&zb);
    RenderStats st;
    render_stats_clear(&st);
    render_triangles(&fs, &cases[c].t, 1, &zb, NULL, &st);
    for (size_t g = 0; g < guard; g++)
      CHECK(mem[g] == (pixel_t)0x0123456789abcdefULL && mem[guard + (size_t)R * R + g] == (pixel_t)0x0123456789abcdefULL,
            "%s: a write outside the screen", cases[c].what);
    const char* why = list_problem(&zb, seen);
    CHECK(!why, "%s: the active-pixel list: %s", cases[c].what, why);
    long covered = 0, expected = 0, unsure = 0;
    for (int j = 0; j < R; j++)
      for (int i = 0; i < R; i++) {
        double margin;
        int want = ray_hit(&cam, &cases[c].t, i, j, &margin);
        int got = zpix(&zb, i, j) != PIXEL_EMPTY;
        covered += got;
        expected += want;
        if (got != want) {
          unsure++;
          CHECK(margin < 1e-3, "%s: pixel (%d, %d) covered %d, ray cast says %d (margin %.3g)", cases[c].what, i, j,
                got, want, margin);
        }
      }
    printf("clipping at %d: %s: %ld pixels, ray casting %ld (%ld on an edge), %lld clipped, %lld rejected\n", R,
           cases[c].what, covered, expected, unsure, (long long)st.clipped, (long long)st.rejected);
  }
  s.num_triangles = 0;
  zbuf_untrack(&zb); /* the pixels are mem's */
}

static void test_clipping(void) {
  clipping_at(128);
  if (!failures) clipping_at(2048);
}

/* The tetra scene scaled by 2^-10 and 2^10 (view, hither and light with it) renders the same
 * bits; scaled by 1e-3 and 1e3, the same picture up to rounding at a few edge pixels. */
static void scale_scene(const Scene* in, double f, Scene* out) {
  *out = *in;
  out->tris = (Triangle*)malloc(sizeof(Triangle) * in->num_triangles);
  for (int64_t t = 0; t < in->num_triangles; t++) {
    out->tris[t] = in->tris[t];
    for (int v = 0; v < 3; v++)
      for (int k = 0; k < 3; k++) out->tris[t].v[v][k] = (float)(in->tris[t].v[v][k] * f);
  }
  for (int k = 0; k < 3; k++) {
    out->view.from[k] = (float)(in->view.from[k] * f);
    out->view.at[k] = (float)(in->view.at[k] * f);
    for (int l = 0; l < in->num_lights; l++) out->lights[l].pos[k] = (float)(in->lights[l].pos[k] * f);
  }
  out->view.hither = (float)(in->view.hither * f);
}

static void test_scale(void) {
  char err[256];
  Scene base;
  CHECK(load_scene("tetra", 7, &base) == 0, "scene");
  ZBuffer a, b;
  CHECK(zbuf_alloc(&a, 256, 256, err, sizeof err) == 0 && zbuf_alloc(&b, 256, 256, err, sizeof err) == 0, "%s", err);
  RenderSettings rs;
  render_settings_default(&rs);
  rs.width = rs.height = 256;
  const double factors[4] = {1.0 / 1024.0, 1024.0, 1e-3, 1e3};
  for (int n = 0; n < 4; n++) {
    Scene s;
    scale_scene(&base, factors[n], &s);
    for (int frame = 1; frame <= 20; frame += 19) {
      RenderStats sa, sb;
      render_frame(&base, frame, &rs, &a, &sa);
      render_frame(&s, frame, &rs, &b, &sb);
      long colour_diff = 0, depth_diff = 0, coverage_diff = 0;
      for (size_t i = 0; i < (size_t)256 * 256; i++) {
        colour_diff += pixel_rgba(a.pixels[i]) != pixel_rgba(b.pixels[i]);
        depth_diff += a.pixels[i] != b.pixels[i];
        coverage_diff += (a.pixels[i] == PIXEL_EMPTY) != (b.pixels[i] == PIXEL_EMPTY);
      }
      if (n < 2) {
        CHECK(depth_diff == 0, "scale %g frame %d: %ld pixels differ (bits)", factors[n], frame, depth_diff);
      } else {
        /* not a power of two: vertex positions round differently, so a few edge pixels change */
        long covered = (long)sa.fragments_written;
        CHECK(coverage_diff * 1000 <= covered && colour_diff * 200 <= covered,
              "scale %g frame %d: %ld pixels differ in coverage, %ld in colour, of %ld", factors[n], frame,
              coverage_diff, colour_diff, covered);
      }
      printf("scale: x %g frame %d: %ld pixels differ in colour, %ld in coverage, %ld in bits\n", factors[n], frame,
             colour_diff, coverage_diff, depth_diff);
    }
    free(s.tris);
  }
  zbuf_free(&a);
  zbuf_free(&b);
  scene_free(&base);
}

/* A triangle of exactly one pixel of area is kept by --subpixel discard, a smaller one dropped;
 * keep draws both. */
static void test_subpixel(void) {
  char err[256];
  ZBuffer zb;
  CHECK(zbuf_alloc(&zb, 64, 64, err, sizeof err) == 0, "%s", err);
  FrameSetup fs;
  ortho_setup(&fs, 64, 64);
  Triangle one = make_tri(10.25, 10.25, 12.25, 10.25, 10.25, 11.25, 0.0f);         /* area 1 */
  Triangle less = make_tri(20.25, 20.25, 22.25, 20.25, 20.25, 21.24609375, 0.0f); /* area 1 - 1/256 */
  for (int mode = 0; mode < 2; mode++) {
    fs.subpixel_mode = mode ? SUBPIXEL_DISCARD : SUBPIXEL_KEEP;
    RenderStats st;
    render_stats_clear(&st);
    zbuf_clear(&zb);
    render_triangles(&fs, &one, 1, &zb, NULL, &st);
    render_triangles(&fs, &less, 1, &zb, NULL, &st);
    CHECK(st.subpixel == 1, "mode %d: %lld subpixel triangles, expected 1", mode, (long long)st.subpixel);
    CHECK(st.subpixel_discarded == (mode ? 1 : 0), "mode %d: %lld discarded", mode, (long long)st.subpixel_discarded);
    CHECK(zpix(&zb, 10, 10) != PIXEL_EMPTY, "mode %d: the one-pixel triangle was not drawn", mode);
    CHECK((zpix(&zb, 20, 20) != PIXEL_EMPTY) == (mode == 0), "mode %d: the subpixel triangle %s", mode,
          mode ? "was drawn" : "was not drawn");
  }
  /* on a scene: discard draws fewer fragments and discards only subpixel triangles */
  Scene s;
  CHECK(load_scene("tetra", 7, &s) == 0, "scene");
  ZBuffer big;
  CHECK(zbuf_alloc(&big, 256, 256, err, sizeof err) == 0, "%s", err);
  RenderSettings rs;
  render_settings_default(&rs);
  rs.width = rs.height = 256;
  RenderStats keep, drop;
  render_frame(&s, 1, &rs, &big, &keep);
  rs.subpixel_mode = SUBPIXEL_DISCARD;
  render_frame(&s, 1, &rs, &big, &drop);
  CHECK(keep.subpixel_discarded == 0 && drop.subpixel_discarded == drop.subpixel && drop.subpixel > 0,
        "discard counts: keep %lld, discard %lld of %lld", (long long)keep.subpixel_discarded,
        (long long)drop.subpixel_discarded, (long long)drop.subpixel);
  CHECK(drop.fragments < keep.fragments, "discard drew %lld fragments, keep %lld", (long long)drop.fragments,
        (long long)keep.fragments);
  printf("subpixel: area 1 kept, area < 1 discarded; tetra frame 1: %lld of %lld triangles subpixel, fragments %lld -> %lld\n",
         (long long)drop.subpixel, (long long)drop.area_count, (long long)keep.fragments, (long long)drop.fragments);
  zbuf_free(&big);
  zbuf_free(&zb);
  scene_free(&s);
}

/* PixelSink: the same Z-buffer as without one; every emitted fragment is at a masked pixel and
 * won its depth test; the last emitted key of a masked pixel is the final one. */
struct SinkLog {
  std::vector<pixel_t> last;
  std::vector<int> count;
  const uint8_t* mask;
  long bad;
  long total; /* fragments handed over */
};

static void sink_emit(PixelSink* sink, const uint32_t* at, const pixel_t* keys, int n) {
  SinkLog* log = (SinkLog*)sink->user;
  if (n <= 0 || n > PIXEL_SINK_STAGE) log->bad++;
  for (int k = 0; k < n; k++) {
    const uint32_t index = at[k];
    const pixel_t key = keys[k];
    if (!log->mask[index]) log->bad++;
    if (log->count[index] > 0 && !(key < log->last[index])) log->bad++; /* must improve */
    log->last[index] = key;
    log->count[index]++;
  }
  log->total += n;
}

static void test_sink(void) {
  char err[256];
  Scene s;
  CHECK(load_scene("teapot", 12, &s) == 0, "scene");
  const int R = 256;
  ZBuffer a, b;
  CHECK(zbuf_alloc(&a, R, R, err, sizeof err) == 0 && zbuf_alloc(&b, R, R, err, sizeof err) == 0, "%s", err);
  RenderSettings rs;
  render_settings_default(&rs);
  rs.width = rs.height = R;
  /* masks: 8 x 8 blocks (no row table), interleaved rows (DPFSL's, every row whole in the row
   * table), and the top half interleaved, the bottom blocks (rows whole and mixed) */
  for (int kind = 0; kind < 3; kind++) {
  std::vector<uint8_t> mask(R * R), rows(R);
  for (int i = 0; i < R * R; i++) {
    const int block = ((i / R) / 8 + (i % R) / 8) % 2, row = (i / R) % 2;
    mask[i] = (uint8_t)(kind == 0 ? block : kind == 1 ? row : i / R < R / 2 ? row : block);
  }
  pixel_sink_rows(mask.data(), R, R, rows.data());
  int whole = 0;
  for (int y = 0; y < R; y++) whole += rows[y] != PIXEL_SINK_ROW_MIXED;
  CHECK(whole == (kind == 0 ? 0 : kind == 1 ? R : R / 2), "mask %d: %d whole rows in the row table", kind, whole);
  for (int frame = 1; frame <= 20; frame += 19) {
    FrameSetup fs;
    CHECK(frame_setup(&s, frame, 20, &rs, &fs, err, sizeof err) == 0, "%s", err);
    RenderStats sa, sb;
    render_stats_clear(&sa);
    render_stats_clear(&sb);
    zbuf_clear(&a);
    zbuf_clear(&b);
    render_triangles(&fs, s.tris, (long)s.num_triangles, &a, NULL, &sa);
    SinkLog log;
    log.last.assign(R * R, PIXEL_EMPTY);
    log.count.assign(R * R, 0);
    log.mask = mask.data();
    log.bad = 0;
    log.total = 0;
    PixelSink sink;
    pixel_sink_init(&sink, mask.data(), sink_emit, &log);
    if (kind > 0) sink.remote_rows = rows.data();
    log.total = 0;
    for (long t = 0; t < (long)s.num_triangles; t += 30) { /* as DPFS: n = 30 per call */
      render_triangles(&fs, s.tris + t, (long)s.num_triangles - t < 30 ? (long)s.num_triangles - t : 30, &b, &sink, &sb);
      /* every emitted fragment handed over by the time the call returns */
      CHECK(sink.staged == 0 && log.total == sb.fragments_emitted,
            "mask %d frame %d: %ld of %lld emits handed over after the call at triangle %ld", kind, frame, log.total,
            (long long)sb.fragments_emitted, t);
    }
    CHECK(memcmp(a.pixels, b.pixels, sizeof(pixel_t) * R * R) == 0, "mask %d frame %d: the sink changed the picture", kind, frame);
    CHECK(log.bad == 0, "mask %d frame %d: %ld bad emits", kind, frame, log.bad);
    long emits = 0;
    for (int i = 0; i < R * R; i++) {
      emits += log.count[i];
      if (mask[i]) CHECK(log.last[i] == b.pixels[i], "mask %d frame %d: pixel %d's last emit is not its final value", kind, frame, i);
    }
    CHECK(emits == sb.fragments_emitted && emits > 0, "mask %d frame %d: %ld emits, stats %lld", kind, frame, emits,
          (long long)sb.fragments_emitted);
    CHECK(sa.fragments == sb.fragments && sa.fragments_written == sb.fragments_written,
          "mask %d frame %d: counts differ with the sink", kind, frame);
    printf("sink: mask %d, frame %d, %ld fragments emitted at masked pixels, same picture\n", kind, frame, emits);
  }
  }
  zbuf_free(&a);
  zbuf_free(&b);
  scene_free(&s);
}

/* A tracked Z-buffer (zbuf_track) lists every pixel it draws first, once: the list is exactly
 * the non-empty pixels and the picture the untracked buffer's, without and with a sink (in
 * DPFS's 30-triangle calls), culling on and off (the clipped path: clipping_at); its clear resets
 * exactly the listed pixels and returns how many, the untracked one width * height. The frames
 * run on one tracked buffer, so a pixel the clear missed would show in the next frame. */
static void test_active_list(void) {
  char err[256];
  const int R = 256;
  ZBuffer a, b;
  CHECK(zbuf_alloc(&a, R, R, err, sizeof err) == 0 && zbuf_alloc(&b, R, R, err, sizeof err) == 0, "%s", err);
  CHECK(a.active == NULL && zbuf_clear(&a) == (int64_t)R * R, "an untracked buffer lists, or its clear is not R * R");
  CHECK(zbuf_track(&b, err, sizeof err) == 0 && b.active && b.active_count == 0, "zbuf_track: %s", err);
  std::vector<uint8_t> mask(R * R), seen;
  for (int i = 0; i < R * R; i++) mask[i] = ((i / R) / 8 + (i % R) / 8) % 2;
  int64_t listed = 0;
  const struct { const char* scene; int sf; } scenes[] = {{"teapot", 12}, {"mountain", 4}};
  for (const auto& sc : scenes) {
    Scene s;
    CHECK(load_scene(sc.scene, sc.sf, &s) == 0, "scene");
    RenderSettings rs;
    render_settings_default(&rs);
    rs.width = rs.height = R;
    for (int cull = 1; cull >= 0; cull--)
      for (int frame = 1; frame <= 20; frame += 19)
        for (int with_sink = 0; with_sink <= 1; with_sink++) {
          rs.cull_backfaces = cull;
          FrameSetup fs;
          CHECK(frame_setup(&s, frame, 20, &rs, &fs, err, sizeof err) == 0, "%s", err);
          RenderStats sa, sb;
          render_stats_clear(&sa);
          render_stats_clear(&sb);
          zbuf_clear(&a);
          const int64_t had = b.active_count;
          CHECK(zbuf_clear(&b) == had && b.active_count == 0, "the tracked clear did not return its list's count");
          for (int64_t t = 0; t < (int64_t)R * R; t++)
            CHECK(b.pixels[t] == PIXEL_EMPTY, "%s frame %d: pixel %lld left by the tracked clear", sc.scene, frame,
                  (long long)t);
          render_triangles(&fs, s.tris, (long)s.num_triangles, &a, NULL, &sa);
          SinkLog log;
          log.last.assign(R * R, PIXEL_EMPTY);
          log.count.assign(R * R, 0);
          log.mask = mask.data();
          log.bad = 0;
          log.total = 0;
    log.total = 0;
          PixelSink sink;
          pixel_sink_init(&sink, mask.data(), sink_emit, &log);
          for (long t = 0; t < (long)s.num_triangles; t += 30)
            render_triangles(&fs, s.tris + t, (long)s.num_triangles - t < 30 ? (long)s.num_triangles - t : 30, &b,
                             with_sink ? &sink : NULL, &sb);
          CHECK(memcmp(a.pixels, b.pixels, sizeof(pixel_t) * R * R) == 0, "%s frame %d: tracking changed the picture",
                sc.scene, frame);
          const char* why = list_problem(&b, seen);
          CHECK(!why, "%s frame %d cull %d sink %d: %s", sc.scene, frame, cull, with_sink, why);
          CHECK(b.active_count > 0 && b.active_count <= sb.fragments_written, "%s frame %d: %lld listed, %lld written",
                sc.scene, frame, (long long)b.active_count, (long long)sb.fragments_written);
          CHECK(sa.fragments_written == sb.fragments_written, "%s frame %d: counts differ with the list", sc.scene, frame);
          listed += b.active_count;
        }
    scene_free(&s);
  }
  printf("active_list: %lld pixels listed over 16 frames, each drawn pixel once (the clipped path: render.clipping)\n",
         (long long)listed);
  zbuf_free(&a);
  zbuf_free(&b);
}

/* Any drawing order gives the same bits (the pixel_min rule). */
static void test_order(void) {
  char err[256];
  Scene s;
  CHECK(load_scene("lattice", 4, &s) == 0, "scene");
  const int R = 256;
  ZBuffer a, b;
  CHECK(zbuf_alloc(&a, R, R, err, sizeof err) == 0 && zbuf_alloc(&b, R, R, err, sizeof err) == 0, "%s", err);
  RenderSettings rs;
  render_settings_default(&rs);
  rs.width = rs.height = R;
  rs.have_bounds = 1;
  scene_bounds(s.tris, (long)s.num_triangles, rs.bounds_lo, rs.bounds_hi);
  std::vector<Triangle> shuffled(s.tris, s.tris + s.num_triangles);
  unsigned seed = 7;
  for (size_t i = shuffled.size() - 1; i > 0; i--) {
    seed = seed * 1664525u + 1013904223u;
    size_t j = seed % (i + 1);
    Triangle t = shuffled[i];
    shuffled[i] = shuffled[j];
    shuffled[j] = t;
  }
  for (int frame = 1; frame <= 20; frame += 19) {
    FrameSetup fs;
    CHECK(frame_setup(&s, frame, 20, &rs, &fs, err, sizeof err) == 0, "%s", err);
    RenderStats sa, sb;
    render_stats_clear(&sa);
    render_stats_clear(&sb);
    zbuf_clear(&a);
    zbuf_clear(&b);
    render_triangles(&fs, s.tris, (long)s.num_triangles, &a, NULL, &sa);
    for (long t = (long)shuffled.size(); t > 0; t -= 7) { /* backwards, in pieces of 7 */
      long from = t - 7 < 0 ? 0 : t - 7;
      render_triangles(&fs, shuffled.data() + from, t - from, &b, NULL, &sb);
    }
    CHECK(memcmp(a.pixels, b.pixels, sizeof(pixel_t) * R * R) == 0, "frame %d: the order changed the picture", frame);
    CHECK(sa.fragments == sb.fragments, "frame %d: fragment counts differ", frame);
    printf("order: lattice frame %d, shuffled and in pieces of 7: same bits\n", frame);
  }
  zbuf_free(&a);
  zbuf_free(&b);
  scene_free(&s);
}

/* frame_setup refuses bad views with a message. */
static void test_setup_errors(void) {
  Scene s;
  CHECK(load_scene("tetra", 3, &s) == 0, "scene");
  RenderSettings rs;
  render_settings_default(&rs);
  FrameSetup fs;
  char err[256];
  struct Bad {
    const char* what;
    const char* expect;
  } bad[] = {{"NaN in from", "NaN"},     {"Inf in light", "light 1"}, {"up parallel", "parallel"},
             {"angle 0", "angle"},       {"res 32", "resolution"},   {"res 4096", "resolution"},
             {"frame 21", "frame 21"},   {"lights 3", "light(s)"},   {"NaN in background", "background"},
             {"from == at", "same point"}};
  for (size_t n = 0; n < sizeof bad / sizeof bad[0]; n++) {
    Scene t = s;
    RenderSettings r = rs;
    int frame = 1;
    switch (n) {
      case 0: t.view.from[1] = NAN; break;
      case 1: t.lights[0].pos[2] = INFINITY; break;
      case 2: for (int k = 0; k < 3; k++) t.view.up[k] = t.view.from[k] - t.view.at[k]; break;
      case 3: t.view.angle_deg = 0.0f; break;
      case 4: r.width = r.height = 32; break;
      case 5: r.width = r.height = 4096; break;
      case 6: frame = 21; break;
      case 7: r.lights = 3; break;
      case 8: t.background[1] = NAN; break;
      case 9: memcpy(t.view.from, t.view.at, sizeof t.view.from); break;
    }
    err[0] = 0;
    int rc = frame_setup(&t, frame, 20, &r, &fs, err, sizeof err);
    CHECK(rc != 0, "%s was accepted", bad[n].what);
    CHECK(strstr(err, bad[n].expect) != NULL, "%s: message '%s' does not say '%s'", bad[n].what, err, bad[n].expect);
    printf("setup_errors: %s -> %s\n", bad[n].what, err);
  }
  ZBuffer zb;
  CHECK(zbuf_alloc(&zb, 63, 64, err, sizeof err) != 0 && strstr(err, "out of range"), "zbuf_alloc(63) accepted");
  scene_free(&s);
}

/* The zoom-in: frame 1 small and centred, the last frame much larger; the object grows in every
 * frame; Table 3's statistics come out in range for tetra. */
static void test_zoom(void) {
  char err[256];
  Scene s;
  CHECK(load_scene("tetra", 9, &s) == 0, "scene");
  ZBuffer zb;
  CHECK(zbuf_alloc(&zb, 512, 512, err, sizeof err) == 0, "%s", err);
  RenderSettings rs;
  render_settings_default(&rs);
  rs.have_bounds = 1;
  scene_bounds(s.tris, (long)s.num_triangles, rs.bounds_lo, rs.bounds_hi);
  double prev = 0;
  int span_first = 0, span_last = 0;
  for (int frame = 1; frame <= 20; frame++) {
    RenderStats st;
    render_frame(&s, frame, &rs, &zb, &st);
    double covered = 0, cx = 0, cy = 0;
    int i_lo = 512, i_hi = -1, j_lo = 512, j_hi = -1;
    for (int j = 0; j < 512; j++)
      for (int i = 0; i < 512; i++)
        if (zpix(&zb, i, j) != PIXEL_EMPTY) {
          covered++;
          cx += i;
          cy += j;
          i_lo = i < i_lo ? i : i_lo;
          i_hi = i > i_hi ? i : i_hi;
          j_lo = j < j_lo ? j : j_lo;
          j_hi = j > j_hi ? j : j_hi;
        }
    CHECK(covered > prev, "frame %d covers %.0f pixels, frame %d covered %.0f", frame, covered, frame - 1, prev);
    const int span = (i_hi - i_lo + 1) > (j_hi - j_lo + 1) ? (i_hi - i_lo + 1) : (j_hi - j_lo + 1);
    const double dc = render_stats_depth_complexity(&st, 512, 512);
    if (frame == 1) {
      span_first = span;
      cx /= covered;
      cy /= covered;
      CHECK(fabs(cx - 256) < 48 && fabs(cy - 256) < 48, "frame 1 not centred: centroid (%.0f, %.0f)", cx, cy);
      CHECK(span < 320, "frame 1 spans %d pixels: not small", span);
      CHECK(dc >= 0.10 && dc <= 0.14, "tetra frame 1 depth complexity %.3f, Table 3 starts at 0.12", dc);
    }
    if (frame == 20) {
      span_last = span;
      CHECK(i_hi - i_lo + 1 >= 460 && j_hi - j_lo + 1 >= 460, "frame 20 spans only %d x %d pixels",
            i_hi - i_lo + 1, j_hi - j_lo + 1);
      CHECK(dc >= 0.9 && dc <= 1.1, "tetra frame 20 depth complexity %.3f, Table 3 ends at 1.01", dc);
    }
    prev = covered;
  }
  printf("zoom: tetra spans %d pixels in frame 1 (centred), %d in frame 20, covering more every frame\n",
         span_first, span_last);
  zbuf_free(&zb);
  scene_free(&s);
}

/* Table 3's two triangle sizes: a triangle half beyond the screen's left edge (inside the guard
 * band) has its whole snapped area in render_stats_avg_triangle_size and only the pixels it draws
 * on screen in render_stats_avg_triangle_pixels; a triangle on screen has the same in both. */
static void test_table3_stats(void) {
  char err[256];
  ZBuffer zb;
  CHECK(zbuf_alloc(&zb, 64, 64, err, sizeof err) == 0, "%s", err);
  FrameSetup fs;
  ortho_setup(&fs, 64, 64);
  const double tris[][6] = {{-32.0, 10.0, 32.0, 10.0, -32.0, 50.0}, {4.0, 4.0, 36.0, 4.0, 4.0, 36.0}};
  const double areas[] = {0.5 * 64 * 40, 0.5 * 32 * 32};
  for (int n = 0; n < 2; n++) {
    const double* v = tris[n];
    Triangle t = make_tri(v[0], v[1], v[2], v[3], v[4], v[5], 0.0f);
    zbuf_clear(&zb);
    RenderStats st;
    render_stats_clear(&st);
    render_triangles(&fs, &t, 1, &zb, NULL, &st);
    long long X[3], Y[3], on_screen = 0;
    for (int k = 0; k < 3; k++) {
      X[k] = llround(v[2 * k] * 256.0);
      Y[k] = llround(v[2 * k + 1] * 256.0);
    }
    for (int j = 0; j < 64; j++)
      for (int i = 0; i < 64; i++) on_screen += covers_exact(X, Y, i, j);
    const double size = render_stats_avg_triangle_size(&st), pixels = render_stats_avg_triangle_pixels(&st);
    printf("table3_stats: triangle %d: area %.1f (expected %.1f), pixels drawn %.1f (expected %lld)\n", n, size,
           areas[n], pixels, on_screen);
    CHECK(st.area_count == 1, "triangle %d: %lld triangles reached scan conversion", n, (long long)st.area_count);
    CHECK(fabs(size - areas[n]) < 1e-9, "triangle %d: area %.3f, expected %.3f", n, size, areas[n]);
    CHECK(pixels == (double)on_screen, "triangle %d: %.1f pixels, expected %lld", n, pixels, on_screen);
    if (n == 0) CHECK(pixels < 0.3 * size, "triangle 0: %.1f pixels drawn of area %.1f", pixels, size);
    if (n == 1) CHECK(fabs(pixels - size) < 0.05 * size, "triangle 1: %.1f pixels for area %.1f", pixels, size);
  }
  zbuf_free(&zb);
}

int main(int argc, char** argv) {
  if (argc != 2) {
    fprintf(stderr, "usage: render_tests TEST\n");
    return 2;
  }
  struct {
    const char* name;
    void (*run)(void);
  } tests[] = {{"fill_rule", test_fill_rule}, {"tiling", test_tiling}, {"interpolation", test_interpolation},
               {"lighting", test_lighting},   {"culling", test_culling}, {"clipping", test_clipping},
               {"scale", test_scale},         {"subpixel", test_subpixel}, {"sink", test_sink},
               {"order", test_order},         {"setup_errors", test_setup_errors}, {"zoom", test_zoom},
               {"table3_stats", test_table3_stats}, {"active_list", test_active_list}};
  for (size_t i = 0; i < sizeof tests / sizeof tests[0]; i++)
    if (!strcmp(argv[1], tests[i].name)) {
      tests[i].run();
      return failures ? 1 : 0;
    }
  fprintf(stderr, "render_tests: no test '%s'\n", argv[1]);
  return 2;
}
