/* nx_engine.h: what nx_core.cpp needs from a messaging engine (nx_engine_mpi.cpp for a real
 * MPI, nx_engine_smpi.cpp for SMPI). soft != 0 is an underscore form: errors return -1 with
 * errno set instead of ending the job. name is the NX call, for messages. */
#ifndef NX_SHIM_NX_ENGINE_H
#define NX_SHIM_NX_ENGINE_H

#include <stddef.h>

#include "nx_internal.h"

void nx_engine_start(void);  /* MPI is up, nx_comm exists */
void nx_engine_finish(void); /* the program is leaving with status 0 (real MPI only) */

int nx_do_csend(long type, const void* buf, long count, long node, int soft);
long nx_do_isend(long type, const void* buf, long count, long node, int soft);
long nx_do_crecv(long typesel, void* buf, long count, long nodesel, long ptypesel, long info[],
                 int soft, const char* name);
long nx_do_irecv(long typesel, void* buf, long count, long nodesel, long ptypesel, long info[],
                 nx_handler_t handler, int soft, const char* name);
long nx_do_msgdone(long mid, int soft);
long nx_do_msgwait(long mid, int soft);
long nx_do_msgcancel(long mid, int soft);
long nx_do_msgignore(long mid, int soft);
long nx_do_probe(long typesel, long nodesel, long ptypesel, long info[], int blocking, int soft,
                 const char* name);
long nx_do_masktrap(long state);
void nx_do_flick(void);


/* shared by both engines (nx_core.cpp) */
void nx_set_msginfo(long type, long length, long node);
/* argument checks: 0 when fine, else the errno value, with a reason in why */
int nx_check_send(long type, long count, long node, char* why, size_t why_len);
int nx_check_recv(long typesel, long count, long nodesel, char* why, size_t why_len);

#endif
