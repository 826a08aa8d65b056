/* sim_cost.cpp: the count-based i860 cost model of the simulated Delta (see sim_cost.h;
 * docs/COST_MODEL.md justifies each weight). */
#include "sim_cost.h"
#include "sim_cost_calibration.h"
#include "nx_sim.h"

#include <errno.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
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

/* Composition's constants are SimCostModel's (sim_cost.h), but gamma: §4.3 measured it. */
#define GAMMA_S 0.58e-6

/* The fields of SimCostModel by name, for --sim-cost and the report. */
struct SimCostField {
  const char* name;
  size_t offset;
};
static const SimCostField sim_cost_fields[] = {
    {"triangle", offsetof(SimCostModel, triangle)},
    {"fragment", offsetof(SimCostModel, fragment)},
    {"clear_s", offsetof(SimCostModel, clear_s)},
    {"queue_s", offsetof(SimCostModel, queue_s)},
    {"scan_s", offsetof(SimCostModel, scan_s)},
    {"copy_s_per_byte", offsetof(SimCostModel, copy_s_per_byte)},
    {"poll_s", offsetof(SimCostModel, poll_s)},
    {"message_s", offsetof(SimCostModel, message_s)},
    {"convert_s", offsetof(SimCostModel, convert_s)},
};
#define SIM_COST_FIELDS ((int)(sizeof sim_cost_fields / sizeof sim_cost_fields[0]))

const char* const sim_cost_quantity_names[SIM_COST_QUANTITIES] = {
    "triangle_cycles_over_hz", "fragment_cycles_over_hz", "pixels_cleared", "pixels_queued", "pixels_scanned",
    "bytes_copied", "polls", "messages", "pixels_converted"};

static double* sim_cost_field(SimCostModel* m, int k) { return (double*)((char*)m + sim_cost_fields[k].offset); }

void sim_cost_calibrated(SimCostModel* m) {
  m->triangle = SIM_COST_TRIANGLE_SCALE;
  m->fragment = SIM_COST_FRAGMENT_SCALE;
  m->clear_s = SIM_COST_CLEAR_S;
  m->queue_s = SIM_COST_QUEUE_S;
  m->scan_s = SIM_COST_SCAN_S;
  m->copy_s_per_byte = SIM_COST_COPY_S_PER_BYTE;
  m->poll_s = SIM_COST_POLL_S;
  m->message_s = SIM_COST_MESSAGE_S;
  m->convert_s = SIM_COST_CONVERT_S;
}

int sim_cost_parse(const char* text, SimCostModel* m, char* err, size_t errlen) {
  const char* p = text;
  while (*p) {
    const char* eq = strchr(p, '=');
    size_t len = eq ? (size_t)(eq - p) : 0;
    int k = 0;
    for (; eq && k < SIM_COST_FIELDS; k++)
      if (strlen(sim_cost_fields[k].name) == len && strncmp(p, sim_cost_fields[k].name, len) == 0) break;
    if (!eq || k == SIM_COST_FIELDS) {
      size_t show = strcspn(p, "=,");
      snprintf(err, errlen, "--sim-cost: '%.*s' is not one of the constants (triangle, fragment, clear_s, "
               "queue_s, scan_s, copy_s_per_byte, poll_s, message_s, convert_s)", (int)show, p);
      return -1;
    }
    char* end = NULL;
    errno = 0;
    double v = strtod(eq + 1, &end);
    if (errno || end == eq + 1 || (*end && *end != ',') || !(v >= 0 && v < 1e6)) {
      snprintf(err, errlen, "--sim-cost: the value of %s is not a number from 0 to 1e6", sim_cost_fields[k].name);
      return -1;
    }
    *sim_cost_field(m, k) = v;
    p = *end ? end + 1 : end;
  }
  return 0;
}

