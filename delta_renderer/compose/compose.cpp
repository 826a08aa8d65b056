/* compose.cpp: the composition contract of §4 -- scheme names, set-up of the regions and the
 * bounded buffers every scheme uses, the per-frame entry point and the serial reference. */
#include "compose.h"
#include "depth_keys.h"
#include "direct_buffers.h"
#include "span_image.h"
#include "sparse_buffer.h"
#include "nx.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char* const scheme_names[SCHEME_COUNT] = {"bs", "pp", "ppb", "dpf", "dpfl", "dpfs", "dpfsl", "direct",
                                                     "radixk", "swap23"};

const char* compose_scheme_name(int scheme) {
  return scheme >= 0 && scheme < SCHEME_COUNT ? scheme_names[scheme] : "?";
}

/* the names above as one line (compose_units checks that the two agree) */
const char* compose_scheme_list(void) { return "bs, pp, ppb, dpf, dpfl, dpfs, dpfsl, direct, radixk, swap23"; }

int compose_scheme_parse(const char* name) {
  for (int s = 0; s < SCHEME_COUNT; s++)
    if (strcmp(name, scheme_names[s]) == 0) return s;
  return -1;
}

int compose_scheme_layout(int scheme) {
  if (scheme == SCHEME_BS) return REGION_HALVING;
  if (scheme == SCHEME_DPFL || scheme == SCHEME_DPFSL) return REGION_INTERLEAVED;
  if (scheme == SCHEME_DIRECT) return REGION_DISPLAY;
  if (scheme == SCHEME_RADIXK || scheme == SCHEME_SWAP23) return REGION_RADIXK;
  return REGION_COHERENT;
}

int compose_scheme_overlaps_rendering(int scheme) {
  return scheme == SCHEME_DPFS || scheme == SCHEME_DPFSL;
}

int compose_scheme_clears_written(int scheme) {
  return scheme == SCHEME_PPB || scheme == SCHEME_DPF || scheme == SCHEME_DPFL || scheme == SCHEME_DPFS ||
         scheme == SCHEME_DPFSL;
}

void compose_options_default(ComposeOptions* opt) {
  memset(opt, 0, sizeof *opt);
  opt->scheme = SCHEME_DPFSL;
  opt->width = 512;
  opt->height = 512;
  opt->rows = 1;
  opt->cols = 1;
  opt->buffer_bytes = COMPOSE_DEFAULT_BUFFER_BYTES;
  opt->poll_every = COMPOSE_DEFAULT_POLL_EVERY;
  opt->message_bytes = COMPOSE_DEFAULT_MESSAGE_BYTES;
  opt->pixel_layout = PIXEL_WIRE_F32; /* the paper's 12-byte active pixel */
  opt->bs_exchange = BS_EXCHANGE_BOTH;  /* a compositor's BS; the paper's renderer asks for ORDERED */
  opt->ppb_boxes = PPB_BOXES_LIST;      /* a compositor's PPB; the paper's renderer asks for SCAN */
  opt->dpf_queues = DPF_QUEUES_LIST;    /* the sort-last renderer's too; SCAN only when asked */
}

void compose_counters_clear(ComposeCounters* c) { memset(c, 0, sizeof *c); }

void compose_counters_add(ComposeCounters* t, const ComposeCounters* p) {
  t->active_pixels += p->active_pixels;
  t->pixels_composed += p->pixels_composed;
  t->bytes_packed += p->bytes_packed;
  t->bytes_unpacked += p->bytes_unpacked;
  for (int k = 0; k < COMPOSE_PHASES; k++) {
    t->messages_sent[k] += p->messages_sent[k];
    t->bytes_sent[k] += p->bytes_sent[k];
    t->pixels_sent[k] += p->pixels_sent[k];
    t->messages_received[k] += p->messages_received[k];
    t->duplicate_pixels[k] += p->duplicate_pixels[k];
  }
  t->polls += p->polls;
  t->pixels_scanned += p->pixels_scanned;
  t->pixels_queued += p->pixels_queued;
  t->pixels_converted += p->pixels_converted;
}

