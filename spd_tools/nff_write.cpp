#include "nff.h"
#include "spd_util.h"
int nff_write(const char* path, const Scene*, char* err, size_t errlen) {
  return spd_fail(err, errlen, "%s: NFF writing not yet implemented", path);
}
void nff_write_header(FILE*, const Scene*) {}
void nff_write_material(FILE*, float, float, float, float, float, float, float, float) {}
