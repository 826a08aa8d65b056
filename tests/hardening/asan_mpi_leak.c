/* asan_mpi_leak.c: checks the Open MPI leak suppressions (lsan_mpi.supp) of the sanitizer pass.
 * Each rank leaks exactly 777 bytes of its own; the test passes only when LeakSanitizer reports
 * that leak and nothing else, i.e. MPI's own leaks are suppressed and ours are not. */
#include <mpi.h>
#include <stdio.h>
#include <stdlib.h>

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  char* leaked = (char*)malloc(777);
  leaked[0] = 1;
  printf("leaking %p\n", (void*)leaked);
  leaked = NULL;
  MPI_Finalize();
  return 0;
}