static int fail(char* err, size_t errlen, const char* what) {
  snprintf(err, errlen, "compose: %s", what);
  return -1;
}

/* Options a context cannot be built from; everything here is local, so every node refuses the
 * same options at once. */
static int check_options(const ComposeOptions* opt, int num_nodes, int my_node, char* err, size_t errlen) {
  if (opt->scheme < 0 || opt->scheme >= SCHEME_COUNT) return fail(err, errlen, "unknown scheme");
  if (opt->rows < 1 || opt->cols < 1 || (int64_t)opt->rows * opt->cols != num_nodes) {
    snprintf(err, errlen, "compose: mesh %d x %d does not fit %d nodes", opt->rows, opt->cols,
             num_nodes);
    return -1;
  }
  if (num_nodes > COMPOSE_MAX_NODES) {
    snprintf(err, errlen, "compose: %d nodes; at most %d", num_nodes, COMPOSE_MAX_NODES);
    return -1;
  }
  if (my_node < 0 || my_node >= num_nodes) return fail(err, errlen, "node out of range");
  if (opt->buffer_bytes < COMPOSE_MIN_BUFFER_BYTES || opt->buffer_bytes > COMPOSE_MAX_BUFFER_BYTES ||
      opt->message_bytes < COMPOSE_MIN_BUFFER_BYTES || opt->message_bytes > COMPOSE_MAX_BUFFER_BYTES) {
    snprintf(err, errlen, "compose: message buffers must hold %d to %d bytes (got %d and %d)",
             COMPOSE_MIN_BUFFER_BYTES, COMPOSE_MAX_BUFFER_BYTES, opt->buffer_bytes,
             opt->message_bytes);
    return -1;
  }
  if (opt->pixel_layout < 0 || opt->pixel_layout >= PIXEL_WIRE_COUNT) {
    snprintf(err, errlen, "compose: pixel layout %d unknown (0 to %d)", opt->pixel_layout, PIXEL_WIRE_COUNT - 1);
    return -1;
  }
  if (opt->pixel_layout != PIXEL_WIRE_F32 &&
      (int64_t)opt->width * opt->height > (int64_t)PIXEL_WIRE_MAX_POSITIONS_COMPACT) {
    snprintf(err, errlen, "compose: the %s pixel layout holds positions below %u; %d x %d has more pixels",
             pixel_wire_name(opt->pixel_layout), PIXEL_WIRE_MAX_POSITIONS_COMPACT, opt->width, opt->height);
    return -1;
  }
  if (opt->poll_every < 1 && opt->poll_every != COMPOSE_POLL_AUTO) {
    snprintf(err, errlen, "compose: --poll-every must be at least 1, or auto (got %d)", opt->poll_every);
    return -1;
  }
  return 0;
}

/* BS, PP and PPB: one incoming portion (and PPB's outgoing packed one and its boxes), and the
 * ring tables of PP's and PPB's pipelines. 0, or -1 out of memory. */
static int init_portions(ComposeContext* ctx) {
  const ComposeOptions* opt = &ctx->opt;
  int64_t portion = 0;
  for (int i = 0; i < opt->rows; i++)
    if (ctx->map.row_sets[i].pixels > portion) portion = ctx->map.row_sets[i].pixels;
  if (opt->scheme == SCHEME_BS) portion = ctx->screen_pixels / 2 + 1;
  ctx->portion_capacity = portion;
  const int s = opt->scheme;
  if (s != SCHEME_BS && s != SCHEME_PP && s != SCHEME_PPB) return 0;
  /* PPB's messages carry a BBox (16 bytes = 2 pixels) before the strips */
  ctx->recv_pixels = (pixel_t*)malloc((size_t)(portion + 2) * sizeof(pixel_t));
  const int ring = opt->rows > opt->cols ? opt->rows : opt->cols;
  ctx->ring_nodes = (long*)malloc((size_t)ring * sizeof(long));
  if (!ctx->recv_pixels || !ctx->ring_nodes) return -1;
  if (s == SCHEME_PPB) {
    ctx->send_pixels = (pixel_t*)malloc((size_t)(portion + 2) * sizeof(pixel_t));
    ctx->part_boxes = (BBox*)malloc((size_t)ctx->num_nodes * sizeof(BBox));
    ctx->ring_boxes = (BBox*)malloc((size_t)ring * sizeof(BBox));
    ctx->ppb_strips = (PpbStrips*)malloc((size_t)(opt->rows + opt->cols) * sizeof(PpbStrips));
    if (!ctx->send_pixels || !ctx->part_boxes || !ctx->ring_boxes || !ctx->ppb_strips) return -1;
  }
  return 0;
}

