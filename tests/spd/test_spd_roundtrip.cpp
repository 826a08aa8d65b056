/* Round trips: generator -> SPD-style NFF -> reader gives the same triangles (to %g print
 * precision), -> .tri -> reader exactly; a Scene through nff_write (%.9g) and back is exact;
 * the streaming .tri reader gives what tri_read gives; and generating twice writes
 * byte-identical files. Usage: test_spd_roundtrip TMP_DIR */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "nff.h"
#include "spd_check.h"
#include "spd_generators.h"
#include "tri_format.h"

static const struct {
  const char* scene;
  int sf;
} kCases[] = {{"tetra", 4}, {"mountain", 4}, {"tree", 3}, {"lattice", 2}, {"teapot", 6}};

static void compare(const char* what, const Scene* a, const Scene* b, double rel, double abs_tol) {
  CHECK(a->num_triangles == b->num_triangles, "%s: %lld vs %lld triangles", what,
        (long long)a->num_triangles, (long long)b->num_triangles);
  int64_t n = a->num_triangles < b->num_triangles ? a->num_triangles : b->num_triangles;
  long bad = 0;
  for (int64_t t = 0; t < n; t++) {
    const float* x = &a->tris[t].v[0][0];
    const float* y = &b->tris[t].v[0][0];
    for (int i = 0; i < 12; i++)
      if (!(fabs((double)x[i] - y[i]) <= rel * fmax(fabs(x[i]), fabs(y[i])) + abs_tol) && bad++ < 3)
        CHECK(0, "%s: triangle %lld value %d: %.9g vs %.9g", what, (long long)t, i, x[i], y[i]);
  }
  CHECK(bad == 0, "%s: %ld values differ", what, bad);
}

static void compare_exact(const char* what, const Scene* a, const Scene* b) {
  CHECK(a->num_triangles == b->num_triangles, "%s: counts", what);
  if (a->num_triangles == b->num_triangles && a->num_triangles > 0)
    CHECK(memcmp(a->tris, b->tris, (size_t)a->num_triangles * sizeof(Triangle)) == 0,
          "%s: triangles differ", what);
  CHECK(strcmp(a->name, b->name) == 0, "%s: name '%s' vs '%s'", what, a->name, b->name);
  CHECK(memcmp(&a->view, &b->view, sizeof a->view) == 0, "%s: view differs", what);
  CHECK(a->num_lights == b->num_lights &&
            memcmp(a->lights, b->lights, sizeof(SceneLight) * (size_t)a->num_lights) == 0,
        "%s: lights differ", what);
  CHECK(memcmp(a->background, b->background, sizeof a->background) == 0, "%s: background", what);
}

static int files_equal(const char* p, const char* q) {
  FILE* a = fopen(p, "rb");
  FILE* b = fopen(q, "rb");
  int same = a && b;
  while (same) {
    int x = fgetc(a), y = fgetc(b);
    if (x != y) same = 0;
    if (x == EOF || y == EOF) break;
  }
  if (a) fclose(a);
  if (b) fclose(b);
  return same;
}

