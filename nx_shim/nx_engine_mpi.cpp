/* nx_engine_mpi.cpp: the NX messaging engine on a real MPI: matching, message ids, handlers.
 *
 * The shim does its own matching: every wait probes MPI for any incoming message on the shim's
 * communicator, hands it to the earliest posted receive that wants it, or keeps it in an
 * unexpected queue. That gives NX's semantics that MPI tags alone cannot: typesel -1 that
 * skips force types, no deadlock when every node sends before any receives (a waiting node
 * always drains what arrives, so every rendezvous completes), handlers that run while a node
 * waits, and EQMSGLONG detected from the probed length before any byte lands.
 *
 * Waits poll (Improbe/Mrecv), which a real machine's cores can afford; the simulated Delta
 * uses nx_engine_smpi.cpp instead.
 */
#include <errno.h>
#include <limits.h>
#include <sched.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "nx_engine.h"

static int g_finishing = 0;
static long g_tag_limit = 0; /* types below travel as the MPI tag; tag g_tag_limit marks a header */

/* ---- the end of the job (docs/NX.md, "Start and end") ----
 * A node that ends with status 0 announces it to every other node on g_ctl_comm, the shim's own
 * communicator (so nothing of the shim's can match a user's collective or message), then keeps
 * taking what others send it until every node has announced its end and every message sent to
 * it has been taken; then MPI_Finalize. Each announcement carries how many collectives the node
 * took part in and how many NX messages it sent to that node, so a node still waiting can tell
 * when a wait can no longer complete: a collective that an ended node never joined, a receive
 * from an ended node all of whose messages have been taken (or from any node, when every other
 * node has ended so). It then ends the job naming both (wait_hopeless). */
static MPI_Comm g_ctl_comm = MPI_COMM_NULL;
enum { CTL_ENDED = 1 };
struct PeerEnd {
  int ended;
  long collectives; /* collectives it took part in */
  long sent_to_me;  /* NX messages it sent to this node */
};
static PeerEnd* g_peer_end = 0;
static long g_peers_ended = 0;
static long* g_sent_to = 0;     /* NX messages this node sent to each node */
static long* g_taken_from = 0;  /* NX messages this node took from MPI, by sender */
static long g_collectives = 0;  /* collectives this node has entered */
static const char* g_collective_name = "";

/* ---- waiting (docs/NX.md, "Waiting") ----
 * A wait polls. With a core for every node of this host that is the lowest latency. With more
 * nodes than cores, a node that waits must give its core to the node it waits for: it yields
 * at every poll in vain from the NX_SPIN_POLLS-th on (idle_yield). That is the first: a poll
 * costs a few microseconds (Open MPI's locks and progress), and Linux's sched_yield hands the
 * core over only once the waiter has had its fair share, so 64 polls before the first yield let
 * a waiter sharing its core with the node it waited for keep that core for hundreds of
 * microseconds at each step of a collective (direct send on 4 ranks over 2 cores, docs/NX.md).
 * Open MPI would yield at every empty poll anywhere (mpi_yield_when_idle, its default when oversubscribed), also in DPFS's
 * msgdone polls between triangles, where the node has work of its own: nx_start turns that off
 * unless the user set it (nx_core.cpp). NX_WAIT=spin or yield overrides the choice.
 * Every NX_SLOW_POLLS polls in vain (a few hundred microseconds) a wait looks further: whether a
 * node it waits for has ended (below, "the end of the job"), whether NX_TIMEOUT has passed
 * with no message arriving, and, once it has found nothing for NX_BACKOFF_AFTER seconds, it
 * sleeps between polls, from NX_SLEEP_FIRST_NS doubling to NX_SLEEP_MAX_NS, so a stalled job
 * does not burn its cores. A message arriving puts the wait back to polling at full speed. */
#define NX_SPIN_POLLS 1
#define NX_SLOW_POLLS 1024 /* a power of two */
#define NX_BACKOFF_AFTER 0.1
#define NX_SLEEP_FIRST_NS 20000L
#define NX_SLEEP_MAX_NS 1000000L
static int g_idle_yield = 0;
static double g_timeout = 0; /* NX_TIMEOUT seconds, 0: off */

static void idle_setup(void) {
  /* collective, whatever NX_WAIT says on this node */
  MPI_Comm local;
  int here = 1;
  MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &local);
  MPI_Comm_size(local, &here);
  MPI_Comm_free(&local);
  g_idle_yield = nx_wait_mode(here) == NX_WAIT_YIELD;
  g_timeout = nx_timeout_seconds();
}

/* What a wait waits for, for the messages that name it. */
enum { WAIT_RECV = 0, WAIT_SEND, WAIT_COLLECTIVE, WAIT_END };
struct Wait {
  const char* call;
  int kind;
  long typesel, nodesel; /* WAIT_RECV (and probes) */
  long type, node, bytes; /* WAIT_SEND */
  long collective;        /* WAIT_COLLECTIVE: this node's collective number */
  long vain;              /* polls in vain since the last message */
  double since;           /* when the wait last saw a message (0: not looked yet) */
  long sleep_ns;          /* 0 while polling at full speed */
};

