/* nx_period.c: iPSC/Delta period code, written as the 1990s sources wrote it.
 *   (no argument)  force types as FORCE_TYPE + mynode() (the iPSC's object-like constant), and
 *                  led(): node k sends FORCE_TYPE + k and an ordinary type 3 to its right
 *                  neighbour; typesel -1 must take the ordinary one, then the force type arrives
 *   killproc       node 1 % n calls killproc(0, 0) while the others wait in gsync: the job ends
 *   killcube       node n - 1 calls killcube(-1, -1) while the others wait in crecv: the job ends
 */
#include <stdio.h>
#include <string.h>

#include "cube.h"

int main(int argc, char** argv) {
  const char* what = argc > 1 ? argv[1] : "";
  long me = mynode(), n = numnodes();
  if (strcmp(what, "killproc") == 0) {
    if (me == 1 % n)
      killproc(0, 0);
    gsync();
    printf("nx_period killproc: node %ld got past killproc (it should not have)\n", me);
    return 0;
  }
  if (strcmp(what, "killcube") == 0) {
    long v;
    if (me == n - 1)
      killcube(-1, -1);
    crecv(9, &v, sizeof v); /* never comes */
    printf("nx_period killcube: node %ld got past killcube (it should not have)\n", me);
    return 0;
  }
  long bad = 0, right = (me + 1) % n, left = (me + n - 1) % n;
  long out = 100 + me, in = -1;
  led(1);
  bad += FORCE_TYPE != 1073741824L;
  csend(FORCE_TYPE + mynode(), &out, sizeof out, right, 0);
  csend(3, &out, sizeof out, right, 0);
  crecv(-1, &in, sizeof in); /* -1 never takes a force type */
  bad += infotype() != 3 || in != 100 + left;
  crecv(FORCE_TYPE + left, &in, sizeof in);
  bad += infotype() != FORCE_TYPE + left || infonode() != left || in != 100 + left;
  led(0);
  long all[1] = {bad}, work[1];
  gisum(all, 1, work);
  if (me == 0)
    printf("nx_period: %ld nodes, FORCE_TYPE + mynode(): %ld wrong\n", n, all[0]);
  return all[0] != 0;
}
