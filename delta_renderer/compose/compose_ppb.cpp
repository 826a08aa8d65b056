/* compose_ppb.cpp: §4.4 PP with a bounding box per portion (PPB, sort-last-full).
 *
 * The steps and portions are PP's (§4.2); each step sends only the bounding box of the
 * portion's active pixels, as the box followed by its packed strips (bbox.h). The boxes come
 * from one pass before composition (the "pre-processing for composition" that §5 counts in
 * Rend) over the renderer's list of the pixels it drew (render.h's ZBuffer::active: O(active
 * pixels), bbox_list_parts), or over the whole local image when none came (sub-images from
 * files, a caller's buffers: bbox_scan_parts); after that they are kept up to date from the
 * boxes received: the box of a composed portion is the hull of the local box and the incoming
 * one. A box is never bigger than its portion, so PPB never sends more pixels than PP.
 * The composition writes exactly the strips of the boxes received, which it keeps, so a
 * tracked Z-buffer is cleared by those and the renderer's list (compose_ppb_clear_written). */
#include "compose.h"
#include "compose_msg_types.h"
#include "nx.h"

#include <string.h>

void compose_ppb_prepare(ComposeContext* ctx, const pixel_t* zbuf, const uint32_t* active, int64_t count) {
  if (active) {
    if (bbox_list_parts(active, count, &ctx->map, ctx->part_boxes) != 0)
      compose_fatal(-1, -1, "an active pixel of the list is off the %lld-pixel screen", (long long)ctx->screen_pixels);
    ctx->counters.pixels_queued += count;
    return;
  }
  bbox_scan_parts(zbuf, &ctx->map, ctx->part_boxes);
  ctx->counters.pixels_scanned += ctx->screen_pixels;
}

int64_t compose_ppb_clear_written(ComposeContext* ctx, pixel_t* zbuf) {
  int64_t n = 0;
  for (int k = 0; k < ctx->ppb_strip_count; k++) {
    const PpbStrips* s = &ctx->ppb_strips[k];
    n += bbox_clear_strips(zbuf, s->runs, s->count, ctx->opt.width, s->box);
  }
  ctx->ppb_strip_count = 0;
  return n;
}

/* One PPB pipeline; boxes[p] is the current box of portion p, updated as portions compose.
 * Returns the box received at the last step (the incoming part of the final portion). */
static BBox ppb_ring(ComposeContext* ctx, pixel_t* zbuf, int ring, int my_pos, const long* nodes,
                     const RunSet* sets, const PixelRun* runs, BBox* boxes, long type_base,
                     int phase) {
  const long next = nodes[(my_pos + 1) % ring];
  const int w = ctx->opt.width;
  int cur = (my_pos - 1 + ring) % ring;
  BBox last_in = bbox_empty();
  for (int j = 1; j < ring; j++) {
    const int k = ((my_pos - 1 - j) % ring + ring) % ring;
    const RunSet* out = &sets[cur];
    const RunSet* in = &sets[k];
    const long type = type_base + j;
    /* message: the box (2 pixels' worth of bytes), then the strips */
    long rmid = irecv(type, ctx->recv_pixels, (long)((in->pixels + 2) * sizeof(pixel_t)));
    BBox box = bbox_intersect(boxes[cur], bbox_of_runs(runs + out->first, out->count, w));
    memcpy(ctx->send_pixels, &box, sizeof box);
    int64_t n = bbox_pack_strips(zbuf, runs + out->first, out->count, w, box, ctx->send_pixels + 2);
    ComposeCounters* c = &ctx->counters;
    c->bytes_packed += n * (int64_t)sizeof(pixel_t);
    compose_charge(ctx); /* the packing, before the message leaves */
    long smid = isend(type, ctx->send_pixels, (long)((n + 2) * sizeof(pixel_t)), next, 0);
    msgwait(rmid);
    /* the box lies in the portion, and its strips fill the rest of the message exactly */
    const long got = infocount(), from = infonode(), prev = nodes[(my_pos - 1 + ring) % ring];
    BBox in_box = bbox_empty();
    if (got >= (long)sizeof in_box) memcpy(&in_box, ctx->recv_pixels, sizeof in_box);
    const BBox inside = bbox_intersect(in_box, bbox_of_runs(runs + in->first, in->count, w));
    long want = -1;
    if (got >= (long)sizeof in_box && (bbox_is_empty(in_box) || memcmp(&inside, &in_box, sizeof in_box) == 0))
      want = (long)((bbox_strip_pixels(runs + in->first, in->count, w, in_box) + 2) * sizeof(pixel_t));
    portion_msg_check(type, got, from, want, prev);
    int64_t m = bbox_unpack_strips_min(zbuf, runs + in->first, in->count, w, in_box,
                                       ctx->recv_pixels + 2);
    if (!bbox_is_empty(in_box)) { /* what compose_ppb_clear_written resets */
      PpbStrips* written = &ctx->ppb_strips[ctx->ppb_strip_count++];
      written->runs = runs + in->first;
      written->count = in->count;
      written->box = in_box;
    }
    boxes[k] = bbox_hull(boxes[k], in_box);
    last_in = in_box;
    c->messages_sent[phase]++;
    c->bytes_sent[phase] += (n + 2) * (int64_t)sizeof(pixel_t);
    c->pixels_sent[phase] += n;
    c->messages_received[phase]++;
    c->pixels_composed += m;
    c->bytes_unpacked += m * (int64_t)sizeof(pixel_t);
    compose_charge(ctx); /* the composition */
    msgwait(smid);
    cur = k;
  }
  return last_in;
}

void compose_ppb(ComposeContext* ctx, pixel_t* zbuf) {
  const int r = ctx->opt.rows, c = ctx->opt.cols;
  long* ring_nodes = ctx->ring_nodes;
  BBox* ring_boxes = ctx->ring_boxes;
  ctx->ppb_strip_count = 0;
  for (int i = 0; i < r; i++) {
    ring_nodes[i] = (long)i * c + ctx->my_col;
    ring_boxes[i] = bbox_empty();
    for (int j = 0; j < c; j++) ring_boxes[i] = bbox_hull(ring_boxes[i], ctx->part_boxes[i * c + j]);
  }
  BBox incoming = ppb_ring(ctx, zbuf, r, ctx->my_row, ring_nodes, ctx->map.row_sets,
                           ctx->map.row_runs, ring_boxes, MSG_PP_PHASE1, 0);
  /* the parts of this row's portion: local boxes grown by what phase 1 brought in */
  const RunSet* parts = ctx->map.node_sets + (int64_t)ctx->my_row * c;
  for (int j = 0; j < c; j++) {
    ring_nodes[j] = (long)ctx->my_row * c + j;
    BBox extent = bbox_of_runs(ctx->map.node_runs + parts[j].first, parts[j].count, ctx->opt.width);
    ring_boxes[j] = bbox_hull(ctx->part_boxes[ctx->my_row * c + j], bbox_intersect(incoming, extent));
  }
  ppb_ring(ctx, zbuf, c, ctx->my_col, ring_nodes, parts, ctx->map.node_runs, ring_boxes,
           MSG_PP_PHASE2, 1);
}
