/* compose.h: the contract of the image composition schemes of §4 (BS §4.1, PP §4.2, PPB §4.4,
 * DPF §4.5, DPFL §4.6, DPFS/DPFSL §4.7) on an r x c logical mesh of N = r * c nodes, and of the
 * modern ones beside them (direct send, radix-k, 2-3 swap).
 *
 * Before composition every node holds a full-screen local Z-buffer of pixel_t (pixel.h):
 * width * height keys, PIXEL_EMPTY where it drew nothing. The depth test is the unsigned
 * minimum of two keys, so any composition order gives the same bits.
 *
 * After composition node n holds, at the positions of its final region, the minimum over all N
 * sub-images; pixels outside its region are left in an unspecified state. The final regions
 * are described by the context's RegionMap (region_map.h): the owner of every pixel and, per
 * node and per mesh row, the runs of pixel indices it owns. The gather (gather.h) and the tests
 * read the same map, so they never depend on how a scheme got there.
 *
 * Pixel index = row * width + column, row 0 the top row (render.h's layout).
 *
 * Setup is local and deterministic: every node computes the same answer from the same
 * options, so a refused shape (BS on a node count that is not a power of two) is refused by all
 * nodes at once, with no message exchanged and nobody left waiting.
 */
#ifndef DELTA_COMPOSE_H
#define DELTA_COMPOSE_H

#include <stddef.h>
#include <stdint.h>

#include "pixel.h"
#include "region_map.h"
#include "bbox.h"
#include "pixel_queue.h"
#include "compose_fatal.h"

enum ComposeScheme {
  SCHEME_BS = 0, /* §4.1 binary swap */
  SCHEME_PP,     /* §4.2 parallel pipeline */
  SCHEME_PPB,    /* §4.4 PP with a bounding box per portion */
  SCHEME_DPF,    /* §4.5 direct pixel forwarding, coherent regions */
  SCHEME_DPFL,   /* §4.6 DPF, scanlines interleaved in phase 1 */
  SCHEME_DPFS,   /* §4.7 DPF overlapped with rendering */
  SCHEME_DPFSL,  /* §4.7 DPFS, scanlines interleaved in phase 1 */
  /* beside the paper's: */
  SCHEME_DIRECT, /* direct send of compressed sub-images to node 0 (IceT's DIRECT) */
  SCHEME_RADIXK, /* radix-k (Peterka et al., SC 2009; IceT's default) */
  SCHEME_SWAP23, /* 2-3 swap (Yu, Wang, Ma, SC 2008): binary swap for any N */
  SCHEME_COUNT
};

const char* compose_scheme_name(int scheme);      /* "bs", "pp", ... */
const char* compose_scheme_list(void);            /* "bs, pp, ..., direct": every name, for messages */
int compose_scheme_parse(const char* name);       /* SCHEME_*, or -1 */
int compose_scheme_layout(int scheme);            /* REGION_* of its final regions */
int compose_scheme_overlaps_rendering(int scheme); /* 1 for DPFS and DPFSL */
/* 1 for the schemes that can name every local pixel their composition writes (PPB, DPF, DPFL,
 * DPFS, DPFSL: compose_clear_written), so that a renderer listing its own writes may clear the
 * Z-buffer by what was written instead of the screen. */
int compose_scheme_clears_written(int scheme);

#define COMPOSE_DEFAULT_BUFFER_BYTES 4096   /* §4.7: A- and B-type buffers of 4 KB */
#define COMPOSE_DEFAULT_POLL_EVERY 30       /* §4.7: check for messages every n = 30 triangles */
/* poll_every = COMPOSE_POLL_AUTO: DPFS/DPFSL choose n themselves after every frame, so that the
 * checks that find nothing cost about COMPOSE_POLL_AUTO_SHARE of the rendering (compose_dpfs.cpp).
 * On the Delta a check (about 4.5 us) cost some 0.2% of 30 triangles' rendering; on a modern core
 * one empty msgdone (a trip through MPI's progress engine, 0.2-0.5 us) costs about as much as 10
 * triangles, so the paper's n = 30 would spend a quarter to a third of the rendering in looking. */
