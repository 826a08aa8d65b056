/* compose_units.cpp: the pure parts of the composition, on one process: region maps (coherent,
 * interleaved, halving), bounding boxes and packed strips, active-pixel message buffers, the
 * scheme table. Exits non-zero on the first group with a failure. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bbox.h"
#include "compose.h"
#include "direct_buffers.h"
#include "span_image.h"
#include "pixel_queue.h"
#include "region_map.h"

static int failures = 0;
#define CHECK(cond, ...)                            \
  do {                                              \
    if (!(cond)) {                                  \
      if (failures < 30) {                          \
        fprintf(stderr, "FAIL %s:%d: ", __FILE__, __LINE__); \
        fprintf(stderr, __VA_ARGS__);               \
        fprintf(stderr, "\n");                      \
      }                                             \
      failures++;                                   \
    }                                               \
  } while (0)

static uint32_t rng_state = 12345;
static uint32_t rng(void) {
  rng_state = rng_state * 1664525u + 1013904223u;
  return rng_state >> 8;
}

/* Every pixel in exactly one node's runs, that node its owner; row runs the union by row. */
static void check_map_structure(const RegionMap* m, const char* what) {
  const int64_t z = (int64_t)m->width * m->height;
  const int nodes = m->rows * m->cols;
  int* seen = (int*)calloc((size_t)z, sizeof(int));
  int* seen_row = (int*)calloc((size_t)z, sizeof(int));
  for (int n = 0; n < nodes; n++) {
    const RunSet* s = &m->node_sets[n];
    int64_t px = 0;
    for (int32_t k = 0; k < s->count; k++) {
      const PixelRun* r = region_node_runs(m, n) + k;
      CHECK(r->begin < r->end, "%s: empty run of node %d", what, n);
      if (k > 0) CHECK(r->begin > (r - 1)->end, "%s: node %d runs touch or overlap", what, n);
      for (int32_t t = r->begin; t < r->end; t++) {
        seen[t]++;
        CHECK(m->owner[t] == n, "%s: pixel %d in node %d's runs, owner %d", what, t, n, m->owner[t]);
      }
      px += r->end - r->begin;
    }
    CHECK(px == s->pixels, "%s: node %d pixels %lld vs runs %lld", what, n, (long long)s->pixels, (long long)px);
  }
  for (int i = 0; i < m->rows; i++) {
    const RunSet* s = &m->row_sets[i];
    for (int32_t k = 0; k < s->count; k++) {
      const PixelRun* r = region_row_runs(m, i) + k;
      for (int32_t t = r->begin; t < r->end; t++) {
        seen_row[t]++;
        CHECK(m->owner[t] / m->cols == i, "%s: pixel %d in row %d's runs, owner %d", what, t, i, m->owner[t]);
      }
    }
  }
  for (int64_t t = 0; t < z; t++) {
    CHECK(seen[t] == 1, "%s: pixel %lld in %d node regions", what, (long long)t, seen[t]);
    CHECK(seen_row[t] == 1, "%s: pixel %lld in %d row regions", what, (long long)t, seen_row[t]);
    if (seen[t] != 1 || seen_row[t] != 1) break;
  }
  free(seen);
  free(seen_row);
}

