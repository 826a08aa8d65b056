/* nx_sim.h: extensions for the simulated Delta (SMPI build). Harmless in the MPI build. */
#ifndef NX_SHIM_NX_SIM_H
#define NX_SHIM_NX_SIM_H

#ifdef __cplusplus
extern "C" {
#endif

/* 1 in the SMPI build (the simulated Delta), 0 under a real MPI. */
int nx_is_simulated(void);

/* Advances this node's simulated clock by s seconds of computation (SMPI); no-op otherwise.
 * Host computation is never charged in SMPI runs, so this is the only way compute time
 * enters the simulation. */
void nx_charge_seconds(double s);

#ifdef __cplusplus
}
#endif

#endif
