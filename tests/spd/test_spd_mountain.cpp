/* The mountain's fractal at the paper's size (SPD.md §3), beyond the SF 3 reference file:
 * the old hash with its SF >= 8 rule equals ((x mod 4) 2^14 + y 2^6) mod 2^16 at SF 9, the
 * Gaussian generator is a pure function of its seed with mean 0 and variance 1, and the SF 9
 * heights span SPD's range of about [-0.610, 0.305]. */
#include <math.h>

#include "spd_check.h"
#include "spd_generators.h"
#include "spd_scenes.h"

int main() {
  /* the hash at SF 9: only x mod 4 matters (SPD's known repetition) */
  long bad = 0;
  for (long x = 0; x <= 512; x += 7)
    for (long y = 0; y <= 512; y += 5)
      if (mountain_seed(x, y, 9) != 21 + (((x % 4) << 14) + (y << 6)) % 65536) bad++;
  CHECK(bad == 0, "SF 9 hash differs from ((x mod 4) 2^14 + y 2^6) mod 2^16 at %ld points", bad);
  /* below SF 8 the third term counts: at SF 3, x << 20, y << 12 and x << 4 */
  CHECK(mountain_seed(4, 0, 3) == 21 + 64, "SF 3 hash of (4, 0)");
  CHECK(mountain_seed(3, 5, 3) == 21 + (((3L << 20) + (5L << 12) + (3L << 4)) & 0xFFFF), "SF 3 hash of (3, 5)");

  /* the generator: pure, and a standard normal over many seeds */
  double sum = 0.0, sum2 = 0.0;
  const int n = 100000;
  for (int s = 0; s < n; s++) {
    double g = mountain_gauss_rand(s);
    CHECK(g == mountain_gauss_rand(s), "seed %d not reproducible", s);
    sum += g;
    sum2 += g * g;
  }
  double mean = sum / n, var = sum2 / n - mean * mean;
  CHECK(fabs(mean) < 0.02 && fabs(var - 1.0) < 0.05, "mean %g variance %g", mean, var);

  /* the paper's mountain */
  Scene s;
  scene_init(&s);
  char err[256];
  CHECK(spd_generate("mountain", 9, NULL, &s, err, sizeof err) == 0, "%s", err);
  float lo = 1e30f, hi = -1e30f;
  for (int64_t t = 0; t < s.num_triangles; t++)
    for (int v = 0; v < 3; v++) {
      if (s.tris[t].v[v][2] < lo) lo = s.tris[t].v[v][2];
      if (s.tris[t].v[v][2] > hi) hi = s.tris[t].v[v][2];
    }
  CHECK(fabs(lo - -0.610) < 0.001 && fabs(hi - 0.305) < 0.001, "SF 9 z range [%g, %g]", lo, hi);
  /* corners of the grid stay at height 0 (the start square) */
  CHECK(s.tris[0].v[0][0] == -1.0f && s.tris[0].v[0][1] == -1.0f && s.tris[0].v[0][2] == 0.0f,
        "first corner");
  scene_free(&s);
  return check_report("spd.mountain");
}
