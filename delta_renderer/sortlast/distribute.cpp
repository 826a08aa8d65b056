/* distribute.cpp: §3.1 group interleaving (and plain interleaving and grouping). */
#include "distribute.h"
#include "sortlast_msg_types.h"
#include "nx.h"
#include "scene_load.h"
#include "tri_format.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char* const mode_names[3] = {"interleave", "group", "group-interleave"};

const char* distribute_mode_name(int mode) { return mode >= 0 && mode < 3 ? mode_names[mode] : "?"; }

int distribute_mode_parse(const char* name) {
  for (int m = 0; m < 3; m++)
    if (strcmp(name, mode_names[m]) == 0) return m;
  return -1;
}

struct DistHeader {
  int64_t status; /* 0 fine, 1 node 0 failed */
  int64_t total;
  Scene scene;    /* tris is meaningless on the receivers */
};

/* Node 0's source of records: a streamed .tri file or a scene in memory. */
struct TriSource {
  TriReader* reader;
  const Scene* memory;
  int64_t next;
};

static long source_read(TriSource* s, Triangle* dst, long max, char* err, size_t errlen) {
  if (s->reader) return tri_read_records(s->reader, dst, max, err, errlen);
  int64_t left = s->memory->num_triangles - s->next;
  long n = left < max ? (long)left : max;
  memcpy(dst, s->memory->tris + s->next, (size_t)n * sizeof(Triangle));
  s->next += n;
  return n;
}

static int ends_with(const char* s, const char* tail) {
  size_t a = strlen(s), b = strlen(tail);
  return a >= b && strcmp(s + a - b, tail) == 0;
}

static int64_t overlap(int64_t a, int64_t b, int64_t lo, int64_t hi) {
  int64_t from = a > lo ? a : lo, to = b < hi ? b : hi;
  return to > from ? to - from : 0;
}

/* Node me's triangles of chunk [first, first + n), counted from the blocks distribute_owner
 * hands out, not triangle by triangle: every node counts its share of every chunk, and
 * 512 simulated nodes looping over all 262,144 triangles twice cost seconds of host time. */
static int64_t share_of_chunk(int mode, int64_t first, int64_t n, int64_t total, int nodes, int me) {
  const int64_t a = first, b = first + n;
  if (n <= 0) return 0;
  if (mode == DIST_INTERLEAVE) {
    /* t in [0, x) with t mod N == me */
    int64_t below_b = b / nodes + (b % nodes > me), below_a = a / nodes + (a % nodes > me);
    return below_b - below_a;
  }
  if (mode == DIST_GROUP) return overlap(a, b, me * total / nodes, (me + 1) * total / nodes);
  int64_t k = 0;
  for (int64_t g = a / DIST_LARGE_GROUP; g * DIST_LARGE_GROUP < b; g++) {
    int64_t base = g * DIST_LARGE_GROUP;
    int64_t size = total - base < DIST_LARGE_GROUP ? total - base : DIST_LARGE_GROUP;
    k += overlap(a, b, base + me * size / nodes, base + (me + 1) * size / nodes);
  }
  return k;
}

static int64_t share_total(int mode, int64_t total, int nodes, int me) {
  return share_of_chunk(mode, 0, total, total, nodes, me);
}

/* Node 0: opens the scene (a streamed .tri, or one loaded or generated in memory) and fills the
 * header every node gets; h->status 1 with a message on failure. */
static void node0_open(int mode, const char* scene_arg, int size_factor, DistHeader* h, TriSource* src,
                       Scene* memory_scene, char* err, size_t errlen) {
  if (mode < 0 || mode > 2) {
    snprintf(err, errlen, "distribute: unknown mode %d", mode);
    h->status = 1;
  } else if (ends_with(scene_arg, ".tri")) {
    src->reader = tri_open(scene_arg, &h->scene, err, errlen);
    if (!src->reader) h->status = 1;
  } else if (scene_load(scene_arg, size_factor, memory_scene, err, errlen) != 0) {
    h->status = 1;
  } else {
    src->memory = memory_scene;
    h->scene = *memory_scene;
  }
  h->total = h->scene.num_triangles;
  h->scene.tris = NULL;
  if (!h->status && h->total < 0) {
    snprintf(err, errlen, "distribute: %s: negative triangle count", scene_arg);
    h->status = 1;
  }
}

