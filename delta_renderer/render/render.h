/* render.h: the one-node renderer of §3.2 (the rendering loop, steps 0-7 and 9), its frame setup
 * (the 20-frame zoom-in of §5) and its per-frame statistics (Table 3).
 *
 * The API the composition schemes build on:
 *   - a ZBuffer allocated once (zbuf_alloc) and cleared per frame (zbuf_clear, step 9); with
 *     zbuf_track it also lists the pixels each frame draws, so DPF's queues and PPB's boxes come
 *     from those (§4.5: a pixel joins its owner's queue as it is rendered) and the clear costs
 *     what was drawn, not the screen;
 *   - frame_setup() fills a FrameSetup (step 0) for frame k of the zoom-in;
 *   - render_triangles() runs steps 1-7 on a range of triangles; it keeps no state between calls
 *     beyond the Z-buffer and the statistics, so DPFS/DPFSL may call it every n = 30 triangles;
 *   - an optional PixelSink sees every fragment that wins the local depth test at a pixel whose
 *     remote_mask byte is non-zero (DPFS forwards those at once), in the order drawn, by the
 *     time render_triangles returns; NULL costs nothing.
 *
 * Pixel layout: pixels[row * width + column], row 0 is the TOP row of the picture (as in the PNG),
 * column 0 the left. Internally rasterisation is in OpenGL window coordinates (y up), so window
 * y maps to row height-1-y.
 */
#ifndef DELTA_RENDER_H
#define DELTA_RENDER_H

#include <stddef.h>
#include <stdint.h>

#include "pixel.h"
#include "scene.h"

#define RENDER_MIN_RES 64
#define RENDER_MAX_RES 2048
#define RENDER_MAX_LIGHTS SCENE_MAX_LIGHTS

/* ---- Z-buffer (step 0 / step 9) ---- */
struct ZBuffer {
  int width, height;
  pixel_t* pixels; /* width * height keys; PIXEL_EMPTY where nothing was drawn */
  /* The frame's active pixels, kept only once zbuf_track turned tracking on (NULL: off, the
   * default, and the rasteriser's loop has no test for it): the index of every pixel whose key
   * a renderer changed from PIXEL_EMPTY since the last zbuf_clear, each once, in the order
   * drawn. Room for width * height + 1 (the append is branch-free: one slot past the end). */
  uint32_t* active;
  int64_t active_count;
};

/* 0, or -1 with a message (size out of [RENDER_MIN_RES, RENDER_MAX_RES], or no memory). */
int zbuf_alloc(ZBuffer* zbuf, int width, int height, char* err, size_t errlen);
/* Tracking on: from now on every render_triangles call lists the pixels it draws first. 0, or
 * -1 with a message (no memory). */
int zbuf_track(ZBuffer* zbuf, char* err, size_t errlen);
void zbuf_untrack(ZBuffer* zbuf); /* tracking off, the list freed (zbuf_free does it too) */
/* Back to an empty buffer; returns the pixels reset (RenderStats::pixels_cleared). Tracking
 * off: every pixel, width * height. On: only the listed ones, and the list emptied; so with
 * tracking on, anything else that wrote into the buffer (a composition: compose.h's
 * compose_clear_written) resets what it wrote itself, and nothing else may empty a pixel. */
int64_t zbuf_clear(ZBuffer* zbuf);
void zbuf_free(ZBuffer* zbuf);

/* ---- settings chosen once per run ---- */
enum SubpixelMode {
  SUBPIXEL_KEEP = 0,    /* accurate (the default): subpixel triangles are rasterised like any other */
  SUBPIXEL_DISCARD = 1  /* the paper's §5: triangles of screen area below one pixel are dropped */
};

#define RENDER_LIGHTS_ALL (-1)

/* The accuracy trades of §3.2's pipeline (docs/ACCURACY.md), switchable one by one in the
 * configurable renderer of accuracy_render.h. The fast pipeline (render_triangles) makes these:
 * 8 subpixel bits, float32 window depth, standard mapping, per-vertex lighting, float transform. */
