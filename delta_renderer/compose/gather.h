/* gather.h: the image reconstruction at the end of §5: each node's composed part brought to
 * node 0, a DPF-like exchange in reverse with no composition -- first along x (every node of a
 * row to the row's column-0 node), then along y (column 0 to node 0). Timed apart from Comp.
 *
 * What travels is the finished picture, 3 bytes of colour per pixel (the background where
 * empty): after composition no depth is needed, and the paper's gather times (Table 10, 0.051
 * to 0.082 s for 512 x 512) are those of about 3 bytes per pixel into node 0. */
#ifndef DELTA_GATHER_H
#define DELTA_GATHER_H

#include <stddef.h>
#include <stdint.h>

#include "pixel.h"
#include "region_map.h"

struct GatherContext {
  uint8_t* scratch;  /* one packed row region, 3 bytes a pixel */
  uint8_t* image;    /* column-0 nodes: the picture their row's parts pass through */
  int64_t capacity;  /* pixels */
  int64_t bytes_sent;
  int64_t messages_sent;
};

int gather_init(GatherContext* g, const RegionMap* map, int my_node, char* err, size_t errlen);
void gather_free(GatherContext* g);

/* Collective. Returns, on node 0, the whole picture (width * height * 3 bytes, top row first,
 * background where empty); NULL on the other nodes. zbuf is only read: each node sends the
 * colours of its final region. */
const uint8_t* gather_to_node0(GatherContext* g, const RegionMap* map, int my_node, const pixel_t* zbuf,
                               const uint8_t background[3]);

#endif