/* Node 0's buffers: chunk k's small groups travel from packed[k % 2] while chunk k + 1 is read. */
struct DistBuffers {
  Triangle* raw;
  Triangle* packed[2];
  long* mids[2];  /* per node, the isend of packed[k]'s share, or -1 */
  int64_t* count; /* per node, its triangles of the chunk */
  int64_t* offset;
};

static int dist_buffers_alloc(DistBuffers* b, int nodes) {
  b->raw = (Triangle*)malloc(sizeof(Triangle) * DIST_LARGE_GROUP);
  b->packed[0] = (Triangle*)malloc(sizeof(Triangle) * DIST_LARGE_GROUP);
  b->packed[1] = (Triangle*)malloc(sizeof(Triangle) * DIST_LARGE_GROUP);
  b->mids[0] = (long*)malloc(sizeof(long) * nodes);
  b->mids[1] = (long*)malloc(sizeof(long) * nodes);
  b->count = (int64_t*)malloc(sizeof(int64_t) * nodes);
  b->offset = (int64_t*)malloc(sizeof(int64_t) * (nodes + 1));
  for (int k = 0; k < 2 && b->mids[k]; k++)
    for (int n = 0; n < nodes; n++) b->mids[k][n] = -1;
  return b->raw && b->packed[0] && b->packed[1] && b->mids[0] && b->mids[1] && b->count && b->offset ? 0 : -1;
}

static void dist_buffers_free(DistBuffers* b) {
  free(b->raw);
  free(b->packed[0]);
  free(b->packed[1]);
  free(b->mids[0]);
  free(b->mids[1]);
  free(b->count);
  free(b->offset);
}

/* Sorts chunk [first, first + got) of raw into packed by owner, each node's triangles in file
 * order: offset[n] is where node n's count[n] begin. */
static void pack_chunk(DistBuffers* b, Triangle* packed, int mode, int64_t first, long got, int64_t total,
                       int nodes) {
  for (int n = 0; n < nodes; n++) b->count[n] = 0;
  for (long k = 0; k < got; k++) b->count[distribute_owner(mode, first + k, total, nodes)]++;
  b->offset[0] = 0;
  for (int n = 0; n < nodes; n++) b->offset[n + 1] = b->offset[n] + b->count[n];
  for (int n = 0; n < nodes; n++) b->count[n] = 0;
  for (long k = 0; k < got; k++) {
    int n = distribute_owner(mode, first + k, total, nodes);
    packed[b->offset[n] + b->count[n]++] = b->raw[k];
  }
}

/* Node 0: reads the scene a large group at a time and sends every node its small groups,
 * keeping its own in local. On a failure (no memory, a bad record half-way) every node still
 * expecting triangles is told to stop waiting. 0, or 1 with a message. */
static int node0_send_shares(int mode, const char* scene_arg, int64_t total, TriSource* src, Scene* local,
                             DistributeStats* stats, char* err, size_t errlen) {
  const int nodes = (int)numnodes();
  DistBuffers b;
  int failed = dist_buffers_alloc(&b, nodes) != 0;
  if (failed) snprintf(err, errlen, "distribute: out of memory");
  long got = 0;
  if (!failed && total > 0) {
    got = source_read(src, b.raw, total < DIST_LARGE_GROUP ? (long)total : DIST_LARGE_GROUP, err, errlen);
    if (got <= 0) failed = 1;
  }
  int64_t first = 0, filled = 0;
  int cur = 0;
  while (!failed && first < total) {
    /* the sends from this buffer two chunks ago must be done before it is overwritten */
    for (int n = 1; n < nodes; n++)
      if (b.mids[cur][n] >= 0) { msgwait(b.mids[cur][n]); b.mids[cur][n] = -1; }
    pack_chunk(&b, b.packed[cur], mode, first, got, total, nodes);
    memcpy(local->tris + filled, b.packed[cur] + b.offset[0], (size_t)b.count[0] * sizeof(Triangle));
    filled += b.count[0];
    for (int n = 1; n < nodes; n++) {
      if (b.count[n] == 0) continue;
      b.mids[cur][n] = isend(MSG_DIST_DATA, b.packed[cur] + b.offset[n], (long)(b.count[n] * sizeof(Triangle)), n, 0);
      stats->messages_sent++;
      stats->bytes_sent += b.count[n] * (int64_t)sizeof(Triangle);
    }
    first += got;
    if (first < total) {
      int64_t left = total - first;
      got = source_read(src, b.raw, left < DIST_LARGE_GROUP ? (long)left : DIST_LARGE_GROUP, err, errlen);
      if (got <= 0) {
        if (got == 0) snprintf(err, errlen, "distribute: %s ended after %lld of %lld triangles", scene_arg,
                               (long long)first, (long long)total);
        failed = 1;
      }
    }
    cur ^= 1;
  }
  for (int k = 0; k < 2 && b.mids[k]; k++)
    for (int n = 1; n < nodes; n++)
      if (b.mids[k][n] >= 0) msgwait(b.mids[k][n]);
  if (failed) {
    int64_t done_upto = first;
    for (int n = 1; n < nodes; n++)
      if (share_of_chunk(mode, done_upto, total - done_upto, total, nodes, n) > 0) {
        int64_t code = 1;
        csend(MSG_DIST_ABORT, &code, sizeof code, n, 0);
      }
  }
  dist_buffers_free(&b);
  return failed;
}

