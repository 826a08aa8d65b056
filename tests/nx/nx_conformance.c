/* nx_conformance.c: the NX calls and their semantics, as a period program would use them.
 *
 * No init call: the first NX call starts MPI, returning from main ends it. Every node runs
 * every check; failures are counted with gisum and node 0 reports. Runs on any node count
 * (1..512); the heavy patterns scale down on large counts so the 512-node SMPI run stays short.
 * Usage: nx_conformance [--big-types-only]
 */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "logical_mesh.h"
#include "nx.h"
#include "nx_sim.h"

static long g_failures = 0;
static long me, nodes;

#define CHECK(cond, ...)                                      \
  do {                                                        \
    if (!(cond)) {                                            \
      printf("node %ld: FAIL %s:%d: ", me, __FILE__, __LINE__); \
      printf(__VA_ARGS__);                                    \
      printf("\n");                                           \
      g_failures++;                                           \
    }                                                         \
  } while (0)

/* Checks that nothing matching typesel -1 is waiting; the syncs keep other nodes' next
 * messages out of the window. */
static void check_nothing_pending(const char* after) {
  gsync();
  CHECK(iprobe(-1) == 0, "after %s: still a message of type %ld from %ld", after, infotype(),
        infonode());
  gsync();
}

static long right(long k) { return (me + k) % nodes; }
static long left(long k) { return (me + nodes - k % nodes) % nodes; }

static void check_identity_and_time(void) {
  CHECK(me >= 0 && me < nodes, "mynode %ld of %ld", me, nodes);
  CHECK(myptype() == 0, "myptype %ld", myptype());
  double t0 = dclock();
  long m0 = mclock();
  gsync();
  double t1 = dclock();
  CHECK(t1 >= t0, "dclock went back: %f then %f", t0, t1);
  CHECK(mclock() >= m0, "mclock went back");
  if (nx_is_simulated()) {
    double before = dclock();
    nx_charge_seconds(0.25);
    double charged = dclock() - before;
    CHECK(charged > 0.2499 && charged < 0.2501, "nx_charge_seconds(0.25) moved dclock by %f",
          charged);
  }
}

static void check_self_send(void) {
  long out[3] = {me, 11, 22}, in[3] = {0, 0, 0};
  csend(101, out, sizeof out, me, 0);
  crecv(101, in, sizeof in);
  CHECK(in[0] == me && in[1] == 11 && in[2] == 22, "self-send got %ld %ld %ld", in[0], in[1],
        in[2]);
  CHECK(infonode() == me && infotype() == 101 && infocount() == sizeof out,
        "self-send info node %ld type %ld count %ld", infonode(), infotype(), infocount());
  /* zero-length message to self */
  csend(102, 0, 0, me, 0);
  crecv(102, 0, 0);
  CHECK(infocount() == 0, "zero-length count %ld", infocount());
}

static void check_broadcast(void) {
  /* node 0 to all; on small jobs every node broadcasts */
  long senders = nodes <= 16 ? nodes : 1;
  for (long s = 0; s < senders; s++) {
    long value = 1000 + s;
    if (me == s) {
      csend(200 + s, &value, sizeof value, -1, 0);
    } else {
      long got = -1;
      crecv(200 + s, &got, sizeof got);
      CHECK(got == 1000 + s && infonode() == s, "broadcast from %ld got %ld from %ld", s, got,
            infonode());
    }
  }
  check_nothing_pending("broadcasts"); /* a broadcast never comes back to its sender */
}

static void check_send_before_receive(long bytes) {
  /* every node sends `bytes` to its right neighbour before any node receives (PP's pattern) */
  char* out = (char*)malloc((size_t)bytes);
  char* in = (char*)malloc((size_t)bytes);
  for (long i = 0; i < bytes; i++)
    out[i] = (char)(me * 31 + i * 7);
  csend(300, out, bytes, right(1), 0);
  crecv(300, in, bytes);
  long from = left(1), bad = 0;
  for (long i = 0; i < bytes; i++)
    bad += in[i] != (char)(from * 31 + i * 7);
  CHECK(bad == 0 && infocount() == bytes, "%ld-byte ring: %ld wrong bytes, count %ld", bytes,
        bad, infocount());
  free(out);
  free(in);
}

