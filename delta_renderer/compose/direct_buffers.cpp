/* direct_buffers.cpp: direct send from the renderer's buffers (direct_buffers.h). Not a scheme of
 * the paper: IceT's DIRECT strategy (K. Moreland et al., SC 2011), as compose_direct.cpp. */
#include "direct_buffers.h"
#include "compose_fatal.h"
#include "compose_msg_types.h"
#include "depth_keys.h"
#include "span_image.h"
#include "nx.h"

#include <stdlib.h>
#include <string.h>

enum { RGB = 3 };

PIXEL_SCREEN_LOOP int64_t direct_paint_picture(const float* depth, const uint8_t* rgba, int64_t pixels,
                                               const uint8_t bg[3], uint8_t* picture) {
  const uint32_t b = rgb8_word(bg);
  uint8_t blank[RGB * KEY_BLOCK];
  rgb8_fill16(blank, bg);
  uint32_t bad = 0;
  int64_t t = 0;
  for (; t + KEY_BLOCK <= pixels; t += KEY_BLOCK) {
    uint8_t* out = picture + RGB * t;
    if (!block_drawn(depth + t)) {
      memcpy(out, blank, sizeof blank);
      continue;
    }
    uint32_t v[KEY_BLOCK];
    for (int j = 0; j < KEY_BLOCK; j++) {
      uint32_t drawn, bad_here;
      const uint32_t colour = (uint32_t)key_at(depth, rgba, t + j, &bad_here, &drawn);
      const uint32_t m = 0u - drawn;
      v[j] = (colour & m) | (b & ~m);
      bad |= bad_here;
    }
    for (int q = 0; q < KEY_BLOCK; q += 4) rgb8_store4(v + q, out + RGB * q);
  }
  for (; t < pixels; t++) {
    uint32_t drawn, bad_here;
    key_at(depth, rgba, t, &bad_here, &drawn);
    memcpy(picture + RGB * t, drawn ? rgba + 4 * t : bg, RGB);
    bad |= bad_here;
  }
  return bad ? depth_first_bad(depth, 0, pixels) : -1;
}

int direct_pieces(int num_nodes) { return num_nodes <= 8 ? DIRECT_MAX_PIECES : 1; }

/* The pixels `node` composites: the whole screen at node 0 (direct), or its final part of
 * radix-k's single round (spread: REGION_RADIXK). */
static void own_range(const ComposeContext* ctx, int spread, int node, int64_t* lo, int64_t* hi) {
  const int64_t z = ctx->screen_pixels;
  *lo = spread ? region_radixk_begin(node, z, ctx->num_nodes) : 0;
  *hi = spread ? region_radixk_begin(node + 1, z, ctx->num_nodes) : z;
}

/* How many bands a sender cuts each range into: pipelining pays for the one destination of
 * direct send, and for spread only on 2 nodes (each node has N - 1 messages to overlap). */
static int pieces_of(const ComposeContext* ctx, int spread) {
  return spread ? (ctx->num_nodes == 2 ? DIRECT_MAX_PIECES : 1) : direct_pieces(ctx->num_nodes);
}

/* Band `piece` of `pieces` of [lo, hi): [*begin, *end), cut on 16-pixel blocks (KEY_BLOCK). */
static void piece_range(int64_t lo, int64_t hi, int piece, int pieces, int64_t* begin, int64_t* end) {
  *begin = piece == 0 ? lo : lo + (((hi - lo) * piece / pieces) & ~(int64_t)(KEY_BLOCK - 1));
  *end = piece + 1 == pieces ? hi : lo + (((hi - lo) * (piece + 1) / pieces) & ~(int64_t)(KEY_BLOCK - 1));
}

static long composite_type(int spread) { return spread ? MSG_RADIXK_SPREAD : MSG_DIRECT; }

/* Packs and sends this node's parts for the others; their sends' ids into mids[*nmids], not
 * waited for: the caller may take messages meanwhile (span_send is not touched again). */
