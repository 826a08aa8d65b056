/* accuracy_tests.cpp: tests of issue 7 (docs/ACCURACY.md), one CTest per case:
 *   accuracy_tests extreme NAME   the remedy keeps the visible-surface error at that extreme
 *                                 within REMEDY_MAX_VISIBLE_ERROR of the double reference
 *   accuracy_tests detects        the probe sees the fast trades' z-fighting at far/near 1e7
 *   accuracy_tests degenerate     slivers, needles, tiny, degenerate, guard-band and non-finite
 *                                 triangles: no crash, no NaN depth, no write outside the screen
 *                                 or away from the triangle (fast pipeline and accurate renders)
 *   accuracy_tests counters      the per-frame counters of the fast and accurate renders, per kind
 *   accuracy_tests reference      the accurate flag selects the accurate path, its ZBuffer picture
 *                                 is the AccBuffer reference's, it keeps the PixelSink contract,
 *                                 and it stays close to the fast one
 *   accuracy_tests trade_options  delta_render's accuracy options: the trades and the renderer
 *   accuracy_tests trades_zbuffer the configurable renderer's ZBuffer path: the AccBuffer picture
 *                                 of the same trades, any split and order the same keys; the
 *                                 quantised ones travel in the compact DPF pixels exactly; a
 *                                 tracked buffer lists each pixel it draws once (render.h)
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "accuracy_extremes.h"
#include "accuracy_render.h"
#include "options.h"
#include "../../spd_tools/spd_generators.h"

static int failures = 0;
#define CHECK(cond, ...)                                   \
  do {                                                     \
    if (!(cond)) {                                         \
      failures++;                                          \
      fprintf(stderr, "FAIL %s:%d: ", __FILE__, __LINE__); \
      fprintf(stderr, __VA_ARGS__);                        \
      fprintf(stderr, "\n");                               \
    }                                                      \
  } while (0)

static double probe_error(const ExtremeCase* c, const AccuracyConfig* cf) {
  char err[256];
  Scene scene;
  scene_init(&scene);
  FrameSetup setup;
  AccBuffer ref, test;
  if (probe_build(c, 256, &scene, &setup, err, sizeof err) || acc_buffer_alloc(&ref, 256, 256, err, sizeof err) ||
      acc_buffer_alloc(&test, 256, 256, err, sizeof err)) {
    fprintf(stderr, "%s\n", err);
    exit(1);
  }
  AccuracyConfig reference;
  accuracy_config_reference(&reference);
  RenderStats stats;
  render_stats_clear(&stats);
  accuracy_render(&setup, &reference, scene.tris, (long)scene.num_triangles, 0, &ref, &stats);
  accuracy_render(&setup, cf, scene.tris, (long)scene.num_triangles, 0, &test, &stats);
  const double e = visible_surface_error(&ref, &test);
  acc_buffer_free(&ref);
  acc_buffer_free(&test);
  scene_free(&scene);
  return e;
}

static int test_extreme(const char* name) {
  for (int i = 0; i < NUM_EXTREME_CASES; i++) {
    if (strcmp(name, extreme_case_names[i])) continue;
    AccuracyConfig remedy, fast;
    accuracy_config_remedy(&remedy);
    accuracy_config_fast(&fast);
    const double e_remedy = probe_error(&extreme_cases[i], &remedy);
    const double e_fast = probe_error(&extreme_cases[i], &fast);
    printf("%s: far/near %g, translate %g, scale %g: wrong visible surface %.4f%% with the fast trades, "
           "%.4f%% with the remedy (bound %.4f%%)\n",
           name, extreme_cases[i].near_far_ratio, extreme_cases[i].translate, extreme_cases[i].scale, 100 * e_fast,
           100 * e_remedy, 100 * REMEDY_MAX_VISIBLE_ERROR);
    CHECK(e_remedy <= REMEDY_MAX_VISIBLE_ERROR, "%s: the remedy's error %.4f%% is above the bound %.4f%%", name,
          100 * e_remedy, 100 * REMEDY_MAX_VISIBLE_ERROR);
    return 0;
  }
  fprintf(stderr, "no extreme case '%s'\n", name);
  return 1;
}

/* The measure itself can fail: at far/near 1e7 the fast trades' float window depth z-fights. */
static void test_detects(void) {
  const ExtremeCase c = {1e7, 0, 1};
  AccuracyConfig fast;
  accuracy_config_fast(&fast);
  const double e = probe_error(&c, &fast);
  printf("far/near 1e7, fast trades: %.3f%% wrong visible surface\n", 100 * e);
  CHECK(e > 0.1, "the probe should see z-fighting of float window depth at far/near 1e7 (got %.4f%%)", 100 * e);
}

/* ---- degenerate triangles ---- */

