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
    if (mode < 0 || mode > 2) {
      snprintf(err, errlen, "distribute: unknown mode %d", mode);
      h.status = 1;
    } else if (ends_with(scene_arg, ".tri")) {
      src.reader = tri_open(scene_arg, &h.scene, err, errlen);
      if (!src.reader) h.status = 1;
    } else if (scene_load(scene_arg, size_factor, &memory_scene, err, errlen) != 0) {
      h.status = 1;
    } else {
      src.memory = &memory_scene;
      h.scene = memory_scene;
    }
    h.total = h.scene.num_triangles;
    h.scene.tris = NULL;
    if (!h.status && h.total < 0) {
      snprintf(err, errlen, "distribute: %s: negative triangle count", scene_arg);
      h.status = 1;
    }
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
  int failed = 0;
  int64_t filled = 0;

  if (me == 0) {
    /* double buffering: chunk k's small groups travel while chunk k + 1 is read */
    Triangle* raw = (Triangle*)malloc(sizeof(Triangle) * DIST_LARGE_GROUP);
    Triangle* packed[2] = {(Triangle*)malloc(sizeof(Triangle) * DIST_LARGE_GROUP),
                           (Triangle*)malloc(sizeof(Triangle) * DIST_LARGE_GROUP)};
    long* mids[2] = {(long*)malloc(sizeof(long) * nodes), (long*)malloc(sizeof(long) * nodes)};
    int64_t* count = (int64_t*)malloc(sizeof(int64_t) * nodes);
    int64_t* offset = (int64_t*)malloc(sizeof(int64_t) * (nodes + 1));
    if (!raw || !packed[0] || !packed[1] || !mids[0] || !mids[1] || !count || !offset) failed = 1;
    if (failed) snprintf(err, errlen, "distribute: out of memory");
    for (int k = 0; k < 2 && mids[k]; k++)
      for (int n = 0; n < nodes; n++) mids[k][n] = -1;
    long got = 0;
    if (!failed && total > 0) {
      got = source_read(&src, raw, total < DIST_LARGE_GROUP ? (long)total : DIST_LARGE_GROUP, err, errlen);
      if (got <= 0) failed = 1;
    }
    int64_t first = 0;
    int cur = 0;
    while (!failed && first < total) {
      /* the sends from this buffer two chunks ago must be done before it is overwritten */
      for (int n = 1; n < nodes; n++)
        if (mids[cur][n] >= 0) { msgwait(mids[cur][n]); mids[cur][n] = -1; }
      for (int n = 0; n < nodes; n++) count[n] = 0;
      for (long k = 0; k < got; k++) count[distribute_owner(mode, first + k, total, nodes)]++;
      offset[0] = 0;
      for (int n = 0; n < nodes; n++) offset[n + 1] = offset[n] + count[n];
      for (int n = 0; n < nodes; n++) count[n] = 0;
      for (long k = 0; k < got; k++) {
        int n = distribute_owner(mode, first + k, total, nodes);
        packed[cur][offset[n] + count[n]++] = raw[k];
      }
      memcpy(local->tris + filled, packed[cur] + offset[0], (size_t)count[0] * sizeof(Triangle));
      filled += count[0];
      for (int n = 1; n < nodes; n++) {
        if (count[n] == 0) continue;
        mids[cur][n] = isend(MSG_DIST_DATA, packed[cur] + offset[n], (long)(count[n] * sizeof(Triangle)), n, 0);
        stats->messages_sent++;
        stats->bytes_sent += count[n] * (int64_t)sizeof(Triangle);
      }
      first += got;
      if (first < total) {
        int64_t left = total - first;
        got = source_read(&src, raw, left < DIST_LARGE_GROUP ? (long)left : DIST_LARGE_GROUP, err, errlen);
        if (got <= 0) {
          if (got == 0) snprintf(err, errlen, "distribute: %s ended after %lld of %lld triangles", scene_arg,
                                 (long long)first, (long long)total);
          failed = 1;
        }
      }
      cur ^= 1;
    }
    for (int k = 0; k < 2 && mids[k]; k++)
      for (int n = 1; n < nodes; n++)
        if (mids[k][n] >= 0) msgwait(mids[k][n]);
    if (failed) {
      /* tell everybody still expecting triangles to stop waiting */
      int64_t done_upto = first;
      for (int n = 1; n < nodes; n++)
        if (share_of_chunk(mode, done_upto, total - done_upto, total, nodes, n) > 0) {
          int64_t code = 1;
          csend(MSG_DIST_ABORT, &code, sizeof code, n, 0);
        }
    }
    free(raw);
    free(packed[0]);
    free(packed[1]);
    free(mids[0]);
    free(mids[1]);
    free(count);
    free(offset);
  } else {
    /* the same chunks in the same order; a message only for a non-empty share */
    for (int64_t first = 0; first < total && !failed; first += DIST_LARGE_GROUP) {
      int64_t n = total - first < DIST_LARGE_GROUP ? total - first : DIST_LARGE_GROUP;
      int64_t k = share_of_chunk(mode, first, n, total, nodes, me);
      if (k == 0) continue;
      crecv(-1, local->tris + filled, (long)(k * sizeof(Triangle)));
      if (infotype() == MSG_DIST_ABORT) {
        snprintf(err, errlen, "node 0 failed while reading the scene (its message says why)");
        failed = 1;
        break;
      }
      if (infotype() != MSG_DIST_DATA || infocount() != (long)(k * sizeof(Triangle))) {
        snprintf(err, errlen, "distribute: node %d expected %lld triangles, got type %ld of %ld bytes", me,
                 (long long)k, infotype(), infocount());
        failed = 1;
        break;
      }
      filled += k;
    }
  }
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
