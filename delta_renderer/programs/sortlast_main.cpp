/* sortlast_main.cpp: delta_sortlast, the sort-last renderer on N nodes (§3-§5) as its own
 * program: delta_render's options plus the sort-last ones (sortlast.h). It draws with the fast
 * pipeline only (no configurable renderer is linked in), so the accuracy trades are refused here
 * and `mpirun -np N delta_render` runs them on N nodes. */
#include <stdio.h>
#include <string.h>

#include "nx.h"
#include "options.h"
#include "sortlast.h"

int main(int argc, char** argv) {
  nx_init(&argc, &argv);
  char err[1024];
  RenderOptions opts;
  SortlastOptions so;
  sortlast_options_default(&so);
  int r = options_parse(argc, argv, &opts, sortlast_option_hook, &so, err, sizeof err);
  if (r == 1) {
    if (mynode() == 0) sortlast_usage(stdout);
    return 0;
  }
  if (r < 0) {
    if (mynode() == 0) fprintf(stderr, "delta_sortlast: %s\n", err);
    fflush(stderr);
    gsync(); /* the message is out before any node ends the job */
    return 2;
  }
  if (options_need_configurable(&opts.settings)) {
    if (mynode() == 0)
      fprintf(stderr, "delta_sortlast: %s: delta_sortlast draws with the fast pipeline only; the accuracy"
              " trades run on N nodes through delta_render (mpirun -np N delta_render %s ...)\n",
              opts.trade_option, opts.trade_option);
    fflush(stderr);
    gsync();
    return 2;
  }
  return sortlast_run(&opts, &so, "delta_sortlast");
}