enum AccDepthFormat {
  ACC_DEPTH_DOUBLE = 0,  /* the reference */
  ACC_DEPTH_FLOAT32 = 1, /* the 8-byte pixel of §4.3 */
  ACC_DEPTH_Q24 = 2,     /* quantised as a 24-bit depth in a DPF message would be */
  ACC_DEPTH_Q16 = 3
};

struct AccuracyConfig {
  int subpixel_bits;      /* 0: no snap (exact coordinates); 1..16: fixed point (fast path: 8) */
  int subpixel_discard;   /* 1: triangles of screen area below one pixel are dropped (§5) */
  int depth_format;       /* AccDepthFormat of the depth that the depth test compares */
  int depth_reversed;     /* 1: the depth is near / d (reversed: far towards 0), not OpenGL's */
  int per_pixel_lighting; /* 1: the lighting formula at every pixel; 0: per vertex (Gouraud) */
  int float_transform;    /* 1: transform and divide in float, as the fast path; 0: double */
  int eye_relative;       /* with float_transform: vertices minus the eye first */
};

struct FrameSetup;
struct ZBuffer;
struct PixelSink;
struct RenderStats;
/* A renderer of render_triangles's contract (the same ZBuffer keys and active list, PixelSink and
 * RenderStats). */
typedef void (*RenderTrianglesFn)(const FrameSetup* setup, const Triangle* tris, long count,
                                  ZBuffer* zbuf, PixelSink* sink, RenderStats* stats);

struct RenderSettings {
  int width, height;   /* RENDER_MIN_RES..RENDER_MAX_RES; default 512 x 512 */
  int subpixel_mode;   /* SubpixelMode */
  int cull_backfaces;  /* 1 (the paper, default): back faces dropped at step 2; 0: drawn too */
  int lights;          /* how many of the scene's lights: 1 (default: the first), N, or RENDER_LIGHTS_ALL */
  float ambient;       /* global ambient term (OpenGL's default light model ambient 0.2) */
  float zoom_start;    /* camera distance of frame 1, in units of the distance at which the scene's
                          bounding sphere just fills the field of view (frame_setup.cpp);
                          0 = the scene's own (zoom_defaults) */
  float zoom_end;      /* the same for the last frame */
  int geometry_only;   /* benchmark: run steps 1-5 and the lighting, but draw nothing */
  /* The scene's bounding box: the zoom-in looks at its centre from a distance set by its size,
   * and near and far are fitted to it (frame_setup.cpp). When have_bounds is 0 frame_setup
   * computes it from scene->tris; on N nodes, where each holds only part of the scene, every
   * node must set the bounds of the WHOLE scene here, or the views and depths differ. */
  int have_bounds;
  float bounds_lo[3], bounds_hi[3];
  /* The accurate reference render (docs/ACCURACY.md): 1 selects the pipeline with every accuracy
   * trade turned off (double-precision transform, setup and depth, no fixed-point snap, subpixel
   * triangles kept, per-pixel lighting), drawn by accuracy_render_triangles (accuracy_render.h).
   * 0 (the default) is the fast pipeline of render_triangles. subpixel_mode and geometry_only
   * do not apply to it (it is the reference); cull_backfaces does. */
  int accurate;
  /* The options of delta_render that choose the trades (--accurate, --subpixel-bits, --depth,
   * --depth-mapping, --lighting, --transform; options.cpp): when render_fn is not NULL,
   * render_triangles hands every call to it -- the configurable renderer with these trades
   * (accuracy_render.h's accuracy_render_fn) -- so that the one-node loop, the sort-last driver
   * and its --check draw with the same renderer. NULL (the default) is the fast pipeline, and
   * trades is then only what it does (render_settings_default fills the fast pipeline's). */
  AccuracyConfig trades;
  RenderTrianglesFn render_fn;
};

void render_settings_default(RenderSettings* settings);

