/* sim_cost.cpp: the count-based i860 cost model of the simulated Delta (see sim_cost.h;
 * docs/COST_MODEL.md justifies each weight). */
#include "sim_cost.h"
#include "sim_cost_calibration.h"
#include "nx_sim.h"

#include <string.h>

/* Rendering, i860 XR cycles per triangle for each step of §3.2's loop, charged in the paper's
 * order (1 normal, 2 cull, 3 light, 4 perspective, 5 clip, 6-7 scan conversion): every
 * front face is lit and transformed before anything knows it is subpixel or off screen. */
#define CYC_FETCH 24           /* the 48-byte record: two 32-byte cache lines missed */
#define CYC_NORMAL 30          /* step 1: two edge vectors and a cross product, 15 flops */
#define CYC_CULL 20            /* step 2: eye - v0 and a dot product, 8 flops, a branch */
#define CYC_LIGHT_FACE 76      /* step 3: normalise the face normal (a reciprocal square root) */
#define CYC_LIGHT_VERTEX 80    /* step 3, per vertex and light: L, |L|, N.L, three channels */
#define CYC_TRANSFORM 168      /* step 4: three 4 x 4 matrix-vector products, 84 flops */
#define CYC_PERSPECTIVE 90     /* step 4: three reciprocals of w (no divider), viewport */
#define CYC_CLIP_TEST 45       /* step 5: outcodes of three vertices against six planes */
#define CYC_CLIP 600           /* step 5: clipping a triangle that crosses a plane */
#define CYC_AREA 20            /* the screen area, the subpixel test (§5 discards those) */
#define CYC_SETUP 210          /* step 6 set-up: edge slopes, z and colour gradients */
/* per fragment */
#define CYC_FRAGMENT 12        /* step 6-7: step z and colours, load the depth, compare */
#define CYC_WRITE 12           /* a winner: colours to bytes, store depth and colour */

/* Composition: not fitted. */
#define GAMMA_S 0.58e-6            /* §4.3: depth comparison and colour assignment per pixel */
#define COPY_S_PER_BYTE 0.025e-6   /* i860 memory copy: 8 bytes in 8 cycles, 40 MB/s */
#define SCAN_S_PER_PIXEL 0.2e-6    /* load an 8-byte pixel, test it, update a box: 8 cycles */
#define QUEUE_S_PER_PIXEL 0.2e-6   /* load the key, find its owner, append: an assumption, to be fitted */
#define POLL_S 2.0e-6              /* §5: each msgdone() adds about 2 us on the Delta */
/* A pixel packed into or read out of a compact layout (pixel.h, --depth 24 / 16): the depth's
 * float to its integer or back (fix/float conversion on the i860's FP unit) and the shifts and
 * masks that place depth, colour and position, about 6 cycles on top of the byte copy
 * (whose bytes COPY_S_PER_BYTE already counts). An assumption, not fitted. */
#define CONVERT_S 0.15e-6

void sim_cost_calibrated(SimCostScales* scales) {
  scales->triangle = SIM_COST_TRIANGLE_SCALE;
  scales->fragment = SIM_COST_FRAGMENT_SCALE;
}

void sim_cost_render_cycles(const RenderStats* d, int lights, double* triangle_cycles, double* fragment_cycles) {
  const double all = (double)d->triangles_in;
  const double front = all - (double)d->culled;
  const double on_screen = front - (double)d->rejected;
  const double set_up = on_screen - (double)d->subpixel_discarded;
  const double per_front = CYC_LIGHT_FACE + 3.0 * CYC_LIGHT_VERTEX * lights + CYC_TRANSFORM + CYC_PERSPECTIVE +
                           CYC_CLIP_TEST;
  *triangle_cycles = all * (CYC_FETCH + CYC_NORMAL + CYC_CULL) + front * per_front +
                     (double)d->clipped * CYC_CLIP + on_screen * CYC_AREA + set_up * CYC_SETUP;
  *fragment_cycles = (double)d->fragments * CYC_FRAGMENT + (double)d->fragments_written * CYC_WRITE;
}

