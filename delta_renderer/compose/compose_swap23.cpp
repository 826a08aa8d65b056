/* compose_swap23.cpp: 2-3 swap image compositing, H. Yu, C. Wang, K.-L. Ma, "Massively parallel
 * volume rendering using 2-3 swap image compositing", SC 2008: binary swap generalised to any
 * number of nodes by groups of 2 and 3. Not a scheme of the paper: beside its seven, to compare.
 *
 * The nodes are split recursively: a block of S >= 2 consecutive nodes splits into g = 2 blocks
 * if S is even, g = 3 if S is an odd multiple of 3, else g = 2 (S odd: the first half floor(S/2)
 * nodes, the second the rest); child j is [a + floor(j S / g), a + floor((j + 1) S / g)). So a
 * power of two is binary swap, 3 a ternary swap, 5 = 2 + 3, 7 = 3 + (2 + 2). Every node
 * computes the same tree from N alone.
 *
 * Once a block [a, a + S) has been composed, its node x holds the block's composite over the
 * range [floor((x - a) Z / S), floor((x - a + 1) Z / S)) (a single node: its whole sub-image).
 * A stage composes a block from its children, deepest blocks first: every node sends each other
 * node of the block the part of its current range that the other's new range covers (children's
 * ranges are at least as large, so a new range overlaps one or two of each child's, and the group is 2 or
 * 3 children: a handful of messages a node), and takes the same from each. A node's own current
 * range need not cover its new one; the rest comes from its own child's nodes, and whatever it
 * held there is a composite of its own child's images, which the minimum absorbs. At the root
 * node n holds [floor(n Z / N), floor((n + 1) Z / N)): region_map.h's REGION_RADIXK.
 * Pieces travel as the runs of their active pixels (span_image.h). */
#include "compose.h"
#include "compose_msg_types.h"
#include "span_exchange.h"

static int swap23_groups(int s) {
  if (s % 2 == 0) return 2;
  return s % 3 == 0 ? 3 : 2;
}

/* the range of node x in the composed block [a, a + s) */
static inline void block_range(int x, int a, int s, int64_t z, int64_t* lo, int64_t* hi) {
  *lo = region_radixk_begin(x - a, z, s);
  *hi = region_radixk_begin(x - a + 1, z, s);
}

/* the child of block [a, a + s) that holds node x: its first node and size */
static inline void child_of(int x, int a, int s, int* ca, int* cs) {
  const int g = swap23_groups(s);
  for (int j = 0; j < g; j++) {
    const int b = a + (int)((int64_t)j * s / g), e = a + (int)((int64_t)(j + 1) * s / g);
    if (x < e) { *ca = b; *cs = e - b; return; }
  }
  *ca = a; *cs = s; /* not reached: x lies in the block */
}

#define SWAP23_MAX_DEPTH 40 /* the tree of 4096 nodes is 13 deep */

void compose_swap23(ComposeContext* ctx, pixel_t* zbuf) {
  const int me = ctx->my_node;
  const int64_t z = ctx->screen_pixels;
  /* this node's chain of blocks, the root first, its own leaf last */
  int chain_a[SWAP23_MAX_DEPTH], chain_s[SWAP23_MAX_DEPTH];
  int depth = 0;
  chain_a[0] = 0;
  chain_s[0] = ctx->num_nodes;
  while (chain_s[depth] > 1) {
    if (depth + 1 >= SWAP23_MAX_DEPTH) compose_fatal(-1, -1, "2-3 swap: a tree deeper than %d", SWAP23_MAX_DEPTH);
    child_of(me, chain_a[depth], chain_s[depth], &chain_a[depth + 1], &chain_s[depth + 1]);
    depth++;
  }
  for (int d = depth - 1; d >= 0; d--) {
    const int a = chain_a[d], s = chain_s[d];
    int64_t cur_lo, cur_hi, new_lo, new_hi;
    block_range(me, chain_a[d + 1], chain_s[d + 1], z, &cur_lo, &cur_hi);
    block_range(me, a, s, z, &new_lo, &new_hi);
    SpanPiece* sends = span_step_sends(ctx);
    SpanPiece* recvs = span_step_recvs(ctx);
    int ns = 0, nr = 0;
    for (int j = 1; j < s; j++) {
      const int x = a + (me - a + j) % s; /* each node starts with the node after it */
      int64_t lo, hi;
      block_range(x, a, s, z, &lo, &hi); /* what x keeps of my current range */
      if (lo < cur_lo) lo = cur_lo;
      if (hi > cur_hi) hi = cur_hi;
      if (lo < hi) sends[ns++] = SpanPiece{x, lo, hi};
      int ca, cs;
      child_of(x, a, s, &ca, &cs);
      block_range(x, ca, cs, z, &lo, &hi); /* what x holds of my new range */
      if (lo < new_lo) lo = new_lo;
      if (hi > new_hi) hi = new_hi;
      if (lo < hi) recvs[nr++] = SpanPiece{x, lo, hi};
    }
    span_exchange(ctx, zbuf, MSG_SWAP23 + d, sends, ns, recvs, nr);
  }
}