static uint64_t rng_state = 0x9E3779B97F4A7C15ull;
static double uniform(void) { /* [0, 1) */
  rng_state = rng_state * 6364136223846793005ull + 1442695040888963407ull;
  return (double)(rng_state >> 11) * (1.0 / 9007199254740992.0);
}

#define RES 128
#define MARGIN 256 /* canary pixels before and after the buffer */
#define CANARY 0x5A5A5A5A5A5A5A5Aull

/* a world point (the probe's camera: eye at the origin looking down -z) at window (wx, wy), depth d */
static void at_window(double wx, double wy, double d, float out[3]) {
  const double tan_half = tan(22.5 * M_PI / 180.0);
  out[0] = (float)((2.0 * wx / RES - 1.0) * d * tan_half);
  out[1] = (float)((2.0 * wy / RES - 1.0) * d * tan_half);
  out[2] = (float)-d;
}

static int make_degenerate(Triangle* tris, int max) {
  int n = 0;
  for (int k = 0; k < 200 && n + 8 <= max; k++) {
    const double d = 2.0 + 50.0 * uniform();
    const double x = -0.5 * RES + 2.0 * RES * uniform(), y = -0.5 * RES + 2.0 * RES * uniform();
    const double len = RES * 3.0 * uniform(), ang = 6.283185307 * uniform();
    const double ex = len * cos(ang), ey = len * sin(ang);
    Triangle* t = &tris[n];
    /* needle: two vertices 1e-6 pixel apart, the third far away */
    at_window(x, y, d, t->v[0]); at_window(x + 1e-6, y, d, t->v[1]); at_window(x + ex, y + ey, d, t->v[2]); t++;
    /* sliver: the third vertex 1e-6 pixel off the line through the others */
    at_window(x, y, d, t->v[0]); at_window(x + ex, y + ey, d, t->v[1]);
    at_window(x + 0.5 * ex - 1e-6 * ey / (len + 1e-30), y + 0.5 * ey + 1e-6 * ex / (len + 1e-30), d, t->v[2]); t++;
    /* tiny: all edges about 1e-6 pixel */
    at_window(x, y, d, t->v[0]); at_window(x + 1e-6, y, d, t->v[1]); at_window(x, y + 1e-6, d, t->v[2]); t++;
    /* exactly collinear, and three times one point */
    at_window(x, y, d, t->v[0]); at_window(x + ex, y + ey, d, t->v[1]); at_window(x + 2 * ex, y + 2 * ey, d, t->v[2]); t++;
    at_window(x, y, d, t->v[0]); memcpy(t->v[1], t->v[0], sizeof t->v[0]); memcpy(t->v[2], t->v[0], sizeof t->v[0]); t++;
    /* at the guard band's limit |x| = 4w (window x = 2.5 RES) and just beyond, across the depth range */
    const double g = 2.5 * RES * (1.0 + (uniform() - 0.5) * 2e-6), gy = -1.5 * RES * (1.0 + (uniform() - 0.5) * 2e-6);
    at_window(g, y, d, t->v[0]); at_window(g, y + ey, 0.999 + 1001.0 * uniform(), t->v[1]); at_window(x, y, d, t->v[2]); t++;
    at_window(x, gy, d, t->v[0]); at_window(g, gy, d, t->v[1]); at_window(g, y, 0.5 + 2.0 * uniform(), t->v[2]); t++;
    /* a sliver from behind the eye to beyond far */
    t->v[0][0] = (float)(ex * 1e-3); t->v[0][1] = (float)(ey * 1e-3); t->v[0][2] = 5.0f;
    at_window(x, y, 2000.0, t->v[1]); at_window(x + 1e-6, y, 2000.0, t->v[2]); t++;
    n = (int)(t - tris);
  }
  /* non-finite vertices */
  const float bad[3] = {NAN, INFINITY, -INFINITY};
  for (int b = 0; b < 3 && n < max; b++) {
    at_window(10, 10, 5, tris[n].v[0]); at_window(100, 10, 5, tris[n].v[1]); at_window(10, 100, 5, tris[n].v[2]);
    tris[n].v[b][b % 3] = bad[b];
    n++;
  }
  for (int i = 0; i < n; i++) {
    /* both windings: culling drops one, the renders with culling off draw both */
    tris[i].rgb[0] = 0.3f + 0.5f * (float)uniform();
    tris[i].rgb[1] = 0.5f;
    tris[i].rgb[2] = 0.7f;
  }
  return n;
}

/* Window bounding box of a triangle wholly in front of the eye, in double; 0 if any vertex is
 * not strictly in front or not finite. */
