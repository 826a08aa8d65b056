/* compose_frame.cpp: one frame's composition by the context's scheme (compose.h): the counters
 * cleared, the scheme's pre-processing (Rend's, §5: from the renderer's active-pixel list when
 * one came, else a scan; or, for a caller's depth and RGBA buffers, with their conversion to keys;
 * but Comp's for DPF's and DPFL's pass over the Z-buffer, DPF_QUEUES_SCAN), then the scheme of
 * its own file; and the reset of what it wrote. The only file that calls the schemes, so a
 * scheme depends on the contract and the contract on no scheme. */
#include "compose.h"
#include "nx.h"

/* DPFS given a whole sub-image: its remote pixels are the fragments, a scanline per "item". */
struct WholeImageSource {
  ComposeContext* ctx;
  pixel_t* image;
};

static void whole_image_chunk(void* user, int64_t first, int64_t count, pixel_t* zbuf) {
  WholeImageSource* src = (WholeImageSource*)user;
  ComposeContext* ctx = src->ctx;
  int w = ctx->opt.width;
  ctx->counters.pixels_scanned += count * w;
  for (int64_t y = first; y < first + count; y++) {
    for (int x = 0; x < w; x++) {
      uint32_t t = (uint32_t)(y * w + x);
      pixel_t key = src->image[t];
      if (key == PIXEL_EMPTY) continue;
      if (ctx->remote_mask[t]) compose_dpfs_emit(ctx, t, key);
      else zbuf[t] = pixel_min(zbuf[t], key);
    }
  }
}

void compose_frame(ComposeContext* ctx, pixel_t* zbuf) {
  double prepared_at;
  compose_frame_split(ctx, zbuf, &prepared_at);
}

void compose_frame_split(ComposeContext* ctx, pixel_t* zbuf, double* prepared_at) {
  compose_frame_listed(ctx, zbuf, NULL, 0, prepared_at);
}

/* The counters of a new frame. */
static void frame_begin(ComposeContext* ctx) {
  compose_counters_clear(&ctx->counters);
  if (ctx->cost_hook) ctx->cost_hook(ctx->cost_user, COMPOSE_COST_COUNTERS_CLEARED);
  ctx->audit_epoch += 2;
}

static int dpf_scheme(const ComposeContext* ctx) {
  return ctx->opt.scheme == SCHEME_DPF || ctx->opt.scheme == SCHEME_DPFL;
}

/* DPF/DPFL with their queues made before the Rend mark (DpfQueues, compose.h). */
static int dpf_queues_listed(const ComposeContext* ctx) {
  return dpf_scheme(ctx) && ctx->opt.dpf_queues == DPF_QUEUES_LIST;
}

/* The pre-processing from an image of keys (and its list of drawn pixels, or NULL). */
static void frame_prepare(ComposeContext* ctx, pixel_t* zbuf, const uint32_t* active, int64_t count) {
  if (ctx->opt.scheme == SCHEME_PPB)
    compose_ppb_prepare(ctx, zbuf, ctx->opt.ppb_boxes == PPB_BOXES_SCAN ? NULL : active, count);
  if (dpf_queues_listed(ctx)) compose_dpf_prepare(ctx, zbuf, active, count);
}

/* The pre-processing done: Rend ends here (§5), then the scheme. */
static void frame_run(ComposeContext* ctx, pixel_t* zbuf, double* prepared_at) {
  compose_charge(ctx); /* the pre-processing is Rend's (§5) */
  const int overlaps = compose_scheme_overlaps_rendering(ctx->opt.scheme);
  if (ctx->opt.sync_prepared && !overlaps) gsync();
  *prepared_at = dclock();
  if (ctx->cost_hook && !overlaps) ctx->cost_hook(ctx->cost_user, COMPOSE_COST_PREPARED);
  switch (ctx->opt.scheme) {
    case SCHEME_BS: compose_bs(ctx, zbuf); break;
    case SCHEME_PP: compose_pp(ctx, zbuf); break;
    case SCHEME_PPB: compose_ppb(ctx, zbuf); break;
    case SCHEME_DPF:
    case SCHEME_DPFL:
      if (!dpf_queues_listed(ctx)) { /* the queues from a pass over the Z-buffer, in Comp */
        compose_dpf_prepare(ctx, zbuf, NULL, 0);
        compose_charge(ctx);
      }
      compose_dpf(ctx, zbuf);
      break;
    case SCHEME_DIRECT: compose_direct(ctx, zbuf); break;
    case SCHEME_RADIXK: compose_radixk(ctx, zbuf); break;
    case SCHEME_SWAP23: compose_swap23(ctx, zbuf); break;
    default: {
      /* the fragments come from the image itself; its local pixels stay where they are */
      WholeImageSource src = {ctx, zbuf};
      double rendering;
      compose_dpfs_frame(ctx, zbuf, ctx->opt.height, whole_image_chunk, &src, &rendering);
      break;
    }
  }
}

void compose_frame_listed(ComposeContext* ctx, pixel_t* zbuf, const uint32_t* active, int64_t count,
                          double* prepared_at) {
  frame_begin(ctx);
  frame_prepare(ctx, zbuf, active, count);
  frame_run(ctx, zbuf, prepared_at);
}

int64_t compose_frame_buffers(ComposeContext* ctx, const float* depth, const uint8_t* rgba, pixel_t* zbuf,
                              uint32_t* active, int64_t* count, double* prepared_at) {
  frame_begin(ctx);
  int64_t bad;
  if (active && !ctx->audit_stamp && dpf_queues_listed(ctx)) {
    bad = compose_dpf_prepare_buffers(ctx, depth, rgba, zbuf, active, count);
  } else {
    if (active) {
      bad = compose_keys_listed(depth, rgba, ctx->screen_pixels, zbuf, active, count);
      if (bad >= 0) { /* the keys listed before the bad block */
        for (int64_t k = 0; k < *count; k++) zbuf[active[k]] = PIXEL_EMPTY;
        *count = 0;
      }
    } else {
      bad = compose_keys_from_depth_rgba(depth, rgba, ctx->screen_pixels, zbuf);
      if (bad >= 0)
        for (int64_t t = 0; t < ctx->screen_pixels; t++) zbuf[t] = PIXEL_EMPTY;
    }
    frame_prepare(ctx, zbuf, active, active ? *count : 0);
  }
  frame_run(ctx, zbuf, prepared_at);
  return bad;
}

int64_t compose_clear_written(ComposeContext* ctx, pixel_t* zbuf) {
  switch (ctx->opt.scheme) {
    case SCHEME_PPB: return compose_ppb_clear_written(ctx, zbuf);
    case SCHEME_DPF:
    case SCHEME_DPFL: return compose_dpf_clear_written(ctx, zbuf);
    case SCHEME_DPFS:
    case SCHEME_DPFSL: return compose_dpfs_clear_written(ctx, zbuf);
    default:
      for (int64_t t = 0; t < ctx->screen_pixels; t++) zbuf[t] = PIXEL_EMPTY;
      return ctx->screen_pixels;
  }
}