/* field by field, not memset: csend sets one up for every message */
static void wait_init(Wait* w, const char* call, int kind) {
  w->call = call;
  w->kind = kind;
  w->typesel = w->nodesel = -1;
  w->type = w->node = w->bytes = w->collective = 0;
  w->vain = 0;
  w->since = 0;
  w->sleep_ns = 0;
}

static void recv_wait(Wait* w, const char* call, long typesel, long nodesel) {
  wait_init(w, call, WAIT_RECV);
  w->typesel = typesel;
  w->nodesel = nodesel;
}

static void send_wait(Wait* w, const char* call, long type, long node, long bytes) {
  wait_init(w, call, WAIT_SEND);
  w->type = type;
  w->node = node;
  w->bytes = bytes;
}

static double now_seconds(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static void wait_slow_path(Wait* w);

/* After the vain-th poll in a row that found nothing (vain >= 1). */
static inline void idle_yield(long vain) {
  if (g_idle_yield && vain >= NX_SPIN_POLLS)
    sched_yield();
}

/* After one poll of a wait; progressed: the poll took a message. */
static void idle_after_poll(Wait* w, int progressed) {
  if (progressed) {
    w->vain = 0;
    w->since = 0;
    w->sleep_ns = 0;
    return;
  }
  w->vain++;
  idle_yield(w->vain);
  if (w->sleep_ns || (w->vain & (NX_SLOW_POLLS - 1)) == 0)
    wait_slow_path(w);
}

/* ---- posted receives and the unexpected queue ---- */

struct PostedRecv {
  long typesel, nodesel, ptypesel;
  char* buf;
  long count;
  nx_handler_t handler;
  int soft;    /* underscore form: EQMSGLONG is returned, not fatal */
  int done;    /* matched (or failed) */
  int error;   /* errno value when failed */
  long type, length, node; /* what matched */
  long mid;    /* id slot, -1 for a blocking crecv */
  PostedRecv *prev, *next;
};

struct QueuedMessage {
  long type, node, length;
  char* data;      /* a system buffer (below), or 0 for an empty message */
  size_t capacity; /* data's size */
  QueuedMessage* next;
};

/* ---- system buffers ----
 * A message that arrives before its receive is posted is held in a buffer of the shim's, as NX
 * held it in its system buffers. The buffers a queued message leaves are kept for the next ones
 * rather than freed: a freed buffer of hundreds of kilobytes goes back to the system (glibc trims
 * the heap's top, or unmaps it), and the next message then faults every page in again while it is
 * copied in. On direct send at 4 ranks (node 0 posts 2 receives for 3 sub-images) that was 120
 * faults a picture, and node 0's compositing took 3.5 ms instead of 1.1 whenever the heap's
 * layout put the buffer at its top (docs/NX.md, "System buffers"). At most NX_SPARE_BUFFERS are
 * kept, NX_SPARE_BYTES in all; beyond that the smallest go. */
#define NX_SPARE_BUFFERS 8
#define NX_SPARE_BYTES (64L << 20)
struct SpareBuffer {
  char* data;
  size_t capacity;
};
static SpareBuffer g_spare[NX_SPARE_BUFFERS];
static int g_spare_count = 0;
static size_t g_spare_bytes = 0;
static long g_held_messages = 0;   /* messages held before their receive (NX_STATS) */
static long g_buffers_made = 0;    /* system buffers malloc'd for them */
static long g_buffer_bytes_made = 0;

/* A buffer of at least `length` bytes: the smallest spare that holds it, or a new one. */
static char* system_buffer_take(long length, size_t* capacity) {
  int best = -1;
  for (int i = 0; i < g_spare_count; i++)
    if (g_spare[i].capacity >= (size_t)length && (best < 0 || g_spare[i].capacity < g_spare[best].capacity))
      best = i;
  if (best >= 0) {
    char* data = g_spare[best].data;
    *capacity = g_spare[best].capacity;
    g_spare_bytes -= g_spare[best].capacity;
    g_spare[best] = g_spare[--g_spare_count];
    return data;
  }
  char* data = (char*)malloc((size_t)length);
  if (!data)
    nx_fatal("out of memory queueing a message of %ld bytes", length);
  *capacity = (size_t)length;
  g_buffers_made++;
  g_buffer_bytes_made += length;
  return data;
}

/* Keeps a buffer for later messages, dropping the smallest kept ones to make room. */
static void system_buffer_give(char* data, size_t capacity) {
  if (!data)
    return;
  if (capacity > (size_t)NX_SPARE_BYTES) {
    free(data);
    return;
  }
  while (g_spare_count > 0 && (g_spare_count == NX_SPARE_BUFFERS || g_spare_bytes + capacity > (size_t)NX_SPARE_BYTES)) {
    int smallest = 0;
    for (int i = 1; i < g_spare_count; i++)
      if (g_spare[i].capacity < g_spare[smallest].capacity)
        smallest = i;
    if (g_spare[smallest].capacity >= capacity) { /* the kept ones are all larger: keep them */
      free(data);
      return;
    }
    g_spare_bytes -= g_spare[smallest].capacity;
    free(g_spare[smallest].data);
    g_spare[smallest] = g_spare[--g_spare_count];
  }
  g_spare[g_spare_count].data = data;
  g_spare[g_spare_count].capacity = capacity;
  g_spare_count++;
  g_spare_bytes += capacity;
}

static PostedRecv* g_posted_head = 0;
static PostedRecv* g_posted_tail = 0;
static long g_posted_handlers = 0;
static QueuedMessage* g_queue_head = 0;
static QueuedMessage* g_queue_tail = 0;

/* ---- message ids ---- */

enum { SLOT_FREE = 0, SLOT_SEND, SLOT_RECV };

struct MsgSlot {
  int kind;
  int ignored;
  int nreq;
  MPI_Request inline_reqs[2];
  MPI_Request* reqs; /* inline_reqs, or malloc'd for a send to -1 */
  PostedRecv recv;
  long* info;
  long send_type, send_node, send_bytes; /* a send's, for messages */
};

static MsgSlot g_slots[NX_MAX_MSGIDS];
static long g_free_ids[NX_MAX_MSGIDS];
static long g_free_count = 0;

/* ---- handlers ---- */

struct DeferredHandler {
  nx_handler_t handler;
  long type, length, node;
};
static DeferredHandler g_deferred[NX_MAX_MSGIDS];
static long g_deferred_count = 0;
static int g_masked = 0;
static int g_in_handler = 0;

/* ---- start and end ---- */

void nx_engine_start(void) {
  int* tag_ub = 0;
  int flag = 0;
  MPI_Comm_get_attr(MPI_COMM_WORLD, MPI_TAG_UB, &tag_ub, &flag);
  g_tag_limit = flag ? *tag_ub : 32767;
  /* NX_TAG_LIMIT lowers the bound, so the header path for large types can be tested. */
  const char* limit_text = getenv("NX_TAG_LIMIT");
  if (limit_text && atol(limit_text) >= 1 && atol(limit_text) < g_tag_limit)
    g_tag_limit = atol(limit_text);
  for (long i = 0; i < NX_MAX_MSGIDS; i++)
    g_free_ids[i] = NX_MAX_MSGIDS - 1 - i;
  g_free_count = NX_MAX_MSGIDS;
  MPI_Comm_dup(MPI_COMM_WORLD, &g_ctl_comm);
  g_peer_end = (PeerEnd*)calloc((size_t)nx_nodes, sizeof(PeerEnd));
  g_sent_to = (long*)calloc((size_t)nx_nodes, sizeof(long));
  g_taken_from = (long*)calloc((size_t)nx_nodes, sizeof(long));
  if (!g_peer_end || !g_sent_to || !g_taken_from)
    nx_fatal("out of memory starting NX on %ld nodes", nx_nodes);
  idle_setup();
}

/* ---- matching ---- */

static int type_matches(long typesel, long type) {
  if (typesel == -1)
    return type < NX_FORCE_TYPE_BASE;
  return typesel == type;
}

static int post_matches(const PostedRecv* p, long type, long node) {
  return type_matches(p->typesel, type) && (p->nodesel == -1 || p->nodesel == node) &&
         (p->ptypesel == -1 || p->ptypesel == 0);
}

static void posted_append(PostedRecv* p) {
  p->next = 0;
  p->prev = g_posted_tail;
  if (g_posted_tail)
    g_posted_tail->next = p;
  else
    g_posted_head = p;
  g_posted_tail = p;
  if (p->handler)
    g_posted_handlers++;
}

static void posted_remove(PostedRecv* p) {
  if (p->prev)
    p->prev->next = p->next;
  else
    g_posted_head = p->next;
  if (p->next)
    p->next->prev = p->prev;
  else
    g_posted_tail = p->prev;
  p->prev = p->next = 0;
  if (p->handler)
    g_posted_handlers--;
}

static void release_slot(long mid) {
  MsgSlot* s = &g_slots[mid];
  if (s->reqs != s->inline_reqs)
    free(s->reqs);
  s->kind = SLOT_FREE;
  s->reqs = 0;
  g_free_ids[g_free_count++] = mid;
}

static void fail_too_long(PostedRecv* p, long type, long node, long length) {
  if (!p->soft)
    nx_fatal("EQMSGLONG: message of type %ld from node %ld is %ld bytes, longer than the "
             "receive buffer of %ld bytes",
             type, node, length, p->count);
  p->error = EQMSGLONG;
  p->done = 1;
}

/* A receive just matched message (type, length, node) whose bytes are in place. */
static void post_completed(PostedRecv* p, long type, long length, long node) {
  p->type = type;
  p->length = length;
  p->node = node;
  p->done = 1;
  if (p->mid >= 0) {
    MsgSlot* s = &g_slots[p->mid];
    if (s->info) {
      s->info[0] = type;
      s->info[1] = length;
      s->info[2] = node;
      s->info[3] = 0;
    }
  }
  if (p->handler) {
    if (g_deferred_count >= NX_MAX_MSGIDS)
      nx_fatal("too many handler calls pending");
    DeferredHandler* d = &g_deferred[g_deferred_count++];
    d->handler = p->handler;
    d->type = type;
    d->length = length;
    d->node = node;
    release_slot(p->mid);
  } else if (p->mid >= 0 && g_slots[p->mid].ignored) {
    release_slot(p->mid);
  }
}

static void queue_append(long type, long node, long length, char* data, size_t capacity) {
  QueuedMessage* q = (QueuedMessage*)malloc(sizeof(QueuedMessage));
  if (!q)
    nx_fatal("out of memory queueing a message of %ld bytes", length);
  q->type = type;
  q->node = node;
  q->length = length;
  q->data = data;
  q->capacity = capacity;
  q->next = 0;
  if (g_queue_tail)
    g_queue_tail->next = q;
  else
    g_queue_head = q;
  g_queue_tail = q;
}

/* A message MPI has shown us but we have not received yet (a matched probe). */
struct ProbedMessage {
  MPI_Status st;
  MPI_Message msg;
};

static int probe_any(int blocking, ProbedMessage* m) {
  int flag = 1;
  if (blocking)
    MPI_Mprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, nx_comm, &m->msg, &m->st);
  else
    MPI_Improbe(MPI_ANY_SOURCE, MPI_ANY_TAG, nx_comm, &flag, &m->msg, &m->st);
  return flag;
}