static int window_box(const FrameSetup* fs, const Triangle* t, double box[4]) {
  box[0] = box[2] = INFINITY;
  box[1] = box[3] = -INFINITY;
  for (int k = 0; k < 3; k++) {
    const double* m = fs->mvp_double;
    double c[4];
    for (int r = 0; r < 4; r++) c[r] = m[r] * t->v[k][0] + m[4 + r] * t->v[k][1] + m[8 + r] * t->v[k][2] + m[12 + r];
    if (!(c[3] > 1e-3) || !isfinite(c[0]) || !isfinite(c[1])) return 0;
    const double wx = (c[0] / c[3] * 0.5 + 0.5) * RES, wy = (c[1] / c[3] * 0.5 + 0.5) * RES;
    box[0] = fmin(box[0], wx); box[1] = fmax(box[1], wx);
    box[2] = fmin(box[2], wy); box[3] = fmax(box[3], wy);
  }
  return 1;
}

static void test_degenerate(void) {
  char err[256];
  const ExtremeCase view = {1e3, 0, 1}; /* near 1, far 1000 */
  Scene scene;
  scene_init(&scene);
  FrameSetup fs;
  if (probe_build(&view, RES, &scene, &fs, err, sizeof err)) {
    fprintf(stderr, "%s\n", err);
    exit(1);
  }
  static Triangle tris[2000];
  const int n = make_degenerate(tris, 2000);
  pixel_t* storage = (pixel_t*)malloc(sizeof(pixel_t) * (RES * RES + 2 * MARGIN));
  ZBuffer zbuf = {RES, RES, storage + MARGIN, NULL, 0}; /* no active-pixel list */
  AccBuffer acc;
  if (!storage || acc_buffer_alloc(&acc, RES, RES, err, sizeof err)) {
    fprintf(stderr, "no memory\n");
    exit(1);
  }
  long drawn = 0, checked = 0;
  for (int cull = 0; cull < 2; cull++)
    for (int path = 0; path < 4; path++) {
      FrameSetup s = fs;
      s.cull_backfaces = cull;
      s.subpixel_mode = SUBPIXEL_KEEP;
      for (int i = 0; i < n; i++) {
        for (int k = 0; k < MARGIN; k++) storage[k] = storage[MARGIN + RES * RES + k] = CANARY;
        zbuf_clear(&zbuf);
        acc_buffer_clear(&acc);
        RenderStats st;
        render_stats_clear(&st);
        AccuracyConfig cf;
        if (path == 0) render_triangles(&s, &tris[i], 1, &zbuf, 0, &st);
        if (path == 1) {
          s.accurate = 1;
          render_path(&s)(&s, &tris[i], 1, &zbuf, 0, &st);
        }
        if (path >= 2) {
          if (path == 2) accuracy_config_reference(&cf);
          else accuracy_config_fast(&cf);
          accuracy_render(&s, &cf, &tris[i], 1, 0, &acc, &st);
        }
        for (int k = 0; k < MARGIN; k++)
          CHECK(storage[k] == CANARY && storage[MARGIN + RES * RES + k] == CANARY,
                "path %d cull %d triangle %d: wrote outside the Z-buffer", path, cull, i);
        double box[4];
        const int boxed = window_box(&s, &tris[i], box);
        for (int p = 0; p < RES * RES; p++) {
          int written;
          double depth;
          if (path < 2) {
            written = zbuf.pixels[p] != PIXEL_EMPTY;
            depth = pixel_depth(zbuf.pixels[p]);
          } else {
            written = acc.tri_id[p] >= 0;
            depth = acc.depth[p];
          }
          if (!written) {
            CHECK(path < 2 || isinf(acc.depth[p]), "path %d: an empty pixel with a depth", path);
            continue;
          }
          drawn++;
          CHECK(isfinite(depth), "path %d cull %d triangle %d: non-finite depth %g at pixel %d", path, cull, i, depth, p);
          if (path < 2) CHECK(depth >= 0.0 && depth < 1.0, "path %d triangle %d: depth %g outside [0, 1)", path, i, depth);
          if (boxed) {
            const int col = p % RES, row = RES - 1 - p / RES;
            const double cx = col + 0.5, cy = row + 0.5;
            checked++;
            CHECK(cx >= box[0] - 1.0 && cx <= box[1] + 1.0 && cy >= box[2] - 1.0 && cy <= box[3] + 1.0,
                  "path %d cull %d triangle %d: pixel (%d, %d) outside the triangle's box [%g, %g] x [%g, %g]", path,
                  cull, i, col, row, box[0], box[1], box[2], box[3]);
          }
        }
      }
    }
  printf("%d degenerate triangles, 4 renders x culling on/off: %ld pixels written, %ld checked against their "
         "triangle's box\n", n, drawn, checked);
  CHECK(drawn > 0, "nothing drawn: the test would not see a wrong write");
  free(storage);
  acc_buffer_free(&acc);
  scene_free(&scene);
}