/* DPF and DPFL: two receive buffers and one active-pixel queue per destination of each phase,
 * all in one sparse store sized for the worst case. 0, or -1 out of memory. */
static int init_dpf_queues(ComposeContext* ctx) {
  const ComposeOptions* opt = &ctx->opt;
  const int layout = opt->pixel_layout;
  for (int k = 0; k < 2; k++)
    if (pmb_alloc_layout(&ctx->msg_recv[k], opt->message_bytes, layout) != 0) return -1;
  const int32_t chunk = ctx->msg_recv[0].max_count;
  int64_t store = 0;
  for (int i = 0; i < opt->rows; i++)
    if (i != ctx->my_row) store += pixel_queue_bytes(ctx->map.row_sets[i].pixels, chunk, layout);
  for (int j = 0; j < opt->cols; j++)
    if (j != ctx->my_col)
      store += pixel_queue_bytes(ctx->map.node_sets[ctx->my_row * opt->cols + j].pixels, chunk, layout);
  ctx->queue_store_bytes = store > 0 ? store : 1;
  ctx->queue_store = (unsigned char*)sparse_buffer_alloc((size_t)ctx->queue_store_bytes);
  ctx->queue_phase1 = (PixelQueue*)calloc((size_t)opt->rows, sizeof(PixelQueue));
  ctx->queue_phase2 = (PixelQueue*)calloc((size_t)opt->cols, sizeof(PixelQueue));
  /* what phase 1 can fill on the row neighbours' parts: their pixels (pages only where used) */
  const int64_t fresh = ctx->map.row_sets[ctx->my_row].pixels - ctx->map.node_sets[ctx->my_node].pixels;
  ctx->dpf_fresh_capacity = fresh + 1;
  ctx->dpf_fresh = (uint32_t*)sparse_buffer_alloc((size_t)ctx->dpf_fresh_capacity * sizeof(uint32_t));
  if (!ctx->queue_store || !ctx->queue_phase1 || !ctx->queue_phase2 || !ctx->dpf_fresh) return -1;
  int64_t at = 0;
  for (int i = 0; i < opt->rows; i++) {
    if (i == ctx->my_row) continue;
    int64_t cap = pixel_queue_bytes(ctx->map.row_sets[i].pixels, chunk, layout);
    pixel_queue_init(&ctx->queue_phase1[i], ctx->queue_store + at, cap, chunk, layout);
    at += cap;
  }
  for (int j = 0; j < opt->cols; j++) {
    if (j == ctx->my_col) continue;
    int64_t cap = pixel_queue_bytes(ctx->map.node_sets[ctx->my_row * opt->cols + j].pixels, chunk, layout);
    pixel_queue_init(&ctx->queue_phase2[j], ctx->queue_store + at, cap, chunk, layout);
    at += cap;
  }
  return 0;
}

/* direct, radixk and swap23 (span_exchange.h): one outgoing piece and two incoming ones of up to
 * piece_pixels pixels, in sparse buffers (pages only where a frame writes: direct's node 0
 * never sends and its others never receive), and one step's lists. 0, or -1 out of memory. */