static void check_all_to_all_before_receive(long bytes) {
  /* every node sends to every node (itself too) before receiving anything */
  char* out = (char*)malloc((size_t)bytes);
  char* in = (char*)malloc((size_t)bytes);
  memset(out, (int)(me & 0x7f), (size_t)bytes);
  for (long n = 0; n < nodes; n++)
    csend(310, out, bytes, n, 0);
  long seen = 0;
  for (long n = 0; n < nodes; n++) {
    crecv(310, in, bytes);
    long from = infonode();
    seen += from;
    CHECK(in[0] == (char)(from & 0x7f) && in[bytes - 1] == (char)(from & 0x7f),
          "all-to-all content from %ld", from);
  }
  CHECK(seen == nodes * (nodes - 1) / 2, "all-to-all senders sum %ld", seen);
  free(out);
  free(in);
}

static void check_order(void) {
  /* 40 messages of alternating types to the right; typesel -1 takes them in sending order */
  for (long i = 0; i < 40; i++)
    csend(400 + (i % 3), &i, sizeof i, right(1), 0);
  for (long i = 0; i < 40; i++) {
    long got = -1;
    crecv(-1, &got, sizeof got);
    CHECK(got == i && infotype() == 400 + (i % 3), "order: got %ld (type %ld), wanted %ld", got,
          infotype(), i);
  }
  /* by type: take type 402 first, then 400, then 401; order kept within each type */
  for (long i = 0; i < 12; i++)
    csend(400 + (i % 3), &i, sizeof i, right(1), 0);
  for (long t = 0; t < 3; t++) {
    long type = 400 + (t + 2) % 3;
    for (long k = 0; k < 4; k++) {
      long got = -1;
      crecv(type, &got, sizeof got);
      CHECK(got == (type - 400) + 3 * k, "order by type %ld: got %ld", type, got);
    }
  }
}

static void check_force_types(void) {
  long f = FORCE_TYPE + 5, big_force = NX_MAX_TYPE;
  long a = 1, b = 2, c = 3, got = 0;
  csend(f, &a, sizeof a, right(1), 0);         /* force first... */
  csend(big_force, &c, sizeof c, right(1), 0); /* ...the largest type... */
  csend(5, &b, sizeof b, right(1), 0);         /* ...then the ordinary one */
  crecv(-1, &got, sizeof got);
  CHECK(got == 2 && infotype() == 5, "typesel -1 took type %ld (value %ld)", infotype(), got);
  check_nothing_pending("force types"); /* -1 never sees a force type */
  CHECK(iprobe(f) == 1 && infotype() == f, "iprobe(FORCE_TYPE + 5) missed it");
  crecv(f, &got, sizeof got);
  CHECK(got == 1 && infotype() == f && infonode() == left(1), "force type got %ld", got);
  crecv(big_force, &got, sizeof got);
  CHECK(got == 3 && infotype() == big_force, "type %ld got %ld", big_force, got);
}

static void check_big_types(void) {
  /* types around and above any plausible MPI_TAG_UB; run with NX_TAG_LIMIT to force the
   * header path */
  static const long types[] = {0, 32766, 32767, 32768, 65536, 999999999, 1073741823,
                               1073741824, 1999999999};
  const long k = sizeof types / sizeof types[0];
  long buf[64];
  for (long i = 0; i < k; i++) {
    for (long j = 0; j < 64; j++)
      buf[j] = types[i] + j + me;
    csend(types[i], buf, sizeof(long) * (1 + i), right(1), 0);
  }
  for (long i = k - 1; i >= 0; i--) { /* in reverse, by exact type */
    memset(buf, 0, sizeof buf);
    crecv(types[i], buf, sizeof buf);
    CHECK(infotype() == types[i] && infocount() == (long)sizeof(long) * (1 + i) &&
              buf[0] == types[i] + left(1) && buf[i] == types[i] + i + left(1),
          "type %ld: info type %ld count %ld value %ld", types[i], infotype(), infocount(),
          buf[0]);
  }
  /* -1 takes the ordinary ones in order, never the force ones */
  for (long i = 0; i < k; i++)
    csend(types[i], &i, sizeof i, right(1), 0);
  for (long i = 0; i < k; i++) {
    if (types[i] >= NX_FORCE_TYPE_BASE)
      continue;
    long got = -1;
    crecv(-1, &got, sizeof got);
    CHECK(got == i && infotype() == types[i], "big types -1: got %ld type %ld", got, infotype());
  }
  check_nothing_pending("big types");
  for (long i = 0; i < k; i++) {
    if (types[i] < NX_FORCE_TYPE_BASE)
      continue;
    long got = -1;
    crecv(types[i], &got, sizeof got);
    CHECK(got == i, "big force type %ld got %ld", types[i], got);
  }
}