static void test_maps(void) {
  int sizes[][2] = {{64, 64}, {37, 29}, {512, 512}, {3, 2}, {1, 1}, {5, 7}};
  int shapes[][2] = {{1, 1}, {1, 2}, {2, 1}, {2, 2}, {1, 6}, {2, 3}, {3, 2}, {6, 1}, {4, 2}, {16, 32}};
  for (auto& sz : sizes)
    for (auto& sh : shapes)
      for (int layout = 0; layout < 3; layout++) {
        const int w = sz[0], h = sz[1], r = sh[0], c = sh[1], n = r * c;
        RegionMap m;
        char err[200], what[100];
        snprintf(what, sizeof what, "layout %d %dx%d mesh %dx%d", layout, w, h, r, c);
        int rc = region_map_build(&m, layout, w, h, r, c, err, sizeof err);
        if (layout == REGION_HALVING && (n & (n - 1))) {
          CHECK(rc != 0 && strstr(err, "power-of-two"), "%s: halving accepted or unclear: %s", what, err);
          continue;
        }
        CHECK(rc == 0, "%s: %s", what, err);
        if (rc) continue;
        if ((int64_t)w * h <= 64 * 64 || n <= 8) check_map_structure(&m, what);
        const int64_t z = (int64_t)w * h;
        if (layout == REGION_COHERENT) {
          /* portions Z/r, parts Z/N, each one run; phase 2 inside phase 1 */
          for (int i = 0; i < r; i++) {
            int64_t expect = (i + 1) * z / r - i * z / r;
            CHECK(m.row_sets[i].pixels == expect, "%s: row %d has %lld, expected %lld", what, i,
                  (long long)m.row_sets[i].pixels, (long long)expect);
            CHECK(m.row_sets[i].count <= 1, "%s: coherent row %d in %d runs", what, i, m.row_sets[i].count);
          }
          if (z % n == 0 && z % r == 0)
            for (int k = 0; k < n; k++) CHECK(m.node_sets[k].pixels == z / n, "%s: node %d has %lld", what, k, (long long)m.node_sets[k].pixels);
        } else if (layout == REGION_INTERLEAVED) {
          for (int y = 0; y < h; y++)
            CHECK(m.owner[(int64_t)y * w] / c == y % r, "%s: line %d not in row %d", what, y, y % r);
          /* parts of a row within one pixel-line's worth of each other */
          for (int i = 0; i < r; i++) {
            int64_t lo = z, hi = 0;
            for (int j = 0; j < c; j++) {
              int64_t p = m.node_sets[i * c + j].pixels;
              if (p < lo) lo = p;
              if (p > hi) hi = p;
            }
            CHECK(hi - lo <= 1, "%s: row %d parts range %lld..%lld", what, i, (long long)lo, (long long)hi);
          }
        } else {
          for (int k = 0; k < n; k++) {
            CHECK(m.node_sets[k].count <= 1, "%s: halving node %d in %d runs", what, k, m.node_sets[k].count);
            CHECK(m.node_sets[k].pixels >= z / n - 1 && m.node_sets[k].pixels <= z / n + 1,
                  "%s: halving node %d has %lld", what, k, (long long)m.node_sets[k].pixels);
          }
        }
        region_map_free(&m);
      }
  RegionMap m;
  char err[200];
  CHECK(region_map_build(&m, REGION_COHERENT, 0, 10, 1, 1, err, sizeof err) != 0, "0-wide screen accepted");
  CHECK(region_map_build(&m, REGION_COHERENT, 10, 10, 0, 1, err, sizeof err) != 0, "0-row mesh accepted");
}

