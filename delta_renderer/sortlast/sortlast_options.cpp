/* sortlast_options.cpp: the sort-last renderer's own command-line options (sortlast.h), parsed
 * through options.h's hook for the options the one-node renderer does not know. */
#include "sortlast.h"
#include "sim_cost.h"
#include "nx_sim.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "distribute.h"

void sortlast_options_default(SortlastOptions* so) {
  memset(so, 0, sizeof *so);
  so->scheme = SCHEME_DPFSL;
  so->distribute = DIST_GROUP_INTERLEAVE;
  so->buffer_bytes = COMPOSE_DEFAULT_BUFFER_BYTES;
  /* the paper's n = 30 on the simulated machines, whose checks cost what the Delta's did; on a
   * real machine an n that keeps the empty checks at 1% of the rendering (compose.h) */
  so->poll_every = nx_is_simulated() ? COMPOSE_DEFAULT_POLL_EVERY : COMPOSE_POLL_AUTO;
  so->bs_exchange = BS_EXCHANGE_ORDERED; /* the paper's BS (compose_bs.cpp) */
  so->ppb_boxes = PPB_BOXES_SCAN;        /* the paper's PPB (compose.h's PpbBoxes) */
  /* O(active pixels); scan is the paper's DPF as session 17 read it, not yet the calibrated
   * model's (compose.h's DpfQueues; docs/SIMULATED_DELTA.md, "Session 17") */
  so->dpf_queues = DPF_QUEUES_LIST;
}

void sortlast_usage(FILE* f) {
  fprintf(f,
          "on N nodes (mpirun -np N), the sort-last options (sections 3.1, 4, 5):\n"
          "  --scheme bs|pp|ppb|dpf|dpfl|dpfs|dpfsl|direct|radixk|swap23  image composition scheme\n"
          "                        (default dpfsl; direct, radixk, swap23: not the paper's, IceT's direct\n"
          "                        send, radix-k (SC 2009) and 2-3 swap (SC 2008), for comparison)\n"
          "  --mesh RxC            logical mesh, R * C = N (default: the most square, 16x32 for 512)\n"
          "  --distribute interleave|group|group-interleave  (default group-interleave)\n"
          "  --buffer-bytes N      DPFS/DPFSL A- and B-type buffer size (default %d)\n"
          "  --poll-every N|auto   DPFS/DPFSL: check for messages every N triangles (the paper's\n"
          "                        %d: the default on the simulated machines), or auto (the default\n"
          "                        under a real MPI): each frame's N from the last, so that checks\n"
          "                        finding nothing cost 1%% of the rendering\n"
          "  --bs-exchange ordered|both  BS: swap a pair's halves one direction at a time, the lower\n"
          "                        node first (ordered, the default: the paper's BS), or both at once\n"
          "  --ppb-boxes scan|list PPB: its first boxes from a pass over the whole Z-buffer (scan, the\n"
          "                        default: the paper's PPB) or from the list of the pixels drawn\n"
          "  --dpf-queues scan|list  DPF/DPFL: the pixels to send from the list of the pixels drawn,\n"
          "                        before Rend ends (list, the default), or from a pass over the\n"
          "                        Z-buffer as the composition begins (scan, counted in Comp: the\n"
          "                        paper's DPF as read in docs/SIMULATED_DELTA.md, \"Session 17\")\n"
          "  --sync-after-render   the schemes that do not overlap rendering: every node waits for\n"
          "                        the others (gsync) before composing, the wait counted in Rend\n"
          "  --report FILE.json    per frame and node: Rend, Comp, messages, bytes, pixels\n"
          "  --check               render each frame on node 0 alone too; exit 1 on any difference\n"
          "  --dump-subimages DIR  each node's Z-buffer before composition as DIR/rank-NNN.zc\n"
          "  --cost-scales T,F     simulated Delta only: the i860 cost model's per-triangle and\n"
          "                        per-fragment factors instead of the calibrated ones\n"
          "                        (bench/calibrate_i860.py; docs/COST_MODEL.md)\n"
          "  --sim-cost N=V,...    simulated Delta only: any of the cost model's constants (triangle,\n"
          "                        fragment, clear_s, queue_s, scan_s, copy_s_per_byte, poll_s,\n"
          "                        message_s, convert_s) instead of the fitted ones (bench/delta_fit.py)\n",
          COMPOSE_DEFAULT_BUFFER_BYTES, COMPOSE_DEFAULT_POLL_EVERY);
}

/* options.h's parsers, as a hook's count of the arguments used: 2, or -1 */
static int hook_int(const char* option, const char* value, long lo, long hi, int* out, char* err,
                    size_t errlen) {
  return options_parse_int(option, value, lo, hi, out, err, errlen) == 0 ? 2 : -1;
}

static int hook_text(const char* option, const char* value, char* out, size_t outlen, char* err,
                     size_t errlen) {
  return options_copy_text(option, value, out, outlen, err, errlen) == 0 ? 2 : -1;
}

