/* compose_fatal.cpp: the composition's fatal path (compose_fatal.h). */
#include "compose_fatal.h"
#include "nx.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

void compose_fatal(long type, long from_node, const char* fmt, ...) {
  char what[512];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(what, sizeof what, fmt, ap);
  va_end(ap);
  if (type < 0) fprintf(stderr, "compose: node %ld: %s\n", (long)mynode(), what);
  else if (from_node < 0) fprintf(stderr, "compose: node %ld: message type %ld: %s\n", (long)mynode(), type, what);
  else fprintf(stderr, "compose: node %ld: message type %ld from node %ld: %s\n", (long)mynode(), type, from_node, what);
  fflush(stderr);
  fflush(stdout);
  exit(1);
}
