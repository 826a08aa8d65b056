/* sortlast.h: the N-node frame driver of the sort-last renderer: §3.1's distribution, then per
 * frame §3.2's rendering of the local share into a full-screen Z-buffer, §4's composition by the
 * chosen scheme and §5's gather to node 0. A node's frame after a gsync'ed start splits into Rend
 * (the Z-buffer's clear, rendering and the scheme's pre-processing; DPFS/DPFSL: their chunks of
 * rendering) and Comp (the rest until its part of the image is composed), Total = Rend + Comp as
 * in every row of §5's tables; the figures are the mean over nodes, averaged over the frames, with
 * the slowest node's Rend and Total beside them in the report; the gather and the input timed
 * apart. */
#ifndef DELTA_SORTLAST_H
#define DELTA_SORTLAST_H

#include <stddef.h>

#include "compose.h"
#include "options.h"

struct SortlastOptions {
  int scheme;               /* --scheme (default dpfsl, the paper's final version) */
  char mesh[64];            /* --mesh RxC; "" = nx's default shape for numnodes() */
  int distribute;           /* --distribute (default group-interleave) */
  int buffer_bytes;         /* --buffer-bytes (4096) */
  int poll_every;           /* --poll-every (30) */
  int bs_exchange;          /* --bs-exchange ordered|both (BsExchange, compose.h; default ordered) */
  int ppb_boxes;            /* --ppb-boxes scan|list (PpbBoxes, compose.h; default scan) */
  int dpf_queues;           /* --dpf-queues scan|list (DpfQueues, compose.h; default list) */
  int sync_after_render;    /* --sync-after-render: ComposeOptions::sync_prepared */
  int check;                /* --check: node 0 renders each frame alone and compares */
  char report[OPTIONS_PATH_LEN];    /* --report FILE.json */
  char dump_dir[OPTIONS_PATH_LEN];  /* --dump-subimages DIR */
  double cost_scales[2];    /* --cost-scales T,F: the cost model's two factors (sim_cost.h);
                               0,0 = the committed calibration. For the calibration tool. */
  char sim_cost[512];       /* --sim-cost name=value,...: constants of the cost model instead of
                               the committed ones (bench/delta_fit.py); "" = none */
  int any_given;            /* one of these options appeared */
};

void sortlast_options_default(SortlastOptions* so);

/* An OptionHook (options.h) for the options above; user is a SortlastOptions*. */
int sortlast_option_hook(const char* option, const char* value, void* user, char* err, size_t errlen);

/* Usage lines of the options above. */
void sortlast_usage(FILE* f);

/* Collective: runs the zoom-in on numnodes() nodes. Returns the process exit status (0 fine,
 * 1 failure or a --check difference, 2 bad use); every node returns the same. */
int sortlast_run(const RenderOptions* ropts, const SortlastOptions* so, const char* program);

#endif
