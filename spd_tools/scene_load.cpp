#include "scene_load.h"
#include "spd_util.h"
int scene_load(const char* n, int, Scene*, char* err, size_t errlen) {
  return spd_fail(err, errlen, "%s: not yet implemented", n);
}
