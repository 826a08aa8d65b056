/* nx_sysbuf.c: messages that arrive before their receive, held in the shim's system buffers
 * (docs/NX.md, "System buffers"). `nx_sysbuf ROUNDS BYTES` on 2 or more nodes: in each round
 * node 1 sends node 0 one message of BYTES, then both meet in a gsync, so node 0 takes the message
 * while it waits there, before its crecv is posted, and holds it; then node 0 receives it and
 * checks every byte. Run with NX_STATS=1, the shim's report at the end says how many buffers the
 * held messages needed: one for every round if each freed buffer went back to malloc, one in all
 * when they are kept. Prints "nx_sysbuf: ROUNDS rounds of BYTES bytes, 0 wrong". */
#include <stdio.h>
#include <stdlib.h>

#include "nx.h"

int main(int argc, char** argv) {
  long me = mynode();
  long rounds = argc > 1 ? atol(argv[1]) : 20;
  long bytes = argc > 2 ? atol(argv[2]) : 300000;
  if (numnodes() < 2 || rounds < 1 || bytes < 1) {
    if (me == 0) printf("nx_sysbuf: needs 2 nodes, ROUNDS >= 1, BYTES >= 1\n");
    return 1;
  }
  unsigned char* msg = (unsigned char*)malloc((size_t)bytes);
  if (!msg) return 1;
  long wrong = 0;
  for (long r = 0; r < rounds; r++) {
    if (me == 1) {
      for (long i = 0; i < bytes; i++) msg[i] = (unsigned char)(i * 7 + r);
      csend(5, msg, bytes, 0, 0);
    }
    gsync();
    if (me == 0) {
      for (long i = 0; i < bytes; i++) msg[i] = 0;
      crecv(5, msg, bytes);
      for (long i = 0; i < bytes; i++) wrong += msg[i] != (unsigned char)(i * 7 + r);
    }
  }
  long work = 0;
  gisum(&wrong, 1, &work);
  if (me == 0) printf("nx_sysbuf: %ld rounds of %ld bytes, %ld wrong\n", rounds, bytes, wrong);
  free(msg);
  return wrong != 0;
}