int main(int argc, char** argv) {
  if (argc != 2) {
    fprintf(stderr, "usage: %s TMP_DIR\n", argv[0]);
    return 2;
  }
  const char* dir = argv[1];
  char err[512], nff_path[1024], nff2_path[1024], tri_path[1024], tri2_path[1024], what[128];
  for (const auto& c : kCases) {
    snprintf(nff_path, sizeof nff_path, "%s/rt_%s.nff", dir, c.scene);
    snprintf(nff2_path, sizeof nff2_path, "%s/rt_%s_2.nff", dir, c.scene);
    snprintf(tri_path, sizeof tri_path, "%s/rt_%s.tri", dir, c.scene);
    snprintf(tri2_path, sizeof tri2_path, "%s/rt_%s_2.tri", dir, c.scene);
    Scene gen, back, tri;
    scene_init(&gen);
    scene_init(&back);
    scene_init(&tri);
    CHECK(spd_generate(c.scene, c.sf, NULL, &gen, err, sizeof err) == 0, "%s", err);

    /* generator -> NFF (tessellated, as SPD -t) -> reader: equal to print precision */
    CHECK(spd_write_nff(nff_path, c.scene, c.sf, NULL, 1, err, sizeof err) == 0, "%s", err);
    CHECK(nff_read(nff_path, &back, NULL, err, sizeof err) == 0, "%s", err);
    snprintf(what, sizeof what, "%s: generator -> NFF -> reader", c.scene);
    compare(what, &gen, &back, 6e-6, 1e-7);
    /* colours are Kd x colour either way, bit for bit */
    long colour_bad = 0;
    for (int64_t t = 0; t < gen.num_triangles && t < back.num_triangles; t++)
      colour_bad += memcmp(gen.tris[t].rgb, back.tris[t].rgb, sizeof gen.tris[t].rgb) != 0;
    CHECK(colour_bad == 0, "%s: %ld colours differ after NFF", c.scene, colour_bad);

    /* -> .tri -> reader: exact */
    CHECK(tri_write(tri_path, &back, err, sizeof err) == 0, "%s", err);
    CHECK(tri_read(tri_path, &tri, err, sizeof err) == 0, "%s", err);
    snprintf(what, sizeof what, "%s: NFF scene -> .tri -> reader", c.scene);
    compare_exact(what, &back, &tri);

    /* the streaming reader, in large groups of 2,000 and in odd small pieces */
    const long pieces[2] = {2000, 7};
    for (long piece : pieces) {
      Scene h;
      TriReader* r = tri_open(tri_path, &h, err, sizeof err);
      CHECK(r != NULL, "%s", err);
      if (!r) continue;
      CHECK(h.num_triangles == tri.num_triangles && h.tris == NULL, "%s: header count", c.scene);
      Triangle* buf = (Triangle*)malloc(sizeof(Triangle) * (size_t)piece);
      int64_t at = 0;
      long got, mismatch = 0;
      while ((got = tri_read_records(r, buf, piece, err, sizeof err)) > 0) {
        if (at + got > tri.num_triangles ||
            memcmp(buf, tri.tris + at, sizeof(Triangle) * (size_t)got) != 0)
          mismatch++;
        at += got;
      }
      CHECK(got == 0, "%s: %s", c.scene, err);
      CHECK(at == tri.num_triangles && mismatch == 0, "%s: streamed %lld of %lld, %ld bad groups",
            c.scene, (long long)at, (long long)tri.num_triangles, mismatch);
      free(buf);
      tri_close(r);
    }

    /* generator .tri directly: exact, and the same triangles as via NFF to print precision */
    CHECK(tri_write(tri_path, &gen, err, sizeof err) == 0, "%s", err);
    CHECK(tri_read(tri_path, &tri, err, sizeof err) == 0, "%s", err);
    snprintf(what, sizeof what, "%s: generator -> .tri -> reader", c.scene);
    compare_exact(what, &gen, &tri);

    /* a Scene through nff_write (%.9g) and back: exact triangles */
    CHECK(nff_write(nff2_path, &gen, err, sizeof err) == 0, "%s", err);
    CHECK(nff_read(nff2_path, &back, NULL, err, sizeof err) == 0, "%s", err);
    snprintf(what, sizeof what,
             "%s: nff_write -> nff_read", c.scene);
    CHECK(back.num_triangles == gen.num_triangles &&
              memcmp(back.tris, gen.tris, sizeof(Triangle) * (size_t)gen.num_triangles) == 0,
          "%s: not bit-exact", what);

    /* SPD's primitive form ('s' and 'c' lines) read back and tessellated by the reader */
    SpdOptions extras;
    spd_options_default(&extras);
    extras.mountain_spheres = extras.tree_ground = extras.teapot_checkerboard = 1;
    Scene gen_all;
    scene_init(&gen_all);
    CHECK(spd_generate(c.scene, c.sf, &extras, &gen_all, err, sizeof err) == 0, "%s", err);
    CHECK(spd_write_nff(nff_path, c.scene, c.sf, &extras, 0, err, sizeof err) == 0, "%s", err);
    CHECK(nff_read(nff_path, &back, NULL, err, sizeof err) == 0, "%s", err);
    snprintf(what, sizeof what, "%s: primitives NFF -> reader", c.scene);
    compare(what, &gen_all, &back, 2e-5, 2e-6);
    scene_free(&gen_all);

    /* determinism: the same scene twice writes the same bytes */
    Scene again;
    scene_init(&again);
    CHECK(spd_generate(c.scene, c.sf, NULL, &again, err, sizeof err) == 0, "%s", err);
    CHECK(tri_write(tri2_path, &again, err, sizeof err) == 0, "%s", err);
    CHECK(files_equal(tri_path, tri2_path), "%s: two .tri writes differ", c.scene);
    CHECK(spd_write_nff(nff_path, c.scene, c.sf, NULL, 1, err, sizeof err) == 0, "%s", err);
    CHECK(spd_write_nff(nff2_path, c.scene, c.sf, NULL, 1, err, sizeof err) == 0, "%s", err);
    CHECK(files_equal(nff_path, nff2_path), "%s: two NFF writes differ", c.scene);
    scene_free(&again);
    remove(nff_path);
    remove(nff2_path);
    remove(tri_path);
    remove(tri2_path);
    scene_free(&gen);
    scene_free(&back);
    scene_free(&tri);
  }
  return check_report("spd.roundtrip");
}
