/* fuzz_nff.cpp: libFuzzer harness for the NFF reader (nff_read_text, the body of nff_read).
 * Each input is read twice: with everything tessellated and with the paper's triangles-only
 * rule; both must either succeed with a well-formed scene or fail with a message naming the
 * input, and the triangles-only scene can never hold more triangles. An accepted scene is also
 * written as .tri and read back, and must come back the same. */
#include <stddef.h>
#include <stdint.h>

#include <unistd.h>

#include "fuzz_check.h"
#include "nff.h"
#include "tri_format.h"

/* An accepted scene must survive the .tri file unchanged: what spdgen or a tool writes from
 * it, the renderer reads back bit for bit. */
static void check_tri_round_trip(const Scene* s) {
  static char path[256];
  if (!path[0]) {
    const char* dir = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
    snprintf(path, sizeof path, "%s/fuzz_nff.%ld.tri", dir, (long)getpid());
  }
  char err[512] = "";
  FUZZ_REQUIRE(tri_write(path, s, err, sizeof err) == 0, "tri_write: %s", err);
  Scene back;
  scene_init(&back);
  FUZZ_REQUIRE(tri_read(path, &back, err, sizeof err) == 0, "tri_read of what tri_write wrote: %s", err);
  FUZZ_REQUIRE(back.num_triangles == s->num_triangles, "count %lld became %lld",
               (long long)s->num_triangles, (long long)back.num_triangles);
  FUZZ_REQUIRE(s->num_triangles == 0 ||
                   memcmp(back.tris, s->tris, (size_t)s->num_triangles * sizeof(Triangle)) == 0,
               "triangles changed in the .tri round trip");
  FUZZ_REQUIRE(memcmp(&back.view, &s->view, sizeof back.view) == 0 &&
                   back.num_lights == s->num_lights &&
                   memcmp(back.lights, s->lights, sizeof(SceneLight) * (size_t)s->num_lights) == 0 &&
                   memcmp(back.background, s->background, sizeof back.background) == 0 &&
                   strcmp(back.name, s->name) == 0,
               "header changed in the .tri round trip");
  scene_free(&back);
  unlink(path);
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const char kName[] = "fuzz.nff";
  char err[512];
  Scene all, tri_only;
  scene_init(&all);
  scene_init(&tri_only);
  err[0] = 0;
  int rc_all = nff_read_text(kName, (const char*)data, size, &all, NULL, err, sizeof err);
  if (rc_all == 0) {
    fuzz_check_scene(&all);
    check_tri_round_trip(&all);
  } else {
    fuzz_check_error(err, kName);
  }

  NffReadOptions o = {0, 0, 1};
  err[0] = 0;
  int rc_tri = nff_read_text(kName, (const char*)data, size, &tri_only, &o, err, sizeof err);
  if (rc_tri == 0) fuzz_check_scene(&tri_only);
  else fuzz_check_error(err, kName);
  if (rc_all == 0 && rc_tri == 0)
    FUZZ_REQUIRE(tri_only.num_triangles <= all.num_triangles, "triangles-only %lld > all %lld",
                 (long long)tri_only.num_triangles, (long long)all.num_triangles);
  scene_free(&all);
  scene_free(&tri_only);
  return 0;
}
