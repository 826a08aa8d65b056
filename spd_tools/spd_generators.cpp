#include "spd_generators.h"
#include <string.h>
#include "spd_util.h"
static const char* const kNames[] = {"teapot", "lattice", "tetra", "tree", "mountain", NULL};
void spd_options_default(SpdOptions* o) { memset(o, 0, sizeof *o); }
const char* const* spd_scene_names(void) { return kNames; }
int spd_is_scene(const char* n) { for (int i = 0; kNames[i]; i++) if (!strcmp(n, kNames[i])) return 1; return 0; }
int spd_default_size_factor(const char*) { return -1; }
int spd_size_factor_range(const char*, int*, int*) { return -1; }
int64_t spd_triangle_count(const char*, int, const SpdOptions*, const char**) { return -1; }
int spd_generate(const char* n, int, const SpdOptions*, Scene*, char* err, size_t errlen) {
  return spd_fail(err, errlen, "%s: not yet implemented", n);
}
int spd_write_nff_stream(FILE*, const char* n, int, const SpdOptions*, int, char* err, size_t errlen) {
  return spd_fail(err, errlen, "%s: not yet implemented", n);
}
int spd_write_nff(const char*, const char* n, int, const SpdOptions*, int, char* err, size_t errlen) {
  return spd_fail(err, errlen, "%s: not yet implemented", n);
}