static void check_async(void) {
  long out = me * 10, in = -1;
  long r = irecv(500, &in, sizeof in);
  long s = isend(500, &out, sizeof out, right(1), 0);
  msgwait(s);
  long polls = 0;
  while (!msgdone(r))
    polls++;
  CHECK(in == left(1) * 10 && infonode() == left(1) && infotype() == 500,
        "irecv got %ld from %ld after %ld polls", in, infonode(), polls);
  /* msgcancel of a receive that never matches; the id is free again afterwards */
  long never = irecv(501, &in, sizeof in);
  msgcancel(never);
  errno = 0;
  CHECK(_msgwait(never) == -1 && errno == EQBADMID, "cancelled id still usable");
  /* msgignore: the receive still takes its message, and the id is released by itself */
  long ignored_in = -1;
  long ig = irecv(502, &ignored_in, sizeof ignored_in);
  msgignore(ig);
  csend(502, &out, sizeof out, right(1), 0);
  csend(503, &out, sizeof out, right(1), 0);
  crecv(503, &in, sizeof in); /* 502 was sent before 503 by the same node */
  CHECK(ignored_in == left(1) * 10, "msgignore'd receive got %ld", ignored_in);
  /* irecvx with nodesel and info[] */
  long info[8] = {-9, -9, -9, -9};
  long rx = irecvx(504, &in, sizeof in, left(1), -1, info);
  csend(504, &out, sizeof out, right(1), 0);
  msgwait(rx);
  CHECK(info[0] == 504 && info[1] == sizeof in && info[2] == left(1) && info[3] == 0,
        "irecvx info %ld %ld %ld %ld", info[0], info[1], info[2], info[3]);
  /* many outstanding receives completed out of order */
  enum { K = 64 };
  long ids[K], vals[K];
  for (long i = 0; i < K; i++)
    ids[i] = irecv(600 + i, &vals[i], sizeof vals[i]);
  for (long i = K - 1; i >= 0; i--) {
    long v = i * 3;
    csend(600 + i, &v, sizeof v, right(1), 0);
  }
  for (long i = 0; i < K; i++) {
    msgwait(ids[i]);
    CHECK(vals[i] == i * 3, "irecv %ld got %ld", i, vals[i]);
  }
  gsync();
}

static void check_crecvx_msginfo(void) {
  if (nodes < 2)
    return;
  /* every node sends type 700 to node 0; node 0 takes them by nodesel, highest first */
  long v = me + 100;
  if (me != 0)
    csend(700, &v, sizeof v, 0, 0);
  if (me == 0) {
    for (long n = nodes - 1; n >= 1; n--) {
      long info[8] = {0};
      long got = -1;
      crecvx(700, &got, sizeof got, n, -1, info);
      CHECK(got == n + 100 && info[0] == 700 && info[1] == sizeof got && info[2] == n &&
                info[3] == 0,
            "crecvx(node %ld) got %ld info %ld %ld %ld %ld", n, got, info[0], info[1], info[2],
            info[3]);
      CHECK(msginfo[0] == 700 && msginfo[1] == sizeof got && msginfo[2] == n && msginfo[3] == 0,
            "msginfo after crecvx: %ld %ld %ld %ld", msginfo[0], msginfo[1], msginfo[2],
            msginfo[3]);
    }
  }
  /* cprobe then crecv: the probe reports the message without taking it */
  long w = me;
  csend(701, &w, sizeof w, right(1), 0);
  cprobe(701);
  CHECK(infotype() == 701 && infonode() == left(1) && infocount() == sizeof w,
        "cprobe info %ld %ld %ld", infotype(), infonode(), infocount());
  long got = -1;
  crecv(701, &got, sizeof got);
  CHECK(got == left(1), "after cprobe got %ld", got);
}

/* hrecv: node 0 serves requests from a handler while it waits in msgwait for "all done" */
static long g_served = 0;
static long g_request;
static void serve_request(long type, long count, long node, long ptype) {
  (void)ptype;
  long reply = g_request * 2;
  if (type != 800 || count != sizeof g_request)
    g_failures++;
  csend(801, &reply, sizeof reply, node, 0);
  g_served++;
  if (g_served < nodes - 1)
    hrecv(800, &g_request, sizeof g_request, serve_request);
}

