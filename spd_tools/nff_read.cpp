#include "nff.h"
#include "spd_util.h"
int nff_read(const char* path, Scene*, const NffReadOptions*, char* err, size_t errlen) {
  return spd_fail(err, errlen, "%s: NFF reading not yet implemented", path);
}
