/* scene_load.cpp: a scene name generates in memory; a .tri or .nff path is read. */
#include "scene_load.h"

#include <string.h>

#include "nff.h"
#include "spd_generators.h"
#include "spd_util.h"
#include "tri_format.h"

static int ends_with(const char* s, const char* suffix) {
  size_t n = strlen(s), m = strlen(suffix);
  return n >= m && strcmp(s + n - m, suffix) == 0;
}

int scene_load(const char* what, int size_factor, Scene* out, char* err, size_t errlen) {
  if (spd_is_scene(what)) return spd_generate(what, size_factor, NULL, out, err, errlen);
  if (ends_with(what, ".tri")) return tri_read(what, out, err, errlen);
  if (ends_with(what, ".nff")) return nff_read(what, out, NULL, err, errlen);
  return spd_fail(err, errlen,
                  "%s: not a scene name (teapot, lattice, tetra, tree, mountain) nor a .tri or .nff file",
                  what);
}
