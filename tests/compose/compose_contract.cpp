/* compose_contract.cpp: the composition contract (compose.h) under mpirun, every scheme on every
 * mesh shape of the node count it is started with.
 *
 * For each shape r x c of numnodes(), scheme, screen size and kind of synthetic sub-image, two
 * frames through one context: each node's final region must equal the serial minimum of all
 * sub-images (every node redraws them all), and after the gather node 0's whole image must.
 * The counts of the issue are checked on every node: PP sends exactly Z - |row portion| pixels
 * in phase 1 and |row portion| - |own part| in phase 2 ((r-1)Z/r and (c-1)Z/N when they divide),
 * PPB never more than PP in either phase, DPF/DPFL phase 1 exactly the active pixels outside the
 * node's phase-1 region, and no pixel twice in a phase. BS on a node count that is not a power
 * of two must be refused by every node with a message saying so.
 * PPB, DPF and DPFL also run given the image's active pixels as a list (compose_frame_listed),
 * shuffled, as a renderer's list comes in the order drawn: the same image, no pixel scanned and
 * every active one queued. After every case, resetting the image's own active pixels and what
 * compose_clear_written says the composition wrote must leave every pixel empty.
 *
 *   mpirun -np N compose_contract [--big]   (--big adds 512 x 512 screens)
 *   smpirun ... compose_contract_smpi --quick [SCHEME]  (64 and 512 simulated nodes: the default shape and
 *       its transpose, a 64 x 64 screen, three kinds of image, one frame; the final regions are
 *       checked through the gather only, so that no node redraws all N sub-images)
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <x86intrin.h>

#include "compose.h"
#include "gather.h"
#include "logical_mesh.h"
#include "nx.h"
#include "synth.h"

static int g_failures = 0;
static int g_cases = 0;
static int g_quick = 0;

#define CHECK(cond, ...)                                        \
  do {                                                          \
    if (!(cond)) {                                              \
      if (g_failures < 20) {                                    \
        fprintf(stderr, "FAIL node %ld [%s] ", mynode(), label); \
        fprintf(stderr, __VA_ARGS__);                           \
        fprintf(stderr, "\n");                                  \
      }                                                         \
      g_failures++;                                             \
    }                                                           \
  } while (0)

/* The indices of the active pixels of image, in an order shuffled by seed; returns how many. */
static int64_t active_list(const pixel_t* image, int64_t z, uint32_t seed, uint32_t* list) {
  int64_t n = 0;
  for (int64_t t = 0; t < z; t++)
    if (image[t] != PIXEL_EMPTY) list[n++] = (uint32_t)t;
  uint32_t x = seed * 2654435761u + 1u;
  for (int64_t k = n - 1; k > 0; k--) { /* Fisher-Yates */
    x = x * 1664525u + 1013904223u;
    const int64_t j = (int64_t)(x % (uint32_t)(k + 1));
    const uint32_t v = list[k];
    list[k] = list[j];
    list[j] = v;
  }
  return n;
}