static int64_t send_parts(ComposeContext* ctx, const float* depth, const uint8_t* rgba, int spread, long* mids,
                          int* nmids_out) {
  ComposeCounters* c = &ctx->counters;
  const int nodes = ctx->num_nodes, me = ctx->my_node, pieces = pieces_of(ctx, spread);
  const int dests = spread ? nodes - 1 : 1;
  int nmids = 0;
  int64_t at = 0, bad = -1;
  for (int j = 1; j <= dests; j++) {
    const int dest = spread ? (me + j) % nodes : 0; /* each node starts with the one after it */
    int64_t lo, hi;
    own_range(ctx, spread, dest, &lo, &hi);
    for (int p = 0; p < pieces; p++) {
      int64_t begin, end, active = 0, bytes = -1;
      piece_range(lo, hi, p, pieces, &begin, &end);
      unsigned char* msg = ctx->span_send + at;
      if (bad < 0) bytes = span_pack_buffers(depth, rgba, begin, end, msg, ctx->span_runs, &active, &bad);
      if (bytes < 0) { /* this band and the rest: their nodes still expect them, as headers that say so */
        const SpanHeader refused = {DIRECT_REFUSED, 0};
        memcpy(msg, &refused, sizeof refused);
        bytes = (int64_t)sizeof refused;
      }
      c->pixels_scanned += end - begin;
      c->active_pixels += active;
      c->bytes_packed += bytes;
      c->pixels_sent[0] += active;
      compose_charge(ctx); /* the packing, before the message leaves */
      mids[nmids++] = isend(composite_type(spread), msg, (long)bytes, dest, 0);
      c->messages_sent[0]++;
      c->bytes_sent[0] += bytes;
      at += bytes;
    }
  }
  *nmids_out = nmids;
  return bad;
}

int64_t direct_buffers_send(ComposeContext* ctx, const float* depth, const uint8_t* rgba) {
  long mids[DIRECT_MAX_PIECES];
  int nmids = 0;
  compose_counters_clear(&ctx->counters);
  const int64_t bad = send_parts(ctx, depth, rgba, 0, mids, &nmids);
  for (int m = 0; m < nmids; m++) msgwait(mids[m]);
  return bad;
}

/* The two receives a node composites through, posted (for spread, before its own sends go, so
 * that the first messages land in them rather than in the NX layer's held buffers). */
static void post_receives(ComposeContext* ctx, int spread, long rmid[2]) {
  const int total = (ctx->num_nodes - 1) * pieces_of(ctx, spread);
  for (int k = 0; k < 2; k++)
    rmid[k] = k < total ? irecv(composite_type(spread), ctx->span_recv[k], (long)ctx->span_capacity) : -1;
}

/* The runs of a message composited into the key image, kept for direct_buffers_finish. */
static void hold_runs(ComposeContext* ctx, const unsigned char* msg, long from) {
  uint32_t spans;
  const SpanRun* runs = span_runs_of(msg, &spans);
  if (spans == 0) return; /* nothing drawn there (the held list may not exist yet) */
  if (ctx->direct_held_count + spans > ctx->direct_held_capacity) {
    int64_t cap = ctx->direct_held_capacity ? 2 * ctx->direct_held_capacity : 4096;
    while (cap < ctx->direct_held_count + spans) cap *= 2;
    SpanRun* grown = (SpanRun*)realloc(ctx->direct_held, sizeof(SpanRun) * (size_t)cap);
    if (!grown) compose_fatal(MSG_DIRECT, from, "out of memory for %lld runs", (long long)cap);
    ctx->direct_held = grown;
    ctx->direct_held_capacity = cap;
  }
  memcpy(ctx->direct_held + ctx->direct_held_count, runs, sizeof(SpanRun) * spans);
  ctx->direct_held_count += spans;
}