static void probe_from(int source, int tag, ProbedMessage* m) {
  MPI_Mprobe(source, tag, nx_comm, &m->msg, &m->st);
}

/* Not MPI_Mrecv: a message above Open MPI's eager limit may need its sender's CPU to finish
 * arriving, and a blocking receive spins inside Open MPI without yielding (nx_start turns its
 * mpi_yield_when_idle off when oversubscribed), holding the core the sender may need: without
 * Open MPI's single-copy transfers, direct send on 4 ranks over 2 cores took 20-28 ms a picture
 * that way instead of 2.9 (docs/NX.md, "Waiting"). So the receive is started and tested here,
 * yielding as the shim's waits do. */
static void recv_probed(void* buf, int count, MPI_Datatype type, ProbedMessage* m) {
  MPI_Request req;
  MPI_Imrecv(buf, count, type, &m->msg, &req);
  for (long vain = 1;; vain++) {
    int done = 0;
    MPI_Test(&req, &done, MPI_STATUS_IGNORE);
    if (done)
      return;
    idle_yield(vain);
  }
}

/* Receives one probed MPI message and gives it to its receive, or queues it. */
static void handle_message(ProbedMessage* m) {
  long node = m->st.MPI_SOURCE;
  long type = m->st.MPI_TAG;
  g_taken_from[node]++;
  int length_int = 0;
  MPI_Get_count(&m->st, MPI_BYTE, &length_int);
  long length = length_int;
  if (type == g_tag_limit) { /* header of a type above the tag bound; the body follows */
    long header[2];
    recv_probed(header, 2, MPI_LONG, m);
    type = header[0];
    length = header[1];
    probe_from((int)node, (int)g_tag_limit, m);
  }
  PostedRecv* p = g_posted_head;
  while (p && !post_matches(p, type, node))
    p = p->next;
  if (p && length > p->count) {
    posted_remove(p);
    fail_too_long(p, type, node, length); /* soft: the message stays queued below */
    p = 0;
  }
  if (p) {
    posted_remove(p);
    recv_probed(p->buf, (int)length, MPI_BYTE, m);
    post_completed(p, type, length, node);
    return;
  }
  char* data = 0;
  size_t capacity = 0;
  if (length > 0)
    data = system_buffer_take(length, &capacity);
  g_held_messages++;
  recv_probed(data, (int)length, MPI_BYTE, m);
  queue_append(type, node, length, data, capacity);
}

