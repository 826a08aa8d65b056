/* test_span_checks.cpp: the checks of one step of radix-k and 2-3 swap (span_exchange.h) on 2
 * nodes. Node 1 sends node 0 one piece of a 16 x 2 screen (its pixels 0 to 7 active) as a step
 * would; node 0 takes it as the case names:
 *   ok      the piece [0, 16) from node 1, as expected: exit 0
 *   range   node 1 sends [16, 32), node 0 expects [0, 16)  -> span_check ends the job
 *   sender  node 0 expects its piece from node 0 (none from node 1) -> span_exchange ends the job
 * Run with mpirun -np 2 (tests/hardening/job_fail.cmake checks the message and the status). */
#include <stdio.h>
#include <string.h>

#include "compose.h"
#include "compose_msg_types.h"
#include "nx.h"
#include "span_exchange.h"

int main(int argc, char** argv) {
  nx_init(&argc, &argv);
  const char* mode = argc > 1 ? argv[1] : "ok";
  if (numnodes() != 2) {
    if (mynode() == 0) fprintf(stderr, "test_span_checks: needs 2 nodes\n");
    return 2;
  }
  ComposeOptions opt;
  compose_options_default(&opt);
  opt.scheme = SCHEME_RADIXK;
  opt.width = 16;
  opt.height = 2;
  opt.rows = 1;
  opt.cols = 2;
  ComposeContext ctx;
  char err[256];
  if (compose_init(&ctx, &opt, 2, (int)mynode(), err, sizeof err) != 0) {
    fprintf(stderr, "test_span_checks: %s\n", err);
    return 2;
  }
  pixel_t zbuf[32];
  for (int t = 0; t < 32; t++) zbuf[t] = PIXEL_EMPTY;
  for (int t = 0; t < 8; t++) zbuf[t + (!strcmp(mode, "range") ? 16 : 0)] = (pixel_t)t;
  if (mynode() == 1) {
    SpanPiece p = {0, 0, 16};
    if (!strcmp(mode, "range")) p.begin = 16, p.end = 32;
    span_exchange(&ctx, zbuf, MSG_RADIXK, &p, 1, NULL, 0);
  } else {
    SpanPiece p = {!strcmp(mode, "sender") ? 0 : 1, 0, 16};
    span_exchange(&ctx, zbuf, MSG_RADIXK, NULL, 0, &p, 1);
    if (ctx.counters.pixels_composed != 8) {
      fprintf(stderr, "test_span_checks: %lld pixels composed, not 8\n", (long long)ctx.counters.pixels_composed);
      return 1;
    }
  }
  gsync();
  compose_free(&ctx);
  if (mynode() == 0) printf("test_span_checks: %s: nothing wrong found\n", mode);
  return 0;
}
