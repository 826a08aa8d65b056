/* fuzz_nff.cpp: libFuzzer harness for the NFF reader (nff_read_text, the body of nff_read).
 * Each input is read twice: with everything tessellated and with the paper's triangles-only
 * rule; both must either succeed with a well-formed scene or fail with a message naming the
 * input, and the triangles-only scene can never hold more triangles. */
#include <stddef.h>
#include <stdint.h>

#include "fuzz_check.h"
#include "nff.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const char kName[] = "fuzz.nff";
  char err[512];
  Scene all, tri_only;
  scene_init(&all);
  scene_init(&tri_only);
  err[0] = 0;
  int rc_all = nff_read_text(kName, (const char*)data, size, &all, NULL, err, sizeof err);
  if (rc_all == 0) fuzz_check_scene(&all);
  else fuzz_check_error(err, kName);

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