/* Every other node: the same chunks in the same order, a message only for a non-empty share.
 * 0, or 1 with a message (node 0 gave up, or a message of the wrong type or size). */
static int receive_share(int mode, int64_t total, Scene* local, char* err, size_t errlen) {
  const int nodes = (int)numnodes(), me = (int)mynode();
  int64_t filled = 0;
  for (int64_t first = 0; first < total; first += DIST_LARGE_GROUP) {
    int64_t n = total - first < DIST_LARGE_GROUP ? total - first : DIST_LARGE_GROUP;
    int64_t k = share_of_chunk(mode, first, n, total, nodes, me);
    if (k == 0) continue;
    crecv(-1, local->tris + filled, (long)(k * sizeof(Triangle)));
    if (infotype() == MSG_DIST_ABORT) {
      snprintf(err, errlen, "node 0 failed while reading the scene (its message says why)");
      return 1;
    }
    if (infotype() != MSG_DIST_DATA || infocount() != (long)(k * sizeof(Triangle))) {
      snprintf(err, errlen, "distribute: node %d expected %lld triangles, got type %ld of %ld bytes", me,
               (long long)k, infotype(), infocount());
      return 1;
    }
    filled += k;
  }
  return 0;
}

int distribute_scene(int mode, const char* scene_arg, int size_factor, Scene* local,
                     DistributeStats* stats, char* err, size_t errlen) {
  const int nodes = (int)numnodes(), me = (int)mynode();
  double t0 = dclock();
  memset(stats, 0, sizeof *stats);
  scene_init(local);
  DistHeader h;
  memset(&h, 0, sizeof h);
  Scene memory_scene;
  scene_init(&memory_scene);
  TriSource src = {0, 0, 0};

  if (me == 0) {
    node0_open(mode, scene_arg, size_factor, &h, &src, &memory_scene, err, errlen);
    for (int n = 1; n < nodes; n++) csend(MSG_DIST_HEADER, &h, sizeof h, n, 0);
  } else {
    crecv(MSG_DIST_HEADER, &h, sizeof h);
  }
  if (h.status) {
    if (me != 0) snprintf(err, errlen, "node 0 could not read the scene (its message says why)");
    if (src.reader) tri_close(src.reader);
    scene_free(&memory_scene);
    return -1;
  }
  const int64_t total = h.total;
  const int64_t mine = share_total(mode, total, nodes, me);
  *local = h.scene;
  local->tris = (Triangle*)malloc((size_t)(mine > 0 ? mine : 1) * sizeof(Triangle));
  local->num_triangles = mine;
  if (!local->tris) {
    /* node 0 would wait for us forever: end the job instead */
    fprintf(stderr, "distribute: node %d: out of memory for %lld triangles\n", me, (long long)mine);
    exit(1);
  }
  int failed = me == 0 ? node0_send_shares(mode, scene_arg, total, &src, local, stats, err, errlen)
                       : receive_share(mode, total, local, err, errlen);
  if (src.reader) tri_close(src.reader);
  scene_free(&memory_scene);

  long status[1] = {failed}, work[1];
  gihigh(status, 1, work);
  if (status[0]) {
    if (!failed) snprintf(err, errlen, "the scene's distribution failed on another node");
    scene_free(local);
    return -1;
  }
  stats->total_triangles = total;
  stats->local_triangles = mine;
  stats->seconds = dclock() - t0;
  return 0;
}