/* Takes one message from MPI if one is there; returns 1 if it did. */
static int poll_once(void) {
  ProbedMessage m;
  if (!probe_any(0, &m))
    return 0;
  handle_message(&m);
  return 1;
}

static void drain_available(void) {
  while (poll_once()) {
  }
}

static void run_deferred_handlers(void) {
  if (g_masked || g_in_handler || g_finishing)
    return;
  while (g_deferred_count > 0) {
    DeferredHandler d = g_deferred[0];
    g_deferred_count--;
    memmove(g_deferred, g_deferred + 1, sizeof(DeferredHandler) * g_deferred_count);
    nx_set_msginfo(d.type, d.length, d.node);
    g_in_handler = 1;
    d.handler(d.type, d.length, d.node, 0);
    g_in_handler = 0;
  }
}

/* One step of a wait: one more message taken from MPI, or a poll in vain (idle_after_poll). */
static void wait_step(Wait* w) {
  idle_after_poll(w, poll_once());
}

void nx_collective_begin(const char* name) {
  g_collectives++;
  g_collective_name = name;
}
void nx_collective_end(void) {}

void nx_wait_collective(MPI_Request* req) {
  Wait w;
  wait_init(&w, g_collective_name, WAIT_COLLECTIVE);
  w.collective = g_collectives;
  for (;;) {
    run_deferred_handlers();
    int flag = 0;
    MPI_Test(req, &flag, MPI_STATUS_IGNORE);
    if (flag)
      return;
    wait_step(&w);
  }
}

