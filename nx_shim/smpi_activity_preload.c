/* smpi_activity_preload.c: preloaded (LD_PRELOAD) into the SMPI process by nx_shim/smpirun-delta,
 * host time only; no simulated figure depends on it (docs/SIMULATED_DELTA.md, "Host time").
 *
 * SimGrid 3.32 keeps, per simulated actor, a std::list of the activities it has started. A
 * communication that completes inside a wait leaves that list, but one that completes inside a
 * test (MPI_Test, MPI_Testany, ...: NX msgdone on the SMPI engine) stays in it for the rest of the
 * run: ActivityImpl::test finishes the activity without unhooking it. Every later completion of
 * that actor walks the whole list (std::list::remove), so the walks grow with the frames: at
 * 512 nodes, DPF's late frames spent half the host time there, for lists of several hundred dead
 * entries. Later SimGrid versions keep that set differently.
 *
 * ActivityImpl::test is an exported function reached through the PLT, so this library wraps it:
 * when the real test says done, the activity is taken out of the issuer's list, as a wait would
 * have done. The list's place in ActorImpl is SimGrid 3.32's (read from its ExecImpl::post and
 * CommImpl::finish); any other version, or a list that does not look sound, is left alone.
 * With DELTA_SMPI_PRELOAD_STATS set, the process says at exit how many it took out (a test reads
 * that).
 */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>

typedef _Bool (*activity_test_fn)(void* activity, void* issuer);
typedef void (*release_fn)(void* activity);
typedef void (*node_delete_fn)(void* node, unsigned long bytes);
typedef void (*version_fn)(int* major, int* minor, int* patch);

/* SimGrid 3.32's ActorImpl: std::list<ActivityImplPtr> activities_ at byte 0xc0 */
enum { ACTOR_ACTIVITIES_OFFSET = 0xc0 };

struct list_node {
  struct list_node* next;
  struct list_node* prev;
  void* activity; /* the intrusive pointer's target */
};
struct activity_list {
  struct list_node head; /* head.activity is the list's size */
};

static activity_test_fn real_test = NULL;
static release_fn release_activity = NULL;
static node_delete_fn delete_node = NULL;
static int fix_enabled = -1; /* -1 not decided yet */
static long unhooked = 0, unsound_lists = 0;

static void decide(void) {
  real_test = (activity_test_fn)dlsym(RTLD_NEXT, "_ZN7simgrid6kernel8activity12ActivityImpl4testEPNS0_5actor9ActorImplE");
  release_activity = (release_fn)dlsym(RTLD_DEFAULT, "_ZN7simgrid6kernel8activity21intrusive_ptr_releaseEPNS1_12ActivityImplE");
  delete_node = (node_delete_fn)dlsym(RTLD_DEFAULT, "_ZdlPvm");
  version_fn version = (version_fn)dlsym(RTLD_DEFAULT, "sg_version_get");
  int major = 0, minor = 0, patch = 0;
  if (version) version(&major, &minor, &patch);
  fix_enabled = real_test && release_activity && delete_node && major == 3 && minor == 32;
}

/* Unhooks every node of list that holds activity, as std::list::remove would; does nothing to a
 * list whose links or size do not agree. */
static void remove_from(struct activity_list* list, void* activity) {
  const size_t size = (size_t)list->head.activity;
  size_t seen = 0;
  for (struct list_node* n = list->head.next; n != &list->head; n = n->next) {
    if (n->next->prev != n || ++seen > size) break;
  }
  if (seen != size) {
    unsound_lists++;
    return;
  }
  struct list_node* n = list->head.next;
  while (n != &list->head) {
    struct list_node* next = n->next;
    if (n->activity == activity) {
      n->prev->next = n->next;
      n->next->prev = n->prev;
      list->head.activity = (void*)((size_t)list->head.activity - 1);
      release_activity(n->activity);
      delete_node(n, sizeof *n);
      unhooked++;
    }
    n = next;
  }
}

/* simgrid::kernel::activity::ActivityImpl::test(simgrid::kernel::actor::ActorImpl*) */
_Bool _ZN7simgrid6kernel8activity12ActivityImpl4testEPNS0_5actor9ActorImplE(void* activity, void* issuer) {
  if (fix_enabled < 0) decide();
  if (!real_test) return 0;
  _Bool done = real_test(activity, issuer);
  if (done && fix_enabled && issuer)
    remove_from((struct activity_list*)((char*)issuer + ACTOR_ACTIVITIES_OFFSET), activity);
  return done;
}

__attribute__((destructor)) static void report(void) {
  if (!getenv("DELTA_SMPI_PRELOAD_STATS")) return;
  fprintf(stderr, "smpi_activity_preload: %s; %ld activities taken out of their actor's list after a test, %ld lists left alone\n",
          fix_enabled == 1 ? "on (SimGrid 3.32)" : fix_enabled == 0 ? "off (not SimGrid 3.32)" : "never called", unhooked,
          unsound_lists);
}