/* ---- the per-frame counters: one triangle of each kind, in the fast and the accurate render ---- */
static void test_counters(void) {
  char err[256];
  const ExtremeCase view = {1e3, 0, 1};
  Scene scene;
  scene_init(&scene);
  FrameSetup fs;
  if (probe_build(&view, RES, &scene, &fs, err, sizeof err)) exit(1);
  ZBuffer zbuf;
  if (zbuf_alloc(&zbuf, RES, RES, err, sizeof err)) exit(1);
  struct Kind {
    const char* name;
    double w[3][3]; /* window x, y and eye depth per vertex */
    int64_t culled, rejected, accepted, clipped, no_pixel, rasterised, lit;
  } kinds[] = {
      {"inside", {{10, 10, 5}, {100, 10, 5}, {10, 100, 5}}, 0, 0, 1, 0, 0, 1, 1},
      {"back-facing", {{10, 10, 5}, {10, 100, 5}, {100, 10, 5}}, 1, 0, 0, 0, 0, 0, 0},
      {"off screen, in the guard band", {{200, 10, 5}, {300, 10, 5}, {200, 100, 5}}, 0, 1, 0, 0, 0, 0, 0},
      {"beyond the guard band", {{400, 10, 5}, {500, 10, 5}, {400, 100, 5}}, 0, 1, 0, 0, 0, 0, 0},
      {"crossing near", {{10, 10, 0.5}, {100, 10, 5}, {10, 100, 5}}, 0, 0, 0, 1, 0, 1, 1},
      {"between pixel centres", {{10.1, 10.1, 5}, {10.3, 10.1, 5}, {10.1, 10.3, 5}}, 0, 0, 1, 0, 1, 0, 0},
  };
  for (size_t k = 0; k < sizeof kinds / sizeof kinds[0]; k++) {
    Triangle t;
    for (int v = 0; v < 3; v++) at_window(kinds[k].w[v][0], kinds[k].w[v][1], kinds[k].w[v][2], t.v[v]);
    t.rgb[0] = t.rgb[1] = t.rgb[2] = 0.5f;
    for (int path = 0; path < 2; path++) {
      FrameSetup s = fs;
      s.accurate = path;
      RenderStats st;
      render_stats_clear(&st);
      zbuf_clear(&zbuf);
      render_path(&s)(&s, &t, 1, &zbuf, 0, &st);
      const Kind* e = &kinds[k];
      const int64_t no_pixel = e->no_pixel;
      CHECK(st.triangles_in == 1 && st.culled == e->culled && st.rejected == e->rejected &&
                st.trivially_accepted == e->accepted && st.clipped == e->clipped && st.no_pixel == no_pixel &&
                st.rasterised == e->rasterised && st.lit == e->lit,
            "%s (%s): in %lld culled %lld rejected %lld accepted %lld clipped %lld no-pixel %lld rasterised %lld "
            "lit %lld; expected culled %lld rejected %lld accepted %lld clipped %lld no-pixel %lld rasterised %lld "
            "lit %lld",
            e->name, path ? "accurate" : "fast", (long long)st.triangles_in, (long long)st.culled,
            (long long)st.rejected, (long long)st.trivially_accepted, (long long)st.clipped, (long long)st.no_pixel,
            (long long)st.rasterised, (long long)st.lit, (long long)e->culled, (long long)e->rejected,
            (long long)e->accepted, (long long)e->clipped, (long long)no_pixel, (long long)e->rasterised,
            (long long)e->lit);
    }
  }
  /* a whole scene: every triangle is counted once, and only those drawn (or clipped) are lit */
  if (spd_generate("lattice", 4, NULL, &scene, err, sizeof err)) exit(1);
  RenderSettings settings;
  render_settings_default(&settings);
  settings.width = settings.height = RES;
  for (int frame = 1; frame <= 20; frame += 19) {
    FrameSetup f;
    if (frame_setup(&scene, frame, 20, &settings, &f, err, sizeof err)) exit(1);
    RenderStats st;
    render_stats_clear(&st);
    zbuf_clear(&zbuf);
    render_triangles(&f, scene.tris, (long)scene.num_triangles, &zbuf, 0, &st);
    printf("lattice frame %d: in %lld culled %lld rejected %lld accepted %lld clipped %lld no-pixel %lld "
           "rasterised %lld lit %lld\n", frame, (long long)st.triangles_in, (long long)st.culled,
           (long long)st.rejected, (long long)st.trivially_accepted, (long long)st.clipped, (long long)st.no_pixel,
           (long long)st.rasterised, (long long)st.lit);
    CHECK(st.triangles_in == st.culled + st.rejected + st.trivially_accepted + st.clipped,
          "frame %d: the counters do not add up to the triangles", frame);
    CHECK(st.lit >= st.rasterised - st.clipped && st.lit <= st.rasterised + st.clipped,
          "frame %d: lit %lld, rasterised %lld, clipped %lld", frame, (long long)st.lit, (long long)st.rasterised,
          (long long)st.clipped);
    CHECK(st.lit < st.triangles_in - st.culled, "frame %d: triangles that draw nothing were lit", frame);
  }
  zbuf_free(&zbuf);
  scene_free(&scene);
}