#define COMPOSE_POLL_AUTO (-1)
#define COMPOSE_POLL_AUTO_SHARE 0.01
#define COMPOSE_DEFAULT_MESSAGE_BYTES (1 << 20) /* DPF/DPFL: bound of one active-pixel message */
#define COMPOSE_MAX_NODES 4096            /* fixed ring tables */
#define COMPOSE_MIN_BUFFER_BYTES 64
#define COMPOSE_MAX_BUFFER_BYTES (64 * 1024 * 1024)

struct ComposeOptions {
  int scheme;           /* SCHEME_* */
  int width, height;    /* the screen */
  int rows, cols;       /* the logical mesh; rows * cols == numnodes() */
  int buffer_bytes;     /* DPFS/DPFSL: bytes of each A- and B-type buffer (--buffer-bytes) */
  int poll_every;       /* DPFS/DPFSL: triangles between checks for messages (--poll-every), or
                           COMPOSE_POLL_AUTO */
  int message_bytes;    /* DPF/DPFL: bytes of one active-pixel message */
  int audit;            /* 1: count pixels a node sends twice in one phase (tests) */
  int pixel_layout;     /* DPF/DPFL/DPFS/DPFSL: PixelWireLayout of an active pixel (pixel.h); the
                           compact ones need the keys of a quantised depth (--depth 24 / 16) and
                           at most 2^24 pixels */
  int bs_exchange;      /* BS: BS_EXCHANGE_BOTH (the default here) or BS_EXCHANGE_ORDERED (the
                           sort-last renderer's default, the paper's) */
  int ppb_boxes;        /* PPB: PPB_BOXES_LIST (the default here) or PPB_BOXES_SCAN (the sort-last
                           renderer's default, the paper's) */
  int dpf_queues;       /* DPF/DPFL: DPF_QUEUES_LIST (the default) or DPF_QUEUES_SCAN (the
                           paper's, as docs/SIMULATED_DELTA.md's session 17 reads it) */
  int sync_prepared;    /* 1: the schemes that do not overlap rendering meet (gsync) once their
                           pre-processing is done, before composing: the wait for the slowest
                           renderer falls before the Rend mark, not in Comp (the sort-last
                           renderer's --sync-after-render) */
};

/* How a BS pair swaps its halves (compose_bs.cpp). ORDERED: one direction at a time, the lower
 * node first (the blocking csend/crecv exchange of the paper's time, which its BS timings show:
 * docs/SIMULATED_DELTA.md); BOTH: both halves in flight at once, as a modern BS does. */
enum BsExchange { BS_EXCHANGE_ORDERED = 0, BS_EXCHANGE_BOTH = 1 };

/* Where PPB's first boxes come from (compose_ppb.cpp). LIST: the renderer's list of the pixels it
 * drew, O(active pixels), where one came (else a scan); SCAN: a pass over the whole local
 * Z-buffer, O(screen), as §4.4's PPB had to without hardware that finds active pixels (its Rend
 * in Table 6 is DPF's plus a constant 13-21 ms from 16 to 512 nodes: docs/SIMULATED_DELTA.md). */
enum PpbBoxes { PPB_BOXES_LIST = 0, PPB_BOXES_SCAN = 1 };

/* Where DPF's and DPFL's queues come from (compose_dpf.cpp). LIST: the renderer's list of the
 * pixels it drew, before the Rend mark (the O(active pixels) pre-processing of a modern sparse
 * compositor); SCAN: once the composition begins, a pass over the pixels of the full-screen local
 * Z-buffer (§3.2) that this node does not own, O(screen) and counted in Comp, as §4.5's stages
 * send their regions Z_k of it. Table 6's DPFL Comp stays at 0.033-0.037 s from 32 to 512 nodes
 * where DPFS's and DPFSL's, which forward their pixels from the A- and B-type buffers (§4.7),
 * fall to 0.012-0.025 s on 256 and 512: docs/SIMULATED_DELTA.md, "Session 17". */