/* Takes the end announcements that have arrived; returns how many. */
static int poll_ended(void) {
  int got = 0;
  for (;;) {
    int flag = 0;
    MPI_Status st;
    MPI_Iprobe(MPI_ANY_SOURCE, CTL_ENDED, g_ctl_comm, &flag, &st);
    if (!flag)
      return got;
    long msg[2];
    MPI_Recv(msg, 2, MPI_LONG, st.MPI_SOURCE, CTL_ENDED, g_ctl_comm, MPI_STATUS_IGNORE);
    PeerEnd* e = &g_peer_end[st.MPI_SOURCE];
    if (!e->ended)
      g_peers_ended++;
    e->ended = 1;
    e->collectives = msg[0];
    e->sent_to_me = msg[1];
    got++;
  }
}

/* 1 when node k has ended and every message it sent this node has been taken. */
static int peer_done(long k) {
  if (k == nx_me)
    return g_taken_from[k] >= g_sent_to[k];
  return g_peer_end[k].ended && g_taken_from[k] >= g_peer_end[k].sent_to_me;
}

static const char* const ended_how = "returned from main or called exit(0)";

/* Ends the job when w can never complete because nodes it waits for have ended. */
static void wait_hopeless(const Wait* w) {
  if (g_peers_ended == 0)
    return;
  if (w->kind == WAIT_COLLECTIVE) {
    for (long k = 0; k < nx_nodes; k++)
      if (k != nx_me && g_peer_end[k].ended && g_peer_end[k].collectives < w->collective)
        nx_fatal("%s: node %ld has ended (%s) without joining this collective (this node's "
                 "collective %ld; node %ld took part in %ld): the job cannot go on",
                 w->call, k, ended_how, w->collective, k, g_peer_end[k].collectives);
    return;
  }
  if (w->kind != WAIT_RECV)
    return; /* an ended node still takes what is sent to it, so sends complete */
  char type[48];
  if (w->typesel == -1)
    snprintf(type, sizeof type, "any ordinary type");
  else
    snprintf(type, sizeof type, "type %ld", w->typesel);
  if (w->nodesel >= 0) {
    if (w->nodesel != nx_me && peer_done(w->nodesel))
      nx_fatal("%s: waits for a message of %s from node %ld, which has ended (%s) and sent "
               "nothing more: the job cannot go on",
               w->call, type, w->nodesel, ended_how);
    return;
  }
  for (long k = 0; k < nx_nodes; k++)
    if (!peer_done(k))
      return;
  nx_fatal("%s: waits for a message of %s from any node, but every other node has ended (%s) "
           "and sent nothing more: the job cannot go on",
           w->call, type, ended_how);
}

/* What w waits for, in words, for the watchdog's message. */
static void wait_describe(const Wait* w, char* text, size_t len) {
  if (w->kind == WAIT_COLLECTIVE) {
    int at = snprintf(text, len, "for every node to join it (this node's collective %ld", w->collective);
    for (long k = 0; k < nx_nodes && at > 0 && (size_t)at < len; k++)
      if (g_peer_end[k].ended)
        at += snprintf(text + at, len - (size_t)at, "; node %ld has ended", k);
    if (at > 0 && (size_t)at < len)
      snprintf(text + at, len - (size_t)at, ")");
  } else if (w->kind == WAIT_SEND) {
    snprintf(text, len, "for node %ld to take its message of type %ld (%ld bytes)", w->node,
             w->type, w->bytes);
  } else {
    char type[48], from[48];
    nx_describe_selectors(w->typesel, w->nodesel, type, sizeof type, from, sizeof from);
    snprintf(text, len, "for a message of %s from %s", type, from);
  }
}

/* Every NX_SLOW_POLLS polls in vain, or at every poll once sleeping: ended peers, the
 * watchdog, the back-off. */
static void wait_slow_path(Wait* w) {
  double now = now_seconds();
  if (w->since == 0)
    w->since = now;
  poll_ended();
  wait_hopeless(w);
  double idle = now - w->since;
  if (g_timeout > 0 && idle >= g_timeout && w->kind != WAIT_END) {
    char what[256];
    wait_describe(w, what, sizeof what);
    nx_fatal("NX_TIMEOUT: %s has waited %.0f s %s, with no message arriving; ending the job "
             "(NX_TIMEOUT=%g s; 0 turns the watchdog off)",
             w->call, idle, what, g_timeout);
  }
  if (idle < NX_BACKOFF_AFTER)
    return;
  w->sleep_ns = w->sleep_ns ? w->sleep_ns * 2 : NX_SLEEP_FIRST_NS;
  if (w->sleep_ns > NX_SLEEP_MAX_NS)
    w->sleep_ns = NX_SLEEP_MAX_NS;
  struct timespec ts = {0, w->sleep_ns};
  nanosleep(&ts, 0);
}