static void test_bbox(void) {
  const int w = 37, h = 29;
  const int64_t z = (int64_t)w * h;
  RegionMap m;
  char err[200];
  for (int layout = 0; layout < 2; layout++) {
    CHECK(region_map_build(&m, layout, w, h, 3, 2, err, sizeof err) == 0, "%s", err);
    pixel_t* img = (pixel_t*)malloc(z * sizeof(pixel_t));
    pixel_t* dst = (pixel_t*)malloc(z * sizeof(pixel_t));
    pixel_t* packed = (pixel_t*)malloc(z * sizeof(pixel_t));
    for (int trial = 0; trial < 50; trial++) {
      int density = trial % 5; /* 0 = empty */
      for (int64_t t = 0; t < z; t++) {
        img[t] = (density && (int)(rng() % 100) < density * 3) ? pixel_make((rng() % 1000) / 1001.0f, rng()) : PIXEL_EMPTY;
        dst[t] = (rng() % 3 == 0) ? pixel_make((rng() % 1000) / 1001.0f, rng()) : PIXEL_EMPTY;
      }
      BBox boxes[6];
      bbox_scan_parts(img, &m, boxes);
      for (int n = 0; n < 6; n++) {
        /* brute-force box */
        BBox b = bbox_empty();
        for (int64_t t = 0; t < z; t++)
          if (m.owner[t] == n && img[t] != PIXEL_EMPTY) {
            BBox p = {(int32_t)(t % w), (int32_t)(t / w), (int32_t)(t % w), (int32_t)(t / w)};
            b = bbox_hull(b, p);
          }
        CHECK(memcmp(&b, &boxes[n], sizeof b) == 0 || (bbox_is_empty(b) && bbox_is_empty(boxes[n])),
              "layout %d trial %d node %d: box (%d,%d)-(%d,%d) vs (%d,%d)-(%d,%d)", layout, trial, n, boxes[n].x0,
              boxes[n].y0, boxes[n].x1, boxes[n].y1, b.x0, b.y0, b.x1, b.y1);
        const PixelRun* runs = region_node_runs(&m, n);
        int32_t count = m.node_sets[n].count;
        int64_t np = bbox_strip_pixels(runs, count, w, boxes[n]);
        CHECK(np <= m.node_sets[n].pixels, "strips bigger than the part");
        int64_t packed_n = bbox_pack_strips(img, runs, count, w, boxes[n], packed);
        CHECK(packed_n == np, "packed %lld, counted %lld", (long long)packed_n, (long long)np);
        /* every active pixel of the part is inside the strips: unpacking reproduces min */
        pixel_t* want = (pixel_t*)malloc(z * sizeof(pixel_t));
        memcpy(want, dst, z * sizeof(pixel_t));
        for (int64_t t = 0; t < z; t++)
          if (m.owner[t] == n) want[t] = pixel_min(want[t], img[t]);
        int64_t un = bbox_unpack_strips_min(dst, runs, count, w, boxes[n], packed);
        CHECK(un == np, "unpacked %lld of %lld", (long long)un, (long long)np);
        for (int64_t t = 0; t < z; t++)
          if (m.owner[t] == n) CHECK(dst[t] == want[t], "strip round trip wrong at %lld", (long long)t);
        free(want);
      }
    }
    free(img);
    free(dst);
    free(packed);
    region_map_free(&m);
  }
}

static void test_pixel_queue(void) {
  PixelMsgBuffer b;
  CHECK(pmb_alloc(&b, 12) != 0, "a buffer without room for a pixel was accepted");
  CHECK(pmb_alloc(&b, 4096) == 0, "alloc 4096");
  CHECK(b.max_count == (int)((4096 - sizeof(PixelMsgHeader)) / 12), "max_count %d", b.max_count);
  CHECK(!pmb_full(&b) && pmb_message_bytes(&b) == (long)sizeof(PixelMsgHeader), "fresh buffer");
  for (int k = 0; k < b.max_count; k++) pmb_append(&b, (uint32_t)k, pixel_make(0.5f, (uint32_t)k));
  CHECK(pmb_full(&b), "full after max_count");
  CHECK(pmb_message_bytes(&b) == (long)sizeof(PixelMsgHeader) + 12L * b.max_count, "bytes %ld", pmb_message_bytes(&b));
  CHECK(pixel_msg_check(b.bytes, pmb_message_bytes(&b), 1 << 20, 1, 1) == (uint32_t)b.max_count, "check");
  pixel_t* img = (pixel_t*)malloc(sizeof(pixel_t) * b.max_count);
  for (int k = 0; k < b.max_count; k++) img[k] = k % 2 ? PIXEL_EMPTY : pixel_make(0.25f, 7);
  CHECK(pixel_msg_compose(img, b.bytes) == b.max_count, "composed count");
  for (int k = 0; k < b.max_count; k++)
    CHECK(img[k] == (k % 2 ? pixel_make(0.5f, (uint32_t)k) : pixel_make(0.25f, 7)), "compose at %d", k);
  free(img);
  pmb_free(&b);
}

