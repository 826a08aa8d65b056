/* nx_stall.c: jobs that must not hang: what the shim does when nodes disagree or stop.
 *   collectives one|subset   servers (node n-1, or every odd node) post hrecv handlers that count
 *                            messages; every other node sends to each server between the
 *                            collectives, and every node calls each NX collective (gsync, the 15
 *                            global operations, gcolx) with a handler posted: the results must be
 *                            right and every message counted
 *   deadlock                 nodes 0 and 1 wait in crecvx for each other, the others in gsync
 *   early_gsync              node 1 returns from main with 0 while the others wait in gsync
 *   early_crecv              node 1 returns while node 0 waits in crecvx for a message from it
 *                            and the others in crecvx for one from node 0 (so only node 0 can
 *                            tell that its wait cannot complete)
 *   stop                     node 1 stops itself (SIGSTOP) while node 0 waits in crecvx for it
 *                            and the others in gsync
 *   livelock                 node 1 sleeps in a loop, never calling NX, while the others wait
 *                            in gsync
 *   stall SECONDS            node 1 sleeps SECONDS, then sends node 0 its message and joins
 *                            gsync: the waiting nodes report the CPU they used meanwhile
 */
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/time.h>
#include <time.h>
#include <unistd.h>

#include "nx.h"

static long me, n;
static long g_failures = 0;
static long g_counted = 0;
static long g_request;

static void count_request(long type, long count, long node, long ptype) {
  (void)node;
  (void)ptype;
  if (type != 900 || count != sizeof g_request)
    g_failures++;
  g_counted++;
  hrecv(900, &g_request, sizeof g_request, count_request); /* one-shot: post the next */
}

static int is_server(long node, int subset) {
  return subset ? node % 2 == 1 : node == n - 1;
}

/* every client sends each server one request */
static long send_requests(int subset) {
  long servers = 0;
  for (long s = 0; s < n; s++) {
    if (!is_server(s, subset))
      continue;
    servers++;
    if (!is_server(me, subset)) {
      long v = me;
      csend(900, &v, sizeof v, s, 0);
    }
  }
  return servers;
}

#define EXPECT(cond, what)                                                   \
  do {                                                                       \
    if (!(cond)) {                                                           \
      printf("node %ld: FAIL %s\n", me, what);                               \
      g_failures++;                                                          \
    }                                                                        \
  } while (0)

static int collectives(int subset) {
  long clients = 0, rounds = 0;
  for (long s = 0; s < n; s++)
    clients += !is_server(s, subset);
  if (is_server(me, subset))
    hrecv(900, &g_request, sizeof g_request, count_request);
  long li[2], lw[2];
  float fs[2], fw[2];
  double ds[2], dw[2];
  long servers = 0;
#define ROUND(call)         \
  servers = send_requests(subset); \
  rounds++;                 \
  call
  ROUND(gsync());
  ROUND(li[0] = me; li[1] = 1; gisum(li, 2, lw));
  EXPECT(li[0] == n * (n - 1) / 2 && li[1] == n, "gisum");
  ROUND(fs[0] = 1.0f; fs[1] = (float)me; gssum(fs, 2, fw));
  EXPECT(fs[0] == (float)n, "gssum");
  ROUND(ds[0] = 0.5; ds[1] = (double)me; gdsum(ds, 2, dw));
  EXPECT(ds[0] == 0.5 * n && ds[1] == n * (n - 1) / 2.0, "gdsum");
  ROUND(li[0] = 2; li[1] = me == 0 ? 3 : 1; giprod(li, 2, lw));
  EXPECT(li[0] == 1L << n && li[1] == 3, "giprod");
  ROUND(fs[0] = 2.0f; fs[1] = 1.0f; gsprod(fs, 2, fw));
  EXPECT(fs[0] == (float)(1L << n) && fs[1] == 1.0f, "gsprod");
  ROUND(ds[0] = 2.0; ds[1] = 1.0; gdprod(ds, 2, dw));
  EXPECT(ds[0] == (double)(1L << n), "gdprod");
  ROUND(li[0] = me; li[1] = -me; gihigh(li, 2, lw));
  EXPECT(li[0] == n - 1 && li[1] == 0, "gihigh");
  ROUND(fs[0] = (float)me; gshigh(fs, 1, fw));
  EXPECT(fs[0] == (float)(n - 1), "gshigh");
  ROUND(ds[0] = (double)me; gdhigh(ds, 1, dw));
  EXPECT(ds[0] == (double)(n - 1), "gdhigh");
  ROUND(li[0] = me; li[1] = -me; gilow(li, 2, lw));
  EXPECT(li[0] == 0 && li[1] == -(n - 1), "gilow");
  ROUND(fs[0] = (float)me; gslow(fs, 1, fw));
  EXPECT(fs[0] == 0.0f, "gslow");
  ROUND(ds[0] = (double)me; gdlow(ds, 1, dw));
  EXPECT(ds[0] == 0.0, "gdlow");
  ROUND(li[0] = 1L << me; gior(li, 1, lw));
  EXPECT(li[0] == (1L << n) - 1, "gior");
  ROUND(li[0] = ~(1L << me); giand(li, 1, lw));
  EXPECT(li[0] == ~((1L << n) - 1), "giand");
  {
    long* lens = (long*)malloc(sizeof(long) * (size_t)n);
    long* all = (long*)malloc(sizeof(long) * (size_t)n);
    for (long i = 0; i < n; i++)
      lens[i] = sizeof(long);
    long mine = 1000 + me;
    ROUND(gcolx(&mine, lens, all));
    for (long i = 0; i < n; i++)
      EXPECT(all[i] == 1000 + i, "gcolx");
    free(lens);
    free(all);
  }
  /* every request was sent before the last collective; a server's handler takes the rest now */
  if (is_server(me, subset))
    for (long spins = 0; g_counted < clients * rounds && spins < 100000000; spins++)
      flick();
  long expected = is_server(me, subset) ? clients * rounds : 0;
  if (g_counted != expected) {
    printf("node %ld: FAIL handler counted %ld of %ld\n", me, g_counted, expected);
    g_failures++;
  }
  long sum[2] = {g_failures, g_counted}, work[2];
  gisum(sum, 2, work);
  if (me == 0)
    printf("nx_stall collectives: %ld nodes, handlers on %ld, %ld collectives, %ld requests "
           "counted, %ld failures\n",
           n, servers, rounds, sum[1], sum[0]);
  return sum[0] != 0;
}