static int init_span_steps(ComposeContext* ctx, int64_t piece_pixels) {
  ctx->span_capacity = span_message_capacity(piece_pixels);
  if (ctx->num_nodes == 1) return 0;
  ctx->span_send = (unsigned char*)sparse_buffer_alloc((size_t)ctx->span_capacity);
  for (int k = 0; k < 2; k++) ctx->span_recv[k] = (unsigned char*)sparse_buffer_alloc((size_t)ctx->span_capacity);
  ctx->span_pieces = (SpanPiece*)malloc(2 * (size_t)ctx->num_nodes * sizeof(SpanPiece));
  ctx->span_slot = (int32_t*)malloc((size_t)ctx->num_nodes * sizeof(int32_t));
  ctx->span_runs = (SpanRun*)malloc(((size_t)piece_pixels / 2 + 2) * sizeof(SpanRun));
  if (!ctx->span_send || !ctx->span_recv[0] || !ctx->span_recv[1] || !ctx->span_pieces || !ctx->span_slot ||
      !ctx->span_runs)
    return -1;
  for (int n = 0; n < ctx->num_nodes; n++) ctx->span_slot[n] = -1;
  return 0;
}

/* DPFS and DPFSL: the remote mask, the A- and B-type buffer rings and every node's route. 0, or
 * -1 out of memory. */
static int init_dpfs_buffers(ComposeContext* ctx) {
  const ComposeOptions* opt = &ctx->opt;
  const int num_nodes = ctx->num_nodes, my_node = ctx->my_node;
  ctx->remote_mask = (uint8_t*)malloc((size_t)ctx->screen_pixels);
  ctx->dpfs_out_a = (DpfsOutBuffer*)calloc((size_t)opt->rows, sizeof(DpfsOutBuffer));
  ctx->dpfs_out_b = (DpfsOutBuffer*)calloc((size_t)opt->cols, sizeof(DpfsOutBuffer));
  ctx->dpfs_route = (DpfsOutBuffer**)calloc((size_t)num_nodes, sizeof(DpfsOutBuffer*));
  ctx->dpfs_route_phase = (uint8_t*)calloc((size_t)num_nodes, 1);
  if (!ctx->remote_mask || !ctx->dpfs_out_a || !ctx->dpfs_out_b || !ctx->dpfs_route || !ctx->dpfs_route_phase)
    return -1;
  /* a pixel of node n goes along y to n's row (A-type) unless n is in this row (B-type) */
  for (int n = 0; n < num_nodes; n++) {
    if (n == my_node) continue;
    const int row = n / opt->cols, col = n % opt->cols;
    ctx->dpfs_route[n] = row != ctx->my_row ? &ctx->dpfs_out_a[row] : &ctx->dpfs_out_b[col];
    ctx->dpfs_route_phase[n] = row != ctx->my_row ? 0 : 1;
  }
  for (int64_t t = 0; t < ctx->screen_pixels; t++)
    ctx->remote_mask[t] = ctx->map.owner[t] != my_node;
  for (int k = 0; k < opt->rows + opt->cols; k++) {
    int is_a = k < opt->rows, idx = is_a ? k : k - opt->rows;
    DpfsOutBuffer* o = is_a ? &ctx->dpfs_out_a[idx] : &ctx->dpfs_out_b[idx];
    o->node = is_a ? (long)idx * opt->cols + ctx->my_col : (long)ctx->my_row * opt->cols + idx;
    for (int b = 0; b < DPFS_RING; b++) o->mid[b] = -1;
    if (is_a ? idx == ctx->my_row : idx == ctx->my_col) continue; /* no buffer to oneself */
    if (pmb_alloc_layout(&o->buf[0], opt->buffer_bytes, opt->pixel_layout) != 0) return -1; /* the rest when needed */
  }
  for (int k = 0; k < 2; k++)
    if (pmb_alloc_layout(&ctx->msg_recv[k], opt->buffer_bytes, opt->pixel_layout) != 0) return -1;
  /* DPFSL's scanlines are whole rows: their owner from a table of rows, not of pixels (a 4-byte
   * load per forwarded fragment from a table the size of the screen missed the cache often).
   * (t * magic) >> 40 is t's row exactly while t * error < 2^40 / width for every t < width *
   * height (any screen up to 8192 x 8192); a larger one looks each owner up per pixel. */
  const uint64_t w = (uint64_t)opt->width, h = (uint64_t)opt->height;
  if ((double)w * (double)w * (double)h >= 1099511627776.0 || h >= ((uint64_t)1 << 23)) return 0;
  ctx->dpfs_row_owner = (int32_t*)malloc(sizeof(int32_t) * (size_t)opt->height);
  if (!ctx->dpfs_row_owner) return -1;
  for (int y = 0; y < opt->height; y++) {
    const int32_t* o = ctx->map.owner + (int64_t)y * opt->width;
    int32_t row_owner = o[0];
    for (int x = 1; x < opt->width; x++)
      if (o[x] != row_owner) row_owner = -1;
    ctx->dpfs_row_owner[y] = row_owner;
  }
  ctx->dpfs_row_magic = ((uint64_t)1 << 40) / w + 1;
  return 0;
}

