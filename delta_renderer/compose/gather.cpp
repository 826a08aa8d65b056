/* gather.cpp: §5 (end), the composed parts to node 0 along x then y, as 24-bit colour. */
#include "gather.h"
#include "compose_fatal.h"
#include "compose_msg_types.h"
#include "pixel_queue.h"
#include "nx.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define RGB_BYTES 3

/* GATHER_RUNS: a run goes on over fewer empty pixels than this (their colours are the
 * background's), so that tiny scattered triangles do not cost a run each: 8 bytes of run and
 * a copy against at most 3 * (GATHER_GAP - 1) bytes of colour. */
#define GATHER_GAP 16

/* The largest GATHER_RUNS message of a part of n pixels: every other pixel drawn. */
static int64_t runs_message_capacity(int64_t n) {
  return (int64_t)sizeof(SpanHeader) + RGB_BYTES * n + (int64_t)sizeof(SpanRun) * (n / 2 + 1);
}

int gather_init(GatherContext* g, const RegionMap* map, int my_node, int collect, char* err, size_t errlen) {
  memset(g, 0, sizeof *g);
  g->collect = collect;
  for (int i = 0; i < map->rows; i++)
    if (map->row_sets[i].pixels > g->capacity) g->capacity = map->row_sets[i].pixels;
  g->scratch_bytes = collect == GATHER_RUNS ? runs_message_capacity(g->capacity) : (g->capacity + 1) * RGB_BYTES;
  g->scratch = (uint8_t*)malloc((size_t)g->scratch_bytes);
  if (collect == GATHER_RUNS) g->spans = (SpanRun*)malloc(sizeof(SpanRun) * (size_t)(g->capacity / 2 + 1));
  if (my_node % map->cols == 0)
    g->image = (uint8_t*)malloc((size_t)map->width * map->height * RGB_BYTES);
  if (!g->scratch || (collect == GATHER_RUNS && !g->spans) || (my_node % map->cols == 0 && !g->image)) {
    snprintf(err, errlen, "gather: out of memory for %lld pixels", (long long)g->capacity);
    gather_free(g);
    return -1;
  }
  return 0;
}

void gather_free(GatherContext* g) {
  free(g->scratch);
  free(g->spans);
  free(g->image);
  memset(g, 0, sizeof *g);
}

/* n keys as 3-byte colours (pixel_to_rgb8 of each), 16 at a time: 16 empty keys (one AND) are
 * 48 bytes of background, the others a colour or the background by a select that vectorises
 * (a clone per instruction set, chosen at load). */
PIXEL_SCREEN_LOOP static void resolve_rgb8(const pixel_t* keys, int64_t n, const uint8_t bg[3], uint8_t* out) {
  const uint32_t b = rgb8_word(bg);
  uint8_t blank[RGB_BYTES * 16];
  rgb8_fill16(blank, bg);
  int64_t i = 0;
  for (; i + 16 <= n; i += 16) {
    pixel_t all = PIXEL_EMPTY;
    for (int j = 0; j < 16; j++) all &= keys[i + j];
    if (all == PIXEL_EMPTY) {
      memcpy(out + RGB_BYTES * i, blank, sizeof blank);
      continue;
    }
    uint32_t v[16];
    for (int j = 0; j < 16; j++) v[j] = keys[i + j] == PIXEL_EMPTY ? b : (uint32_t)keys[i + j];
    for (int q = 0; q < 16; q += 4) rgb8_store4(v + q, out + RGB_BYTES * (i + q));
  }
  for (; i < n; i++) pixel_to_rgb8(keys[i], bg, out + RGB_BYTES * i);
}

/* The colours of the pixels of runs, packed in run order; returns the pixels. */
static int64_t pack_colours(const pixel_t* zbuf, const PixelRun* runs, int32_t count, const uint8_t bg[3],
                            uint8_t* out) {
  int64_t n = 0;
  for (int32_t k = 0; k < count; k++) {
    const int64_t len = runs[k].end - runs[k].begin;
    resolve_rgb8(zbuf + runs[k].begin, len, bg, out + RGB_BYTES * n);
    n += len;
  }
  return n;
}

