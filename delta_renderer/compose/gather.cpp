/* gather.cpp: §5 (end), the composed parts to node 0 along x then y, as 24-bit colour. */
#include "gather.h"
#include "compose_msg_types.h"
#include "pixel_queue.h"
#include "nx.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define RGB_BYTES 3

int gather_init(GatherContext* g, const RegionMap* map, int my_node, char* err, size_t errlen) {
  memset(g, 0, sizeof *g);
  for (int i = 0; i < map->rows; i++)
    if (map->row_sets[i].pixels > g->capacity) g->capacity = map->row_sets[i].pixels;
  g->scratch = (uint8_t*)malloc((size_t)(g->capacity + 1) * RGB_BYTES);
  if (my_node % map->cols == 0)
    g->image = (uint8_t*)malloc((size_t)map->width * map->height * RGB_BYTES);
  if (!g->scratch || (my_node % map->cols == 0 && !g->image)) {
    snprintf(err, errlen, "gather: out of memory for %lld pixels", (long long)g->capacity);
    gather_free(g);
    return -1;
  }
  return 0;
}

void gather_free(GatherContext* g) {
  free(g->scratch);
  free(g->image);
  memset(g, 0, sizeof *g);
}

/* n keys as 3-byte colours (pixel_to_rgb8 of each): four pixels to three 32-bit stores, so the
 * loop vectorises where the processor allows (a clone per instruction set, chosen at load). */
PIXEL_SCREEN_LOOP static void resolve_rgb8(const pixel_t* keys, int64_t n, const uint8_t bg[3], uint8_t* out) {
  const uint32_t b = (uint32_t)bg[0] | (uint32_t)bg[1] << 8 | (uint32_t)bg[2] << 16;
  int64_t i = 0;
  for (; i + 4 <= n; i += 4) {
    uint32_t v[4];
    for (int j = 0; j < 4; j++) v[j] = (keys[i + j] == PIXEL_EMPTY ? b : (uint32_t)keys[i + j]) & 0xFFFFFFu;
    const uint32_t w0 = v[0] | v[1] << 24, w1 = v[1] >> 8 | v[2] << 16, w2 = v[2] >> 16 | v[3] << 8;
    memcpy(out + RGB_BYTES * i, &w0, 4);
    memcpy(out + RGB_BYTES * i + 4, &w1, 4);
    memcpy(out + RGB_BYTES * i + 8, &w2, 4);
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

static void send_packed(GatherContext* g, long type, int64_t pixels, long to) {
  csend(type, g->scratch, (long)(pixels * RGB_BYTES), to, 0);
  g->bytes_sent += pixels * RGB_BYTES;
  g->messages_sent++;
}

/* One part into the picture: its size and sender checked before it is placed. */
static void receive_part(GatherContext* g, long type, const RunSet* s, const PixelRun* runs, long from) {
  const long bytes = (long)(s->pixels * RGB_BYTES);
  crecv(type, g->scratch, bytes);
  portion_msg_check(type, infocount(), infonode(), bytes, from);
  copy_runs(g->image, runs, s->count, g->scratch, 1);
}

const uint8_t* gather_to_node0(GatherContext* g, const RegionMap* map, int my_node, const pixel_t* zbuf,
                               const uint8_t background[3]) {
  const int c = map->cols, r = map->rows;
  const int i = my_node / c, j = my_node % c;
  g->bytes_sent = 0;
  g->messages_sent = 0;
  const RunSet* own = &map->node_sets[my_node];
  if (map->layout == REGION_DISPLAY) { /* node 0 holds the picture already: nothing travels */
    if (my_node != 0) return NULL;
    resolve_rgb8(zbuf, (int64_t)map->width * map->height, background, g->image);
    return g->image;
  }
  if (j != 0) {
    int64_t n = pack_colours(zbuf, region_node_runs(map, my_node), own->count, background, g->scratch);
    send_packed(g, MSG_GATHER_X + j, n, (long)i * c);
    return NULL;
  }
  /* column 0: its own part, then its row's, into the picture */
  const PixelRun* runs = region_node_runs(map, my_node);
  for (int32_t k = 0; k < own->count; k++)
    resolve_rgb8(zbuf + runs[k].begin, runs[k].end - runs[k].begin, background, g->image + RGB_BYTES * runs[k].begin);
  for (int jj = 1; jj < c; jj++) {
    const int node = i * c + jj;
    receive_part(g, MSG_GATHER_X + jj, &map->node_sets[node], region_node_runs(map, node), node);
  }
  if (i != 0) {
    const RunSet* s = &map->row_sets[i];
    int64_t n = copy_runs(g->image, region_row_runs(map, i), s->count, g->scratch, 0);
    send_packed(g, MSG_GATHER_Y + i, n, 0);
    return NULL;
  }
  for (int ii = 1; ii < r; ii++)
    receive_part(g, MSG_GATHER_Y + ii, &map->row_sets[ii], region_row_runs(map, ii), (long)ii * c);
  return g->image;
}