int compose_init(ComposeContext* ctx, const ComposeOptions* opt, int num_nodes, int my_node,
                 char* err, size_t errlen) {
  memset(ctx, 0, sizeof *ctx);
  ctx->opt = *opt;
  ctx->dpfs.auto_every = COMPOSE_DEFAULT_POLL_EVERY; /* COMPOSE_POLL_AUTO's first frame: the paper's n */
  if (check_options(opt, num_nodes, my_node, err, errlen) != 0) return -1;
  ctx->num_nodes = num_nodes;
  ctx->my_node = my_node;
  ctx->my_row = my_node / opt->cols;
  ctx->my_col = my_node % opt->cols;
  ctx->screen_pixels = (int64_t)opt->width * opt->height;
  ctx->node_row = (int32_t*)malloc(sizeof(int32_t) * (size_t)num_nodes);
  ctx->node_col = (int32_t*)malloc(sizeof(int32_t) * (size_t)num_nodes);
  if (!ctx->node_row || !ctx->node_col) {
    free(ctx->node_row);
    free(ctx->node_col);
    ctx->node_row = ctx->node_col = NULL;
    return fail(err, errlen, "out of memory for the composition buffers");
  }
  for (int n = 0; n < num_nodes; n++) {
    ctx->node_row[n] = n / opt->cols;
    ctx->node_col[n] = n % opt->cols;
  }
  if (region_map_build(&ctx->map, compose_scheme_layout(opt->scheme), opt->width, opt->height,
                       opt->rows, opt->cols, err, errlen) != 0) {
    free(ctx->node_row);
    free(ctx->node_col);
    ctx->node_row = ctx->node_col = NULL;
    return -1;
  }
  const int s = opt->scheme;
  int failed = init_portions(ctx) != 0;
  if (!failed && (s == SCHEME_DPF || s == SCHEME_DPFL)) failed = init_dpf_queues(ctx) != 0;
  if (!failed && (s == SCHEME_DPFS || s == SCHEME_DPFSL)) failed = init_dpfs_buffers(ctx) != 0;
  /* direct's pieces are the whole screen; radix-k's and 2-3 swap's at most half (every step
   * splits among at least two) */
  /* direct from buffers packs its bands one after another into one buffer, and the compositor's
   * radix-k of a single round every part it sends (direct_buffers.h): the whole screen's pixels,
   * and a header and a run more per message, of which radix-k has up to (N - 1) x pieces, each
   * one pixel long at worst (sparse buffers: pages only where a picture writes) */
  if (!failed && s == SCHEME_DIRECT) failed = init_span_steps(ctx, ctx->screen_pixels + 2 * DIRECT_MAX_PIECES) != 0;
  if (!failed && s == SCHEME_RADIXK)
    failed = init_span_steps(ctx, ctx->screen_pixels + 2 * DIRECT_MAX_SPREAD * DIRECT_MAX_PIECES) != 0;
  if (!failed && s == SCHEME_SWAP23) failed = init_span_steps(ctx, ctx->screen_pixels / 2 + 1) != 0;
  if (!failed && opt->audit) {
    ctx->audit_stamp = (uint32_t*)calloc((size_t)ctx->screen_pixels, sizeof(uint32_t));
    failed = !ctx->audit_stamp;
  }
  if (failed) {
    compose_free(ctx);
    return fail(err, errlen, "out of memory for the composition buffers");
  }
  return 0;
}

