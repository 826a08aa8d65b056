/* sortlast_report.h: what a sort-last run reports (--report FILE.json): per frame and node the
 * times, the composition's and the renderer's counts and the cost model's charges, collected on
 * node 0 once after the last frame. */
#ifndef DELTA_SORTLAST_REPORT_H
#define DELTA_SORTLAST_REPORT_H

#include <stddef.h>
#include <stdint.h>

#include "compose.h"
#include "render.h"
#include "sim_cost.h"

/* One node's figures for one frame, gathered on node 0 for the report. */
struct NodeFrameRecord {
  double rend, comp, gather;
  int64_t triangles;
  ComposeCounters counters;
  RenderStats render;
  /* the simulated Delta's charges (sim_cost.h), 0 under a real MPI */
  double charged_render_s, charged_compose_s, triangle_cycles, fragment_cycles;
  /* what each constant multiplied (sim_cost.h's quantities): by the end of Rend, and in all */
  double quantity_rend[SIM_COST_QUANTITIES], quantity[SIM_COST_QUANTITIES];
};

struct RunSummary {
  const char* scene;
  int64_t triangles;
  int nodes, rows, cols, scheme, distribute, width, height, buffer_bytes, poll_every;
  int first, frames;
  double avg_rend, avg_comp, avg_total, avg_gather, distribution_s, rate;
  double avg_rend_max, avg_total_max; /* the slowest node's, averaged over the frames */
  int simulated, lights;
  SimCostModel model;
};

/* Peak resident memory of this process so far, in bytes. */
int64_t peak_memory_bytes(void);

/* Per frame: Rend, Comp and Total as the mean over nodes, the gather's maximum, and the maxima
 * over nodes of Rend and of Total. */
#define SORTLAST_FRAME_FIGURES 6

/* Node 0: the report as JSON, via a temporary renamed into place. frame_max holds per frame the
 * SORTLAST_FRAME_FIGURES above; records are frame-major
 * (records[frame * nodes + node]); peak is per node. 0, or -1 with a message. */
int write_report(const char* path, const RunSummary* s, const double* frame_max,
                 const NodeFrameRecord* records, const long* peak, char* err, size_t errlen);

/* Collective, after the last frame: every node's per-frame records to node 0, which holds them
 * frame-major. */
void collect_records(const NodeFrameRecord* mine, int frames, NodeFrameRecord* records);

#endif
