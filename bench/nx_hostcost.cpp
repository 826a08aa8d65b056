/* nx_hostcost.cpp: what one message costs the machine that runs the job, in host time -- on the
 * simulated Delta, the simulator's own cost per simulated message, which bounds how fast a
 * sweep can be (docs/SIMULATED_DELTA.md, "Host time"). Prints a table; never fails on speed.
 *
 *   nx_shim/smpirun-delta -np 512 build/smpi/nx_shim/nx_hostcost_smpi [--rounds K]
 *   mpirun -np 4 build/nx_shim/nx_hostcost [--rounds K]
 *
 * Every node runs the same rounds of one pattern, then the host time over all of them is divided
 * by the messages all nodes sent:
 *   ring L    each node csends L bytes to node + 1 and crecvs from node - 1 (an irecv posted
 *             first, as PP's steps do), L = 8 B, 4 KiB (a DPFS buffer), 128 KiB (a PP
 *             column step's portion at 16 rows);
 *   gihigh    one 1-integer maximum over all nodes (the frame driver runs three a frame),
 *             counted as the log2 N messages each node sends in recursive doubling on the
 *             Delta platform (N log2 N in all for a power of two N).
 * Host time is the wall clock of the process (not the simulated clock, which dclock gives), read
 * around the rounds on node 0 after a gsync. Every message and maximum is checked: a wrong one
 * makes the exit status 1.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#ifdef NX_SMPI
#include <sys/syscall.h>
#include <unistd.h>
#endif

#include "nx.h"

enum { RING = 21 };

/* the host's clock: SMPI's header maps clock_gettime onto the simulated clock, so the
 * simulated build asks the kernel directly */
static double host_seconds(void) {
  struct timespec ts;
#ifdef NX_SMPI
  syscall(SYS_clock_gettime, CLOCK_MONOTONIC, &ts);
#else
  clock_gettime(CLOCK_MONOTONIC, &ts);
#endif
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static char* g_send;
static char* g_recv;
static long g_wrong; /* rounds whose message or maximum was not what was sent */

static void ring_round(long bytes) {
  const long me = mynode(), n = numnodes();
  if (n < 2) return;
  long mid = irecv(RING, g_recv, bytes);
  csend(RING, g_send, bytes, (me + 1) % n, 0);
  msgwait(mid);
  /* every node's buffer holds its own number in each byte: the left neighbour's must arrive */
  const char want = (char)((me + n - 1) % n);
  if (infocount() != bytes || infonode() != (me + n - 1) % n || g_recv[0] != want || g_recv[bytes - 1] != want)
    g_wrong++;
}

static void gihigh_round(void) {
  long x = mynode(), work;
  gihigh(&x, 1, &work);
  if (x != numnodes() - 1) g_wrong++;
}

/* messages per round over all nodes */
static double ring_messages(void) { return numnodes() > 1 ? (double)numnodes() : 0; }
static double gihigh_messages(void) {
  long n = numnodes(), rounds = 0;
  while ((1L << rounds) < n) rounds++;
  return (double)n * (double)rounds;
}

int main(int argc, char** argv) {
  int rounds = 50;
  for (int k = 1; k < argc; k++) {
    if (!strcmp(argv[k], "--rounds") && k + 1 < argc) {
      char* end = 0;
      long r = strtol(argv[++k], &end, 10);
      if (*end || r < 1 || r > 100000) {
        fprintf(stderr, "nx_hostcost: --rounds '%s': expected 1 to 100000\n", argv[k]);
        return 2;
      }
      rounds = (int)r;
    } else {
      fprintf(stderr, "usage: nx_hostcost [--rounds K]\n");
      return 2;
    }
  }
  const long big = 128 * 1024;
  g_send = (char*)calloc(1, (size_t)big);
  g_recv = (char*)calloc(1, (size_t)big);
  if (!g_send || !g_recv) {
    fprintf(stderr, "nx_hostcost: out of memory\n");
    return 1;
  }
  const long me = mynode(), n = numnodes();
  memset(g_send, (int)(me & 0xFF), (size_t)big);
  if (me == 0)
    printf("Host time per message, %ld nodes, %d rounds each (%s)\n%-14s %14s %16s %14s\n", n, rounds,
#ifdef NX_SMPI
           "simulated machine: the simulator's cost",
#else
           "real machine",
#endif
           "pattern", "messages", "host us/message", "host s");
  const long sizes[3] = {8, 4096, big};
  for (int p = 0; p < 4; p++) {
    gsync();
    double t0 = host_seconds();
    for (int r = 0; r < rounds; r++) {
      if (p < 3) ring_round(sizes[p]);
      else gihigh_round();
    }
    gsync();
    double t1 = host_seconds();
    double messages = (p < 3 ? ring_messages() : gihigh_messages()) * rounds;
    if (me == 0) {
      char name[32];
      if (p < 3) snprintf(name, sizeof name, "ring %ld B", sizes[p]);
      else snprintf(name, sizeof name, "gihigh");
      if (messages > 0)
        printf("%-14s %14.0f %16.2f %14.3f\n", name, messages, (t1 - t0) / messages * 1e6, t1 - t0);
      else
        printf("%-14s %14s %16s %14.3f\n", name, "0", "-", t1 - t0);
    }
  }
  long wrong = g_wrong, work;
  gisum(&wrong, 1, &work);
  if (me == 0)
    printf("%s: %ld rounds with a wrong message or maximum\n", wrong ? "nx_hostcost FAILED" : "nx_hostcost", wrong);
  free(g_send);
  free(g_recv);
  return wrong ? 1 : 0;
}
