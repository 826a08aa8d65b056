/* gather.h: the image reconstruction at the end of §5: each node's composed part brought to
 * node 0, a DPF-like exchange in reverse with no composition -- first along x (every node of a
 * row to the row's column-0 node), then along y (column 0 to node 0). Timed apart from Comp. */
#ifndef DELTA_GATHER_H
#define DELTA_GATHER_H

#include <stddef.h>
#include <stdint.h>

#include "pixel.h"
#include "region_map.h"

struct GatherContext {
  pixel_t* scratch;  /* one packed row region */
  int64_t capacity;  /* pixels */
  int64_t bytes_sent;
  int64_t messages_sent;
};

int gather_init(GatherContext* g, const RegionMap* map, char* err, size_t errlen);
void gather_free(GatherContext* g);

/* Collective. On node 0, zbuf then holds the whole composed image; other nodes' zbuf keeps
 * their own part and, on column 0, their row's. */
void gather_to_node0(GatherContext* g, const RegionMap* map, int my_node, pixel_t* zbuf);

#endif
