/* sim_cost.h: the count-based i860 cost model of the simulated Delta (DESIGN.md, "The simulated
 * Delta"; docs/COST_MODEL.md gives every weight and why).
 *
 * SMPI charges no host computation (smpi/simulate-computation:no), so a node's simulated clock
 * moves only by the network model and by nx_charge_seconds. This file turns counts into i860
 * seconds and charges them where the work happens:
 *   - rendering (§3.2) from RenderStats: per-triangle cycles of each pipeline step, in the
 *     paper's order of steps, times the calibrated factor `triangle`; per-fragment cycles times
 *     the calibrated factor `fragment`; at 40 MHz;
 *   - composition (§4) from ComposeCounters at constants that are not fitted: gamma = 0.58 us
 *     per composed pixel (§4.3), an i860 memory copy per byte packed, a scan per pixel
 *     inspected (PPB's boxes, DPF's active pixels, where no active-pixel list came with the
 *     image), as much per active pixel taken from the renderer's list instead (its owner's
 *     queue or box), 2 us per msgdone poll (§5), and 0.15 us per pixel converted to or from a
 *     compact wire layout (--depth 24 / 16, pixel.h). The Z-buffer's clear
 *     (RenderStats::pixels_cleared) is counted but not charged yet.
 * Not modelled: the configurable renderer (delta_render --accurate and the other trade options,
 * accuracy_render.h) is charged the fast pipeline's cycles for the same counts, although it
 * computes in double and lights per pixel; a simulated run with those options times the fast
 * pipeline's rendering with the trades' counts (docs/ACCURACY.md).
 * The two factors are fitted on two published cells only (bench/calibrate_i860.py writes
 * sim_cost_calibration.h); everything else the simulation prints is a prediction.
 *
 * Mechanics: one SimCharge per node; the driver points it at the frame's RenderStats and the
 * ComposeContext's counters, and sim_charge() charges whatever they gained since its last call.
 * The schemes call the context's cost hook (sim_charge_compose_hook) after they compose or pack, so a message leaves and a
 * wait ends at the right simulated time. Under a real MPI the charge is inactive and computes
 * nothing.
 */
#ifndef DELTA_SIM_COST_H
#define DELTA_SIM_COST_H

#include <stddef.h>
#include <stdint.h>

#include "compose.h"
#include "render.h"

#define I860_HZ 40.0e6 /* the Delta's i860 XR clock */

/* The model's free constants. Each has a physical meaning and a plausible range (bench/delta_fit.py
 * holds the ranges and their sources; docs/SIMULATED_DELTA.md, "The fitted constants"); the
 * committed values are sim_cost_calibration.h, fitted by bench/delta_fit.py on the training cells
 * only. gamma (0.58 us per composed pixel) is the paper's own measurement and is not among them. */
struct SimCostModel {
  double triangle;        /* factor on the per-triangle cycles below (steps 1-5, scan set-up) */
  double fragment;        /* factor on the per-fragment cycles (steps 6-7) */
  double clear_s;         /* per Z-buffer pixel cleared for the next frame (step 9) */
  double queue_s;         /* per active pixel put into its owner's queue or box (§4.4, §4.5) */
  double scan_s;          /* per pixel inspected where no active list exists (a finished image) */
  double copy_s_per_byte; /* per byte copied into or out of a message buffer */
  double poll_s;          /* per msgdone poll (§5: about 2 us on the Delta) */
  double message_s;       /* per message sent or taken: the scheme's own handling (buffer
                             management, headers, the broken pipeline), beyond NX's alpha */
  double convert_s;       /* per pixel put into or read out of a compact layout (--depth 24/16) */
};

/* The committed calibration (sim_cost_calibration.h). */
void sim_cost_calibrated(SimCostModel* model);
/* name=value[,name=value...] over model's fields (the names above); 0, or -1 with a message. */
int sim_cost_parse(const char* text, SimCostModel* model, char* err, size_t errlen);
/* "name=value,..." of every field, for reports. */
void sim_cost_format(const SimCostModel* model, char* out, size_t outlen);

/* i860 cycles of rendering the counts in d with `lights` lights, before the factors. */
void sim_cost_render_cycles(const RenderStats* d, int lights, double* triangle_cycles, double* fragment_cycles);
double sim_cost_render_seconds(const RenderStats* d, int lights, const SimCostModel* model);
/* Seconds of the composition work in d. */
double sim_cost_compose_seconds(const ComposeCounters* d, const SimCostModel* model);

/* What each constant of SimCostModel multiplies, in SimCostModel's order (the per-triangle and
 * per-fragment cycles divided by the clock, so that every quantity times its constant is seconds). */
#define SIM_COST_QUANTITIES 9
extern const char* const sim_cost_quantity_names[SIM_COST_QUANTITIES];

struct SimCharge {
  int active;                    /* nx_is_simulated(); 0: every call returns at once */
  int lights;
  SimCostModel model;
  const RenderStats* render;     /* counts the frame keeps adding to, or NULL */
  const ComposeCounters* compose;
  RenderStats render_seen;       /* what was charged already */
  ComposeCounters compose_seen;
  /* this frame so far */
  double render_s, compose_s;
  double triangle_cycles, fragment_cycles;
  double quantity[SIM_COST_QUANTITIES];      /* this frame so far */
  double quantity_rend[SIM_COST_QUANTITIES]; /* at the end of Rend (sim_charge_mark) */
  double rend_compose_s;                     /* compose_s at the end of Rend */
  double chunk_start[SIM_COST_QUANTITIES];   /* DPFS: quantity when its chunk began */
  int chunked;                               /* DPFS: a chunk began this frame */
};

void sim_charge_init(SimCharge* s, const SimCostModel* model);
/* A new frame: render and compose are the counts to follow (either may be NULL); what they hold
 * now is taken as already charged. */
void sim_charge_frame(SimCharge* s, const RenderStats* render, const ComposeCounters* compose, int lights);
/* compose's counters were cleared (compose_frame_split does at its start). */
void sim_charge_compose_cleared(SimCharge* s);
/* Rend ends here: quantity_rend takes the frame's quantities so far. */
void sim_charge_mark(SimCharge* s);
/* DPFS: a chunk of Rend begins or ends; quantity_rend gains what was charged before the first
 * chunk (the clear) and inside each. */
void sim_charge_chunk(SimCharge* s, int begin);
/* Charges the counts gained since the last call to this node's simulated clock. */
void sim_charge(SimCharge* s);
/* The composition's cost hook (compose.h's ComposeCostHook); user is the SimCharge. */
void sim_charge_compose_hook(void* user, int event);

#endif