/* ---- the accurate flag ---- */
static void test_reference(void) {
  char err[256];
  Scene scene;
  scene_init(&scene);
  if (spd_generate("tetra", 5, NULL, &scene, err, sizeof err)) {
    fprintf(stderr, "%s\n", err);
    exit(1);
  }
  RenderSettings settings;
  render_settings_default(&settings);
  settings.width = settings.height = 128;
  settings.accurate = 1;
  FrameSetup fs;
  if (frame_setup(&scene, 20, 20, &settings, &fs, err, sizeof err)) {
    fprintf(stderr, "%s\n", err);
    exit(1);
  }
  CHECK(fs.accurate == 1, "frame_setup did not pass the accurate flag on");
  CHECK(render_path(&fs) == accuracy_render_triangles, "accurate: render_path is not the accurate render");
  ZBuffer zbuf;
  AccBuffer acc;
  if (zbuf_alloc(&zbuf, 128, 128, err, sizeof err) || acc_buffer_alloc(&acc, 128, 128, err, sizeof err)) exit(1);
  zbuf_clear(&zbuf);
  RenderStats st;
  render_stats_clear(&st);
  render_path(&fs)(&fs, scene.tris, (long)scene.num_triangles, &zbuf, 0, &st);
  AccuracyConfig cf;
  accuracy_config_reference(&cf);
  accuracy_render(&fs, &cf, scene.tris, (long)scene.num_triangles, 0, &acc, &st);
  static uint8_t a[128 * 128 * 3], b[128 * 128 * 3], c[128 * 128 * 3];
  image_resolve(&zbuf, fs.background, 3, a);
  acc_buffer_resolve(&acc, fs.background, b);
  long differ = 0;
  for (int i = 0; i < 128 * 128; i++) differ += memcmp(a + 3 * i, b + 3 * i, 3) != 0;
  /* the ZBuffer keeps the double depth rounded to float: only ties it creates may differ */
  printf("accurate ZBuffer against AccBuffer reference: %ld of %d pixels differ\n", differ, 128 * 128);
  CHECK(differ <= 128 * 128 / 1000, "the accurate ZBuffer picture differs from the reference at %ld pixels", differ);
  /* the PixelSink contract of render_triangles: every write at a remote pixel is emitted, with
   * its key; the last emitted key of a pixel is the pixel's final key */
  static uint8_t remote[128 * 128];
  static pixel_t last[128 * 128];
  for (int i = 0; i < 128 * 128; i++) {
    remote[i] = (uint8_t)(i % 3 != 0);
    last[i] = PIXEL_EMPTY;
  }
  struct Last {
    static void emit(PixelSink* sink, const uint32_t* index, const pixel_t* key, int n) {
      for (int k = 0; k < n; k++) ((pixel_t*)sink->user)[index[k]] = key[k];
    }
  };
  PixelSink sink;
  pixel_sink_init(&sink, remote, Last::emit, last);
  zbuf_clear(&zbuf);
  RenderStats sst;
  render_stats_clear(&sst);
  render_path(&fs)(&fs, scene.tris, (long)scene.num_triangles, &zbuf, &sink, &sst);
  long sink_wrong = 0;
  for (int i = 0; i < 128 * 128; i++) sink_wrong += remote[i] ? last[i] != zbuf.pixels[i] : last[i] != PIXEL_EMPTY;
  printf("accurate with a sink: %lld written, %lld emitted\n", (long long)sst.fragments_written,
         (long long)sst.fragments_emitted);
  CHECK(sink_wrong == 0 && sst.fragments_emitted > 0 && sst.fragments_emitted < sst.fragments_written,
        "accurate render with a PixelSink: %ld pixels whose last emitted key is not their final one", sink_wrong);
  fs.accurate = 0;
  CHECK(render_path(&fs) == render_triangles, "default: render_path is not render_triangles");
  zbuf_clear(&zbuf);
  render_triangles(&fs, scene.tris, (long)scene.num_triangles, &zbuf, 0, &st);
  image_resolve(&zbuf, fs.background, 3, c);
  double sum2 = 0;
  long fast_differ = 0;
  for (int i = 0; i < 128 * 128 * 3; i++) sum2 += (double)(b[i] - c[i]) * (b[i] - c[i]);
  for (int i = 0; i < 128 * 128; i++) fast_differ += memcmp(b + 3 * i, c + 3 * i, 3) != 0;
  const double psnr = 10 * log10(255.0 * 255.0 / (sum2 / (128 * 128 * 3) + 1e-30));
  printf("fast against accurate: %ld pixels differ, PSNR %.2f dB\n", fast_differ, psnr);
  CHECK(fast_differ > 0, "the accurate render should differ from the fast one (per-pixel lighting)");
  CHECK(psnr > 30.0, "the fast and accurate pictures are too far apart: PSNR %.2f dB", psnr);
  zbuf_free(&zbuf);
  acc_buffer_free(&acc);
  scene_free(&scene);
}

