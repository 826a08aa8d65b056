/* cube.h: the iPSC/860 header. Same calls as nx.h; the iPSC programs' view of the machine. */
#ifndef NX_SHIM_CUBE_H
#define NX_SHIM_CUBE_H
#include "nx.h"
#endif