enum DpfQueues { DPF_QUEUES_LIST = 0, DPF_QUEUES_SCAN = 1 };

void compose_options_default(ComposeOptions* opt);

/* Phases of the counters: phase 1 = y (columns; BS: all its stages), phase 2 = x (rows). */
#define COMPOSE_PHASES 2

/* Per frame and node; the simulated Delta charges time from these counts. */
struct ComposeCounters {
  int64_t active_pixels;          /* non-empty pixels of the local sub-image (DPFS: fragments) */
  int64_t pixels_composed;        /* depth comparisons of received pixels with local ones */
  int64_t bytes_packed;           /* bytes copied into message buffers */
  int64_t bytes_unpacked;         /* bytes read out of received messages */
  int64_t messages_sent[COMPOSE_PHASES];
  int64_t bytes_sent[COMPOSE_PHASES];
  int64_t pixels_sent[COMPOSE_PHASES];
  int64_t messages_received[COMPOSE_PHASES];
  int64_t duplicate_pixels[COMPOSE_PHASES]; /* audit only: positions sent twice in a phase */
  int64_t polls;                  /* DPFS: checks for incoming messages while rendering */
  int64_t pixels_scanned;         /* local pixels inspected before composition (PPB's boxes,
                                     DPF's active-pixel queues) when no active-pixel list came
                                     with the image (compose_frame_listed): every pixel looked at */
  int64_t pixels_queued;          /* active pixels taken from the list instead (DPF, DPFL: its
                                     owner found, queued unless this node's; PPB: its part's box
                                     grown; DPFS: a fragment into its owner's buffer as it is
                                     drawn): the same pre-processing, O(active) (§4.4, §4.5) */
  int64_t pixels_converted;       /* pixels packed into or read out of a compact layout (the
                                     quantised depth's integer to and from the key's float) */
};

void compose_counters_clear(ComposeCounters* c);
void compose_counters_add(ComposeCounters* total, const ComposeCounters* part);

/* One DPFS A- or B-type destination: a ring of buffers, one being filled and the others
 * possibly in flight, so a full buffer goes out at once and rendering goes on: a message is
 * complete only once its receiver next looks, up to poll_every triangles later (or, on a loaded
 * machine, once the receiver's process is scheduled again). Buffers beyond the first are
 * allocated when first needed, so the ring costs memory only where the pixels go (at most
 * DPFS_RING x buffer_bytes per destination). A node waits for its oldest send only when a ring
 * is full or DPFS_MAX_IN_FLIGHT sends are out (the NX id table holds 4,096). */
#define DPFS_RING 256
#define DPFS_MAX_IN_FLIGHT 2048
/* DPFS: the frame in progress (compose_dpfs_frame) */
struct DpfsFrameState {
  pixel_t* zbuf;
  long rmid[2];   /* posted A- and B-type receives, -1 when no more are expected */
  int lasts[2];   /* last messages received of each type */
  int expect[2];  /* r - 1 and c - 1 */
  int64_t auto_every; /* COMPOSE_POLL_AUTO: the n of the next frame (the paper's 30 at first) */
};
struct DpfsOutBuffer {
  PixelMsgBuffer buf[DPFS_RING];
  long mid[DPFS_RING];  /* isend of buf[k], or -1 */
  int fill;             /* the buffer being filled */
  int in_flight;        /* buffers before fill (cyclically) still being sent */
  long node;            /* destination */
};