void compose_free(ComposeContext* ctx) {
  region_map_free(&ctx->map);
  free(ctx->recv_pixels);
  free(ctx->send_pixels);
  free(ctx->part_boxes);
  free(ctx->ring_nodes);
  sparse_buffer_free(ctx->span_send, (size_t)ctx->span_capacity);
  for (int k = 0; k < 2; k++) sparse_buffer_free(ctx->span_recv[k], (size_t)ctx->span_capacity);
  free(ctx->span_pieces);
  free(ctx->span_slot);
  free(ctx->span_runs);
  free(ctx->direct_held);
  free(ctx->ring_boxes);
  for (int k = 0; k < 2; k++) pmb_free(&ctx->msg_recv[k]);
  sparse_buffer_free(ctx->queue_store, (size_t)ctx->queue_store_bytes);
  sparse_buffer_free(ctx->dpf_fresh, (size_t)ctx->dpf_fresh_capacity * sizeof(uint32_t));
  free(ctx->ppb_strips);
  free(ctx->queue_phase1);
  free(ctx->queue_phase2);
  for (int b = 0; b < DPFS_RING; b++) {
    if (ctx->dpfs_out_a)
      for (int i = 0; i < ctx->opt.rows; i++) pmb_free(&ctx->dpfs_out_a[i].buf[b]);
    if (ctx->dpfs_out_b)
      for (int j = 0; j < ctx->opt.cols; j++) pmb_free(&ctx->dpfs_out_b[j].buf[b]);
  }
  free(ctx->dpfs_out_a);
  free(ctx->dpfs_out_b);
  free(ctx->dpfs_route);
  free(ctx->dpfs_route_phase);
  free(ctx->dpfs_row_owner);
  free(ctx->node_row);
  free(ctx->node_col);
  free(ctx->remote_mask);
  free(ctx->audit_stamp);
  memset(ctx, 0, sizeof *ctx);
}

int64_t compose_clear_runs(pixel_t* zbuf, const PixelRun* runs, int32_t count) {
  int64_t n = 0;
  for (int32_t k = 0; k < count; k++) {
    for (int32_t t = runs[k].begin; t < runs[k].end; t++) zbuf[t] = PIXEL_EMPTY;
    n += runs[k].end - runs[k].begin;
  }
  return n;
}

void compose_reference_add(pixel_t* acc, const pixel_t* subimage, int64_t pixels) {
  for (int64_t t = 0; t < pixels; t++) acc[t] = pixel_min(acc[t], subimage[t]);
}

PIXEL_SCREEN_LOOP int64_t compose_keys_from_depth_rgba(const float* depth, const uint8_t* rgba, int64_t pixels,
                                                       pixel_t* out) {
  /* blocks with nothing drawn only store PIXEL_EMPTY; the others one branch-free pass each; a
   * bad depth is found afterwards, if any was seen */
  uint32_t bad = 0;
  for (int64_t t0 = 0; t0 < pixels; t0 += KEY_BLOCK) {
    const int64_t t1 = t0 + KEY_BLOCK <= pixels ? t0 + KEY_BLOCK : pixels;
    if (t1 - t0 == KEY_BLOCK && !block_drawn(depth + t0)) {
      for (int i = 0; i < KEY_BLOCK; i++) out[t0 + i] = PIXEL_EMPTY;
      continue;
    }
    pixel_t block[KEY_BLOCK];
    uint32_t bad_here;
    if (t1 - t0 == KEY_BLOCK)
      block_keys(depth, rgba, t0, KEY_BLOCK, block, &bad_here);
    else
      block_keys(depth, rgba, t0, (int)(t1 - t0), block, &bad_here);
    memcpy(out + t0, block, sizeof(pixel_t) * (size_t)(t1 - t0));
    bad |= bad_here;
  }
  return bad ? depth_first_bad(depth, 0, pixels) : -1;
}

