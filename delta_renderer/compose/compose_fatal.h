/* compose_fatal.h: the one way the composition ends a job. A broken message (wrong size, a pixel
 * off the screen or of another node, the wrong layout or sender) cannot be composed around: the
 * picture would be wrong, and its sender's peers would wait for messages that never come. So
 * every check of compose/ calls compose_fatal, which names this node, the message type, its
 * sender and what was wrong on one line of stderr, then exits non-zero; the NX shim turns a
 * non-zero exit into the end of the whole job (docs/NX.md, "Start and end"), so no rank hangs. */
#ifndef DELTA_COMPOSE_FATAL_H
#define DELTA_COMPOSE_FATAL_H

/* "compose: node N: message type T from node M: what". type < 0: no message is involved (out of
 * memory, a broken invariant); from_node < 0: the sender is not known or not the point. */
void compose_fatal(long type, long from_node, const char* fmt, ...)
    __attribute__((noreturn, format(printf, 3, 4)));

#endif