static void run_case(int rows, int cols, int scheme, int width, int height, int kind,
                     int overlapped, int buffer_bytes, int message_bytes, int listed) {
  const int n_nodes = (int)numnodes(), me = (int)mynode();
  char label[160];
  snprintf(label, sizeof label, "np %d mesh %dx%d %s %dx%d %s%s%s buf %d msg %d", n_nodes, rows, cols,
           compose_scheme_name(scheme), width, height, synth_kind_name(kind),
           overlapped ? " overlapped" : "", listed ? " listed" : "", buffer_bytes, message_bytes);
  g_cases++;
  ComposeOptions opt;
  compose_options_default(&opt);
  opt.scheme = scheme;
  opt.width = width;
  opt.height = height;
  opt.rows = rows;
  opt.cols = cols;
  opt.buffer_bytes = buffer_bytes;
  opt.message_bytes = message_bytes;
  opt.poll_every = g_quick ? COMPOSE_DEFAULT_POLL_EVERY : 3;
  opt.audit = 1;
  ComposeContext ctx;
  char err[256];
  int rc = compose_init(&ctx, &opt, n_nodes, me, err, sizeof err);
  const int pow2 = (n_nodes & (n_nodes - 1)) == 0;
  if (scheme == SCHEME_BS && !pow2) {
    CHECK(rc != 0, "BS accepted %d nodes", n_nodes);
    CHECK(rc != 0 && strstr(err, "power-of-two") != NULL, "refusal does not say why: %s", err);
    if (rc == 0) compose_free(&ctx);
    return;
  }
  CHECK(rc == 0, "compose_init: %s", err);
  if (rc != 0) return;
  GatherContext gather, gather_runs; /* §5's gather, and the one of runs: the same picture */
  rc = gather_init(&gather, &ctx.map, me, GATHER_FULL, err, sizeof err);
  CHECK(rc == 0, "gather_init: %s", err);
  const int rc_runs = gather_init(&gather_runs, &ctx.map, me, GATHER_RUNS, err, sizeof err);
  CHECK(rc_runs == 0, "gather_init (runs): %s", err);
  const int64_t z = (int64_t)width * height;
  pixel_t* zbuf = (pixel_t*)malloc((size_t)z * sizeof(pixel_t));
  pixel_t* ref = (pixel_t*)malloc((size_t)z * sizeof(pixel_t));
  pixel_t* mine = (pixel_t*)malloc((size_t)z * sizeof(pixel_t)); /* this node's image alone */
  uint32_t* list = (uint32_t*)malloc((size_t)z * sizeof(uint32_t));
  for (int frame = 0; frame < (g_quick ? 1 : 2); frame++) {
    SynthImage img = {kind, (uint32_t)(1000 * frame + 17 * kind + width), width, height, n_nodes};
    for (int64_t t = 0; t < z; t++) ref[t] = zbuf[t] = PIXEL_EMPTY;
    const int check_region = !g_quick || me == 0;
    if (check_region)
      for (int n = 0; n < n_nodes; n++) synth_draw(&img, n, 0, synth_items(&img, n), ref, NULL);
    int64_t active_outside_row = 0;
    for (int64_t t = 0; t < z; t++) mine[t] = PIXEL_EMPTY;
    synth_draw(&img, me, 0, synth_items(&img, me), mine, NULL);
    const int64_t active = active_list(mine, z, (uint32_t)(31 * frame + 7 * kind + me), list);
    if (!overlapped) {
      memcpy(zbuf, mine, (size_t)z * sizeof(pixel_t));
      for (int64_t t = 0; t < z; t++)
        if (zbuf[t] != PIXEL_EMPTY && ctx.map.owner[t] / cols != ctx.my_row) active_outside_row++;
    }
    gsync();
    if (overlapped) {
      SynthChunkUser u = {&img, me, &ctx};
      double rend_end;
      compose_counters_clear(&ctx.counters);
      compose_dpfs_frame(&ctx, zbuf, synth_items(&img, me), synth_draw_chunk, &u, &rend_end);
    } else if (listed) {
      double prepared;
      compose_frame_listed(&ctx, zbuf, list, active, &prepared);
    } else {
      compose_frame(&ctx, zbuf);
    }
    /* the contract: this node's final region is composed */
    const RunSet* own = &ctx.map.node_sets[me];
    const PixelRun* runs = region_node_runs(&ctx.map, me);
    int64_t wrong = 0, first_wrong = -1;
    for (int32_t k = 0; check_region && k < own->count; k++)
      for (int32_t t = runs[k].begin; t < runs[k].end; t++)
        if (zbuf[t] != ref[t]) {
          if (first_wrong < 0) first_wrong = t;
          wrong++;
        }
    CHECK(wrong == 0, "frame %d: %lld pixels of the final region differ (first at %lld)", frame,
          (long long)wrong, (long long)first_wrong);
    /* the counts */
    const ComposeCounters* cn = &ctx.counters;
    const int64_t row_px = ctx.map.row_sets[ctx.my_row].pixels;
    const int64_t own_px = own->pixels;
    const int64_t pp1 = z - row_px, pp2 = row_px - own_px;
    if (scheme == SCHEME_PP) {
      CHECK(cn->pixels_sent[0] == pp1, "PP phase 1 sent %lld, expected %lld", (long long)cn->pixels_sent[0], (long long)pp1);
      CHECK(cn->pixels_sent[1] == pp2, "PP phase 2 sent %lld, expected %lld", (long long)cn->pixels_sent[1], (long long)pp2);
      if (z % n_nodes == 0)
        CHECK(cn->pixels_sent[0] + cn->pixels_sent[1] == (rows - 1) * (z / rows) + (cols - 1) * (z / n_nodes),
              "PP sent %lld, not (r-1)Z/r + (c-1)Z/N", (long long)(cn->pixels_sent[0] + cn->pixels_sent[1]));
      CHECK(cn->messages_sent[0] == rows - 1 && cn->messages_sent[1] == cols - 1,
            "PP took %lld + %lld steps", (long long)cn->messages_sent[0], (long long)cn->messages_sent[1]);
    }
    if (scheme == SCHEME_PPB) {
      CHECK(cn->pixels_sent[0] <= pp1, "PPB phase 1 sent %lld > PP's %lld", (long long)cn->pixels_sent[0], (long long)pp1);
      CHECK(cn->pixels_sent[1] <= pp2, "PPB phase 2 sent %lld > PP's %lld", (long long)cn->pixels_sent[1], (long long)pp2);
      if (kind == SYNTH_EMPTY) CHECK(cn->pixels_sent[0] + cn->pixels_sent[1] == 0, "PPB sent pixels of an empty frame");
    }
    if (scheme == SCHEME_BS)
      CHECK(cn->pixels_sent[0] == z - own_px, "BS sent %lld, expected %lld", (long long)cn->pixels_sent[0], (long long)(z - own_px));
    if (scheme == SCHEME_DPF || scheme == SCHEME_DPFL)
      CHECK(cn->pixels_sent[0] == active_outside_row, "DPF phase 1 sent %lld, active outside the phase-1 region %lld",
            (long long)cn->pixels_sent[0], (long long)active_outside_row);
    CHECK(cn->duplicate_pixels[0] == 0 && cn->duplicate_pixels[1] == 0, "pixels sent twice in a phase: %lld, %lld",
          (long long)cn->duplicate_pixels[0], (long long)cn->duplicate_pixels[1]);
    if (listed && (scheme == SCHEME_PPB || scheme == SCHEME_DPF || scheme == SCHEME_DPFL))
      CHECK(cn->pixels_scanned == 0 && cn->pixels_queued == active, "listed: %lld pixels scanned, %lld queued of %lld active",
            (long long)cn->pixels_scanned, (long long)cn->pixels_queued, (long long)active);
    if (scheme == SCHEME_DPFS || scheme == SCHEME_DPFSL) /* every pixel it sends went into a buffer once */
      CHECK(cn->pixels_queued == cn->pixels_sent[0] + cn->pixels_sent[1], "DPFS queued %lld pixels, sent %lld",
            (long long)cn->pixels_queued, (long long)(cn->pixels_sent[0] + cn->pixels_sent[1]));
    else if (!listed)
      CHECK(cn->pixels_queued == 0, "%lld pixels queued with no list", (long long)cn->pixels_queued);
    if (kind == SYNTH_EMPTY && scheme >= SCHEME_DPF)
      CHECK(cn->pixels_sent[0] + cn->pixels_sent[1] == 0, "a sparse scheme sent pixels of an empty frame");
    /* the gather */
    const uint8_t background[3] = {12, 34, 56};
    for (int way = 0; way < 4; way++) { /* full or runs, into the gather's picture or the caller's */
      const int how = way & 1, into_caller = way >> 1;
      uint8_t* caller = into_caller && me == 0 ? (uint8_t*)malloc(3 * (size_t)z) : NULL;
      if (caller) memset(caller, 0xA5, 3 * (size_t)z); /* what was there before must not show */
      const uint8_t* picture = gather_to_node0(how ? &gather_runs : &gather, &ctx.map, me, zbuf, background, caller);
      CHECK((me == 0) == (picture != NULL), "the gather returned %s picture on node %d", picture ? "a" : "no", me);
      CHECK(!caller || picture == caller, "the gather did not put the picture into the caller's buffer");
      if (me == 0 && picture) {
        int64_t bad = 0;
        for (int64_t t = 0; t < z; t++) {
          uint8_t want[3];
          pixel_to_rgb8(ref[t], background, want);
          bad += memcmp(want, picture + 3 * t, 3) != 0;
        }
        CHECK(bad == 0, "frame %d: gathered image (%s, %s) differs in %lld pixels", frame, how ? "runs" : "full",
              into_caller ? "the caller's buffer" : "its own", (long long)bad);
      }
      free(caller);
    }
    /* the clear: this node's own pixels and what the composition says it wrote */
    for (int64_t k = 0; k < active; k++) zbuf[list[k]] = PIXEL_EMPTY;
    const int64_t cleared = compose_clear_written(&ctx, zbuf);
    const int64_t left = compose_count_active(zbuf, z);
    CHECK(left == 0, "frame %d: %lld pixels left after the clear of what was drawn and composed (%lld reset)", frame,
          (long long)left, (long long)cleared);
    if (compose_scheme_clears_written(scheme))
      CHECK(compose_clear_written(&ctx, zbuf) == 0, "frame %d: a second clear of what was composed reset pixels", frame);
  }
  if (g_quick && me == 0 && getenv("COMPOSE_CONTRACT_TIMES")) {
    printf("%.3f Gcycles: %s\n", (double)__rdtsc() * 1e-9, label); /* SMPI does not virtualise it */
  }
  free(zbuf);
  free(ref);
  free(mine);
  free(list);
  gather_free(&gather);
  gather_free(&gather_runs);
  compose_free(&ctx);
}