static void check_handlers(void) {
  if (nodes < 2)
    return;
  if (me == 0) {
    long done_count = 0;
    hrecv(800, &g_request, sizeof g_request, serve_request);
    long all_done = irecv(802, &done_count, sizeof done_count);
    msgwait(all_done); /* the handler runs inside this wait */
    CHECK(g_served == nodes - 1, "handler served %ld of %ld", g_served, nodes - 1);
  } else {
    long req = me, reply = -1;
    csend(800, &req, sizeof req, 0, 0);
    crecv(801, &reply, sizeof reply);
    CHECK(reply == me * 2, "handler reply %ld", reply);
    long one = 1;
    if (me == 1) {
      /* node 1 tells node 0 once every requester has its reply */
      for (long n = 2; n < nodes; n++) {
        long ack;
        crecv(803, &ack, sizeof ack);
      }
      csend(802, &one, sizeof one, 0, 0);
    } else {
      csend(803, &one, sizeof one, 1, 0);
    }
  }
  gsync();
  /* masktrap: a masked handler does not run in flick, and runs once unmasked */
  static long masked_buf;
  long previous = masktrap(1);
  CHECK(previous == 0, "masktrap previous %ld", previous);
  long value = 5;
  csend(810, &value, sizeof value, me, 0); /* the message is already there... */
  {
    extern void nx_conf_count_hit(long, long, long, long);
    hrecv(810, &masked_buf, sizeof masked_buf, nx_conf_count_hit);
  }
  flick();
  extern long nx_conf_hits;
  CHECK(nx_conf_hits == 0, "masked handler ran");
  masktrap(0); /* ...and the handler runs from here on, once its message is in */
  for (long spins = 0; nx_conf_hits == 0 && spins < 1000000; spins++)
    flick();
  CHECK(nx_conf_hits == 1 && masked_buf == 5, "unmasked handler hits %ld value %ld",
        nx_conf_hits, masked_buf);
}
long nx_conf_hits = 0;
void nx_conf_count_hit(long type, long count, long node, long ptype) {
  (void)count;
  (void)ptype;
  if (type == 810 && node == me)
    nx_conf_hits++;
}

static void check_underscore_forms(void) {
  long small = 0, big[4] = {1, 2, 3, 4};
  errno = 0;
  CHECK(_csend(1, big, sizeof big, nodes, 0) == -1 && errno == EQBADNODE, "_csend bad node");
  errno = 0;
  CHECK(_csend(-5, big, sizeof big, 0, 0) == -1 && errno == EQBADTYPE, "_csend bad type");
  errno = 0;
  CHECK(_csend(1, big, -1, 0, 0) == -1 && errno == EQBADCOUNT, "_csend bad count");
  errno = 0;
  CHECK(_crecv(-7, big, sizeof big) == -1 && errno == EQBADTYPE, "_crecv bad typesel");
  errno = 0;
  CHECK(_msgwait(123456) == -1 && errno == EQBADMID, "_msgwait bad id");
  errno = 0;
  CHECK(_msgdone(-3) == -1 && errno == EQBADMID, "_msgdone bad id");
  errno = 0;
  CHECK(_isend(1, big, sizeof big, -2, 0) == -1 && errno == EQBADNODE, "_isend bad node");
  /* too long for the buffer: -1 and EQMSGLONG. Under MPI the message stays for a larger
   * receive; under SMPI the failing receive consumes it (docs/NX.md), so it is sent again. */
  int simulated = nx_is_simulated();
  long info[8];
  long again[4] = {0};
  csend(900, big, sizeof big, me, 0);
  errno = 0;
  CHECK(_crecv(900, &small, sizeof small) == -1 && errno == EQMSGLONG, "_crecv EQMSGLONG");
  if (simulated)
    csend(900, big, sizeof big, me, 0);
  errno = 0;
  CHECK(_crecvx(900, &small, sizeof small, me, -1, info) == -1 && errno == EQMSGLONG,
        "_crecvx EQMSGLONG");
  if (!simulated)
    CHECK(_crecv(900, again, sizeof again) == (long)sizeof again && again[3] == 4,
          "message lost after EQMSGLONG");
  /* the same for a posted _irecv that a long message matches later */
  long r = _irecv(901, &small, sizeof small);
  CHECK(r >= 0, "_irecv returned %ld", r);
  csend(901, big, sizeof big, me, 0);
  errno = 0;
  CHECK(_msgwait(r) == -1 && errno == EQMSGLONG, "_irecv/_msgwait EQMSGLONG");
  if (!simulated)
    CHECK(_crecv(901, again, sizeof again) == (long)sizeof again, "message lost after _irecv");
  /* running out of ids: _irecv returns -1 with EQNOMID; all ids come back afterwards.
   * (One node only under SMPI, whose receive cancellation is costly in host time.) */
  static long ids[NX_MAX_MSGIDS + 1];
  long taken = 0;
  errno = 0;
  for (; (!simulated || me == 0) && taken <= NX_MAX_MSGIDS; taken++) {
    ids[taken] = _irecv(902, &small, sizeof small);
    if (ids[taken] < 0)
      break;
  }
  if (!simulated || me == 0)
    CHECK(taken == NX_MAX_MSGIDS && errno == EQNOMID, "ids: took %ld, errno %d", taken, errno);
  for (long i = 0; i < taken; i++)
    msgcancel(ids[i]);
  long fresh = _irecv(902, &small, sizeof small);
  CHECK(fresh >= 0, "no id after cancelling all");
  msgcancel(fresh);
  CHECK(_gsync() == 0, "_gsync");
}

