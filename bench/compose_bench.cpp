/* compose_bench.cpp: composition time per frame of each scheme of §4 on this machine, on the
 * same synthetic frame for every scheme and node count: SYNTH_COVER38's discs (about 38% of the
 * screen covered in all) dealt round the nodes. It compares the schemes with each other; against
 * IceT, on the images IceT was timed on, see bench/compose_icet.py.
 *
 * Per scheme, each the maximum over nodes after a gsync'ed start, median (and best) of --reps
 * frames: Comp = the paper's Comp, after the scheme's pre-processing (PPB's boxes, DPF's queues,
 * which §5 counts in Rend); All = pre-processing and Comp, from a finished sub-image to the
 * composed region (a compositing library's call, less the keys and the collect); Total =
 * drawing the sub-image (the fake renderer) and composing, where DPFS/DPFSL's overlap shows.
 * Also pixels, bytes and messages sent per node per frame. Prints figures; never fails on speed.
 *
 *   mpirun -np N compose_bench [--res 512] [--reps 40] [--buffer-bytes 4096] [--poll-every 30]
 *                              [--mesh RxC] [--scheme NAME] [--message-bytes 1048576]
 *                              [--depth float|24|16]
 * (--scheme: that scheme only; --message-bytes: DPF/DPFL's bound of one message; --depth: the
 * synthetic depths quantised to 24 or 16 bits, as delta_render --depth does, and DPF, DPFL,
 * DPFS and DPFSL send them in the 9- or 8-byte pixel of pixel.h. With --depth, Total's
 * "drawing" copies the quantised sub-image scanline by scanline, forwarding its remote pixels,
 * for float too, so that the three depths compare like with like.)
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "compose.h"
#include "logical_mesh.h"
#include "nx.h"
#include "synth.h"

static int cmp_double(const void* a, const void* b) {
  double x = *(const double*)a, y = *(const double*)b;
  return x < y ? -1 : x > y;
}

/* --depth: the sub-image already drawn (and quantised) is "rendered" a scanline per item */
struct CopyUser {
  const pixel_t* image;
  int width;
  ComposeContext* ctx;
};

static void copy_chunk(void* user, int64_t first, int64_t count, pixel_t* zbuf) {
  CopyUser* u = (CopyUser*)user;
  for (int64_t t = first * u->width; t < (first + count) * u->width; t++) {
    const pixel_t key = u->image[t];
    if (key == PIXEL_EMPTY) continue;
    if (u->ctx->remote_mask[t]) compose_dpfs_emit(u->ctx, (uint32_t)t, key);
    else zbuf[t] = pixel_min(zbuf[t], key);
  }
}

/* The depth of key as the configurable renderer quantises it (accuracy_render.cpp): step
 * floor(z * 2^bits) of 2^bits; the alpha 255 that every renderer writes. */
static pixel_t quantise_key(pixel_t key, int bits) {
  if (key == PIXEL_EMPTY || bits == 0) return key;
  const double steps = (double)(1u << bits);
  double m = (double)(int64_t)((double)pixel_depth(key) * steps);
  if (m > steps - 1) m = steps - 1;
  return pixel_make((float)(m / steps), pixel_rgba(key) | 0xFF000000u);
}