/* The zoom-in's (start, end) for a scene name (per SPD scene; others get a common default). */
void zoom_defaults(const char* scene_name, float* start, float* end);

/* Axis-aligned bounding box of the triangles (lo > hi when count is 0). */
void scene_bounds(const Triangle* tris, long count, float lo[3], float hi[3]);

/* ---- per-frame setup (step 0) ---- */
struct FrameSetup {
  int width, height;
  int frame, num_frames;
  /* OpenGL-style matrices, column-major (m[col*4+row]), as glLoadMatrixf takes them */
  float modelview[16];  /* gluLookAt(eye, at, up) */
  float projection[16]; /* gluPerspective(fov_deg, aspect 1, near_z, far_z) */
  float mvp[16];        /* projection * modelview */
  float viewport[4];    /* x, y, width, height: glViewport */
  float eye_world[3], at_world[3], up_world[3];
  float fov_deg;
  float near_z, far_z;  /* positive distances along -z in eye space */
  int num_lights;
  float light_world[RENDER_MAX_LIGHTS][3];
  float light_eye[RENDER_MAX_LIGHTS][3];
  float light_rgb[RENDER_MAX_LIGHTS][3];
  float ambient;
  float background[3];
  int cull_backfaces;
  int subpixel_mode;
  int geometry_only;
  int accurate; /* RenderSettings::accurate */
  AccuracyConfig trades;       /* RenderSettings::trades */
  RenderTrianglesFn render_fn; /* RenderSettings::render_fn: NULL = the fast pipeline */
  /* The same view in double, for the accurate reference render (the float matrices above are
   * these rounded) */
  double mvp_double[16];
  double eye_double[3], centre_double[3];
  double near_double, far_double;
};

/* Fill setup for frame (1-based) of num_frames of the zoom-in of scene. 0, or -1 with a message
 * (bad frame numbers, non-finite or degenerate view, no light, empty scene). */
int frame_setup(const Scene* scene, int frame, int num_frames, const RenderSettings* settings,
                FrameSetup* setup, char* err, size_t errlen);

/* ---- fragments for remote owners (DPFS / DPFSL) ---- */
/* The renderer stages the fragments it forwards and hands them over PIXEL_SINK_STAGE at a time,
 * in the order drawn, and the rest before render_triangles returns: an indirect call per
 * fragment, and the compositor's counters kept per fragment, cost more than the forwarding's
 * stores (render_bench --sink). */
#define PIXEL_SINK_STAGE 256
#define PIXEL_SINK_ROW_MIXED 2 /* remote_rows: this row has both; remote_mask decides */
struct PixelSink {
  const uint8_t* remote_mask; /* width*height bytes, same layout as ZBuffer::pixels */
  /* count staged fragments, pixel indices and keys in the order drawn */
  void (*take)(PixelSink* sink, const uint32_t* pixel_index, const pixel_t* key, int count);
  void* user;
  /* optional, height bytes (row 0 the top, as ZBuffer::pixels): 0 no pixel of the row is remote,
   * 1 all are, PIXEL_SINK_ROW_MIXED remote_mask says. Interleaved scanlines (DPFSL) are whole
   * rows, so no fragment there reads the width*height mask (pixel_sink_rows). */
  const uint8_t* remote_rows;
  int staged;
  uint32_t stage_index[PIXEL_SINK_STAGE];
  pixel_t stage_key[PIXEL_SINK_STAGE];
};

/* A sink with nothing staged and no row table (set remote_rows after, if wanted). */
static inline void pixel_sink_init(PixelSink* sink, const uint8_t* remote_mask,
                                   void (*take)(PixelSink*, const uint32_t*, const pixel_t*, int), void* user) {
  sink->remote_mask = remote_mask;
  sink->take = take;
  sink->user = user;
  sink->remote_rows = 0;
  sink->staged = 0;
}
/* remote_rows of a remote_mask: rows[height] from mask[width * height] */
void pixel_sink_rows(const uint8_t* mask, int width, int height, uint8_t* rows);