void nx_engine_finish(void) {
  /* The end protocol above: announce, then keep taking messages until every node has ended
   * and everything sent here has been taken, so no sender is left waiting on this node. */
  g_finishing = 1;
  long* msgs = (long*)malloc(sizeof(long) * 2 * (size_t)nx_nodes);
  MPI_Request* reqs = (MPI_Request*)malloc(sizeof(MPI_Request) * (size_t)nx_nodes);
  if (!msgs || !reqs)
    nx_fatal("out of memory at the end of the job");
  int nreq = 0;
  for (long k = 0; k < nx_nodes; k++) {
    if (k == nx_me)
      continue;
    msgs[2 * k] = g_collectives;
    msgs[2 * k + 1] = g_sent_to[k];
    MPI_Isend(&msgs[2 * k], 2, MPI_LONG, (int)k, CTL_ENDED, g_ctl_comm, &reqs[nreq++]);
  }
  Wait w;
  wait_init(&w, "the end of the job", WAIT_END);
  for (;;) {
    poll_ended();
    int all = g_peers_ended == nx_nodes - 1;
    for (long k = 0; all && k < nx_nodes; k++)
      all = peer_done(k);
    int sent = 0;
    MPI_Testall(nreq, reqs, &sent, MPI_STATUSES_IGNORE);
    if (all && sent)
      break;
    wait_step(&w);
  }
  free(msgs);
  free(reqs);
  MPI_Comm_free(&g_ctl_comm);
  const char* stats = getenv("NX_STATS");
  if (stats && *stats && strcmp(stats, "0") != 0)
    fprintf(stderr, "nx: node %ld: %ld messages held before their receive, in %ld system buffers made (%ld bytes)\n",
            nx_me, g_held_messages, g_buffers_made, g_buffer_bytes_made);
  while (g_spare_count > 0)
    free(g_spare[--g_spare_count].data);
  g_spare_bytes = 0;
}

/* Waits for a send's requests: w says which (csend, msgwait, msgcancel of a send). */
static void wait_requests(MPI_Request* reqs, int n, Wait* w) {
  for (;;) {
    int flag = 0;
    MPI_Testall(n, reqs, &flag, MPI_STATUSES_IGNORE);
    if (flag)
      return;
    run_deferred_handlers();
    wait_step(w);
  }
}

/* Takes the first queued message matching p, if any, completing p. */
static int take_from_queue(PostedRecv* p) {
  QueuedMessage* prev = 0;
  for (QueuedMessage* q = g_queue_head; q; prev = q, q = q->next) {
    if (!post_matches(p, q->type, q->node))
      continue;
    if (q->length > p->count) {
      fail_too_long(p, q->type, q->node, q->length);
      return 1;
    }
    if (q->length > 0)
      memcpy(p->buf, q->data, (size_t)q->length);
    if (prev)
      prev->next = q->next;
    else
      g_queue_head = q->next;
    if (g_queue_tail == q)
      g_queue_tail = prev;
    long type = q->type, length = q->length, node = q->node;
    system_buffer_give(q->data, q->capacity);
    free(q);
    post_completed(p, type, length, node);
    return 1;
  }
  return 0;
}

static QueuedMessage* find_queued(long typesel, long nodesel, long ptypesel) {
  for (QueuedMessage* q = g_queue_head; q; q = q->next)
    if (type_matches(typesel, q->type) && (nodesel == -1 || nodesel == q->node) &&
        (ptypesel == -1 || ptypesel == 0))
      return q;
  return 0;
}

static long take_slot(int soft) {
  if (g_free_count == 0) {
    if (soft)
      return -1;
    nx_fatal("out of message ids: %d are outstanding (release them with msgwait, msgdone, "
             "msgcancel or msgignore)",
             NX_MAX_MSGIDS);
  }
  long mid = g_free_ids[--g_free_count];
  MsgSlot* s = &g_slots[mid];
  memset(s, 0, sizeof *s);
  s->reqs = s->inline_reqs;
  return mid;
}

/* ---- sending ---- */

/* Starts the MPI sends of one NX message to one node; returns how many requests it used. */
static int start_one_send(long type, const void* buf, long count, long node, MPI_Request* reqs) {
  g_sent_to[node]++;
  if (type >= g_tag_limit) {
    /* the 16-byte header goes eagerly; the body may wait for its receiver like any other */
    long header[2] = {type, count};
    MPI_Send(header, 2, MPI_LONG, (int)node, (int)g_tag_limit, nx_comm);
    MPI_Isend(buf, (int)count, MPI_BYTE, (int)node, (int)g_tag_limit, nx_comm, &reqs[0]);
    return 1;
  }
  MPI_Isend(buf, (int)count, MPI_BYTE, (int)node, (int)type, nx_comm, &reqs[0]);
  return 1;
}