/* An option of two words: *out becomes first_value or second_value. */
static int hook_pair(const char* option, const char* value, const char* first, int first_value, const char* second,
                     int second_value, int* out, char* err, size_t errlen) {
  if (!value || (strcmp(value, first) != 0 && strcmp(value, second) != 0)) {
    snprintf(err, errlen, "%s: '%s' is not one of %s, %s", option, value ? value : "", first, second);
    return -1;
  }
  *out = strcmp(value, first) == 0 ? first_value : second_value;
  return 2;
}

int sortlast_option_hook(const char* o, const char* v, void* user, char* err, size_t errlen) {
  SortlastOptions* so = (SortlastOptions*)user;
  int used = 0;
  if (strcmp(o, "--scheme") == 0) {
    if (!v) {
      snprintf(err, errlen, "--scheme needs a value");
      return -1;
    }
    so->scheme = compose_scheme_parse(v);
    if (so->scheme < 0) {
      snprintf(err, errlen, "--scheme: '%s' is not one of %s", v, compose_scheme_list());
      return -1;
    }
    used = 2;
  } else if (strcmp(o, "--mesh") == 0) {
    used = hook_text(o, v, so->mesh, sizeof so->mesh, err, errlen);
  } else if (strcmp(o, "--distribute") == 0) {
    if (!v) {
      snprintf(err, errlen, "--distribute needs a value");
      return -1;
    }
    so->distribute = distribute_mode_parse(v);
    if (so->distribute < 0) {
      snprintf(err, errlen, "--distribute: '%s' is not one of interleave, group, group-interleave", v);
      return -1;
    }
    used = 2;
  } else if (strcmp(o, "--buffer-bytes") == 0) {
    used = hook_int(o, v, COMPOSE_MIN_BUFFER_BYTES, COMPOSE_MAX_BUFFER_BYTES, &so->buffer_bytes, err, errlen);
  } else if (strcmp(o, "--poll-every") == 0) {
    if (v && strcmp(v, "auto") == 0) {
      so->poll_every = COMPOSE_POLL_AUTO;
      used = 2;
    } else if ((used = hook_int(o, v, 1, 1000000000L, &so->poll_every, err, errlen)) < 0 && v &&
               strstr(err, "not an integer")) {
      snprintf(err, errlen, "--poll-every: '%s' is neither an integer nor auto", v);
    }
  } else if (strcmp(o, "--bs-exchange") == 0) {
    used = hook_pair(o, v, "ordered", BS_EXCHANGE_ORDERED, "both", BS_EXCHANGE_BOTH, &so->bs_exchange, err, errlen);
  } else if (strcmp(o, "--sync-after-render") == 0) {
    so->sync_after_render = 1;
    used = 1;
  } else if (strcmp(o, "--ppb-boxes") == 0) {
    used = hook_pair(o, v, "scan", PPB_BOXES_SCAN, "list", PPB_BOXES_LIST, &so->ppb_boxes, err, errlen);
  } else if (strcmp(o, "--dpf-queues") == 0) {
    used = hook_pair(o, v, "scan", DPF_QUEUES_SCAN, "list", DPF_QUEUES_LIST, &so->dpf_queues, err, errlen);
  } else if (strcmp(o, "--report") == 0) {
    used = hook_text(o, v, so->report, sizeof so->report, err, errlen);
  } else if (strcmp(o, "--dump-subimages") == 0) {
    used = hook_text(o, v, so->dump_dir, sizeof so->dump_dir, err, errlen);
  } else if (strcmp(o, "--cost-scales") == 0) {
    if (!v) {
      snprintf(err, errlen, "--cost-scales needs a value (T,F)");
      return -1;
    }
    char* end = NULL;
    errno = 0;
    double t = strtod(v, &end);
    double f = -1;
    if (!errno && end != v && *end == ',') {
      const char* second = end + 1;
      f = strtod(second, &end);
      if (errno || end == second || *end) f = -1;
    } else {
      t = -1;
    }
    if (!(t > 0 && t < 1e6 && f > 0 && f < 1e6)) {
      snprintf(err, errlen, "--cost-scales: '%s' is not two positive numbers T,F", v);
      return -1;
    }
    so->cost_scales[0] = t;
    so->cost_scales[1] = f;
    used = 2;
  } else if (strcmp(o, "--sim-cost") == 0) {
    SimCostModel probe;
    sim_cost_calibrated(&probe);
    if (!v) {
      snprintf(err, errlen, "--sim-cost needs a value (name=value,...)");
      return -1;
    }
    if (sim_cost_parse(v, &probe, err, errlen) != 0) return -1;
    used = hook_text(o, v, so->sim_cost, sizeof so->sim_cost, err, errlen);
  } else if (strcmp(o, "--check") == 0) {
    so->check = 1;
    used = 1;
  }
  if (used > 0) so->any_given = 1;
  return used;
}
