/* sortlast_msg_types.h: NX message types of the frame driver (the distribution of §3.1 and the
 * report), in the blocks after the composition's (compose_msg_types.h). */
#ifndef DELTA_SORTLAST_MSG_TYPES_H
#define DELTA_SORTLAST_MSG_TYPES_H

#include "compose_msg_types.h" /* MSG_COMPOSE_BASE */

#define MSG_DIST_HEADER (MSG_COMPOSE_BASE + 9 * 10000L)    /* scene header and triangle count */
#define MSG_DIST_DATA (MSG_COMPOSE_BASE + 9 * 10000L + 1)  /* a small group of triangles */
#define MSG_DIST_ABORT (MSG_COMPOSE_BASE + 9 * 10000L + 2) /* node 0 failed while reading */
#define MSG_REPORT_RECORDS (MSG_COMPOSE_BASE + 10 * 10000L) /* a node's per-frame records, after the run */

#endif