/* Band `piece` of this node's own range [lo, hi) into the picture; *bad, if still -1, gets its
 * first bad pixel. */
static void paint_band(int64_t lo, int64_t hi, int piece, int pieces, const float* depth, const uint8_t* rgba,
                       const uint8_t background[3], uint8_t* picture, int64_t* bad) {
  int64_t begin, end;
  piece_range(lo, hi, piece, pieces, &begin, &end);
  const int64_t b = direct_paint_picture(depth + begin, rgba + 4 * begin, end - begin, background, picture + 3 * begin);
  if (*bad < 0 && b >= 0) *bad = begin + b;
}

/* rmid: the receives post_receives posted. */
static int64_t receive_parts(ComposeContext* ctx, pixel_t* zbuf, const float* depth, const uint8_t* rgba,
                             const uint8_t background[3], uint8_t* picture, int spread, long rmid[2]) {
  ComposeCounters* c = &ctx->counters;
  ctx->direct_held_count = 0;
  /* Two receives posted, each message composited as it lands, whichever node it is from; a
   * node's bands come in order (NX keeps one sender's messages of a type in order), and the last
   * message of a band goes straight into the picture. This node's own bands are painted while
   * nothing has come, and a band before anything is composited into it. */
  const int nodes = ctx->num_nodes, me = ctx->my_node, pieces = pieces_of(ctx, spread);
  const int others = nodes - 1, total = others * pieces;
  const long type = composite_type(spread);
  int64_t lo, hi;
  own_range(ctx, spread, me, &lo, &hi);
  int band_left[DIRECT_MAX_PIECES], band_touched[DIRECT_MAX_PIECES], painted = 0;
  int64_t bad = -1, begin, end;
  for (int p = 0; p < pieces; p++) {
    band_left[p] = others;
    band_touched[p] = 0; /* no message composited into the band yet: its zbuf rows are empty */
  }
  for (int n = 0; n < nodes; n++) ctx->span_slot[n] = n == me ? -1 : 0; /* the band expected next */
  for (int m = 0; m < total; m++) {
    const int k = m & 1;
    int arrived = 0; /* msgdone's 1 completes (and releases) the receive, as msgwait does */
    while (painted < pieces && !(arrived = (int)msgdone(rmid[k])))
      paint_band(lo, hi, painted++, pieces, depth, rgba, background, picture, &bad);
    if (!arrived) msgwait(rmid[k]);
    const long got = infocount(), from = infonode();
    if (from < 0 || from >= nodes || from == me || ctx->span_slot[from] >= pieces)
      compose_fatal(type, from, "no more of a sub-image comes from that node");
    const int p = ctx->span_slot[from]++;
    while (painted <= p) paint_band(lo, hi, painted++, pieces, depth, rgba, background, picture, &bad);
    piece_range(lo, hi, p, pieces, &begin, &end);
    const int last = --band_left[p] == 0;
    const unsigned char* msg = ctx->span_recv[k];
    SpanHeader h;
    memcpy(&h, msg, got >= (long)sizeof h ? sizeof h : 0);
    if (got == (long)sizeof h && h.spans == DIRECT_REFUSED && h.pixels == 0) {
      /* that node's image is bad: the agreement after the exchange says so everywhere */
    } else {
      c->pixels_composed += span_check(msg, got, begin, end, from, type);
      if (last) {
        span_composite_final(zbuf, msg, depth, rgba, background, picture, !band_touched[p]);
      } else {
        span_composite_buffers(zbuf, msg, depth, rgba, !band_touched[p]);
        hold_runs(ctx, msg, from);
      }
      band_touched[p] = 1;
    }
    c->messages_received[0]++;
    c->bytes_unpacked += got;
    compose_charge(ctx); /* this node's composition of that message */
    rmid[k] = m + 2 < total ? irecv(type, ctx->span_recv[k], (long)ctx->span_capacity) : -1;
  }
  while (painted < pieces) /* alone, or nothing came into the last bands */
    paint_band(lo, hi, painted++, pieces, depth, rgba, background, picture, &bad);
  for (int n = 0; n < nodes; n++) ctx->span_slot[n] = -1;
  c->pixels_scanned += hi - lo;
  return bad;
}