static double cpu_seconds(void) {
  struct rusage ru;
  getrusage(RUSAGE_SELF, &ru);
  return ru.ru_utime.tv_sec + ru.ru_stime.tv_sec + 1e-6 * (ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
}
static double wall_seconds(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

int main(int argc, char** argv) {
  const char* what = argc > 1 ? argv[1] : "";
  me = mynode();
  n = numnodes();
  long v = 0;
  if (strcmp(what, "collectives") == 0)
    return collectives(argc > 2 && strcmp(argv[2], "subset") == 0);
  if (strcmp(what, "deadlock") == 0) {
    if (me < 2)
      crecvx(5, &v, sizeof v, 1 - me, -1, 0);
    else
      gsync();
  } else if (strcmp(what, "early_gsync") == 0) {
    if (me == 1)
      return 0;
    gsync();
  } else if (strcmp(what, "early_crecv") == 0) {
    if (me == 1)
      return 0;
    if (me == 0)
      crecvx(5, &v, sizeof v, 1, -1, 0);
    else
      crecvx(6, &v, sizeof v, 0, -1, 0);
  } else if (strcmp(what, "stop") == 0 || strcmp(what, "livelock") == 0) {
    if (me == 1) {
      if (what[0] == 's')
        raise(SIGSTOP);
      for (;;)
        usleep(10000);
    }
    if (me == 0 && what[0] == 's')
      crecvx(5, &v, sizeof v, 1, -1, 0);
    else
      gsync();
  } else if (strcmp(what, "stall") == 0) {
    double seconds = argc > 2 ? atof(argv[2]) : 3.0;
    gsync();
    if (me == 1) {
      usleep((useconds_t)(seconds * 1e6));
      csend(5, &v, sizeof v, 0, 0);
      gsync();
      return 0;
    }
    double c0 = cpu_seconds(), w0 = wall_seconds();
    if (me == 0)
      crecvx(5, &v, sizeof v, 1, -1, 0);
    else
      gsync();
    double c1 = cpu_seconds(), w1 = wall_seconds();
    double share = (c1 - c0) / (w1 - w0);
    /* the waits of the stall, not the start: the bound is generous (a core each would be 100%) */
    printf("nx_stall stall: node %ld waited %.2f s in %s using %.0f%% of a core: %s\n", me,
           w1 - w0, me == 0 ? "crecvx" : "gsync", 100 * share, share < 0.2 ? "low" : "HIGH");
    if (me == 0)
      gsync();
    return share >= 0.2;
  } else {
    fprintf(stderr, "nx_stall: unknown case '%s'\n", what);
    return 2;
  }
  printf("nx_stall %s: node %ld got to the end (it should not have)\n", what, me);
  return 0;
}
