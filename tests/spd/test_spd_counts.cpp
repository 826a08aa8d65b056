/* Exact triangle counts: the paper's Table 2 at the default size factors, and the closed
 * formulas of SPD.md §2 at other size factors and options, against what the generators emit. */
#include <string.h>

#include "spd_check.h"
#include "spd_generators.h"

static void check_count(const char* name, int sf, const SpdOptions* o, long long expected) {
  long long formula = (long long)spd_triangle_count(name, sf, o, NULL);
  CHECK(formula == expected, "%s SF %d: formula gives %lld, expected %lld", name, sf, formula, expected);
  Scene s;
  scene_init(&s);
  char err[256];
  int rc = spd_generate(name, sf, o, &s, err, sizeof err);
  CHECK(rc == 0, "%s SF %d: %s", name, sf, err);
  CHECK(s.num_triangles == expected, "%s SF %d: generated %lld, expected %lld", name, sf,
        (long long)s.num_triangles, expected);
  CHECK(strcmp(s.name, name) == 0, "%s: scene name '%s'", name, s.name);
  scene_free(&s);
}

int main() {
  /* Table 2 of the paper, at size factor 0 (= default) */
  check_count("mountain", 0, NULL, 524288);
  check_count("tree", 0, NULL, 425776);
  check_count("tetra", 0, NULL, 262144);
  check_count("lattice", 0, NULL, 235200);
  check_count("teapot", 0, NULL, 159600);
  CHECK(spd_default_size_factor("mountain") == 9 && spd_default_size_factor("tree") == 10 &&
            spd_default_size_factor("tetra") == 9 && spd_default_size_factor("lattice") == 9 &&
            spd_default_size_factor("teapot") == 50,
        "default size factors");

  /* other size factors, worked by hand from the formulas */
  check_count("tetra", 1, NULL, 4);
  check_count("tetra", 3, NULL, 64);
  check_count("tetra", 6, NULL, 4096);
  check_count("mountain", 1, NULL, 8);
  check_count("mountain", 3, NULL, 128);
  check_count("mountain", 6, NULL, 8192);
  check_count("tree", 1, NULL, 3 * 208);
  check_count("tree", 3, NULL, 15 * 208);
  check_count("tree", 11, NULL, 4095LL * 208);
  check_count("lattice", 1, NULL, 8 * 192 + 12 * 16);
  check_count("lattice", 2, NULL, 27 * 192 + 54 * 16);
  check_count("lattice", 12, NULL, 2197LL * 192 + 3 * 12 * 169 * 16);
  check_count("teapot", 2, NULL, 256 - 16);
  check_count("teapot", 4, NULL, 992);
  check_count("teapot", 6, NULL, 64 * 36 - 48);

  /* the parts the paper left out, as options */
  SpdOptions o;
  spd_options_default(&o);
  o.mountain_spheres = 1;
  check_count("mountain", 3, &o, 128 + 4 * 192);
  spd_options_default(&o);
  o.tree_ground = 1;
  check_count("tree", 3, &o, 15 * 208 + 2);
  spd_options_default(&o);
  o.teapot_checkerboard = 1;
  check_count("teapot", 4, &o, 992 + 32);
  /* the resolutions: 12 U^2 per sphere, 4 C per cone */
  spd_options_default(&o);
  o.sphere_resolution = 3;
  o.cone_resolution = 6;
  check_count("lattice", 2, &o, 27 * 108 + 54 * 24);
  check_count("tree", 2, &o, 7 * (108 + 24));

  /* the names and the range bounds */
  int n = 0;
  for (const char* const* p = spd_scene_names(); *p; p++) n++;
  CHECK(n == 5, "five scene names, got %d", n);
  int lo, hi;
  CHECK(spd_size_factor_range("tetra", &lo, &hi) == 0 && lo == 1 && hi >= 9, "tetra range");
  CHECK(spd_triangle_count("tetra", hi + 1, NULL, NULL) == -1, "tetra SF beyond range has no count");
  CHECK(spd_triangle_count("cube", 1, NULL, NULL) == -1, "unknown scene has no count");
  CHECK(spd_triangle_count("teapot", 1, NULL, NULL) == -1, "teapot n = 1 is out of range");
  return check_report("spd.counts");
}