/* Starts an NX send (node -1: every other node) into slot s's requests. */
static void start_send(MsgSlot* s, long type, const void* buf, long count, long node) {
  if (node == -1) {
    long targets = nx_nodes - 1;
    if (targets > 2) {
      s->reqs = (MPI_Request*)malloc(sizeof(MPI_Request) * (size_t)targets);
      if (!s->reqs)
        nx_fatal("out of memory starting a send to all nodes");
    }
    s->nreq = 0;
    for (long n = 0; n < nx_nodes; n++)
      if (n != nx_me)
        s->nreq += start_one_send(type, buf, count, n, s->reqs + s->nreq);
  } else {
    s->nreq = start_one_send(type, buf, count, node, s->reqs);
  }
}

int nx_do_csend(long type, const void* buf, long count, long node, int soft) {
  NX_ENSURE_STARTED();
  char why[160];
  int err = nx_check_send(type, count, node, why, sizeof why);
  if (err) {
    if (soft) {
      errno = err;
      return -1;
    }
    nx_fatal("csend: %s", why);
  }
  MsgSlot s;
  s.reqs = s.inline_reqs;
  start_send(&s, type, buf, count, node);
  if (s.nreq > 0) {
    Wait w;
    send_wait(&w, soft ? "_csend" : "csend", type, node, count);
    wait_requests(s.reqs, s.nreq, &w);
  }
  if (s.reqs != s.inline_reqs)
    free(s.reqs);
  return 0;
}

long nx_do_isend(long type, const void* buf, long count, long node, int soft) {
  NX_ENSURE_STARTED();
  char why[160];
  int err = nx_check_send(type, count, node, why, sizeof why);
  if (err) {
    if (soft) {
      errno = err;
      return -1;
    }
    nx_fatal("isend: %s", why);
  }
  long mid = take_slot(soft);
  if (mid < 0) {
    errno = EQNOMID;
    return -1;
  }
  MsgSlot* s = &g_slots[mid];
  s->kind = SLOT_SEND;
  s->send_type = type;
  s->send_node = node;
  s->send_bytes = count;
  start_send(s, type, buf, count, node);
  return mid;
}

/* ---- receiving ---- */

static void init_post(PostedRecv* p, long typesel, void* buf, long count, long nodesel,
                      long ptypesel, nx_handler_t handler, int soft, long mid) {
  memset(p, 0, sizeof *p);
  p->typesel = typesel;
  p->nodesel = nodesel;
  p->ptypesel = ptypesel;
  p->buf = (char*)buf;
  p->count = count;
  p->handler = handler;
  p->soft = soft;
  p->mid = mid;
}

long nx_do_crecv(long typesel, void* buf, long count, long nodesel, long ptypesel,
                    long info[], int soft, const char* name) {
  NX_ENSURE_STARTED();
  char why[160];
  int err = nx_check_recv(typesel, count, nodesel, why, sizeof why);
  if (err) {
    if (soft) {
      errno = err;
      return -1;
    }
    nx_fatal("%s: %s", name, why);
  }
  PostedRecv p;
  init_post(&p, typesel, buf, count, nodesel, ptypesel, 0, soft, -1);
  if (!take_from_queue(&p)) {
    posted_append(&p);
    Wait w;
    recv_wait(&w, name, typesel, nodesel);
    while (!p.done) {
      run_deferred_handlers();
      if (p.done)
        break;
      wait_step(&w);
    }
  }
  run_deferred_handlers();
  if (p.error) {
    errno = p.error;
    return -1;
  }
  nx_set_msginfo(p.type, p.length, p.node);
  if (info) {
    info[0] = p.type;
    info[1] = p.length;
    info[2] = p.node;
    info[3] = 0;
  }
  return p.length;
}

long nx_do_irecv(long typesel, void* buf, long count, long nodesel, long ptypesel,
                     long info[], nx_handler_t handler, int soft, const char* name) {
  NX_ENSURE_STARTED();
  char why[160];
  int err = nx_check_recv(typesel, count, nodesel, why, sizeof why);
  if (err) {
    if (soft) {
      errno = err;
      return -1;
    }
    nx_fatal("%s: %s", name, why);
  }
  long mid = take_slot(soft);
  if (mid < 0) {
    errno = EQNOMID;
    return -1;
  }
  MsgSlot* s = &g_slots[mid];
  s->kind = SLOT_RECV;
  s->info = info;
  init_post(&s->recv, typesel, buf, count, nodesel, ptypesel, handler, soft, mid);
  if (!take_from_queue(&s->recv))
    posted_append(&s->recv);
  return mid;
}