/* A cost model's hook (the simulated Delta's: sim/sim_cost.h). The schemes call it with
 * COMPOSE_COST_CHARGE where time must have passed before the next NX call (after they compose or
 * pack, before a message leaves or a wait starts), so that the counts gained since the last call
 * are charged at the right simulated moment; compose_frame_split calls it with
 * COMPOSE_COST_COUNTERS_CLEARED when it clears the counters, COMPOSE_COST_PREPARED where Rend
 * ends, and DPFS, whose Rend is its chunks of rendering, COMPOSE_COST_CHUNK_BEGIN and _END around
 * each. NULL on real runs: the composition
 * knows nothing of any cost model. */
enum ComposeCostEvent {
  COMPOSE_COST_CHARGE = 0,
  COMPOSE_COST_COUNTERS_CLEARED = 1,
  COMPOSE_COST_PREPARED = 2,    /* Rend ends (the pre-processing done) */
  COMPOSE_COST_CHUNK_BEGIN = 3, /* DPFS: a chunk of rendering (Rend's) begins ... */
  COMPOSE_COST_CHUNK_END = 4    /* ... and ends */
};
typedef void (*ComposeCostHook)(void* user, int event);

/* PPB: one received box's strips, inside runs[0, count) (compose_clear_written resets them) */
struct PpbStrips {
  const PixelRun* runs;
  int32_t count;
  BBox box;
};

/* radix-k and 2-3 swap: one piece of a step (span_exchange.h), zbuf[begin, end) to or from node */
struct SpanPiece {
  int32_t node;
  int64_t begin, end;
};

struct ComposeContext {
  ComposeOptions opt;
  ComposeCostHook cost_hook;    /* installed by the driver after compose_init, or NULL */
  void* cost_user;
  int num_nodes, my_node, my_row, my_col;
  RegionMap map;                /* final regions (compose_scheme_layout) */
  int64_t screen_pixels;
  /* scratch, sized once at setup */
  pixel_t* recv_pixels;         /* BS/PP/PPB: one incoming portion */
  pixel_t* send_pixels;         /* PPB: one outgoing packed portion */
  int64_t portion_capacity;     /* pixels in each of those */
  BBox* part_boxes;             /* PPB: bounding box per final part (num_nodes) */
  long* ring_nodes;             /* PP/PPB: the nodes of the pipeline running (max(rows, cols)) */
  unsigned char* span_send;     /* direct, radixk, swap23: one outgoing piece (span_exchange.h) */
  unsigned char* span_recv[2];  /* the same: two incoming ones */
  int64_t span_capacity;        /* bytes of each of those */
  SpanPiece* span_pieces;       /* direct, radixk, swap23: one step's sends and receives (2 * num_nodes) */
  int32_t* span_slot;           /* direct, radixk, swap23: per node, its piece among the step's receives, or -1 */
  struct SpanRun* span_runs;    /* the same: the runs of the piece being packed (span_pack) */
  struct SpanRun* direct_held;  /* direct from buffers, node 0: the runs of the messages composited
                                   into the key image, grown as needed (direct_buffers.h) */
  int64_t direct_held_count, direct_held_capacity;
  BBox* ring_boxes;             /* PPB: the current box of each portion of that pipeline */
  unsigned char* queue_store;   /* DPF: room for every active-pixel queue, sized once */
  int64_t queue_store_bytes;    /* its size (a sparse_buffer) */
  PixelQueue* queue_phase1;     /* DPF: one per mesh row (to the node of this column there) */
  PixelQueue* queue_phase2;     /* DPF: one per mesh column (to the node of this row there) */
  PixelMsgBuffer msg_recv[2];   /* DPF and DPFS: incoming */
  uint8_t* remote_mask;         /* DPFS: 1 where the final owner is another node */
  DpfsOutBuffer* dpfs_out_a;    /* DPFS: rows - 1 A-type buffers, indexed by mesh row */
  DpfsOutBuffer* dpfs_out_b;    /* DPFS: cols - 1 B-type buffers, indexed by mesh column */
  DpfsOutBuffer** dpfs_route;   /* DPFS: per node, the buffer its pixels go into (NULL: this one) */
  uint8_t* dpfs_route_phase;    /* DPFS: per node, 0 (A-type, y) or 1 (B-type, x) */
  int32_t* dpfs_row_owner;      /* DPFS: per row, the owner of all its pixels, or -1 (mixed) */
  uint64_t dpfs_row_magic;      /* DPFS: row of pixel t = (t * magic) >> 40, without a division */
  int dpfs_in_flight;           /* DPFS: sends not yet reaped, all destinations */
  DpfsFrameState dpfs;          /* DPFS: this frame's receives */
  int32_t* node_row;            /* per node, its mesh row and column (no division per pixel) */
  int32_t* node_col;
  /* what the last frame's composition wrote into the local image (compose_clear_written) */
  int wrote_own;                /* DPF, DPFS: its final region was composed into */
  uint32_t* dpf_fresh;          /* DPF: positions of a row neighbour's part that phase 1 filled */
  int64_t dpf_fresh_count;      /*   where nothing was drawn */
  int64_t dpf_fresh_capacity;   /*   (those parts' pixels, + 1) */
  PpbStrips* ppb_strips;        /* PPB: every box received (rows - 1 + cols - 1) */
  int ppb_strip_count;
  uint32_t* audit_stamp;        /* audit: per pixel, the last (frame, phase) it was sent in */
  uint32_t audit_epoch;
  ComposeCounters counters;     /* this frame (cleared by every compose_frame) */
};

