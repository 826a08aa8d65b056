/* distribute.h: §3.1 dataset partition and distribution.
 *
 *  - interleave: triangle t to node t mod N;
 *  - group: contiguous blocks, node n gets [floor(nT/N), floor((n+1)T/N));
 *  - group-interleave (the default, the paper's): large groups of 2,000 triangles, each split
 *    into N small groups the same way, small group i to node i.
 * Node 0 alone reads the scene, a large group at a time, reading the next one while the
 * current one's small groups are on their way (double buffering with isend). A scene name that
 * is generated in memory is handed out the same way, as if node 0 had read it. Every node gets
 * its triangles in file order, and the scene's header (view, lights, background).
 *
 * Failure on node 0 (no such file, bad header, a bad record half-way) reaches every node:
 * nobody is left waiting, and every node returns -1.
 */
#ifndef DELTA_DISTRIBUTE_H
#define DELTA_DISTRIBUTE_H

#include <stddef.h>
#include <stdint.h>

#include "scene.h"

enum DistributeMode { DIST_INTERLEAVE = 0, DIST_GROUP = 1, DIST_GROUP_INTERLEAVE = 2 };

#define DIST_LARGE_GROUP 2000 /* §3.1 and §5: triangles per large group */

const char* distribute_mode_name(int mode); /* "interleave", "group", "group-interleave" */
int distribute_mode_parse(const char* name); /* DIST_*, or -1 */

/* The node that gets triangle t of total under mode. */
static inline int distribute_owner(int mode, int64_t t, int64_t total, int nodes) {
  if (mode == DIST_INTERLEAVE) return (int)(t % nodes);
  if (mode == DIST_GROUP) return (int)(((t + 1) * nodes - 1) / total);
  int64_t g = t / DIST_LARGE_GROUP;
  int64_t size = total - g * DIST_LARGE_GROUP;
  if (size > DIST_LARGE_GROUP) size = DIST_LARGE_GROUP;
  int64_t u = t - g * DIST_LARGE_GROUP;
  return (int)(((u + 1) * nodes - 1) / size);
}

struct DistributeStats {
  int64_t total_triangles;  /* in the scene */
  int64_t local_triangles;  /* this node's share */
  int64_t messages_sent;    /* node 0 */
  int64_t bytes_sent;       /* node 0 */
  double seconds;           /* reading and distribution, timed apart (§5) */
};

/* Collective. scene_arg and size_factor matter on node 0 only (scene_load's meaning; a .tri path
 * is streamed). Fills local with the header and this node's triangles (malloc'd; scene_free).
 * 0, or -1 on every node with a message (node 0's names the problem; the others say node 0
 * failed). */
int distribute_scene(int mode, const char* scene_arg, int size_factor, Scene* local,
                     DistributeStats* stats, char* err, size_t errlen);

#endif