void sim_cost_format(const SimCostModel* model, char* out, size_t outlen) {
  SimCostModel m = *model;
  size_t used = 0;
  out[0] = 0;
  for (int k = 0; k < SIM_COST_FIELDS && used < outlen; k++)
    used += (size_t)snprintf(out + used, outlen - used, "%s%s=%.9g", k ? "," : "", sim_cost_fields[k].name,
                             *sim_cost_field(&m, k));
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

double sim_cost_render_seconds(const RenderStats* d, int lights, const SimCostModel* m) {
  double t, f;
  sim_cost_render_cycles(d, lights, &t, &f);
  return (m->triangle * t + m->fragment * f) / I860_HZ + m->clear_s * (double)d->pixels_cleared;
}

/* The composition's quantities of d into q (SimCostModel's order; the render slots untouched);
 * returns the seconds of the fixed part, gamma's. */
static double compose_quantities(const ComposeCounters* d, double* q) {
  /* gamma covers reading an 8-byte pixel out of a message; what a message holds beyond that
   * (a sparse pixel's position, a pixel passed on) is copied at the memory rate */
  double extra = (double)d->bytes_unpacked - 8.0 * (double)d->pixels_composed;
  if (extra < 0) extra = 0;
  double messages = 0;
  for (int p = 0; p < COMPOSE_PHASES; p++) messages += (double)(d->messages_sent[p] + d->messages_received[p]);
  q[3] = (double)d->pixels_queued;
  q[4] = (double)d->pixels_scanned;
  q[5] = (double)d->bytes_packed + extra;
  q[6] = (double)d->polls;
  q[7] = messages;
  q[8] = (double)d->pixels_converted;
  return GAMMA_S * (double)d->pixels_composed;
}

/* Seconds of the composition whose quantities are q, gamma's part being fixed. */
static double compose_seconds_of(double fixed, const double* q, const SimCostModel* m) {
  /* the sum in the order of the model before the fit (bit-identical figures at its constants) */
  return fixed + m->copy_s_per_byte * q[5] + m->scan_s * q[4] + m->queue_s * q[3] + m->poll_s * q[6] +
         m->message_s * q[7] + m->convert_s * q[8];
}

double sim_cost_compose_seconds(const ComposeCounters* d, const SimCostModel* m) {
  double q[SIM_COST_QUANTITIES] = {0};
  double fixed = compose_quantities(d, q);
  return compose_seconds_of(fixed, q, m);
}

void sim_charge_init(SimCharge* s, const SimCostModel* model) {
  memset(s, 0, sizeof *s);
  s->active = nx_is_simulated();
  s->model = *model;
  s->lights = 1;
}

void sim_charge_frame(SimCharge* s, const RenderStats* render, const ComposeCounters* compose, int lights) {
  s->render = render;
  s->compose = compose;
  s->lights = lights;
  s->render_s = s->compose_s = s->triangle_cycles = s->fragment_cycles = s->rend_compose_s = 0;
  memset(s->quantity, 0, sizeof s->quantity);
  memset(s->quantity_rend, 0, sizeof s->quantity_rend);
  s->chunked = 0;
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
    d.pixels_cleared = r->pixels_cleared - s->render_seen.pixels_cleared;
    if (d.triangles_in || d.fragments || d.pixels_cleared) {
      double t, f;
      sim_cost_render_cycles(&d, s->lights, &t, &f);
      double rs = sim_cost_render_seconds(&d, s->lights, &s->model);
      s->triangle_cycles += t;
      s->fragment_cycles += f;
      s->quantity[0] += t / I860_HZ;
      s->quantity[1] += f / I860_HZ;
      s->quantity[2] += (double)d.pixels_cleared;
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
    for (int k = 0; k < COMPOSE_PHASES; k++) {
      d.messages_sent[k] = c->messages_sent[k] - p->messages_sent[k];
      d.messages_received[k] = c->messages_received[k] - p->messages_received[k];
    }
    d.polls = c->polls - p->polls;
    d.pixels_converted = c->pixels_converted - p->pixels_converted;
    double q[SIM_COST_QUANTITIES] = {0};
    double cs = compose_seconds_of(compose_quantities(&d, q), q, &s->model);
    for (int k = 3; k < SIM_COST_QUANTITIES; k++) s->quantity[k] += q[k];
    s->compose_s += cs;
    seconds += cs;
    s->compose_seen = *c;
  }
  if (seconds > 0) nx_charge_seconds(seconds);
}

void sim_charge_mark(SimCharge* s) {
  memcpy(s->quantity_rend, s->quantity, sizeof s->quantity);
  s->rend_compose_s = s->compose_s;
}

void sim_charge_chunk(SimCharge* s, int begin) {
  sim_charge(s);
  if (begin) {
    if (!s->chunked) sim_charge_mark(s);
    s->chunked = 1;
    memcpy(s->chunk_start, s->quantity, sizeof s->quantity);
  } else {
    for (int k = 0; k < SIM_COST_QUANTITIES; k++) s->quantity_rend[k] += s->quantity[k] - s->chunk_start[k];
  }
}

void sim_charge_compose_hook(void* user, int event) {
  SimCharge* s = (SimCharge*)user;
  switch (event) {
    case COMPOSE_COST_COUNTERS_CLEARED: sim_charge_compose_cleared(s); break;
    case COMPOSE_COST_PREPARED: sim_charge(s); sim_charge_mark(s); break;
    case COMPOSE_COST_CHUNK_BEGIN: sim_charge_chunk(s, 1); break;
    case COMPOSE_COST_CHUNK_END: sim_charge_chunk(s, 0); break;
    default: sim_charge(s); break;
  }
}
