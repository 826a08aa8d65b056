/* nx_fault.h: shim-level fault injection for the hardening tests (NX_FAULT, docs/NX.md).
 *
 * NX_FAULT is read once when NX starts. Unset, every hook is one predictable branch on
 * nx_fault.armed. Set, one node misbehaves once, at a chosen send or blocking wait:
 *   kill:NODE:TYPES[:K]      NODE raises SIGKILL just before its K-th send of a type in TYPES
 *   truncate:NODE:TYPES[:K]  that send goes out 4 bytes shorter (when it has 4 or more)
 *   stray:NODE:TYPES[:K]     before that send, NODE sends a copy with type + 1 to the same node
 *   kill-in-wait:NODE[:K]    NODE raises SIGKILL inside its K-th blocking wait
 * TYPES is LO-HI or one type; K defaults to 1. Sends are csend and isend (and their underscore
 * forms); blocking waits are crecv, crecvx, msgwait, gsync and the global operations.
 * The functions live in this header, so every build of the shim (CMake's and Makefile.legacy's)
 * gets them without a new source file; they use only what nx_internal.h and nx_engine.h declare
 * (the state, struct NxFault, is declared in nx_internal.h and defined with the rest of the
 * shim's state in nx_core.cpp), so nothing here depends on nx_core.cpp itself. */
#ifndef NX_SHIM_NX_FAULT_H
#define NX_SHIM_NX_FAULT_H

#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nx_engine.h"   /* nx_do_csend */
#include "nx_internal.h" /* nx_fatal, nx_me, nx_nodes, nx_fault */

enum { NX_FAULT_KILL = 1, NX_FAULT_TRUNCATE, NX_FAULT_STRAY, NX_FAULT_KILL_IN_WAIT };

static const char* const nx_fault_usage =
    "expected kill:NODE:LO-HI[:K], truncate:NODE:LO-HI[:K], stray:NODE:LO-HI[:K] or "
    "kill-in-wait:NODE[:K]";

/* Reads a decimal long at *p; 0 when there is none. */
static inline int nx_fault_read_long(const char** p, long* v) {
  char* end = 0;
  if (**p < '0' || **p > '9')
    return 0;
  *v = strtol(*p, &end, 10);
  *p = end;
  return 1;
}

/* Parses NX_FAULT (at start); a malformed value ends the job naming the problem. */
static inline void nx_fault_setup(void) {
  const char* spec = getenv("NX_FAULT");
  if (!spec || !*spec)
    return;
  snprintf(nx_fault.spec, sizeof nx_fault.spec, "%s", spec);
  nx_fault.k = 1;
  const char* p = spec;
  static const struct { const char* name; int mode; } modes[] = {
      {"kill-in-wait:", NX_FAULT_KILL_IN_WAIT}, {"kill:", NX_FAULT_KILL},
      {"truncate:", NX_FAULT_TRUNCATE}, {"stray:", NX_FAULT_STRAY}};
  for (size_t i = 0; i < sizeof modes / sizeof modes[0] && !nx_fault.mode; i++)
    if (strncmp(p, modes[i].name, strlen(modes[i].name)) == 0) {
      nx_fault.mode = modes[i].mode;
      p += strlen(modes[i].name);
    }
  if (!nx_fault.mode)
    nx_fatal("NX_FAULT='%s': unknown mode; %s", nx_fault.spec, nx_fault_usage);
  long node = -1;
  const char* bad = 0;
  if (!nx_fault_read_long(&p, &node) || node >= nx_nodes)
    bad = "NODE must be a node of this job";
  if (!bad && nx_fault.mode != NX_FAULT_KILL_IN_WAIT) {
    if (*p++ != ':' || !nx_fault_read_long(&p, &nx_fault.type_lo))
      bad = "missing the message type range LO-HI";
    nx_fault.type_hi = nx_fault.type_lo;
    if (!bad && *p == '-') {
      p++;
      if (!nx_fault_read_long(&p, &nx_fault.type_hi) || nx_fault.type_hi < nx_fault.type_lo)
        bad = "bad type range (LO-HI with LO <= HI)";
    }
  }
  if (!bad && *p == ':') {
    p++;
    if (!nx_fault_read_long(&p, &nx_fault.k) || nx_fault.k < 1)
      bad = "K must be 1 or more";
  }
  if (!bad && *p)
    bad = "unexpected text after the last field";
  if (bad)
    nx_fatal("NX_FAULT='%s': %s (this job has nodes 0..%ld); %s", nx_fault.spec, bad,
             nx_nodes - 1, nx_fault_usage);
  nx_fault.armed = node == nx_me;
}

static inline void nx_fault_fired(const char* what) {
  nx_fault.armed = 0;
  fprintf(stderr, "nx: NX_FAULT fired: node %ld %s (NX_FAULT=%s)\n", nx_me, what, nx_fault.spec);
  fflush(stderr);
  fflush(stdout);
}

/* Before a send: may kill the node, shorten *count, or send the stray copy. */
static inline void nx_fault_send(long type, const void* buf, long* count, long node) {
  if (nx_fault.mode == NX_FAULT_KILL_IN_WAIT || type < nx_fault.type_lo ||
      type > nx_fault.type_hi || ++nx_fault.seen < nx_fault.k)
    return;
  char what[160];
  if (nx_fault.mode == NX_FAULT_KILL) {
    snprintf(what, sizeof what, "kills itself before send %ld of type %ld (%ld bytes to node %ld)",
             nx_fault.k, type, *count, node);
    nx_fault_fired(what);
    raise(SIGKILL);
  } else if (nx_fault.mode == NX_FAULT_TRUNCATE) {
    if (*count < 4) {
      nx_fault.seen--; /* too short to truncate: wait for the next one */
      return;
    }
    snprintf(what, sizeof what, "truncates send %ld of type %ld to node %ld: %ld bytes, not %ld",
             nx_fault.k, type, node, *count - 4, *count);
    nx_fault_fired(what);
    *count -= 4;
  } else if (nx_fault.mode == NX_FAULT_STRAY) {
    snprintf(what, sizeof what,
             "sends a stray copy of type %ld (%ld bytes to node %ld) before send %ld of type %ld",
             type + 1, *count, node, nx_fault.k, type);
    nx_fault_fired(what);
    nx_do_csend(type + 1, buf, *count, node, 1);
  }
}

/* When a blocking wait begins; name is the NX call. */
static inline void nx_fault_wait(const char* name) {
  if (nx_fault.mode != NX_FAULT_KILL_IN_WAIT || ++nx_fault.seen < nx_fault.k)
    return;
  char what[160];
  snprintf(what, sizeof what, "kills itself in blocking wait %ld (%s)", nx_fault.k, name);
  nx_fault_fired(what);
  raise(SIGKILL);
}

#define NX_FAULT_SEND(type, buf, count, node)        \
  do {                                               \
    if (__builtin_expect(nx_fault.armed, 0))         \
      nx_fault_send((type), (buf), &(count), (node)); \
  } while (0)

#define NX_FAULT_WAIT(name)                  \
  do {                                       \
    if (__builtin_expect(nx_fault.armed, 0)) \
      nx_fault_wait(name);                   \
  } while (0)

#endif
