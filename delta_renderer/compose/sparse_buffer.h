/* sparse_buffer.h: buffers sized for the worst case of which a frame writes a little (a DPF
 * node's active-pixel queues, its 1 MiB receive buffers). Large ones are mapped apart from
 * malloc's heap, so that only the pages written are ever backed: on the simulated Delta the
 * heap is in 2 MiB huge pages (nx_shim/smpirun-delta), and 512 nodes' mostly empty queues
 * faulted in whole took 2.5 GB of a DPFL run (docs/SIMULATED_DELTA.md). */
#ifndef DELTA_SPARSE_BUFFER_H
#define DELTA_SPARSE_BUFFER_H

#include <stddef.h>

/* from this size on a buffer has pages of its own; smaller ones come from malloc */
#define SPARSE_BUFFER_MIN_BYTES (256 * 1024)

/* NULL when out of memory; the contents are undefined, as malloc's. Free with the same byte
 * count. */
void* sparse_buffer_alloc(size_t bytes);
void sparse_buffer_free(void* buffer, size_t bytes);

#endif