/* compose_keys_listed over [begin, end): the drawn pixels' keys into out, their indices appended
 * at active[*count] (with active NULL, a constant where it is inlined, nothing is listed); -1, or
 * the first bad index of the block that had one (out reset there). */
static inline __attribute__((always_inline)) int64_t keys_listed_range(const float* depth, const uint8_t* rgba,
                                                                       int64_t begin, int64_t end, pixel_t* out,
                                                                       uint32_t* active, int64_t* count) {
  /* a drawn block: its keys in one pass that vectorises (empty where not drawn, which out holds
   * there already), then its drawn pixels' indices listed without a branch (drawn and empty
   * pixels mix unpredictably in a block of tiny triangles): stored always, counted if drawn */
  int64_t n = active ? *count : 0;
  for (int64_t t0 = begin; t0 < end; t0 += KEY_BLOCK) {
    const int64_t t1 = t0 + KEY_BLOCK <= end ? t0 + KEY_BLOCK : end;
    if (t1 - t0 == KEY_BLOCK && !block_drawn(depth + t0)) continue;
    pixel_t block[KEY_BLOCK];
    uint32_t bad;
    const uint32_t mask = t1 - t0 == KEY_BLOCK ? block_keys(depth, rgba, t0, KEY_BLOCK, block, &bad)
                                               : block_keys(depth, rgba, t0, (int)(t1 - t0), block, &bad);
    if (bad) { /* out left empty where this block lies: the caller clears only what is listed */
      if (active) *count = n;
      return depth_first_bad(depth, t0, t1);
    }
    memcpy(out + t0, block, sizeof(pixel_t) * (size_t)(t1 - t0));
    if (!active) continue;
    for (int64_t t = t0; t < t1; t++) {
      active[n] = (uint32_t)t;
      n += (mask >> (t - t0)) & 1;
    }
  }
  if (active) *count = n;
  return -1;
}

PIXEL_SCREEN_LOOP int64_t compose_keys_listed(const float* depth, const uint8_t* rgba, int64_t pixels, pixel_t* out,
                                              uint32_t* active, int64_t* count) {
  *count = 0;
  return keys_listed_range(depth, rgba, 0, pixels, out, active, count);
}

PIXEL_SCREEN_LOOP int64_t compose_keys_runs(const float* depth, const uint8_t* rgba, const PixelRun* runs,
                                            int32_t nruns, pixel_t* out) {
  for (int32_t k = 0; k < nruns; k++) {
    const int64_t bad = keys_listed_range(depth, rgba, runs[k].begin, runs[k].end, out, NULL, NULL);
    if (bad >= 0) return bad;
  }
  return -1;
}

PIXEL_SCREEN_LOOP int64_t compose_keys_listed_runs(const float* depth, const uint8_t* rgba, const PixelRun* runs,
                                                   int32_t nruns, pixel_t* out, uint32_t* active, int64_t* count) {
  for (int32_t k = 0; k < nruns; k++) {
    const int64_t bad = keys_listed_range(depth, rgba, runs[k].begin, runs[k].end, out, active, count);
    if (bad >= 0) return bad;
  }
  return -1;
}

int64_t compose_count_active(const pixel_t* zbuf, int64_t pixels) {
  int64_t n = 0;
  for (int64_t t = 0; t < pixels; t++) n += zbuf[t] != PIXEL_EMPTY;
  return n;
}