/* ---- delta_render's accuracy options and the configurable ZBuffer path ---- */

/* options_parse of delta_render's words, then accuracy_render_fn, as main.cpp does */
static void parse_words(const char* words, RenderOptions* opts) {
  static char buf[512];
  char* argv[32];
  int argc = 0;
  snprintf(buf, sizeof buf, "delta_render --scene tetra %s", words);
  for (char* w = strtok(buf, " "); w && argc < 31; w = strtok(NULL, " ")) argv[argc++] = w;
  argv[argc] = NULL;
  char err[256];
  if (options_parse(argc, argv, opts, NULL, NULL, err, sizeof err) != 0) {
    fprintf(stderr, "options '%s': %s\n", words, err);
    exit(1);
  }
  opts->settings.render_fn = accuracy_render_fn(&opts->settings);
}

static void test_trade_options(void) {
  AccuracyConfig fast, ref;
  accuracy_config_fast(&fast);
  accuracy_config_reference(&ref);
  RenderSettings d;
  render_settings_default(&d);
  CHECK(memcmp(&d.trades, &fast, sizeof fast) == 0, "render_settings_default's trades are not the fast pipeline's");
  CHECK(accuracy_render_fn(&d) == NULL, "the defaults do not select the fast pipeline");
  struct Case {
    const char* words;
    RenderTrianglesFn fn;
    int accurate, bits, depth, reversed, per_pixel, float_transform, eye_relative, discard;
  };
  const Case cases[] = {
      {"", NULL, 0, 8, ACC_DEPTH_FLOAT32, 0, 0, 1, 0, 0},
      {"--subpixel discard", NULL, 0, 8, ACC_DEPTH_FLOAT32, 0, 0, 1, 0, 1},
      {"--subpixel-bits 8 --depth float --depth-mapping standard --lighting vertex --transform float", NULL, 0, 8,
       ACC_DEPTH_FLOAT32, 0, 0, 1, 0, 0},
      {"--accurate", accuracy_render_triangles, 1, 0, ACC_DEPTH_DOUBLE, 0, 1, 0, 0, 0},
      {"--subpixel-bits 0 --depth double --lighting pixel --transform double", accuracy_render_triangles, 1, 0,
       ACC_DEPTH_DOUBLE, 0, 1, 0, 0, 0},
      {"--subpixel-bits 4 --accurate", accuracy_render_configured, 0, 4, ACC_DEPTH_DOUBLE, 0, 1, 0, 0, 0},
      {"--accurate --subpixel discard", accuracy_render_configured, 0, 0, ACC_DEPTH_DOUBLE, 0, 1, 0, 0, 1},
      {"--subpixel discard --depth 24", accuracy_render_configured, 0, 8, ACC_DEPTH_Q24, 0, 0, 1, 0, 1},
      {"--depth 16 --depth-mapping reversed", accuracy_render_configured, 0, 8, ACC_DEPTH_Q16, 1, 0, 1, 0, 0},
      {"--lighting pixel", accuracy_render_configured, 0, 8, ACC_DEPTH_FLOAT32, 0, 1, 1, 0, 0},
      {"--transform eye-relative --accurate", accuracy_render_configured, 0, 0, ACC_DEPTH_DOUBLE, 0, 1, 1, 1, 0},
      {"--transform double", accuracy_render_configured, 0, 8, ACC_DEPTH_FLOAT32, 0, 0, 0, 0, 0},
  };
  for (const Case& c : cases) {
    RenderOptions o;
    parse_words(c.words, &o);
    const AccuracyConfig* t = &o.settings.trades;
    CHECK(o.settings.render_fn == c.fn, "'%s': the wrong renderer", c.words);
    CHECK(o.settings.accurate == c.accurate, "'%s': accurate %d, expected %d", c.words, o.settings.accurate,
          c.accurate);
    CHECK(t->subpixel_bits == c.bits && t->depth_format == c.depth && t->depth_reversed == c.reversed &&
              t->per_pixel_lighting == c.per_pixel && t->float_transform == c.float_transform &&
              t->eye_relative == c.eye_relative && t->subpixel_discard == c.discard,
          "'%s': trades %d %d %d %d %d %d %d", c.words, t->subpixel_bits, t->depth_format, t->depth_reversed,
          t->per_pixel_lighting, t->float_transform, t->eye_relative, t->subpixel_discard);
    CHECK((o.settings.subpixel_mode == SUBPIXEL_DISCARD) == c.discard, "'%s': subpixel mode disagrees", c.words);
  }
}

