/* compose_msg_types.h: NX message types of the composition (§4) and the gather (§5). One block
 * of 10,000 per purpose (blocks 9 and up belong to the frame driver: sortlast_msg_types.h); the offset inside a block tells the step (or the
 * sending column/row where a receiver must tell senders apart). The nx_shim's and the
 * renderer's own types stay below 1,000,000; these are all ordinary NX types (< 2^30). */
#ifndef DELTA_COMPOSE_MSG_TYPES_H
#define DELTA_COMPOSE_MSG_TYPES_H

#define MSG_COMPOSE_BASE 1000000L
#define MSG_BS_STAGE (MSG_COMPOSE_BASE + 0 * 10000L)       /* + stage */
#define MSG_PP_PHASE1 (MSG_COMPOSE_BASE + 1 * 10000L)      /* + step (PP and PPB) */
#define MSG_PP_PHASE2 (MSG_COMPOSE_BASE + 2 * 10000L)      /* + step */
#define MSG_DPF_PHASE1 (MSG_COMPOSE_BASE + 3 * 10000L)     /* + step */
#define MSG_DPF_PHASE2 (MSG_COMPOSE_BASE + 4 * 10000L)     /* + step */
#define MSG_DPFS_A (MSG_COMPOSE_BASE + 5 * 10000L)         /* A-type: phase 1, along y */
#define MSG_DPFS_B (MSG_COMPOSE_BASE + 6 * 10000L)         /* B-type: phase 2, along x */
#define MSG_GATHER_X (MSG_COMPOSE_BASE + 7 * 10000L)       /* + sender's column */
#define MSG_GATHER_Y (MSG_COMPOSE_BASE + 8 * 10000L)       /* + sender's row */
/* blocks 9 and 10 are the frame driver's; the modern schemes from 11 */
#define MSG_DIRECT (MSG_COMPOSE_BASE + 11 * 10000L)        /* a compressed sub-image to node 0 */
#define MSG_RADIXK (MSG_COMPOSE_BASE + 12 * 10000L)        /* + round */
#define MSG_RADIXK_SPREAD (MSG_RADIXK + 50)                /* radix-k's single round from the buffers */
#define MSG_RADIXK_COLLECT (MSG_RADIXK + 100)              /* + sender: its finished part to node 0 */
#define MSG_SWAP23 (MSG_COMPOSE_BASE + 13 * 10000L)        /* + depth of the block composed (root 0) */

#endif
