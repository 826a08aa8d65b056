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

#include <stdint.h>

#include "compose.h"
#include "render.h"

#define I860_HZ 40.0e6 /* the Delta's i860 XR clock */

/* The two calibrated factors: the i860 cycles of the weights below are multiplied by them. */
struct SimCostScales {
  double triangle; /* per-triangle work (steps 1-5 and the scan-conversion setup) */
  double fragment; /* per-fragment work (steps 6-7: interpolation, depth test, write) */
};

/* The committed calibration (sim_cost_calibration.h). */
void sim_cost_calibrated(SimCostScales* scales);

/* i860 cycles of rendering the counts in d with `lights` lights, before the factors. */
void sim_cost_render_cycles(const RenderStats* d, int lights, double* triangle_cycles, double* fragment_cycles);
double sim_cost_render_seconds(const RenderStats* d, int lights, const SimCostScales* scales);
/* Seconds of the composition work in d (no factor: the paper's gamma and stated constants). */
double sim_cost_compose_seconds(const ComposeCounters* d);

struct SimCharge {
  int active;                    /* nx_is_simulated(); 0: every call returns at once */
  int lights;
  SimCostScales scales;
  const RenderStats* render;     /* counts the frame keeps adding to, or NULL */
  const ComposeCounters* compose;
  RenderStats render_seen;       /* what was charged already */
  ComposeCounters compose_seen;
  /* this frame so far */
  double render_s, compose_s;
  double triangle_cycles, fragment_cycles;
};

void sim_charge_init(SimCharge* s, const SimCostScales* scales);
/* A new frame: render and compose are the counts to follow (either may be NULL); what they hold
 * now is taken as already charged. */
void sim_charge_frame(SimCharge* s, const RenderStats* render, const ComposeCounters* compose, int lights);
/* compose's counters were cleared (compose_frame_split does at its start). */
void sim_charge_compose_cleared(SimCharge* s);
/* Charges the counts gained since the last call to this node's simulated clock. */
void sim_charge(SimCharge* s);
/* The composition's cost hook (compose.h's ComposeCostHook); user is the SimCharge. */
void sim_charge_compose_hook(void* user, int event);

#endif