int64_t direct_buffers_receive(ComposeContext* ctx, pixel_t* zbuf, const float* depth, const uint8_t* rgba,
                               const uint8_t background[3], uint8_t* picture) {
  compose_counters_clear(&ctx->counters);
  long rmid[2];
  post_receives(ctx, 0, rmid);
  return receive_parts(ctx, zbuf, depth, rgba, background, picture, 0, rmid);
}

int64_t direct_spread_compose(ComposeContext* ctx, pixel_t* zbuf, const float* depth, const uint8_t* rgba,
                              const uint8_t background[3], uint8_t* picture, long* collect_mids) {
  const int nodes = ctx->num_nodes, me = ctx->my_node;
  if (me == 0) /* the others' finished parts land in the picture while node 0 composites its own */
    for (int n = 1; n < nodes; n++) {
      int64_t lo, hi;
      own_range(ctx, 1, n, &lo, &hi);
      collect_mids[n] = irecv(MSG_RADIXK_COLLECT + n, picture + 3 * lo, (long)(3 * (hi - lo)));
    }
  compose_counters_clear(&ctx->counters);
  long rmid[2], mids[DIRECT_MAX_SPREAD * DIRECT_MAX_PIECES];
  int nmids = 0;
  /* On 2 nodes both of a node's messages fit the two receives, posted before its own go: none is
   * held and copied (3-4% faster on Teapot's frame 20, 5 alternated runs). With more nodes the
   * sends go and complete first (posting first was 4% slower at 4 ranks there). */
  const int post_first = nodes == 2;
  if (post_first) post_receives(ctx, 1, rmid);
  const int64_t bad_sent = send_parts(ctx, depth, rgba, 1, mids, &nmids);
  if (!post_first) {
    for (int m = 0; m < nmids; m++) msgwait(mids[m]);
    nmids = 0;
    post_receives(ctx, 1, rmid);
  }
  const int64_t bad_own = receive_parts(ctx, zbuf, depth, rgba, background, picture, 1, rmid);
  for (int m = 0; m < nmids; m++) msgwait(mids[m]);
  /* the parts are checked in sending order, not the screen's: name the first bad pixel on it */
  return bad_sent >= 0 || bad_own >= 0 ? depth_first_bad(depth, 0, ctx->screen_pixels) : -1;
}

void direct_spread_collect(ComposeContext* ctx, const uint8_t* picture, const long* collect_mids) {
  const int nodes = ctx->num_nodes, me = ctx->my_node;
  if (me == 0) {
    for (int n = 1; n < nodes; n++) msgwait(collect_mids[n]);
    return;
  }
  int64_t lo, hi;
  own_range(ctx, 1, me, &lo, &hi);
  csend(MSG_RADIXK_COLLECT + me, (void*)(picture + 3 * lo), (long)(3 * (hi - lo)), 0, 0);
}

void direct_buffers_finish(ComposeContext* ctx, pixel_t* zbuf, uint8_t* picture) {
  /* a pixel of two held runs, or of the last message, is empty by the time it is seen again */
  for (int64_t k = 0; k < ctx->direct_held_count; k++) {
    const SpanRun r = ctx->direct_held[k];
    for (uint32_t t = r.start; t < r.start + r.length; t++) {
      const pixel_t key = zbuf[t];
      if (key == PIXEL_EMPTY) continue;
      const uint32_t colour = (uint32_t)key;
      memcpy(picture + RGB * (size_t)t, &colour, RGB);
      zbuf[t] = PIXEL_EMPTY;
    }
  }
  ctx->direct_held_count = 0;
}