static void test_schemes(void) {
  for (int s = 0; s < SCHEME_COUNT; s++)
    CHECK(compose_scheme_parse(compose_scheme_name(s)) == s, "scheme %d round trip", s);
  CHECK(compose_scheme_parse("dpfx") == -1, "unknown scheme parsed");
  {
    char list[256] = "";
    for (int s = 0; s < SCHEME_COUNT; s++) {
      strcat(list, compose_scheme_name(s));
      if (s + 1 < SCHEME_COUNT) strcat(list, ", ");
    }
    CHECK(strcmp(list, compose_scheme_list()) == 0, "compose_scheme_list '%s' lists the table '%s'", compose_scheme_list(), list);
  }
  CHECK(compose_scheme_layout(SCHEME_DIRECT) == REGION_DISPLAY, "direct composes at node 0");
  CHECK(compose_scheme_layout(SCHEME_RADIXK) == REGION_RADIXK && compose_scheme_layout(SCHEME_SWAP23) == REGION_RADIXK,
        "radixk and swap23 end with node n's n-th part");
  {
    /* REGION_RADIXK: one run per node, [floor(n Z / N), floor((n + 1) Z / N)), whatever the mesh */
    RegionMap m;
    char err[256];
    CHECK(region_map_build(&m, REGION_RADIXK, 37, 29, 7, 1, err, sizeof err) == 0, "radix-k map: %s", err);
    const int64_t z = 37 * 29;
    for (int n = 0; n < 7; n++) {
      const PixelRun* r = region_node_runs(&m, n);
      CHECK(m.node_sets[n].count == 1 && r[0].begin == n * z / 7 && r[0].end == (n + 1) * z / 7,
            "radix-k map: node %d owns its n-th part", n);
    }
    region_map_free(&m);
  }
  CHECK(compose_scheme_layout(SCHEME_DPFL) == REGION_INTERLEAVED && compose_scheme_layout(SCHEME_DPFSL) == REGION_INTERLEAVED,
        "the L schemes interleave");
  CHECK(compose_scheme_layout(SCHEME_BS) == REGION_HALVING, "BS halves");
  ComposeOptions o;
  compose_options_default(&o);
  CHECK(o.buffer_bytes == 4096 && o.poll_every == 30, "§4.7 defaults");
  ComposeContext ctx;
  char err[256];
  o.scheme = SCHEME_BS;
  o.rows = 2;
  o.cols = 3;
  CHECK(compose_init(&ctx, &o, 6, 0, err, sizeof err) != 0 && strstr(err, "power-of-two"), "BS on 6: %s", err);
  o.scheme = SCHEME_PP;
  CHECK(compose_init(&ctx, &o, 8, 0, err, sizeof err) != 0 && strstr(err, "does not fit"), "2x3 on 8: %s", err);
  o.poll_every = 0;
  o.rows = 1;
  o.cols = 1;
  CHECK(compose_init(&ctx, &o, 1, 0, err, sizeof err) != 0, "poll-every 0 accepted");
  o.poll_every = COMPOSE_POLL_AUTO;
  o.scheme = SCHEME_DPFSL;
  CHECK(compose_init(&ctx, &o, 1, 0, err, sizeof err) == 0 && ctx.dpfs.auto_every == COMPOSE_DEFAULT_POLL_EVERY,
        "poll-every auto refused, or not started at the paper's 30: %s", err);
  compose_free(&ctx);
  /* DPFS's owner of a forwarded fragment: the row table (a multiply for the division) gives the
   * map's owner at every pixel, on odd and power-of-two widths, whole rows (DPFSL) and mixed ones
   * (DPFS on a mesh of two columns); beyond its exact range there is no table */
  {
    const int sizes[][2] = {{64, 64}, {333, 97}, {512, 512}, {1000, 3}, {2048, 2048}, {8191, 16}, {1 << 20, 1}};
    for (unsigned k = 0; k < sizeof sizes / sizeof sizes[0]; k++) {
      for (int scheme = SCHEME_DPFS; scheme <= SCHEME_DPFSL; scheme++) {
        compose_options_default(&o);
        o.scheme = scheme;
        o.width = sizes[k][0];
        o.height = sizes[k][1];
        o.rows = 2;
        o.cols = 2;
        const int nodes = o.height >= 2 ? 4 : 2;
        if (nodes == 2) o.rows = 1;
        CHECK(compose_init(&ctx, &o, nodes, nodes - 1, err, sizeof err) == 0, "%s %d x %d: %s",
              compose_scheme_name(scheme), o.width, o.height, err);
        const int64_t z = (int64_t)o.width * o.height;
        const int want_table = (double)o.width * o.width * o.height < 1099511627776.0;
        CHECK((ctx.dpfs_row_owner != NULL) == want_table, "%s %d x %d: row table %s", compose_scheme_name(scheme),
              o.width, o.height, ctx.dpfs_row_owner ? "beyond its exact range" : "missing");
        int64_t wrong = 0, whole = 0, table_wrong = 0;
        for (int64_t t = 0; t < z; t++)
          wrong += compose_dpfs_owner_of(ctx.dpfs_row_owner, ctx.dpfs_row_magic, ctx.map.owner, (uint32_t)t) !=
                   ctx.map.owner[t];
        for (int y = 0; ctx.dpfs_row_owner && y < o.height; y++) {
          int one = 1;
          for (int x = 1; x < o.width; x++) one &= ctx.map.owner[(int64_t)y * o.width + x] == ctx.map.owner[(int64_t)y * o.width];
          whole += one;
          table_wrong += one ? ctx.dpfs_row_owner[y] != ctx.map.owner[(int64_t)y * o.width] : ctx.dpfs_row_owner[y] != -1;
        }
        CHECK(wrong == 0 && table_wrong == 0, "%s %d x %d: %lld pixels' owners wrong, %lld rows of the table",
              compose_scheme_name(scheme), o.width, o.height, (long long)wrong, (long long)table_wrong);
        if (o.width == 512 && scheme == SCHEME_DPFSL) /* the benchmark's screen: every scanline one node's */
          CHECK(whole == o.height, "DPFSL %d x %d: %lld of %d rows whole", o.width, o.height, (long long)whole, o.height);
        compose_free(&ctx);
      }
    }
  }
  /* the auto n: an empty check of 0.3 us against 0.03 us a triangle wants 1,000 triangles between
   * checks (1%); from 30 it gets there within a factor of 8 a frame, and stays */
  const int64_t tris = 80000;
  const double rendering = 0.03e-6 * tris;
  int64_t n = 30;
  n = compose_poll_auto_next(n, tris, rendering, 0.3e-6 * 100, 100);
  CHECK(n == 240, "from 30: %lld, not 240 (8 times at most)", (long long)n);
  n = compose_poll_auto_next(n, tris, rendering, 0.3e-6 * 100, 100);
  CHECK(n == 1000, "from 240: %lld, not 1000", (long long)n);
  n = compose_poll_auto_next(n, tris, rendering, 0.3e-6 * 100, 100);
  CHECK(n == 1000, "at 1000: %lld, not kept", (long long)n);
  CHECK(compose_poll_auto_next(1000, tris, rendering, 0.3e-6 * 100 * 1000, 100) == 8000, "not 8 times at most up");
  CHECK(compose_poll_auto_next(1000, tris, rendering, 0.3e-9, 100) == 125, "not 8 times at most down");
  CHECK(compose_poll_auto_next(1000, 500, 0.03e-6 * 500, 0.3e-6 * 100, 100) == 500, "more than the items");
  CHECK(compose_poll_auto_next(1000, tris, rendering, 0, 0) == 1000, "moved without an empty check");
  CHECK(compose_poll_auto_next(1, tris, 0, 0.3e-6, 1) == 1, "moved without rendering");
  CHECK(compose_poll_auto_next(2, tris, rendering, 1e-12, 1) == 1, "below 1");
}

