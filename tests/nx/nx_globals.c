/* nx_globals.c: period code keeps state in globals; under SMPI all nodes share one process,
 * so each node's globals must be its own (SMPI privatization). Each node writes its id into
 * globals of every storage kind, lets every other node do the same, and reads its own back. */
#include <stdio.h>

#include "nx.h"

long g_plain_global;            /* .bss */
long g_initialised_global = 42; /* .data */
static long g_file_static;
static char g_big_buffer[1 << 20]; /* a 1 MiB table, like a Z-buffer */

static long* function_static(void) {
  static long counter;
  return &counter;
}

int main(void) {
  long me = mynode(), n = numnodes(), bad = 0;
  if (g_initialised_global != 42)
    bad++;
  g_plain_global = me;
  g_initialised_global = me * 3;
  g_file_static = me * 5;
  *function_static() += me + 1;
  for (long i = 0; i < (long)sizeof g_big_buffer; i += 4096)
    g_big_buffer[i] = (char)(me & 0x7f);
  gsync(); /* every node has written its values now */
  long token = me;
  csend(1, &token, sizeof token, (me + 1) % n, 0); /* and the others ran in between */
  crecv(1, &token, sizeof token);
  gsync();
  if (g_plain_global != me || g_initialised_global != me * 3 || g_file_static != me * 5 ||
      *function_static() != me + 1)
    bad++;
  for (long i = 0; i < (long)sizeof g_big_buffer; i += 4096)
    if (g_big_buffer[i] != (char)(me & 0x7f)) {
      bad++;
      break;
    }
  if (bad)
    printf("node %ld: globals mixed: %ld %ld %ld %ld\n", me, g_plain_global,
           g_initialised_global, g_file_static, *function_static());
  long total[1] = {bad}, work[1];
  gisum(total, 1, work);
  if (me == 0)
    printf("nx_globals: %ld nodes, %ld with mixed globals\n", n, total[0]);
  return total[0] != 0;
}
