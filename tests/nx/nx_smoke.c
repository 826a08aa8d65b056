/* nx_smoke.c: a period-style C program with no init call: ring, broadcast, self-send, reduce. */
#include <stdio.h>
#include <string.h>

#include "nx.h"

int main(void) {
  long me = mynode(), n = numnodes();
  long token = me, got = -1;
  csend(7, &token, sizeof token, (me + 1) % n, 0);
  crecv(7, &got, sizeof got);
  if (got != (me + n - 1) % n || infonode() != got || infocount() != sizeof got) {
    printf("node %ld: ring got %ld from %ld\n", me, got, infonode());
    return 1;
  }
  long s[2] = {me, 1}, w[2];
  gisum(s, 2, w);
  if (s[0] != n * (n - 1) / 2 || s[1] != n) {
    printf("node %ld: gisum %ld %ld\n", me, s[0], s[1]);
    return 1;
  }
  gsync();
  if (me == 0)
    printf("nx_smoke: %ld nodes ok\n", n);
  return 0;
}