/* Another renderer's image into keys: the listed conversion (only the drawn pixels, into an
 * empty buffer) gives the full conversion's keys, lists exactly the drawn pixels in order, and
 * both name the first bad depth. Sizes around the 16-pixel blocks; sparse, dense and mixed images;
 * -0, 0 and depths next to 1.0. After a bad depth the listed buffer is empty but where it listed.
 * Direct send's pieces (direct_buffers.h) agree with them: the runs packed from the buffers are
 * the bytes packed from the full keys, over any index range; the picture painted from the buffers
 * is the full keys' picture; two more images composited into it, the first into the key image
 * and the last straight into the picture, give the picture of the three images' minimum, and
 * leave the key image empty. */
static void check_direct_pieces(const float* depth, const uint8_t* rgba, const pixel_t* full, int64_t n,
                                int64_t want_bad, int density);

static void test_keys(void) {
  const int sizes[] = {1, 15, 16, 17, 33, 64 * 64 + 5};
  for (int si = 0; si < (int)(sizeof sizes / sizeof sizes[0]); si++) {
    const int64_t n = sizes[si];
    for (int density = 0; density < 4; density++) {
      for (int bad_case = 0; bad_case < 3; bad_case++) {
        float* depth = (float*)malloc(sizeof(float) * n);
        uint8_t* rgba = (uint8_t*)malloc(4 * n);
        pixel_t* full = (pixel_t*)malloc(sizeof(pixel_t) * n);
        pixel_t* listed = (pixel_t*)malloc(sizeof(pixel_t) * n);
        uint32_t* active = (uint32_t*)malloc(sizeof(uint32_t) * n);
        for (int64_t t = 0; t < n; t++) {
          const uint32_t r = rng();
          const int drawn = density == 3 || (density > 0 && (int)(r % 3) < density);
          const float special[4] = {0.0f, -0.0f, 0.99999994f, 0.5f};
          depth[t] = drawn ? (r & 16 ? special[(r >> 5) & 3] : (float)(r % 1000) / 1000.0f) : 1.0f;
          for (int k = 0; k < 4; k++) rgba[4 * t + k] = (uint8_t)(rng() & 255);
          listed[t] = PIXEL_EMPTY;
        }
        int64_t want_bad = -1;
        if (bad_case) {
          want_bad = (int64_t)(rng() % (uint32_t)n);
          const float nan = __builtin_nanf("");
          depth[want_bad] = bad_case == 1 ? nan : 1.5f;
        }
        int64_t count = -1;
        const int64_t got_full = compose_keys_from_depth_rgba(depth, rgba, n, full);
        const int64_t got_listed = compose_keys_listed(depth, rgba, n, listed, active, &count);
        CHECK(got_full == want_bad && got_listed == want_bad, "keys n %lld density %d: bad %lld, %lld, want %lld",
              (long long)n, density, (long long)got_full, (long long)got_listed, (long long)want_bad);
        if (want_bad < 0) {
          int64_t drawn = 0, mismatched = 0, misordered = 0;
          for (int64_t t = 0; t < n; t++) {
            mismatched += full[t] != listed[t];
            if (full[t] != PIXEL_EMPTY) drawn++;
          }
          for (int64_t k = 0; k < count; k++) {
            misordered += full[active[k]] == PIXEL_EMPTY || (k > 0 && active[k] <= active[k - 1]);
          }
          CHECK(!mismatched && count == drawn && !misordered,
                "keys n %lld density %d: %lld keys differ, %lld listed of %lld drawn, %lld out of order",
                (long long)n, density, (long long)mismatched, (long long)count, (long long)drawn,
                (long long)misordered);
        } else {
          for (int64_t k = 0; k < count; k++) listed[active[k]] = PIXEL_EMPTY;
          int64_t left = 0;
          for (int64_t t = 0; t < n; t++) left += listed[t] != PIXEL_EMPTY;
          CHECK(!left, "keys n %lld density %d: %lld keys left unlisted after the bad depth", (long long)n, density,
                (long long)left);
        }
        check_direct_pieces(depth, rgba, full, n, want_bad, density);
        free(depth);
        free(rgba);
        free(full);
        free(listed);
        free(active);
      }
    }
  }
}

