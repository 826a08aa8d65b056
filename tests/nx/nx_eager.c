/* nx_eager.c: the MCA parameters the NX shim gives Open MPI before it starts it (nx_core.cpp:
 * the shared-memory transport's eager limit, docs/NX.md "Eager sends"; mpi_yield_when_idle,
 * "Waiting"), read back through the MPI tools interface once the shim has started MPI:
 * `nx_eager EXPECTED [PARAMETER]` (default btl_vader_eager_limit) prints "nx_eager: N nodes,
 * PARAMETER EXPECTED on every node" when every node has it, else each node's value and exits 1. */
#include <mpi.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nx.h"

int main(int argc, char** argv) {
  long me = mynode(); /* the first NX call starts MPI */
  long expected = argc > 1 ? atol(argv[1]) : -1;
  const char* name = argc > 2 ? argv[2] : "btl_vader_eager_limit";
  int provided = 0;
  if (MPI_T_init_thread(MPI_THREAD_SINGLE, &provided) != MPI_SUCCESS) {
    printf("nx_eager: node %ld: MPI_T_init_thread failed\n", me);
    return 1;
  }
  int index = -1;
  int found = MPI_T_cvar_get_index(name, &index) == MPI_SUCCESS;
  if (!found && strcmp(name, "btl_vader_eager_limit") == 0)
    found = MPI_T_cvar_get_index("btl_sm_eager_limit", &index) == MPI_SUCCESS;
  if (!found) {
    printf("nx_eager: node %ld: this MPI has no parameter %s\n", me, name);
    MPI_T_finalize();
    return 1;
  }
  MPI_T_cvar_handle handle;
  int count = 0;
  MPI_T_cvar_handle_alloc(index, NULL, &handle, &count);
  /* the eager limit is a size_t in Open MPI 4, mpi_yield_when_idle a bool (an int): both land
   * in the low bytes of a zeroed 8-byte value on a little-endian machine */
  unsigned long long value = 0;
  MPI_T_cvar_read(handle, &value);
  MPI_T_cvar_handle_free(&handle);
  MPI_T_finalize();
  long low = (long)value, high = (long)value, work = 0;
  gilow(&low, 1, &work);
  gihigh(&high, 1, &work);
  if (low != expected || high != expected) {
    printf("nx_eager: node %ld: %s %llu, expected %ld\n", me, name, value, expected);
    return 1;
  }
  if (me == 0)
    printf("nx_eager: %ld nodes, %s %ld on every node\n", numnodes(), name, expected);
  return 0;
}