static void check_reductions(void) {
  enum { N = 5 };
  long lx[N + 1], lw[N + 1];
  float fx[N + 1], fw[N + 1];
  double dx[N + 1], dw[N + 1];
  const long canary = 0x5a5a5a5aL;
#define RESET()                          \
  for (long i = 0; i <= N; i++) {        \
    lx[i] = me + i + 1;                  \
    fx[i] = (float)(me + i + 1);         \
    dx[i] = (double)(me + i + 1);        \
    lw[i] = canary;                      \
    fw[i] = (float)canary;               \
    dw[i] = (double)canary;              \
  }                                      \
  lx[N] = canary;                        \
  fx[N] = (float)canary;                 \
  dx[N] = (double)canary
  long sum0 = nodes * (nodes - 1) / 2;
  RESET();
  gisum(lx, N, lw);
  gssum(fx, N, fw);
  gdsum(dx, N, dw);
  for (long i = 0; i < N; i++) {
    long want = sum0 + nodes * (i + 1);
    CHECK(lx[i] == want && fx[i] == (float)want && dx[i] == (double)want, "sum[%ld]: %ld %f %f",
          i, lx[i], fx[i], dx[i]);
  }
  CHECK(lx[N] == canary && lw[N] == canary && fw[N] == (float)canary && dw[N] == (double)canary,
        "a reduction wrote past n");
  RESET();
  gihigh(lx, N, lw);
  gshigh(fx, N, fw);
  gdhigh(dx, N, dw);
  CHECK(lx[0] == nodes && fx[1] == nodes + 1 && dx[2] == nodes + 2, "high %ld %f %f", lx[0],
        fx[1], dx[2]);
  RESET();
  gilow(lx, N, lw);
  gslow(fx, N, fw);
  gdlow(dx, N, dw);
  CHECK(lx[0] == 1 && fx[1] == 2 && dx[2] == 3, "low %ld %f %f", lx[0], fx[1], dx[2]);
  /* products of small factors: node k contributes 1 except nodes 0 and 1 (2 and 3) */
  long lp[2] = {me == 0 ? 2 : 1, me == 1 ? 3 : 1}, lpw[2];
  float fp[1] = {me < 3 ? 2.0f : 1.0f}, fpw[1];
  double dp[1] = {me < 4 ? 0.5 : 1.0}, dpw[1];
  giprod(lp, 2, lpw);
  gsprod(fp, 1, fpw);
  gdprod(dp, 1, dpw);
  long nf = nodes < 3 ? nodes : 3, nd = nodes < 4 ? nodes : 4;
  CHECK(lp[0] == 2 && lp[1] == (nodes > 1 ? 3 : 1), "giprod %ld %ld", lp[0], lp[1]);
  CHECK(fp[0] == (float)(1L << nf), "gsprod %f", fp[0]);
  CHECK(dp[0] == 1.0 / (double)(1L << nd), "gdprod %f", dp[0]);
  long bits[2] = {1L << (me % 60), ~(1L << (me % 60))}, bw[2];
  gior(bits, 1, bw);
  giand(bits + 1, 1, bw);
  long want_or = 0;
  for (long n = 0; n < nodes; n++)
    want_or |= 1L << (n % 60);
  CHECK(bits[0] == want_or && bits[1] == ~want_or, "gior %lx giand %lx", bits[0], bits[1]);
  /* gcolx: node k contributes k % 3 + 1 bytes of value k */
  long* lens = (long*)malloc(sizeof(long) * (size_t)nodes);
  long total = 0;
  for (long n = 0; n < nodes; n++)
    total += lens[n] = n % 3 + 1;
  char mine[3];
  memset(mine, (int)(me & 0x7f), sizeof mine);
  char* all = (char*)malloc((size_t)total + 1);
  all[total] = 'Z';
  gcolx(mine, lens, all);
  long at = 0, bad = 0;
  for (long n = 0; n < nodes; n++)
    for (long j = 0; j < lens[n]; j++)
      bad += all[at++] != (char)(n & 0x7f);
  CHECK(bad == 0 && all[total] == 'Z', "gcolx: %ld wrong bytes", bad);
  free(lens);
  free(all);
}