/* 0, or -1 with a message naming the problem (scheme, shape, sizes). No communication. */
int compose_init(ComposeContext* ctx, const ComposeOptions* opt, int num_nodes, int my_node,
                 char* err, size_t errlen);
void compose_free(ComposeContext* ctx);

/* Compose the frame held in zbuf (width * height pixels, a full local sub-image). Collective:
 * every node calls it once per frame. After it returns this node's final region holds the
 * composed image. DPFS/DPFSL given a full sub-image treat its remote pixels as the rendered
 * fragments (the overlapped form is compose_dpfs_frame). */
void compose_frame(ComposeContext* ctx, pixel_t* zbuf);
/* The same, telling when the scheme's pre-processing (PPB's boxes) ended: that part is Rend. */
void compose_frame_split(ComposeContext* ctx, pixel_t* zbuf, double* prepared_at);
/* The same, given the image's active pixels: active[0, count) holds the index of every pixel
 * of zbuf that is not PIXEL_EMPTY, each once, in any order (a renderer's list: render.h's
 * ZBuffer::active). DPF, DPFL and PPB build their queues and boxes from it (pixels_queued), as
 * §4.5's renderer fills the queues while it draws, instead of scanning the screen; the others
 * do not need it. active NULL: the scan (pixels_scanned), as compose_frame_split. */
void compose_frame_listed(ComposeContext* ctx, pixel_t* zbuf, const uint32_t* active, int64_t count,
                          double* prepared_at);
/* The same from a caller's depth and RGBA buffers into zbuf (every pixel PIXEL_EMPTY where the
 * scheme keeps a list, active non-NULL: compose_scheme_clears_written): the keys, the list and the
 * pre-processing (DPF and DPFL in one pass: compose_dpf_prepare_buffers), then the scheme. Returns
 * -1, or the first bad depth's index, the image having taken part as nothing drawn (*count 0). */
int64_t compose_frame_buffers(ComposeContext* ctx, const float* depth, const uint8_t* rgba, pixel_t* zbuf,
                              uint32_t* active, int64_t* count, double* prepared_at);
/* Resets to PIXEL_EMPTY every pixel of zbuf that the last frame's composition (compose_frame*
 * or compose_dpfs_frame, on this zbuf) wrote, and returns how many it reset: DPF and DPFL the
 * final region and what phase 1 filled on row neighbours' parts, PPB every received box's
 * strips, DPFS and DPFSL the final region; a scheme that cannot name them (BS, PP, direct,
 * radix-k, 2-3 swap) resets the whole screen. With the renderer's own writes reset too (its
 * list), zbuf is empty again. A second call before the next frame resets nothing. */
