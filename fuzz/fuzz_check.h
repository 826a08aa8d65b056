/* fuzz_check.h: what a fuzz harness asserts. A broken invariant aborts, so that libFuzzer (and
 * the replay test) reports the input that broke it. */
#ifndef FUZZ_CHECK_H
#define FUZZ_CHECK_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "scene.h"

#define FUZZ_REQUIRE(cond, ...)                                                     \
  do {                                                                              \
    if (!(cond)) {                                                                  \
      fprintf(stderr, "%s:%d: invariant broken: %s: ", __FILE__, __LINE__, #cond); \
      fprintf(stderr, __VA_ARGS__);                                                 \
      fputc('\n', stderr);                                                          \
      abort();                                                                      \
    }                                                                               \
  } while (0)

/* A scene a reader accepted: everything the renderer relies on (scene.h conventions). */
static inline void fuzz_check_scene(const Scene* s) {
  FUZZ_REQUIRE(s->num_triangles >= 0, "count %lld", (long long)s->num_triangles);
  FUZZ_REQUIRE(s->num_triangles == 0 || s->tris != NULL, "no triangle array");
  FUZZ_REQUIRE(memchr(s->name, 0, SCENE_NAME_LEN) != NULL, "name not terminated");
  FUZZ_REQUIRE(s->num_lights >= 0 && s->num_lights <= SCENE_MAX_LIGHTS, "lights %d", s->num_lights);
  FUZZ_REQUIRE(s->view.xres >= 1 && s->view.yres >= 1, "resolution %d x %d", s->view.xres,
               s->view.yres);
  FUZZ_REQUIRE(isfinite(s->view.angle_deg) && s->view.angle_deg > 0 && s->view.angle_deg < 180,
               "angle %g", (double)s->view.angle_deg);
  for (int i = 0; i < 3; i++)
    FUZZ_REQUIRE(isfinite(s->view.from[i]) && isfinite(s->view.at[i]) && isfinite(s->view.up[i]) &&
                     isfinite(s->background[i]),
                 "view or background not finite");
  for (int l = 0; l < s->num_lights; l++)
    for (int i = 0; i < 3; i++)
      FUZZ_REQUIRE(isfinite(s->lights[l].pos[i]) && isfinite(s->lights[l].rgb[i]),
                   "light %d not finite", l);
  for (int64_t t = 0; t < s->num_triangles; t++) {
    const float* f = &s->tris[t].v[0][0];
    for (int i = 0; i < 12; i++)
      FUZZ_REQUIRE(isfinite(f[i]), "triangle %lld field %d is %g", (long long)t, i, (double)f[i]);
  }
}

/* A rejected input: a message that names the input. */
static inline void fuzz_check_error(const char* err, const char* name) {
  FUZZ_REQUIRE(err[0] != 0, "failure without a message");
  FUZZ_REQUIRE(strncmp(err, name, strlen(name)) == 0, "message does not start with '%s': %s", name,
               err);
}

#endif