int main(int argc, char** argv) {
  nx_init(&argc, &argv);
  const int nodes = (int)numnodes(), me = (int)mynode();
  int res = 512, reps = 40, buffer_bytes = COMPOSE_DEFAULT_BUFFER_BYTES, poll_every = COMPOSE_DEFAULT_POLL_EVERY;
  int only = -1, message_bytes = COMPOSE_DEFAULT_MESSAGE_BYTES;
  int depth_bits = -1; /* --depth: -1 none, 0 float, 24, 16 */
  for (int k = 1; k + 1 < argc; k += 2) {
    if (strcmp(argv[k], "--res") == 0) res = atoi(argv[k + 1]);
    else if (strcmp(argv[k], "--reps") == 0) reps = atoi(argv[k + 1]);
    else if (strcmp(argv[k], "--buffer-bytes") == 0) buffer_bytes = atoi(argv[k + 1]);
    else if (strcmp(argv[k], "--poll-every") == 0) poll_every = atoi(argv[k + 1]);
    else if (strcmp(argv[k], "--mesh") == 0) continue;
    else if (strcmp(argv[k], "--message-bytes") == 0) message_bytes = atoi(argv[k + 1]);
    else if (strcmp(argv[k], "--depth") == 0) {
      const char* v = argv[k + 1];
      depth_bits = !strcmp(v, "float") ? 0 : !strcmp(v, "24") ? 24 : !strcmp(v, "16") ? 16 : -2;
      if (depth_bits == -2) {
        if (me == 0) fprintf(stderr, "compose_bench: --depth: '%s' is not float, 24 or 16\n", v);
        return 2;
      }
    }
    else if (strcmp(argv[k], "--scheme") == 0) {
      only = compose_scheme_parse(argv[k + 1]);
      if (only < 0) {
        if (me == 0) fprintf(stderr, "compose_bench: --scheme: '%s' is not a scheme\n", argv[k + 1]);
        return 2;
      }
    }
    else {
      if (me == 0) fprintf(stderr, "compose_bench: unknown option %s\n", argv[k]);
      return 2;
    }
  }
  if (res < 8 || reps < 1) {
    if (me == 0) fprintf(stderr, "compose_bench: --res at least 8, --reps at least 1\n");
    return 2;
  }
  LogicalMesh mesh = mesh_from_args(argc, argv);
  const int64_t z = (int64_t)res * res;
  SynthImage img = {SYNTH_COVER38, 7u, res, res, nodes};
  pixel_t* zbuf = (pixel_t*)malloc((size_t)z * sizeof(pixel_t));
  pixel_t* image = (pixel_t*)malloc((size_t)z * sizeof(pixel_t));
  double* comp = (double*)malloc(sizeof(double) * reps);
  double* all = (double*)malloc(sizeof(double) * reps);
  double* total = (double*)malloc(sizeof(double) * reps);
  /* coverage of the whole frame, and of this node's sub-image */
  for (int64_t t = 0; t < z; t++) image[t] = PIXEL_EMPTY;
  for (int n = 0; n < nodes; n++) synth_draw(&img, n, 0, synth_items(&img, n), image, NULL);
  double coverage = (double)compose_count_active(image, z) / (double)z;
  for (int64_t t = 0; t < z; t++) image[t] = PIXEL_EMPTY;
  synth_draw(&img, me, 0, synth_items(&img, me), image, NULL);
  const int layout = depth_bits == 24 ? PIXEL_WIRE_Q24 : depth_bits == 16 ? PIXEL_WIRE_Q16 : PIXEL_WIRE_F32;
  if (depth_bits > 0)
    for (int64_t t = 0; t < z; t++) image[t] = quantise_key(image[t], depth_bits);
  if (me == 0) {
    printf("compose_bench: %d ranks, mesh %ld x %ld, %d x %d, %.1f%% of the screen covered, %d frames per scheme,"
           " buffer %d bytes, poll every %d items%s%s\n",
           nodes, mesh.rows, mesh.columns, res, res, coverage * 100.0, reps, buffer_bytes, poll_every,
           depth_bits >= 0 ? ", active pixels with " : "", depth_bits >= 0 ? pixel_wire_name(layout) : "");
    printf("%-6s %11s %11s %11s %11s %12s %12s %10s\n", "scheme", "comp ms", "(best)", "all ms", "total ms",
           "pixels/node", "bytes/node", "msgs/node");
  }
  double dpfl_comp = 0, dpfl_all = 0, dpfl_total = 0, dpfsl_total = 0, pp_comp = 0;
  int ran_pp = 0, ran_dpfl = 0, ran_dpfsl = 0;
  for (int scheme = 0; scheme < SCHEME_COUNT; scheme++) {
    if (only >= 0 && scheme != only) continue;
    ComposeOptions opt;
    compose_options_default(&opt);
    opt.scheme = scheme;
    opt.width = opt.height = res;
    opt.rows = (int)mesh.rows;
    opt.cols = (int)mesh.columns;
    opt.buffer_bytes = buffer_bytes;
    opt.poll_every = poll_every;
    opt.message_bytes = message_bytes;
    opt.pixel_layout = layout;
    ComposeContext ctx;
    char err[256];
    if (compose_init(&ctx, &opt, nodes, me, err, sizeof err) != 0) {
      if (me == 0) printf("%-6s %s\n", compose_scheme_name(scheme), err);
      continue;
    }
    const int overlapped = compose_scheme_overlaps_rendering(scheme);
    long sent[3] = {0, 0, 0}, work[3];
    for (int rep = 0; rep < reps + 2; rep++) { /* two warm-up frames */
      double c_time, a_time, t_time, prepared;
      /* Comp alone, the sub-image ready */
      memcpy(zbuf, image, (size_t)z * sizeof(pixel_t));
      gsync();
      double t0 = dclock();
      compose_frame_split(&ctx, zbuf, &prepared);
      double t1 = dclock();
      c_time = t1 - prepared;
      a_time = t1 - t0;
      if (rep == reps + 1) {
        sent[0] = (long)(ctx.counters.pixels_sent[0] + ctx.counters.pixels_sent[1]);
        sent[1] = (long)(ctx.counters.bytes_sent[0] + ctx.counters.bytes_sent[1]);
        sent[2] = (long)(ctx.counters.messages_sent[0] + ctx.counters.messages_sent[1]);
      }
      /* Total: draw and compose (DPFS/DPFSL overlapped) */
      for (int64_t t = 0; t < z; t++) zbuf[t] = PIXEL_EMPTY;
      gsync();
      t0 = dclock();
      if (overlapped && depth_bits >= 0) {
        CopyUser u = {image, res, &ctx};
        double rend_end;
        compose_counters_clear(&ctx.counters);
        compose_dpfs_frame(&ctx, zbuf, res, copy_chunk, &u, &rend_end);
      } else if (overlapped) {
        SynthChunkUser u = {&img, me, &ctx};
        double rend_end;
        compose_counters_clear(&ctx.counters);
        compose_dpfs_frame(&ctx, zbuf, synth_items(&img, me), synth_draw_chunk, &u, &rend_end);
      } else if (depth_bits >= 0) {
        memcpy(zbuf, image, (size_t)z * sizeof(pixel_t));
        compose_frame(&ctx, zbuf);
      } else {
        synth_draw(&img, me, 0, synth_items(&img, me), zbuf, NULL);
        compose_frame(&ctx, zbuf);
      }
      t_time = dclock() - t0;
      double m[3] = {c_time, a_time, t_time}, mw[3];
      gdhigh(m, 3, mw);
      if (rep >= 2) {
        comp[rep - 2] = m[0];
        all[rep - 2] = m[1];
        total[rep - 2] = m[2];
      }
    }
    gisum(sent, 3, work);
    qsort(comp, reps, sizeof(double), cmp_double);
    qsort(all, reps, sizeof(double), cmp_double);
    qsort(total, reps, sizeof(double), cmp_double);
    if (me == 0)
      printf("%-6s %11.3f %11.3f %11.3f %11.3f %12.0f %12.0f %10.1f\n", compose_scheme_name(scheme),
             comp[reps / 2] * 1e3, comp[0] * 1e3, all[reps / 2] * 1e3, total[reps / 2] * 1e3,
             (double)sent[0] / nodes, (double)sent[1] / nodes, (double)sent[2] / nodes);
    if (scheme == SCHEME_DPFL) {
      ran_dpfl = 1;
      dpfl_comp = comp[reps / 2];
      dpfl_all = all[reps / 2];
      dpfl_total = total[reps / 2];
    }
    if (scheme == SCHEME_DPFSL) {
      ran_dpfsl = 1;
      dpfsl_total = total[reps / 2];
    }
    if (scheme == SCHEME_PP) {
      ran_pp = 1;
      pp_comp = comp[reps / 2];
    }
    compose_free(&ctx);
  }
  /* the ratios between the schemes run (one rank composes nothing). No IceT figure here: the
   * synthetic frame is not the images IceT was timed on, and Comp leaves out the keys and the
   * collect; bench/compose_icet.py compares with IceT (docs/COMPOSITION.md, "Against IceT") */
  if (me == 0 && nodes > 1 && ran_dpfl) {
    printf("DPFL: comp %.3f ms, all %.3f ms", dpfl_comp * 1e3, dpfl_all * 1e3);
    if (ran_pp) printf("; PP comp / DPFL comp = %.1fx", pp_comp / dpfl_comp);
    if (ran_dpfsl) printf("; DPFSL total / DPFL total = %.2f", dpfsl_total / dpfl_total);
    printf("\n");
  }
  free(zbuf);
  free(image);
  free(comp);
  free(all);
  free(total);
  return 0;
}