/* Packed colours to the positions of runs in a picture, or (to_picture 0) the other way. */
static int64_t copy_runs(uint8_t* image, const PixelRun* runs, int32_t count, uint8_t* packed, int to_picture) {
  int64_t n = 0;
  for (int32_t k = 0; k < count; k++) {
    const size_t len = (size_t)(runs[k].end - runs[k].begin);
    uint8_t* at = image + (size_t)RGB_BYTES * runs[k].begin;
    if (to_picture)
      memcpy(at, packed + RGB_BYTES * n, len * RGB_BYTES);
    else
      memcpy(packed + RGB_BYTES * n, at, len * RGB_BYTES);
    n += (int64_t)len;
  }
  return n;
}

static void send_message(GatherContext* g, long type, int64_t bytes, long to) {
  csend(type, g->scratch, (long)bytes, to, 0);
  g->bytes_sent += bytes;
  g->messages_sent++;
}

/* One part into the picture: its size and sender checked before it is placed. */
static void receive_part(GatherContext* g, uint8_t* image, long type, const RunSet* s, const PixelRun* runs,
                         long from) {
  const long bytes = (long)(s->pixels * RGB_BYTES);
  const int one_run = s->count == 1; /* straight into its place */
  crecv(type, one_run ? image + (size_t)RGB_BYTES * runs[0].begin : g->scratch, bytes);
  portion_msg_check(type, infocount(), infonode(), bytes, from);
  if (!one_run) copy_runs(image, runs, s->count, g->scratch, 1);
}

/* GATHER_RUNS: the drawn pixels of a part into g->scratch as a message; returns its bytes. The
 * part is the runs' pixels in order; drawn means not PIXEL_EMPTY in zbuf, or, from a picture
 * (zbuf NULL), a colour other than the background (the same picture either way). */
static inline int drawn_at(const pixel_t* zbuf, const uint8_t* image, const uint8_t bg[3], int32_t t) {
  return zbuf ? zbuf[t] != PIXEL_EMPTY : memcmp(image + RGB_BYTES * (size_t)t, bg, RGB_BYTES) != 0;
}

static inline int keys_all_empty(const pixel_t* keys) {
  pixel_t all = PIXEL_EMPTY;
  for (int j = 0; j < 16; j++) all &= keys[j];
  return all == PIXEL_EMPTY;
}

static int64_t pack_drawn_runs(GatherContext* g, const pixel_t* zbuf, const uint8_t* image, const PixelRun* runs,
                               int32_t count, const uint8_t bg[3]) {
  uint8_t* colours = g->scratch + sizeof(SpanHeader);
  uint32_t spans = 0, pixels = 0, base = 0;
  for (int32_t k = 0; k < count; k++) {
    const int32_t b = runs[k].begin, e = runs[k].end;
    int32_t t = b;
    while (t < e) {
      if (zbuf) /* 16 empty keys at once (one AND) */
        while (t + 16 <= e && keys_all_empty(zbuf + t)) t += 16;
      while (t < e && !drawn_at(zbuf, image, bg, t)) t++;
      if (t == e) break;
      const int32_t start = t;
      for (;;) { /* a gap shorter than GATHER_GAP goes along, as background colours */
        while (t < e && drawn_at(zbuf, image, bg, t)) t++;
        int32_t gap_end = t;
        while (gap_end < e && gap_end - t < GATHER_GAP && !drawn_at(zbuf, image, bg, gap_end)) gap_end++;
        if (gap_end == t || gap_end == e || gap_end - t == GATHER_GAP) break;
        t = gap_end;
      }
      if (zbuf)
        resolve_rgb8(zbuf + start, t - start, bg, colours + RGB_BYTES * (size_t)pixels);
      else
        memcpy(colours + RGB_BYTES * (size_t)pixels, image + RGB_BYTES * (size_t)start, RGB_BYTES * (size_t)(t - start));
      const uint32_t at = base + (uint32_t)(start - b), len = (uint32_t)(t - start);
      if (spans && g->spans[spans - 1].start + g->spans[spans - 1].length == at) {
        g->spans[spans - 1].length += len; /* a run continuing onto the next of the part's runs */
      } else {
        g->spans[spans].start = at;
        g->spans[spans].length = len;
        spans++;
      }
      pixels += len;
    }
    base += (uint32_t)(e - b);
  }
  const SpanHeader h = {spans, pixels};
  memcpy(g->scratch, &h, sizeof h);
  memcpy(colours + RGB_BYTES * (size_t)pixels, g->spans, sizeof(SpanRun) * spans);
  return (int64_t)sizeof h + RGB_BYTES * (int64_t)pixels + (int64_t)sizeof(SpanRun) * spans;
}