int main(int argc, char** argv) {
  nx_init(&argc, &argv);
  int big = argc > 1 && strcmp(argv[1], "--big") == 0;
  g_quick = argc > 1 && strcmp(argv[1], "--quick") == 0;
  /* --quick SCHEME: that scheme only (a 512-node simulation of all seven takes long) */
  int only_scheme = g_quick && argc > 2 ? compose_scheme_parse(argv[2]) : -1;
  const int n_nodes = (int)numnodes();
  if (g_quick) {
    LogicalMesh m = mesh_default_shape(n_nodes);
    const int shapes[2][2] = {{(int)m.rows, (int)m.columns}, {(int)m.columns, (int)m.rows}};
    const int kinds[3] = {SYNTH_COVER38, SYNTH_SOME_EMPTY, SYNTH_EMPTY};
    /* beyond 64 nodes the simulation's own cost per case dominates: one shape, one image */
    const int num_shapes = n_nodes > 64 || m.rows == m.columns ? 1 : 2;
    const int num_kinds = n_nodes > 64 ? 1 : 3;
    for (int sh = 0; sh < num_shapes; sh++)
      for (int scheme = 0; scheme < SCHEME_COUNT; scheme++)
        for (int k = 0; k < num_kinds && (only_scheme < 0 || only_scheme == scheme); k++) {
          run_case(shapes[sh][0], shapes[sh][1], scheme, 64, 64, kinds[k], 0, COMPOSE_DEFAULT_BUFFER_BYTES,
                   COMPOSE_DEFAULT_MESSAGE_BYTES, 0);
          if (compose_scheme_overlaps_rendering(scheme))
            run_case(shapes[sh][0], shapes[sh][1], scheme, 64, 64, kinds[k], 1, 256, COMPOSE_DEFAULT_MESSAGE_BYTES, 0);
          if (k == 0 && (scheme == SCHEME_PPB || scheme == SCHEME_DPF || scheme == SCHEME_DPFL))
            run_case(shapes[sh][0], shapes[sh][1], scheme, 64, 64, kinds[k], 0, COMPOSE_DEFAULT_BUFFER_BYTES,
                     COMPOSE_DEFAULT_MESSAGE_BYTES, 1);
        }
  }
  struct { int w, h; } sizes[] = {{64, 64}, {37, 29}, {512, 512}};
  const int num_sizes = big ? 3 : 2;
  for (int rows = 1; rows <= n_nodes && !g_quick; rows++) {
    if (n_nodes % rows) continue;
    const int cols = n_nodes / rows;
    for (int scheme = 0; scheme < SCHEME_COUNT; scheme++) {
      for (int sz = 0; sz < num_sizes; sz++) {
        for (int kind = 0; kind < SYNTH_KINDS; kind++) {
          /* the odd size for the kinds whose splits matter; 512 x 512 for the realistic one */
          if (sz == 1 && kind != SYNTH_BLOBS && kind != SYNTH_SOME_EMPTY && kind != SYNTH_FULL) continue;
          if (sz == 2 && kind != SYNTH_COVER38) continue;
          const int w = sizes[sz].w, h = sizes[sz].h;
          run_case(rows, cols, scheme, w, h, kind, 0, COMPOSE_DEFAULT_BUFFER_BYTES,
                   COMPOSE_DEFAULT_MESSAGE_BYTES, 0);
          if (scheme == SCHEME_BS && (n_nodes & (n_nodes - 1)) != 0) break; /* refused once is enough */
          if (compose_scheme_overlaps_rendering(scheme)) {
            run_case(rows, cols, scheme, w, h, kind, 1, COMPOSE_DEFAULT_BUFFER_BYTES, COMPOSE_DEFAULT_MESSAGE_BYTES, 0);
            if (sz == 1) run_case(rows, cols, scheme, w, h, kind, 1, 64, COMPOSE_DEFAULT_MESSAGE_BYTES, 0);
          }
          if (scheme == SCHEME_PPB || scheme == SCHEME_DPF || scheme == SCHEME_DPFL)
            run_case(rows, cols, scheme, w, h, kind, 0, COMPOSE_DEFAULT_BUFFER_BYTES, COMPOSE_DEFAULT_MESSAGE_BYTES, 1);
          if ((scheme == SCHEME_DPF || scheme == SCHEME_DPFL) && sz == 1)
            for (int l = 0; l <= 1; l++) run_case(rows, cols, scheme, w, h, kind, 0, COMPOSE_DEFAULT_BUFFER_BYTES, 64, l);
        }
        if (scheme == SCHEME_BS && (n_nodes & (n_nodes - 1)) != 0) break;
      }
    }
  }
  long f[1] = {g_failures}, work[1];
  gisum(f, 1, work);
  if (mynode() == 0)
    printf("compose_contract: %d nodes, %d cases per node, %ld failures\n", n_nodes, g_cases, f[0]);
  return f[0] ? 1 : 0;
}
