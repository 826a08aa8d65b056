/* mesh.h: the Touchstone Delta header. Same calls as nx.h; a Delta program that wants the
 * node's place in the r x c mesh includes logical_mesh.h as well. */
#ifndef NX_SHIM_MESH_H
#define NX_SHIM_MESH_H
#include "nx.h"
#endif