/* Where a part's packed pixels go in the picture: its runs, walked forward. */
struct PartCursor {
  const PixelRun* runs;
  int32_t k;    /* the run holding packed offset base */
  int64_t base; /* packed offset of runs[k].begin */
};

/* Packed pixels [at, at + n) of the part (at at or past the cursor's run) into the picture: the
 * colours from src, or the background (blank: 16 of it) where src is NULL. */
static void place_packed(PartCursor* c, uint8_t* image, int64_t at, int64_t n, const uint8_t* src,
                         const uint8_t* blank) {
  while (n > 0) {
    while (at >= c->base + (c->runs[c->k].end - c->runs[c->k].begin)) {
      c->base += c->runs[c->k].end - c->runs[c->k].begin;
      c->k++;
    }
    const int64_t room = c->base + (c->runs[c->k].end - c->runs[c->k].begin) - at;
    const int64_t m = n < room ? n : room;
    uint8_t* dst = image + RGB_BYTES * (size_t)(c->runs[c->k].begin + (at - c->base));
    if (src) {
      memcpy(dst, src, RGB_BYTES * (size_t)m);
      src += RGB_BYTES * m;
    } else {
      int64_t i = 0;
      for (; i + 16 <= m; i += 16) memcpy(dst + RGB_BYTES * i, blank, RGB_BYTES * 16);
      memcpy(dst + RGB_BYTES * i, blank, RGB_BYTES * (size_t)(m - i));
    }
    at += m;
    n -= m;
  }
}

/* GATHER_RUNS: one part's message, checked, into the picture: its runs' colours, the background
 * between them (each pixel of the part written once). */
static void receive_runs(GatherContext* g, uint8_t* image, long type, const RunSet* s, const PixelRun* runs,
                         long from, const uint8_t background[3]) {
  crecv(type, g->scratch, (long)g->scratch_bytes);
  const long bytes = infocount(), node = infonode();
  pixel_msg_check_sender(type, node, from);
  SpanHeader h;
  if (bytes < (long)sizeof h) compose_fatal(type, node, "%ld bytes, shorter than a header of runs", bytes);
  memcpy(&h, g->scratch, sizeof h);
  if (h.pixels > (uint64_t)s->pixels ||
      (int64_t)bytes != (int64_t)sizeof h + RGB_BYTES * (int64_t)h.pixels + (int64_t)sizeof(SpanRun) * h.spans)
    compose_fatal(type, node, "%u runs of %u pixels do not fill its %ld bytes (a part of %lld pixels)", h.spans,
                  h.pixels, bytes, (long long)s->pixels);
  const uint8_t* colours = g->scratch + sizeof h;
  const uint8_t* span_bytes = colours + RGB_BYTES * (size_t)h.pixels;
  uint8_t blank[RGB_BYTES * 16];
  rgb8_fill16(blank, background);
  PartCursor cur = {runs, 0, 0};
  int64_t filled = 0, placed = 0; /* packed offsets: the part up to filled is written */
  for (uint32_t q = 0; q < h.spans; q++) {
    SpanRun sr;
    memcpy(&sr, span_bytes + sizeof sr * q, sizeof sr);
    if ((int64_t)sr.start < filled || sr.length == 0 || (int64_t)sr.start + sr.length > s->pixels ||
        placed + sr.length > (int64_t)h.pixels)
      compose_fatal(type, node, "run %u (%u pixels at %u) lies outside the part's %lld pixels or before the run before it",
                    q, sr.length, sr.start, (long long)s->pixels);
    place_packed(&cur, image, filled, (int64_t)sr.start - filled, NULL, blank);
    place_packed(&cur, image, sr.start, sr.length, colours + RGB_BYTES * (size_t)placed, blank);
    filled = (int64_t)sr.start + sr.length;
    placed += sr.length;
  }
  if (placed != (int64_t)h.pixels)
    compose_fatal(type, node, "its runs hold %lld pixels; its header says %u", (long long)placed, h.pixels);
  place_packed(&cur, image, filled, s->pixels - filled, NULL, blank);
}