/* The picture of keys: 3 bytes a pixel, background where empty. */
static void picture_of(const pixel_t* keys, int64_t n, const uint8_t bg[3], uint8_t* out) {
  for (int64_t t = 0; t < n; t++) pixel_to_rgb8(keys[t], bg, out + 3 * t);
}

static void check_direct_pieces(const float* depth, const uint8_t* rgba, const pixel_t* full, int64_t n,
                                int64_t want_bad, int density) {
  const uint8_t bg[3] = {7, 130, 255};
  const int64_t cap = span_message_capacity(n);
  unsigned char* a = (unsigned char*)malloc((size_t)cap);
  unsigned char* b = (unsigned char*)malloc((size_t)cap);
  SpanRun* runs = (SpanRun*)malloc(sizeof(SpanRun) * ((size_t)n / 2 + 2));
  uint8_t* picture = (uint8_t*)malloc(3 * (size_t)n);
  uint8_t* want = (uint8_t*)malloc(3 * (size_t)n);
  /* the packing, over the whole range and over one that starts and ends inside blocks */
  const int64_t ranges[2][2] = {{0, n}, {n / 3, n - n / 5}};
  for (int g = 0; g < 2; g++) {
    const int64_t lo = ranges[g][0], hi = ranges[g][1];
    int64_t active = -1, bad = -1;
    const int64_t got = span_pack_buffers(depth, rgba, lo, hi, a, runs, &active, &bad);
    const int bad_inside = want_bad >= lo && want_bad < hi;
    if (bad_inside) {
      CHECK(got < 0 && bad == want_bad, "pack n %lld [%lld, %lld): %lld bytes, bad %lld, want bad %lld", (long long)n,
            (long long)lo, (long long)hi, (long long)got, (long long)bad, (long long)want_bad);
      continue;
    }
    if (want_bad >= 0) continue; /* full's keys stop at the bad depth */
    int64_t active_keys = -1;
    const int64_t want_bytes = span_pack(full, lo, hi, b, runs, &active_keys);
    CHECK(got == want_bytes && active == active_keys && !memcmp(a, b, (size_t)got),
          "pack n %lld density %d [%lld, %lld): %lld bytes (%lld pixels), from the keys %lld (%lld)", (long long)n,
          density, (long long)lo, (long long)hi, (long long)got, (long long)active, (long long)want_bytes,
          (long long)active_keys);
  }
  CHECK(direct_paint_picture(depth, rgba, n, bg, picture) == want_bad, "paint n %lld: bad not %lld", (long long)n,
        (long long)want_bad);
  if (want_bad < 0) {
    picture_of(full, n, bg, want);
    CHECK(!memcmp(picture, want, 3 * (size_t)n), "paint n %lld density %d: not the keys' picture", (long long)n,
          density);
    /* two other images: one through the key image, the last straight into the picture */
    pixel_t* other[2];
    pixel_t* zbuf = (pixel_t*)malloc(sizeof(pixel_t) * (size_t)n);
    pixel_t* ref = (pixel_t*)malloc(sizeof(pixel_t) * (size_t)n);
    memcpy(ref, full, sizeof(pixel_t) * (size_t)n);
    for (int k = 0; k < 2; k++) {
      other[k] = (pixel_t*)malloc(sizeof(pixel_t) * (size_t)n);
      for (int64_t t = 0; t < n; t++) {
        const uint32_t r = rng();
        other[k][t] = r % 3 == 0 ? PIXEL_EMPTY : pixel_make((float)(r % 997) / 997.0f, rng());
      }
      compose_reference_add(ref, other[k], n);
    }
    for (int64_t t = 0; t < n; t++) zbuf[t] = PIXEL_EMPTY;
    /* as node 0 of direct send takes two messages of a band (direct_buffers_receive) */
    ComposeContext ctx;
    memset(&ctx, 0, sizeof ctx);
    int64_t active = 0;
    span_pack(other[0], 0, n, a, runs, &active);
    span_composite_buffers(zbuf, a, depth, rgba, 1); /* the band's first message: zbuf empty */
    uint32_t spans;
    const SpanRun* held = span_runs_of(a, &spans);
    ctx.direct_held = (SpanRun*)malloc(sizeof(SpanRun) * (spans + 1));
    memcpy(ctx.direct_held, held, sizeof(SpanRun) * spans);
    ctx.direct_held_count = spans;
    span_pack(other[1], 0, n, b, runs, &active);
    span_composite_final(zbuf, b, depth, rgba, bg, picture, 0);
    direct_buffers_finish(&ctx, zbuf, picture);
    free(ctx.direct_held);
    picture_of(ref, n, bg, want);
    int64_t left = 0;
    for (int64_t t = 0; t < n; t++) left += zbuf[t] != PIXEL_EMPTY;
    CHECK(!memcmp(picture, want, 3 * (size_t)n) && !left,
          "direct n %lld density %d: not the three images' picture, or %lld keys left", (long long)n, density,
          (long long)left);
    /* two nodes: the only message of a band, fresh (zbuf neither read nor written: it is left
     * holding a marker it must not see through, and must still hold it after) */
    direct_paint_picture(depth, rgba, n, bg, picture);
    memcpy(ref, full, sizeof(pixel_t) * (size_t)n);
    compose_reference_add(ref, other[1], n);
    for (int64_t t = 0; t < n; t++) zbuf[t] = 0x0123456789abcdefull;
    span_composite_final(zbuf, b, depth, rgba, bg, picture, 1);
    picture_of(ref, n, bg, want);
    int64_t touched = 0;
    for (int64_t t = 0; t < n; t++) touched += zbuf[t] != 0x0123456789abcdefull;
    CHECK(!memcmp(picture, want, 3 * (size_t)n) && !touched,
          "direct fresh n %lld density %d: not the two images' picture, or zbuf touched at %lld pixels", (long long)n,
          density, (long long)touched);
    /* and a fresh first message of three: the same key image as with zbuf read */
    for (int64_t t = 0; t < n; t++) zbuf[t] = PIXEL_EMPTY;
    span_composite_buffers(zbuf, a, depth, rgba, 0);
    pixel_t* read_back = (pixel_t*)malloc(sizeof(pixel_t) * (size_t)n);
    memcpy(read_back, zbuf, sizeof(pixel_t) * (size_t)n);
    for (int64_t t = 0; t < n; t++) zbuf[t] = PIXEL_EMPTY;
    span_composite_buffers(zbuf, a, depth, rgba, 1);
    CHECK(!memcmp(read_back, zbuf, sizeof(pixel_t) * (size_t)n), "direct n %lld density %d: fresh key image differs",
          (long long)n, density);
    free(read_back);
    for (int k = 0; k < 2; k++) free(other[k]);
    free(zbuf);
    free(ref);
  }
  free(a);
  free(b);
  free(runs);
  free(picture);
  free(want);
}

int main() {
  test_keys();
  test_maps();
  test_bbox();
  test_pixel_queue();
  test_schemes();
  printf("compose_units: %d failures\n", failures);
  return failures ? 1 : 0;
}
