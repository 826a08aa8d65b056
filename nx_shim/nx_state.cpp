/* nx_state.cpp: the shim's process state (started, communicator, this node and the node count,
 * the NX_FAULT of nx_fault.h) and its one fatal path, below everything else of the shim: the
 * start and the calls (nx_core.cpp), the engines and the fault injection all use them. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

#include "nx_internal.h"

int nx_started = 0;
MPI_Comm nx_comm = MPI_COMM_NULL;
long nx_me = 0, nx_nodes = 1;
NxFault nx_fault;

void nx_fatal(const char* fmt, ...) {
  char text[512];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(text, sizeof text, fmt, ap);
  va_end(ap);
  fprintf(stderr, "nx: node %ld: %s\n", nx_me, text);
  fflush(stderr);
  fflush(stdout);
#ifdef NX_SMPI
  exit(1); /* SMPI's MPI_Abort ends the simulation with status 0; exit ends it with 1 */
#else
  MPI_Abort(MPI_COMM_WORLD, 1);
  exit(1);
#endif
}

void nx_describe_selectors(long typesel, long nodesel, char* type, size_t typelen, char* from, size_t fromlen) {
  if (typesel == -1)
    snprintf(type, typelen, "any ordinary type");
  else
    snprintf(type, typelen, "type %ld", typesel);
  if (nodesel == -1)
    snprintf(from, fromlen, "any node");
  else
    snprintf(from, fromlen, "node %ld", nodesel);
}
