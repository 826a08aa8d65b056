/* nx_collective.cpp: NX global operations (gsync, g{i,s,d}{sum,prod,high,low}, gior, giand,
 * gcolx). Every node of a job uses the same form of MPI collective, whatever handlers it has
 * posted: MPI matches a blocking collective only with a blocking one (SMPI reports the mix as a
 * deadlock), and NX handlers do not change what a collective is.
 *  - real MPI: the non-blocking collectives, waited for while serving incoming messages and
 *    handlers (nx_wait_collective), so a node in a collective never blocks a node still sending
 *    to it;
 *  - SMPI: the blocking ones (better algorithms than SMPI's non-blocking ones, and the simulated
 *    times the project's figures rest on); sends are detached there, so no sender waits on a
 *    node inside one, and handlers whose messages came meanwhile run as it returns.
 * work[] is never touched: MPI reduces in place. */
#include <stdlib.h>

#include "nx_engine.h"
#include "nx_fault.h"

static void reduce_in_place(void* x, long n, MPI_Datatype type, MPI_Op op, const char* name) {
  NX_ENSURE_STARTED();
  if (n < 0)
    nx_fatal("%s: negative element count %ld", name, n);
  if (n == 0)
    return;
  NX_FAULT_WAIT(name);
  nx_collective_begin(name);
#ifdef NX_SMPI
  MPI_Allreduce(MPI_IN_PLACE, x, (int)n, type, op, nx_comm);
#else
  MPI_Request req;
  MPI_Iallreduce(MPI_IN_PLACE, x, (int)n, type, op, nx_comm, &req);
  nx_wait_collective(&req);
#endif
  nx_collective_end();
}

extern "C" {

void gsync(void) {
  NX_ENSURE_STARTED();
  NX_FAULT_WAIT("gsync");
  nx_collective_begin("gsync");
#ifdef NX_SMPI
  MPI_Barrier(nx_comm);
#else
  MPI_Request req;
  MPI_Ibarrier(nx_comm, &req);
  nx_wait_collective(&req);
#endif
  nx_collective_end();
}
long _gsync(void) {
  gsync();
  return 0;
}

void gisum(long x[], long n, long*) { reduce_in_place(x, n, MPI_LONG, MPI_SUM, "gisum"); }
void gssum(float x[], long n, float*) { reduce_in_place(x, n, MPI_FLOAT, MPI_SUM, "gssum"); }
void gdsum(double x[], long n, double*) { reduce_in_place(x, n, MPI_DOUBLE, MPI_SUM, "gdsum"); }
void giprod(long x[], long n, long*) { reduce_in_place(x, n, MPI_LONG, MPI_PROD, "giprod"); }
void gsprod(float x[], long n, float*) { reduce_in_place(x, n, MPI_FLOAT, MPI_PROD, "gsprod"); }
void gdprod(double x[], long n, double*) { reduce_in_place(x, n, MPI_DOUBLE, MPI_PROD, "gdprod"); }
void gihigh(long x[], long n, long*) { reduce_in_place(x, n, MPI_LONG, MPI_MAX, "gihigh"); }
void gshigh(float x[], long n, float*) { reduce_in_place(x, n, MPI_FLOAT, MPI_MAX, "gshigh"); }
void gdhigh(double x[], long n, double*) { reduce_in_place(x, n, MPI_DOUBLE, MPI_MAX, "gdhigh"); }
void gilow(long x[], long n, long*) { reduce_in_place(x, n, MPI_LONG, MPI_MIN, "gilow"); }
void gslow(float x[], long n, float*) { reduce_in_place(x, n, MPI_FLOAT, MPI_MIN, "gslow"); }
void gdlow(double x[], long n, double*) { reduce_in_place(x, n, MPI_DOUBLE, MPI_MIN, "gdlow"); }
void gior(long x[], long n, long*) { reduce_in_place(x, n, MPI_LONG, MPI_BOR, "gior"); }
void giand(long x[], long n, long*) { reduce_in_place(x, n, MPI_LONG, MPI_BAND, "giand"); }

void gcolx(const void* x, const long xlens[], void* y) {
  NX_ENSURE_STARTED();
  NX_FAULT_WAIT("gcolx");
  int* counts = (int*)malloc(sizeof(int) * 2 * (size_t)nx_nodes);
  if (!counts)
    nx_fatal("gcolx: out of memory");
  int* displs = counts + nx_nodes;
  long offset = 0;
  for (long i = 0; i < nx_nodes; i++) {
    if (xlens[i] < 0 || offset + xlens[i] > 0x7fffffffL)
      nx_fatal("gcolx: xlens[%ld] = %ld makes the result negative or over 2 GiB", i, xlens[i]);
    counts[i] = (int)xlens[i];
    displs[i] = (int)offset;
    offset += xlens[i];
  }
  nx_collective_begin("gcolx");
#ifdef NX_SMPI
  MPI_Allgatherv(x, counts[nx_me], MPI_BYTE, y, counts, displs, MPI_BYTE, nx_comm);
#else
  MPI_Request req;
  MPI_Iallgatherv(x, counts[nx_me], MPI_BYTE, y, counts, displs, MPI_BYTE, nx_comm, &req);
  nx_wait_collective(&req);
#endif
  nx_collective_end();
  free(counts);
}

} /* extern "C" */