static inline int pixel_sink_remote(const PixelSink* sink, size_t index, size_t row) {
  if (sink->remote_rows) {
    const uint8_t r = sink->remote_rows[row];
    if (r != PIXEL_SINK_ROW_MIXED) return r;
  }
  return sink->remote_mask[index];
}
static inline void pixel_sink_flush(PixelSink* sink) {
  if (sink->staged) {
    sink->take(sink, sink->stage_index, sink->stage_key, sink->staged);
    sink->staged = 0;
  }
}
static inline void pixel_sink_put(PixelSink* sink, uint32_t index, pixel_t key) {
  const int n = sink->staged;
  sink->stage_index[n] = index;
  sink->stage_key[n] = key;
  sink->staged = n + 1;
  if (n + 1 == PIXEL_SINK_STAGE) pixel_sink_flush(sink);
}

/* ---- per-frame statistics ---- */
struct RenderStats {
  int64_t triangles_in;       /* given to render_triangles */
  int64_t culled;             /* back-facing (step 2) */
  int64_t rejected;           /* wholly outside the view volume */
  int64_t trivially_accepted; /* inside the guard band and between near and far: no clipping */
  int64_t clipped;            /* went through the clipper (step 5) */
  int64_t subpixel;           /* reached scan conversion with screen area below one pixel */
  int64_t subpixel_discarded; /* of those, dropped (SUBPIXEL_DISCARD only) */
  int64_t no_pixel;           /* reached scan conversion but covered no pixel centre */
  int64_t rasterised;         /* covered at least one pixel centre */
  int64_t fragments;          /* pixel centres covered (before the depth test) */
  int64_t fragments_written;  /* fragments that won the depth test when drawn */
  int64_t fragments_emitted;  /* given to a PixelSink */
  int64_t lit;                /* lighting evaluated (step 3): the triangles that cover a pixel
                                 centre, and every clipped one (lit before clipping); culled,
                                 rejected (off screen) and no-pixel triangles are never lit */
  double area_sum;            /* screen area in pixels of the triangles reaching scan conversion */
  int64_t area_count;         /* how many triangles area_sum adds up */
  int64_t pixels_cleared;     /* the frame's clear (zbuf_clear, and a composition's own reset
                                 when the buffer is tracked): pixels reset to PIXEL_EMPTY */
};

void render_stats_clear(RenderStats* stats);
void render_stats_add(RenderStats* total, const RenderStats* part);
/* Table 3: average triangle size = area_sum / area_count (pixels of snapped screen area, parts
 * outside the screen within the guard band included);
 * depth complexity = fragments / (width * height). */
double render_stats_avg_triangle_size(const RenderStats* stats);
double render_stats_depth_complexity(const RenderStats* stats, int width, int height);
/* Table 3's average triangle size as a rasteriser measures it (docs/RENDERER.md, Table 3): the
 * pixels drawn on screen (fragments) per triangle reaching scan conversion (area_count). It equals
 * render_stats_avg_triangle_size while the triangles lie on screen, and is smaller once near ones
 * reach beyond the screen's edges. */
double render_stats_avg_triangle_pixels(const RenderStats* stats);

/* ---- the rendering loop, steps 1-7 ---- */
void render_triangles(const FrameSetup* setup, const Triangle* tris, long count, ZBuffer* zbuf,
                      PixelSink* sink, RenderStats* stats);

/* ---- the final picture ---- */
/* Colour of every pixel (the background where empty) into out: width*height*channels bytes,
 * channels 3 (RGB) or 4 (RGBA, alpha 255), top row first. */
void image_resolve(const ZBuffer* zbuf, const float background[3], int channels, uint8_t* out);
/* The background colour as the picture's 3 bytes. */
void image_background_rgb8(const float background[3], uint8_t out[3]);
/* A packed RGB picture of pixels pixels as channels 3 (a copy) or 4 (alpha 255). */
void image_rgb_to_channels(const uint8_t* rgb, int64_t pixels, int channels, uint8_t* out);

#endif
