/* gather.h: the image reconstruction at the end of §5: each node's composed part brought to
 * node 0, a DPF-like exchange in reverse with no composition -- first along x (every node of a
 * row to the row's column-0 node), then along y (column 0 to node 0). Timed apart from Comp.
 *
 * What travels is the finished picture, 3 bytes of colour per pixel (the background where
 * empty): after composition no depth is needed, and the paper's gather times (Table 10, 0.051
 * to 0.082 s for 512 x 512) are those of about 3 bytes per pixel into node 0. GATHER_RUNS sends
 * only the drawn pixels' colours, as runs (the message: SpanHeader, the colours, then the runs
 * as SpanRun in the part's packed order); the receiver writes the background between them. */
#ifndef DELTA_GATHER_H
#define DELTA_GATHER_H

#include <stddef.h>
#include <stdint.h>

#include "pixel.h"
#include "region_map.h"
#include "span_image.h"

/* What travels: */
enum {
  GATHER_FULL = 0, /* §5's: every pixel of a part, 3 bytes of colour (the paper's tables) */
  GATHER_RUNS = 1  /* what the picture holds: the runs of the part's drawn pixels and their colours;
                    * the background between them (issue 17: a collect that costs what the picture
                    * holds). Same picture, bit for bit. */
};

struct GatherContext {
  int collect;       /* GATHER_* */
  uint8_t* scratch;  /* one packed row region, 3 bytes a pixel (GATHER_RUNS: its message, at most) */
  int64_t scratch_bytes;
  SpanRun* spans;    /* GATHER_RUNS: the runs of the message being packed */
  uint8_t* image;    /* column-0 nodes: the picture their row's parts pass through */
  int64_t capacity;  /* pixels */
  int64_t bytes_sent;
  int64_t messages_sent;
};

int gather_init(GatherContext* g, const RegionMap* map, int my_node, int collect, char* err, size_t errlen);
void gather_free(GatherContext* g);

/* Collective. Returns, on node 0, the whole picture (width * height * 3 bytes, top row first,
 * background where empty): picture itself when node 0 passes one (the caller's buffer, so no
 * copy follows), else the gather's own; NULL on the other nodes. zbuf is only read: each node
 * sends the colours of its final region. */
const uint8_t* gather_to_node0(GatherContext* g, const RegionMap* map, int my_node, const pixel_t* zbuf,
                               const uint8_t background[3], uint8_t* picture);

#endif