double sim_cost_render_seconds(const RenderStats* d, int lights, const SimCostScales* scales) {
  double t, f;
  sim_cost_render_cycles(d, lights, &t, &f);
  return (scales->triangle * t + scales->fragment * f) / I860_HZ;
}

double sim_cost_compose_seconds(const ComposeCounters* d) {
  /* gamma covers reading an 8-byte pixel out of a message; what a message holds beyond that
   * (a sparse pixel's position, a pixel passed on) is copied at the memory rate */
  double extra = (double)d->bytes_unpacked - 8.0 * (double)d->pixels_composed;
  if (extra < 0) extra = 0;
  return GAMMA_S * (double)d->pixels_composed + COPY_S_PER_BYTE * ((double)d->bytes_packed + extra) +
         SCAN_S_PER_PIXEL * (double)d->pixels_scanned + QUEUE_S_PER_PIXEL * (double)d->pixels_queued +
         POLL_S * (double)d->polls +
         CONVERT_S * (double)d->pixels_converted;
}

void sim_charge_init(SimCharge* s, const SimCostScales* scales) {
  memset(s, 0, sizeof *s);
  s->active = nx_is_simulated();
  s->scales = *scales;
  s->lights = 1;
}

void sim_charge_frame(SimCharge* s, const RenderStats* render, const ComposeCounters* compose, int lights) {
  s->render = render;
  s->compose = compose;
  s->lights = lights;
  s->render_s = s->compose_s = s->triangle_cycles = s->fragment_cycles = 0;
  if (render) s->render_seen = *render;
  else memset(&s->render_seen, 0, sizeof s->render_seen);
  if (compose) s->compose_seen = *compose;
  else compose_counters_clear(&s->compose_seen);
}

void sim_charge_compose_cleared(SimCharge* s) { compose_counters_clear(&s->compose_seen); }

void sim_charge(SimCharge* s) {
  if (!s || !s->active) return;
  double seconds = 0;
  if (s->render) {
    const RenderStats* r = s->render;
    RenderStats d;
    memset(&d, 0, sizeof d);
    d.triangles_in = r->triangles_in - s->render_seen.triangles_in;
    d.culled = r->culled - s->render_seen.culled;
    d.rejected = r->rejected - s->render_seen.rejected;
    d.clipped = r->clipped - s->render_seen.clipped;
    d.subpixel_discarded = r->subpixel_discarded - s->render_seen.subpixel_discarded;
    d.fragments = r->fragments - s->render_seen.fragments;
    d.fragments_written = r->fragments_written - s->render_seen.fragments_written;
    d.pixels_cleared = r->pixels_cleared - s->render_seen.pixels_cleared; /* not charged (yet) */
    if (d.triangles_in || d.fragments) {
      double t, f;
      sim_cost_render_cycles(&d, s->lights, &t, &f);
      double rs = (s->scales.triangle * t + s->scales.fragment * f) / I860_HZ;
      s->triangle_cycles += t;
      s->fragment_cycles += f;
      s->render_s += rs;
      seconds += rs;
    }
    s->render_seen = *r;
  }
  if (s->compose) {
    const ComposeCounters* c = s->compose;
    const ComposeCounters* p = &s->compose_seen;
    ComposeCounters d;
    compose_counters_clear(&d);
    d.pixels_composed = c->pixels_composed - p->pixels_composed;
    d.bytes_packed = c->bytes_packed - p->bytes_packed;
    d.bytes_unpacked = c->bytes_unpacked - p->bytes_unpacked;
    d.pixels_scanned = c->pixels_scanned - p->pixels_scanned;
    d.pixels_queued = c->pixels_queued - p->pixels_queued;
    d.polls = c->polls - p->polls;
    d.pixels_converted = c->pixels_converted - p->pixels_converted;
    double cs = sim_cost_compose_seconds(&d);
    s->compose_s += cs;
    seconds += cs;
    s->compose_seen = *c;
  }
  if (seconds > 0) nx_charge_seconds(seconds);
}

void sim_charge_compose_hook(void* user, int event) {
  SimCharge* s = (SimCharge*)user;
  if (event == COMPOSE_COST_COUNTERS_CLEARED) sim_charge_compose_cleared(s);
  else sim_charge(s);
}