int64_t compose_clear_written(ComposeContext* ctx, pixel_t* zbuf);

/* The schemes (one file each). */
void compose_bs(ComposeContext* ctx, pixel_t* zbuf);
void compose_pp(ComposeContext* ctx, pixel_t* zbuf);
/* the bounding boxes, from the active list (or NULL: a scan of the screen) */
void compose_ppb_prepare(ComposeContext* ctx, const pixel_t* zbuf, const uint32_t* active, int64_t count);
void compose_ppb(ComposeContext* ctx, pixel_t* zbuf);
int64_t compose_ppb_clear_written(ComposeContext* ctx, pixel_t* zbuf);
/* DPF and DPFL (the map differs): prepare builds the active-pixel queues from the active list
 * (or NULL: a scan of the pixels this node does not own; the "pre-processing for composition"
 * §5 counts in Rend), compose_dpf sends them. */
void compose_dpf_prepare(ComposeContext* ctx, const pixel_t* zbuf, const uint32_t* active, int64_t count);
/* DPF and DPFL given a caller's depth and RGBA buffers (depth_keys.h's reading) and an empty zbuf:
 * the pre-processing made in the same pass as the keys, by the final regions. A pixel of another
 * mesh row goes from the buffers straight into its phase-1 queue (nothing of phase 1 lands on it
 * here, so it needs no key), and so does a row neighbour's on a mesh of one row (no phase 1);
 * this node's own pixels, and a row neighbour's where phase 1 may land, become keys in zbuf,
 * listed in active (*count of them), and the neighbours' are queued from that list as
 * compose_dpf_prepare does. On one mesh row with other nodes the own pixels go unlisted: the
 * composition writes the own region and compose_dpf_clear_written clears it whole. Returns -1, or the first bad depth's index in screen order, with the
 * queues and the list empty again (the image then takes part as nothing drawn). No audit. */
int64_t compose_dpf_prepare_buffers(ComposeContext* ctx, const float* depth, const uint8_t* rgba, pixel_t* zbuf,
                                    uint32_t* active, int64_t* count);
void compose_dpf(ComposeContext* ctx, pixel_t* zbuf);
int64_t compose_dpf_clear_written(ComposeContext* ctx, pixel_t* zbuf);
/* The modern schemes (one file each, each naming its source). */
void compose_direct(ComposeContext* ctx, pixel_t* zbuf);
void compose_radixk(ComposeContext* ctx, pixel_t* zbuf);
void compose_swap23(ComposeContext* ctx, pixel_t* zbuf);

/* DPFS/DPFSL (§4.7) overlapped with rendering. The caller's render_chunk renders items
 * [first, first + count) into zbuf, handing every fragment at a remote_mask pixel to
 * compose_dpfs_emit(ctx, pixel_index, key) instead of keeping it. compose_dpfs_frame calls it
 * every poll_every items and checks for messages in between (the first while loop), then runs
 * the second and third loops. *render_seconds gets the time spent in render_chunk (and in
 * sending the buffers it filled): §5's "exact rendering time and pre-processing for
 * composition", the message handling between chunks being composition's. The caller clears
 * ctx->counters first (compose_counters_clear). */
typedef void (*ComposeRenderChunk)(void* user, int64_t first, int64_t count, pixel_t* zbuf);
void compose_dpfs_frame(ComposeContext* ctx, pixel_t* zbuf, int64_t num_items,
                        ComposeRenderChunk render_chunk, void* user, double* render_seconds);
void compose_dpfs_emit(ComposeContext* ctx, uint32_t pixel_index, pixel_t key);
/* DPFS: the final owner of pixel t, from ctx->dpfs_row_owner (with ctx->dpfs_row_magic) where
 * the row has one owner and the table exists, else from the map (ctx->map.owner). */