/* One part from node `from` into the picture, by the way the gather was set up. */
static void take_part(GatherContext* g, uint8_t* image, long type, const RunSet* s, const PixelRun* runs, long from,
                      const uint8_t background[3]) {
  if (g->collect == GATHER_RUNS) {
    receive_runs(g, image, type, s, runs, from, background);
  } else {
    receive_part(g, image, type, s, runs, from);
  }
}

const uint8_t* gather_to_node0(GatherContext* g, const RegionMap* map, int my_node, const pixel_t* zbuf,
                               const uint8_t background[3], uint8_t* picture) {
  const int c = map->cols, r = map->rows;
  const int i = my_node / c, j = my_node % c;
  g->bytes_sent = 0;
  g->messages_sent = 0;
  const RunSet* own = &map->node_sets[my_node];
  uint8_t* image = my_node == 0 && picture ? picture : g->image;
  if (map->layout == REGION_DISPLAY) { /* node 0 holds the picture already: nothing travels */
    if (my_node != 0) return NULL;
    resolve_rgb8(zbuf, (int64_t)map->width * map->height, background, image);
    return image;
  }
  const PixelRun* runs = region_node_runs(map, my_node);
  const int as_runs = g->collect == GATHER_RUNS;
  if (j != 0) {
    const int64_t bytes = as_runs ? pack_drawn_runs(g, zbuf, NULL, runs, own->count, background)
                                  : pack_colours(zbuf, runs, own->count, background, g->scratch) * RGB_BYTES;
    send_message(g, MSG_GATHER_X + j, bytes, (long)i * c);
    return NULL;
  }
  /* column 0: its own part, then its row's, into the picture */
  for (int32_t k = 0; k < own->count; k++)
    resolve_rgb8(zbuf + runs[k].begin, runs[k].end - runs[k].begin, background, image + RGB_BYTES * runs[k].begin);
  for (int jj = 1; jj < c; jj++) {
    const int node = i * c + jj;
    take_part(g, image, MSG_GATHER_X + jj, &map->node_sets[node], region_node_runs(map, node), node, background);
  }
  if (i != 0) {
    const RunSet* s = &map->row_sets[i];
    const PixelRun* row = region_row_runs(map, i);
    const int64_t bytes = as_runs ? pack_drawn_runs(g, NULL, image, row, s->count, background)
                                  : copy_runs(image, row, s->count, g->scratch, 0) * RGB_BYTES;
    send_message(g, MSG_GATHER_Y + i, bytes, 0);
    return NULL;
  }
  for (int ii = 1; ii < r; ii++)
    take_part(g, image, MSG_GATHER_Y + ii, &map->row_sets[ii], region_row_runs(map, ii), (long)ii * c, background);
  return image;
}
