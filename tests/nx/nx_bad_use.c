/* nx_bad_use.c: misuse that must end the job with a non-zero status and a clear message.
 *   eqmsglong   node 1 receives 8 bytes into a 4-byte buffer (the others wait in gsync)
 *   mesh ARGS   parses --mesh from the arguments (a bad or unfitting shape)
 *   ids         one node takes message ids until they run out
 *   badnode     csend to a node that does not exist
 *   die         node 1 is killed by a signal while the others wait for it
 *   exit        node 1 calls exit(3) while the others wait for it
 *   early       node 0 returns from main while the others still send to it (must succeed)
 */
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "logical_mesh.h"
#include "nx.h"

int main(int argc, char** argv) {
  const char* what = argc > 1 ? argv[1] : "";
  long me = mynode(), n = numnodes();
  if (strcmp(what, "eqmsglong") == 0) {
    long long eight = 8;
    if (me == 0)
      csend(77, &eight, sizeof eight, 1 % n, 0);
    if (me == 1 % n) {
      int four;
      crecv(77, &four, sizeof four);
    }
    gsync();
  } else if (strcmp(what, "mesh") == 0) {
    struct LogicalMesh m = mesh_from_args(argc, argv);
    printf("mesh %ldx%ld\n", m.rows, m.columns);
    gsync();
    return 0;
  } else if (strcmp(what, "ids") == 0) {
    long buf;
    if (me == n - 1)
      for (long i = 0; i <= NX_MAX_MSGIDS; i++)
        irecv(5, &buf, sizeof buf);
    gsync();
  } else if (strcmp(what, "badnode") == 0) {
    long v = 1;
    if (me == 0)
      csend(1, &v, sizeof v, n + 3, 0);
    gsync();
  } else if (strcmp(what, "die") == 0) {
    long v;
    if (me == 1 % n)
      raise(SIGKILL);
    crecv(9, &v, sizeof v); /* never comes */
  } else if (strcmp(what, "exit") == 0) {
    long v;
    if (me == 1 % n)
      exit(3);
    crecv(9, &v, sizeof v); /* never comes */
  } else if (strcmp(what, "early") == 0) {
    /* node 0 leaves at once; the others send it 1 MiB each, which it never receives */
    if (me != 0) {
      char* big = (char*)calloc(1 << 20, 1);
      csend(3, big, 1 << 20, 0, 0);
      free(big);
    }
    if (me == 0)
      printf("nx_bad_use early: node 0 returns\n");
    return 0;
  } else {
    fprintf(stderr, "nx_bad_use: unknown case '%s'\n", what);
    return 2;
  }
  printf("nx_bad_use %s: node %ld got to the end (it should not have)\n", what, me);
  return 0;
}
