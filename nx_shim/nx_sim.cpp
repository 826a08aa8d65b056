/* nx_sim.cpp: the simulated-Delta extensions (nx_sim.h). */
#include "nx_sim.h"

#include "nx_internal.h"

#ifdef NX_SMPI
#include <simgrid/host.h>
#include <smpi/smpi.h>
#endif

extern "C" int nx_is_simulated(void) {
#ifdef NX_SMPI
  return 1;
#else
  return 0;
#endif
}

extern "C" void nx_charge_seconds(double s) {
#ifdef NX_SMPI
  NX_ENSURE_STARTED();
  if (s > 0)
    smpi_execute_flops(s * sg_host_get_speed(sg_host_self())); /* exactly s at this host's speed */
#else
  (void)s;
#endif
}