static MsgSlot* lookup_slot(long mid, const char* name, int soft, int handler_ok = 0) {
  NX_ENSURE_STARTED();
  if (mid < 0 || mid >= NX_MAX_MSGIDS || g_slots[mid].kind == SLOT_FREE ||
      g_slots[mid].ignored ||
      (!handler_ok && g_slots[mid].kind == SLOT_RECV && g_slots[mid].recv.handler)) {
    if (soft) {
      errno = EQBADMID;
      return 0;
    }
    nx_fatal("%s: %ld is not a message id in use", name, mid);
  }
  return &g_slots[mid];
}

/* Completes a finished id: 0 fine, else errno value. Releases the id. */
static int finish_slot(long mid) {
  MsgSlot* s = &g_slots[mid];
  int err = 0;
  if (s->kind == SLOT_RECV) {
    if (s->recv.error)
      err = s->recv.error;
    else
      nx_set_msginfo(s->recv.type, s->recv.length, s->recv.node);
  }
  release_slot(mid);
  return err;
}

long nx_do_msgdone(long mid, int soft) {
  MsgSlot* s = lookup_slot(mid, "msgdone", soft);
  if (!s)
    return -1;
  int done = 0;
  if (s->kind == SLOT_SEND) {
    int flag = 1;
    if (s->nreq > 0)
      MPI_Testall(s->nreq, s->reqs, &flag, MPI_STATUSES_IGNORE);
    if (!flag) {
      drain_available();
      MPI_Testall(s->nreq, s->reqs, &flag, MPI_STATUSES_IGNORE);
    }
    done = flag;
  } else {
    if (!s->recv.done)
      drain_available();
    done = s->recv.done;
  }
  run_deferred_handlers();
  if (!done)
    return 0;
  int err = finish_slot(mid);
  if (err) {
    errno = err;
    return -1;
  }
  return 1;
}

long nx_do_msgwait(long mid, int soft) {
  MsgSlot* s = lookup_slot(mid, "msgwait", soft);
  if (!s)
    return -1;
  Wait w;
  if (s->kind == SLOT_SEND) {
    send_wait(&w, soft ? "_msgwait" : "msgwait", s->send_type, s->send_node, s->send_bytes);
    if (s->nreq > 0)
      wait_requests(s->reqs, s->nreq, &w);
  } else {
    recv_wait(&w, soft ? "_msgwait" : "msgwait", s->recv.typesel, s->recv.nodesel);
    while (!s->recv.done) {
      run_deferred_handlers();
      if (s->recv.done)
        break;
      wait_step(&w);
    }
  }
  run_deferred_handlers();
  long length = s->kind == SLOT_RECV ? s->recv.length : 0;
  int err = finish_slot(mid);
  if (err) {
    errno = err;
    return -1;
  }
  return length;
}

long nx_do_msgcancel(long mid, int soft) {
  MsgSlot* s = lookup_slot(mid, "msgcancel", soft, 1); /* withdraws an hrecv too */
  if (!s)
    return -1;
  if (s->kind == SLOT_SEND) {
    Wait w;
    send_wait(&w, soft ? "_msgcancel" : "msgcancel", s->send_type, s->send_node, s->send_bytes);
    if (s->nreq > 0)
      wait_requests(s->reqs, s->nreq, &w);
  } else if (!s->recv.done) {
    posted_remove(&s->recv);
  }
  release_slot(mid);
  return 0;
}

long nx_do_msgignore(long mid, int soft) {
  MsgSlot* s = lookup_slot(mid, "msgignore", soft);
  if (!s)
    return -1;
  if (s->kind == SLOT_SEND) {
    for (int i = 0; i < s->nreq; i++)
      MPI_Request_free(&s->reqs[i]);
    release_slot(mid);
  } else if (s->recv.done) {
    release_slot(mid);
  } else {
    s->ignored = 1; /* released when it matches */
  }
  return 0;
}

long nx_do_probe(long typesel, long nodesel, long ptypesel, long info[], int blocking,
                     int soft, const char* name) {
  NX_ENSURE_STARTED();
  char why[160];
  int err = nx_check_recv(typesel, 0, nodesel, why, sizeof why);
  if (err) {
    if (soft) {
      errno = err;
      return -1;
    }
    nx_fatal("%s: %s", name, why);
  }
  QueuedMessage* q;
  drain_available();
  run_deferred_handlers();
  Wait w;
  recv_wait(&w, name, typesel, nodesel);
  while (!(q = find_queued(typesel, nodesel, ptypesel))) {
    if (!blocking)
      return 0;
    wait_step(&w);
    run_deferred_handlers();
  }
  nx_set_msginfo(q->type, q->length, q->node);
  if (info) {
    info[0] = q->type;
    info[1] = q->length;
    info[2] = q->node;
    info[3] = 0;
  }
  return 1;
}

long nx_do_masktrap(long state) {
  long previous = g_masked;
  g_masked = state ? 1 : 0;
  if (!g_masked)
    run_deferred_handlers();
  return previous;
}

void nx_do_flick(void) {
  drain_available();
  run_deferred_handlers();
}
