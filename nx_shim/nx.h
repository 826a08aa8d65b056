/* nx.h: Intel NX message passing (Paragon, as on the iPSC/860 and the Touchstone Delta) on MPI.
 *
 * Period programs include this header (or cube.h / mesh.h) and call no init: MPI starts on the
 * first NX call and ends when the program returns from main or calls exit(). All counts are
 * bytes, all arguments long, as NX had them. See docs/NX.md for the full contract.
 *
 * Choices where NX left things undefined (each is tested in tests/nx/):
 *  - Types: ordinary 0..1,073,741,823; force types FORCE_TYPE + t = 2^30 + t up to 1,999,999,999
 *    (FORCE_TYPE is the iPSC headers' object-like constant, 1073741824, as period code writes it).
 *    typesel -1 matches any ordinary type, never a force type. Any type works whatever
 *    MPI_TAG_UB is (types above the tag bound travel with a small header).
 *  - Order: messages from one node to another are matched in the order sent.
 *  - A receive matches the earliest posted receive first (irecv, hrecv, crecv in posting
 *    order); a message no receive wants is kept until one does.
 *  - csend and isend's buffer: csend returns when the buffer may be reused, at any length,
 *    whether or not a receive is posted. csend to node -1 sends to every other node.
 *    A node may send to itself.
 *  - A message longer than the receive buffer (EQMSGLONG) ends the job with a message naming
 *    the node, type and both lengths; the underscore forms return -1 with errno = EQMSGLONG and
 *    leave the message queued for a later, larger receive.
 *  - Message ids: NX_MAX_MSGIDS may be outstanding (isend/irecv/hrecv not yet released by
 *    msgdone returning 1, msgwait, msgcancel or msgignore's completion); one more ends the job.
 *  - ptype: one process per node; myptype() is 0, messages carry ptype 0, a ptype argument of a
 *    send is accepted and ignored, ptypesel must be -1 or 0 to match.
 *  - msginfo[]: [0] type, [1] count (bytes), [2] node, [3] ptype of the last message received
 *    or probed by this node; infotype() etc. read it. crecvx/irecvx's info[] gets the same 4.
 *  - Handlers (hrecv) are one-shot, run inside NX calls (any wait, msgdone, iprobe, flick),
 *    never inside another handler, and not while masktrap(1) is in force.
 *  - msgcancel of a send waits until its buffer is reusable (MPI cannot take a send back);
 *    msgcancel of a receive withdraws it if it has not matched yet.
 *  - Collectives are the same on every node whether or not it has handlers posted.
 *  - No hang (docs/NX.md, "Hangs"): a wait that a node which has ended can no longer satisfy
 *    ends the job naming both; NX_TIMEOUT=seconds (600 by default, 0 off) ends a job whose node
 *    has waited that long in one call with no message arriving; a deadlocked simulation ends
 *    with status 1, each node's call named.
 */
#ifndef NX_SHIM_NX_H
#define NX_SHIM_NX_H

#ifdef __cplusplus
extern "C" {
#endif

#define NX_FORCE_TYPE_BASE 1073741824L /* 2^30 */
#define NX_MAX_TYPE 1999999999L
/* object-like, as in the iPSC headers: period code writes FORCE_TYPE + mynode() */
#define FORCE_TYPE 1073741824L
#define NX_MAX_MSGIDS 4096

/* errno values set by the underscore forms (numbered clear of the system's). */
#define EQMSGLONG 2001  /* message longer than the receive buffer */
#define EQNOMID 2002    /* out of message ids */
#define EQBADMID 2003   /* not a message id in use */
#define EQBADTYPE 2004  /* type or typesel out of range */
#define EQBADNODE 2005  /* no such node */
#define EQBADCOUNT 2006 /* negative count */

extern long msginfo[8];

/* identity and time */
long mynode(void);
long numnodes(void);
long myptype(void);
double dclock(void); /* seconds */
long mclock(void);   /* milliseconds */

/* point to point */
void csend(long type, const void* buf, long count, long node, long ptype);
void crecv(long typesel, void* buf, long count);
long isend(long type, const void* buf, long count, long node, long ptype);
long irecv(long typesel, void* buf, long count);
void crecvx(long typesel, void* buf, long count, long nodesel, long ptypesel, long info[]);
long irecvx(long typesel, void* buf, long count, long nodesel, long ptypesel, long info[]);
long msgdone(long mid);
void msgwait(long mid);
void msgcancel(long mid);
void msgignore(long mid);
void cprobe(long typesel);
long iprobe(long typesel);
void cprobex(long typesel, long nodesel, long ptypesel, long info[]);
long iprobex(long typesel, long nodesel, long ptypesel, long info[]);
long infocount(void);
long infonode(void);
long infotype(void);
long infoptype(void);

/* handlers */
typedef void (*nx_handler_t)(long type, long count, long node, long ptype);
long hrecv(long typesel, void* buf, long count, nx_handler_t handler);
long hrecvx(long typesel, void* buf, long count, long nodesel, long ptypesel, nx_handler_t handler);
long masktrap(long state); /* 1 masks handlers, 0 unmasks; returns the previous state */
void flick(void);          /* give handlers and incoming messages a chance to run */

/* collectives: x[n] combined over all nodes, result on every node; work[n] is scratch */
void gsync(void);
void gisum(long x[], long n, long work[]);
void gssum(float x[], long n, float work[]);
void gdsum(double x[], long n, double work[]);
void giprod(long x[], long n, long work[]);
void gsprod(float x[], long n, float work[]);
void gdprod(double x[], long n, double work[]);
void gihigh(long x[], long n, long work[]);
void gshigh(float x[], long n, float work[]);
void gdhigh(double x[], long n, double work[]);
void gilow(long x[], long n, long work[]);
void gslow(float x[], long n, float work[]);
void gdlow(double x[], long n, double work[]);
void gior(long x[], long n, long work[]);
void giand(long x[], long n, long work[]);
/* gcolx: node i contributes xlens[i] bytes from x; y gets all contributions in node order */
void gcolx(const void* x, const long xlens[], void* y);

/* underscore forms: -1 with errno set where the plain forms end the job */
long _csend(long type, const void* buf, long count, long node, long ptype);
long _crecv(long typesel, void* buf, long count);
long _isend(long type, const void* buf, long count, long node, long ptype);
long _irecv(long typesel, void* buf, long count);
long _crecvx(long typesel, void* buf, long count, long nodesel, long ptypesel, long info[]);
long _irecvx(long typesel, void* buf, long count, long nodesel, long ptypesel, long info[]);
long _msgdone(long mid);
long _msgwait(long mid);
long _msgcancel(long mid);
long _msgignore(long mid);
long _cprobe(long typesel);
long _iprobe(long typesel);
long _gsync(void);

/* processes: one per node here, so ending any process ends the job (docs/NX.md, "Processes").
 * killproc and killcube print "nx: node N: killproc(node, ptype): ..." and end the job with
 * status 1; led (the Delta's front-panel light) is accepted and does nothing. */
void killproc(long node, long ptype);
void killcube(long node, long ptype);
void led(long state);

/* extension: let MPI see the arguments first (optional; without it MPI starts on first use) */
void nx_init(int* argc, char*** argv);

#ifdef __cplusplus
}
#endif

#endif