static inline int compose_dpfs_owner_of(const int32_t* row_owner, uint64_t row_magic, const int32_t* owner,
                                        uint32_t t) {
  const int o = row_owner ? row_owner[((uint64_t)t * row_magic) >> 40] : -1;
  return o >= 0 ? o : owner[t];
}
/* The same for count fragments in the order drawn (a PixelSink's take). */
void compose_dpfs_emit_many(ComposeContext* ctx, const uint32_t* pixel_index, const pixel_t* key, int count);
/* COMPOSE_POLL_AUTO: the n of the next frame from this one's figures (this frame's n, its items,
 * the seconds of rendering, and of the num_empty checks that found nothing), so that those checks
 * cost COMPOSE_POLL_AUTO_SHARE of the rendering: an empty check's mean time over (the share x the
 * rendering of one item). Within 1 .. num_items, and at most 8 times this frame's n either way,
 * so one disturbed frame (a descheduled core) cannot throw it far; n itself without figures. */
int64_t compose_poll_auto_next(int64_t n, int64_t num_items, double rendering, double empty_checks,
                               int64_t num_empty);
int64_t compose_dpfs_clear_written(ComposeContext* ctx, pixel_t* zbuf);
/* Resets the pixels of runs[0, count) to PIXEL_EMPTY; returns how many (compose_clear_written). */
int64_t compose_clear_runs(pixel_t* zbuf, const PixelRun* runs, int32_t count);

static inline void compose_charge(ComposeContext* ctx) {
  if (ctx->cost_hook) ctx->cost_hook(ctx->cost_user, COMPOSE_COST_CHARGE);
}

/* The serial reference: out = the pixel-wise minimum of count sub-images. */
void compose_reference_add(pixel_t* acc, const pixel_t* subimage, int64_t pixels);

/* Another renderer's image as keys: depth (window depth in [0, 1], 1.0 = nothing drawn) and RGBA
 * bytes per pixel into out, PIXEL_EMPTY where the depth is 1.0. Returns -1, or the index of the
 * first pixel whose depth is NaN or outside [0, 1] (-0 counts as 0). */
int64_t compose_keys_from_depth_rgba(const float* depth, const uint8_t* rgba, int64_t pixels, pixel_t* out);
/* The same for an out that is all PIXEL_EMPTY already: the drawn pixels (depth below 1.0) get
 * their keys and their indices go into active (room for `pixels`), in increasing order; *count
 * gets how many. The depths are read once, in blocks of 16; a block with nothing drawn costs no
 * write, a block with something drawn is rewritten whole (PIXEL_EMPTY where nothing was). On a
 * bad depth it returns that index with *count the pixels written so far (the caller resets
 * them). */
int64_t compose_keys_listed(const float* depth, const uint8_t* rgba, int64_t pixels, pixel_t* out,
                            uint32_t* active, int64_t* count);
/* The same over the pixels of runs[0, nruns) only, appending to active[*count, ...) (the caller
 * sets *count, 0 for a fresh list): in the order of the runs. */
int64_t compose_keys_listed_runs(const float* depth, const uint8_t* rgba, const PixelRun* runs, int32_t nruns,
                                 pixel_t* out, uint32_t* active, int64_t* count);
/* The same without the list, for pixels the caller resets another way (a region it clears whole):
 * keys into out (PIXEL_EMPTY already where nothing is drawn) over runs[0, nruns); -1, or the first
 * bad index met, with nothing written from its block on. */
int64_t compose_keys_runs(const float* depth, const uint8_t* rgba, const PixelRun* runs, int32_t nruns,
                          pixel_t* out);

/* Active (non-empty) pixels of an image. */
int64_t compose_count_active(const pixel_t* zbuf, int64_t pixels);

#endif