/* The configurable ZBuffer path against the AccBuffer render of the same trades: the same
 * picture (the key orders as the compared depth); any split and order of the triangles, and
 * render_triangles with render_fn set, the same keys. */
/* Pixels wrong in a tracked buffer's active-pixel list: listed twice or empty, or drawn and not
 * listed (render.h's ZBuffer::active: exactly the non-empty pixels, each once). */
static long list_errors(const ZBuffer* zb) {
  static uint8_t seen[RES * RES];
  memset(seen, 0, sizeof seen);
  long bad = 0;
  for (int64_t k = 0; k < zb->active_count; k++) {
    const uint32_t t = zb->active[k];
    if (t >= (uint32_t)(RES * RES)) return bad + 1;
    bad += seen[t]++ != 0 || zb->pixels[t] == PIXEL_EMPTY;
  }
  for (int i = 0; i < RES * RES; i++) bad += zb->pixels[i] != PIXEL_EMPTY && !seen[i];
  return bad;
}

static void test_trades_zbuffer(void) {
  struct Config {
    const char* name;
    int from_reference, bits, depth, reversed, per_pixel, float_transform, eye_relative, discard;
  };
  const Config configs[] = {
      {"fast's", 0, 8, ACC_DEPTH_FLOAT32, 0, 0, 1, 0, 0},
      {"reference", 1, 0, ACC_DEPTH_DOUBLE, 0, 1, 0, 0, 0},
      {"reference, float32", 1, 0, ACC_DEPTH_FLOAT32, 0, 1, 0, 0, 0},
      {"24-bit", 0, 8, ACC_DEPTH_Q24, 0, 0, 1, 0, 0},
      {"16-bit", 0, 8, ACC_DEPTH_Q16, 0, 0, 1, 0, 0},
      {"reversed float32", 0, 8, ACC_DEPTH_FLOAT32, 1, 0, 1, 0, 0},
      {"reversed 24-bit", 0, 8, ACC_DEPTH_Q24, 1, 0, 1, 0, 0},
      {"reversed 16-bit, per pixel", 1, 4, ACC_DEPTH_Q16, 1, 1, 0, 0, 0},
      {"eye-relative, reversed, discard", 0, 6, ACC_DEPTH_FLOAT32, 1, 0, 1, 1, 1},
      {"2 bits, double transform", 0, 2, ACC_DEPTH_FLOAT32, 0, 0, 0, 0, 0},
  };
  /* Mountain's frame 20 at the paper's size is where 16-bit depth changes the picture
   * (docs/ACCURACY.md), so that the quantised keys are seen to matter */
  const char* scenes[] = {"lattice", "mountain"};
  const int sizes[] = {4, 9};
  const int frames[] = {1, 20};
  static uint8_t fast_picture[RES * RES * 3];
  char err[256];
  ZBuffer whole, split;
  AccBuffer acc;
  if (zbuf_alloc(&whole, RES, RES, err, sizeof err) || zbuf_alloc(&split, RES, RES, err, sizeof err) ||
      zbuf_track(&split, err, sizeof err) || acc_buffer_alloc(&acc, RES, RES, err, sizeof err)) {
    fprintf(stderr, "%s\n", err);
    exit(1);
  }
  static uint8_t a[RES * RES * 3], b[RES * RES * 3];
  for (int sc = 0; sc < 2; sc++) {
    Scene scene;
    scene_init(&scene);
    if (spd_generate(scenes[sc], sizes[sc], NULL, &scene, err, sizeof err)) {
      fprintf(stderr, "%s\n", err);
      exit(1);
    }
    const long n = (long)scene.num_triangles;
    for (int fi = sc; fi < 2; fi++) {
      RenderSettings settings;
      render_settings_default(&settings);
      settings.width = settings.height = RES;
      FrameSetup fs;
      if (frame_setup(&scene, frames[fi], 20, &settings, &fs, err, sizeof err)) {
        fprintf(stderr, "%s\n", err);
        exit(1);
      }
      for (const Config& c : configs) {
        AccuracyConfig* t = &fs.trades;
        memset(t, 0, sizeof *t);
        t->subpixel_bits = c.bits;
        t->depth_format = c.depth;
        t->depth_reversed = c.reversed;
        t->per_pixel_lighting = c.per_pixel;
        t->float_transform = c.float_transform;
        t->eye_relative = c.eye_relative;
        t->subpixel_discard = c.discard;
        RenderStats st;
        render_stats_clear(&st);
        zbuf_clear(&whole);
        accuracy_render_configured(&fs, scene.tris, n, &whole, 0, &st);
        acc_buffer_clear(&acc);
        accuracy_render(&fs, t, scene.tris, n, 0, &acc, &st);
        image_resolve(&whole, fs.background, 3, a);
        acc_buffer_resolve(&acc, fs.background, b);
        long differ = 0, drawn = 0;
        for (int i = 0; i < RES * RES; i++) {
          differ += memcmp(a + 3 * i, b + 3 * i, 3) != 0;
          drawn += whole.pixels[i] != PIXEL_EMPTY;
        }
        /* double depth goes into the key rounded to float: only the ties that makes may differ */
        const long allowed = c.depth == ACC_DEPTH_DOUBLE ? RES * RES / 1000 : 0;
        printf("%s %d, %s: %ld of %ld drawn pixels differ from the AccBuffer render\n", scenes[sc], frames[fi],
               c.name, differ, drawn);
        CHECK(c.discard || drawn > RES * RES / 50, "%s %d %s: only %ld pixels drawn", scenes[sc], frames[fi],
              c.name, drawn);
        if (&c == &configs[0]) memcpy(fast_picture, a, sizeof fast_picture);
        if (sc == 1 && c.depth == ACC_DEPTH_Q16 && !c.reversed) {
          long changed = 0;
          for (int i = 0; i < RES * RES; i++) changed += memcmp(a + 3 * i, fast_picture + 3 * i, 3) != 0;
          printf("  16-bit against float32 depth: %ld pixels changed\n", changed);
          CHECK(changed > 0, "mountain 20: 16-bit depth changes nothing; the test cannot see the quantised keys");
        }
        CHECK(differ <= allowed, "%s %d %s: %ld pixels differ from the AccBuffer render", scenes[sc], frames[fi],
              c.name, differ);
        /* a quantised depth's keys travel in DPF's compact pixels exactly (pixel.h) */
        if (c.depth == ACC_DEPTH_Q24 || c.depth == ACC_DEPTH_Q16) {
          const int layout = c.depth == ACC_DEPTH_Q24 ? PIXEL_WIRE_Q24 : PIXEL_WIRE_Q16;
          long changed = 0;
          for (int i = 0; i < RES * RES; i++) {
            if (whole.pixels[i] == PIXEL_EMPTY) continue;
            unsigned char wire[16];
            uint32_t pos;
            const uint32_t inexact = pixel_wire_put(wire, layout, (uint32_t)i, whole.pixels[i]);
            changed += inexact || pixel_wire_get(wire, layout, &pos) != whole.pixels[i] || pos != (uint32_t)i;
          }
          CHECK(changed == 0, "%s %d %s: %ld keys do not travel exactly as %s", scenes[sc], frames[fi], c.name,
                changed, pixel_wire_name(layout));
        }
        /* the second half first, in pieces of 30 (as DPFS calls), through render_triangles */
        fs.render_fn = accuracy_render_configured;
        zbuf_clear(&split);
        for (long start = n / 2; start < n; start += 30)
          render_triangles(&fs, scene.tris + start, start + 30 < n ? 30 : n - start, &split, 0, &st);
        for (long start = 0; start < n / 2; start += 30)
          render_triangles(&fs, scene.tris + start, start + 30 < n / 2 ? 30 : n / 2 - start, &split, 0, &st);
        fs.render_fn = NULL;
        CHECK(memcmp(whole.pixels, split.pixels, sizeof(pixel_t) * RES * RES) == 0,
              "%s %d %s: another split and order of the triangles gives other keys", scenes[sc], frames[fi], c.name);
        const long wrong = list_errors(&split); /* split is tracked */
        CHECK(wrong == 0, "%s %d %s: %ld pixels wrong in the active-pixel list", scenes[sc], frames[fi], c.name, wrong);
      }
    }
    scene_free(&scene);
  }
  zbuf_free(&whole);
  zbuf_free(&split);
  acc_buffer_free(&acc);
}

int main(int argc, char** argv) {
  if (argc < 2) {
    fprintf(stderr, "usage: accuracy_tests extreme NAME | detects | degenerate | counters | reference | trade_options | trades_zbuffer\n");
    return 2;
  }
  if (!strcmp(argv[1], "extreme") && argc == 3) {
    if (test_extreme(argv[2])) return 2;
  } else if (!strcmp(argv[1], "detects")) {
    test_detects();
  } else if (!strcmp(argv[1], "degenerate")) {
    test_degenerate();
  } else if (!strcmp(argv[1], "counters")) {
    test_counters();
  } else if (!strcmp(argv[1], "reference")) {
    test_reference();
  } else if (!strcmp(argv[1], "trade_options")) {
    test_trade_options();
  } else if (!strcmp(argv[1], "trades_zbuffer")) {
    test_trades_zbuffer();
  } else {
    fprintf(stderr, "unknown test '%s'\n", argv[1]);
    return 2;
  }
  if (failures) fprintf(stderr, "%d failure(s)\n", failures);
  return failures ? 1 : 0;
}