static void check_mesh(void) {
  struct LogicalMesh m = mesh_default_shape(nodes);
  CHECK(m.rows * m.columns == nodes && m.rows <= m.columns, "default shape %ldx%ld", m.rows,
        m.columns);
  if (nodes == 512)
    CHECK(m.rows == 16 && m.columns == 32, "512 nodes: %ldx%ld", m.rows, m.columns);
  long r = mesh_row(&m, me), c = mesh_column(&m, me);
  CHECK(mesh_node_at(&m, r, c) == me, "node_at(row, column)");
  /* the y sub-ring: pass my id around my column and see it come back */
  long token = me, got = -1;
  for (long step = 0; step < m.rows; step++) {
    csend(1000, &token, sizeof token, mesh_y_next(&m, me), 0);
    crecv(1000, &got, sizeof got);
    CHECK(infonode() == mesh_y_prev(&m, me) && mesh_column(&m, infonode()) == c,
          "y ring from %ld", infonode());
    token = got;
  }
  CHECK(token == me, "y ring came back with %ld", token);
  for (long step = 0; step < m.columns; step++) {
    csend(1001, &token, sizeof token, mesh_x_next(&m, me), 0);
    crecv(1001, &got, sizeof got);
    CHECK(infonode() == mesh_x_prev(&m, me) && mesh_row(&m, infonode()) == r, "x ring from %ld",
          infonode());
    token = got;
  }
  CHECK(token == me, "x ring came back with %ld", token);
}

/* NX_CONF_TRACE=1: node 0 prints when each check starts (host seconds), to find slow ones */
static void trace(const char* what) {
  static const char* enabled = 0;
  static int looked = 0;
  if (!looked) {
    enabled = getenv("NX_CONF_TRACE");
    looked = 1;
  }
  if (enabled && (me == 0 || enabled[0] == 'a')) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    printf("nx_conformance: node %ld: %s at dclock %.6f, host clock %.3f\n", me, what, dclock(),
           ts.tv_sec + ts.tv_nsec * 1e-9);
    fflush(stdout);
  }
}
/* NX_CONF_SKIP=word,word: leave out the checks whose names contain a word (to find slow ones) */
static int skipped(const char* what) {
  const char* skip = getenv("NX_CONF_SKIP");
  char name[64], word[64];
  size_t n = strcspn(what, "(");
  if (!skip || n >= sizeof name)
    return 0;
  memcpy(name, what, n);
  name[n] = 0;
  while (*skip) {
    size_t w = strcspn(skip, ",");
    if (w > 0 && w < sizeof word) {
      memcpy(word, skip, w);
      word[w] = 0;
      if (strstr(name, word))
        return 1;
    }
    skip += w + (skip[w] == ',');
  }
  return 0;
}
#define RUN(check) (skipped(#check) ? (void)0 : (trace(#check), check))

int main(int argc, char** argv) {
  me = mynode(); /* no init: this starts MPI */
  nodes = numnodes();
  int big_only = argc > 1 && strcmp(argv[1], "--big-types-only") == 0;
  if (!big_only) {
    RUN(check_identity_and_time());
    RUN(check_self_send());
    RUN(check_broadcast());
    RUN(check_send_before_receive(nodes <= 16 ? 4L << 20 : 1L << 20));
    RUN(check_all_to_all_before_receive(nodes <= 8 ? 1L << 20 : 1024));
    RUN(check_order());
    RUN(check_force_types());
  }
  RUN(check_big_types());
  if (!big_only) {
    RUN(check_async());
    RUN(check_crecvx_msginfo());
    RUN(check_handlers());
    RUN(check_underscore_forms());
    RUN(check_reductions());
    RUN(check_mesh());
  }
  long failures[1] = {g_failures}, work[1];
  gisum(failures, 1, work);
  if (me == 0)
    printf("nx_conformance: %ld nodes, %s, %ld failures\n", nodes,
           nx_is_simulated() ? "SMPI" : "MPI", failures[0]);
  return failures[0] != 0;
}
