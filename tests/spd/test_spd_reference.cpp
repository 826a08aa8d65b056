/* Against SPD 3.6's own output (the .nff files of tests/data, made by SPD at small size factors):
 *  1. our SPD-style NFF equals SPD's file token for token, numbers to %g print precision
 *     (header, lights, materials, spheres, every vertex and normal, in the same order);
 *  2. the reader's triangles of SPD's file ('p 3'/'pp 3' only) equal spd_generate's, vertex for
 *     vertex, with the same colours, and the same view, lights and background;
 *  3. the reader's full tessellation of SPD's file (spheres, quads) equals spd_generate with the
 *     extras on. Usage: test_spd_reference DATA_DIR */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "nff.h"
#include "spd_check.h"
#include "spd_generators.h"

struct RefCase {
  const char* file;
  const char* scene;
  int sf;
  int primitives; /* SPD wrote spheres as 's' (mount, no -t) */
};

static const RefCase kCases[] = {
    {"tetra.nff", "tetra", 3, 0},     {"mount.nff", "mountain", 3, 1}, {"teapot.nff", "teapot", 4, 0},
    {"tree.nff", "tree", 3, 0},       {"lattice.nff", "lattice", 2, 0},
};

static int close_enough(double a, double b) {
  /* %g keeps 6 significant digits: half a unit in the 6th digit, plus float storage */
  return fabs(a - b) <= 6e-6 * fmax(fabs(a), fabs(b)) + 1e-7;
}

static char* slurp(FILE* f, long* len) {
  fseek(f, 0, SEEK_END);
  *len = ftell(f);
  rewind(f);
  char* buf = (char*)malloc((size_t)*len + 1);
  if (fread(buf, 1, (size_t)*len, f) != (size_t)*len) *len = 0;
  buf[*len] = 0;
  return buf;
}

static void compare_tokens(const char* name, char* ours, char* ref) {
  char *sa, *sb;
  char* a = strtok_r(ours, " \t\r\n", &sa);
  char* b = strtok_r(ref, " \t\r\n", &sb);
  long index = 0, bad = 0;
  while (a && b) {
    char *ea, *eb;
    double x = strtod(a, &ea), y = strtod(b, &eb);
    int num_a = ea != a && !*ea, num_b = eb != b && !*eb;
    int same = (num_a && num_b) ? close_enough(x, y) : (!num_a && !num_b && strcmp(a, b) == 0);
    if (!same && bad++ < 5) CHECK(same, "%s: token %ld: ours '%s', SPD's '%s'", name, index, a, b);
    a = strtok_r(NULL, " \t\r\n", &sa);
    b = strtok_r(NULL, " \t\r\n", &sb);
    index++;
  }
  CHECK(!a && !b, "%s: token counts differ (one file ends at token %ld)", name, index);
  CHECK(bad == 0, "%s: %ld tokens differ", name, bad);
  CHECK(index > 100, "%s: only %ld tokens compared", name, index);
}

static void compare_scenes(const char* what, const Scene* ours, const Scene* ref) {
  CHECK(ours->num_triangles == ref->num_triangles, "%s: %lld triangles, SPD's file %lld", what,
        (long long)ours->num_triangles, (long long)ref->num_triangles);
  long bad = 0;
  int64_t n = ours->num_triangles < ref->num_triangles ? ours->num_triangles : ref->num_triangles;
  for (int64_t t = 0; t < n; t++) {
    const float* a = &ours->tris[t].v[0][0];
    const float* b = &ref->tris[t].v[0][0];
    for (int i = 0; i < 12; i++)
      if (!close_enough(a[i], b[i]) && bad++ < 5)
        CHECK(0, "%s: triangle %lld value %d: ours %.9g, SPD's %.9g", what, (long long)t, i, a[i], b[i]);
  }
  CHECK(bad == 0, "%s: %ld values differ", what, bad);
  const float* va = ours->view.from;
  const float* vb = ref->view.from;
  for (int i = 0; i < 9; i++) CHECK(close_enough(va[i], vb[i]), "%s: view value %d", what, i);
  CHECK(close_enough(ours->view.angle_deg, ref->view.angle_deg), "%s: angle", what);
  CHECK(close_enough(ours->view.hither, ref->view.hither), "%s: hither", what);
  CHECK(ours->view.xres == ref->view.xres && ours->view.yres == ref->view.yres, "%s: resolution", what);
  CHECK(ours->num_lights == ref->num_lights, "%s: %d lights, SPD %d", what, ours->num_lights,
        ref->num_lights);
  for (int l = 0; l < ours->num_lights && l < ref->num_lights; l++)
    for (int i = 0; i < 3; i++)
      CHECK(close_enough(ours->lights[l].pos[i], ref->lights[l].pos[i]) &&
                ours->lights[l].rgb[i] == 1.0f && ref->lights[l].rgb[i] == 1.0f,
            "%s: light %d", what, l);
  for (int i = 0; i < 3; i++)
    CHECK(close_enough(ours->background[i], ref->background[i]), "%s: background", what);
}

int main(int argc, char** argv) {
  if (argc != 2) {
    fprintf(stderr, "usage: %s DATA_DIR\n", argv[0]);
    return 2;
  }
  char err[512];
  for (const RefCase& c : kCases) {
    char path[1024];
    snprintf(path, sizeof path, "%s/%s", argv[1], c.file);
    SpdOptions extras;
    spd_options_default(&extras);
    extras.mountain_spheres = extras.tree_ground = extras.teapot_checkerboard = 1;

    /* 1. NFF text against SPD's */
    FILE* f = tmpfile();
    CHECK(f != NULL, "tmpfile");
    if (!f) continue;
    int rc = spd_write_nff_stream(f, c.scene, c.sf, &extras, !c.primitives, err, sizeof err);
    CHECK(rc == 0, "%s: %s", c.scene, err);
    long len_ours, len_ref;
    char* ours = slurp(f, &len_ours);
    fclose(f);
    FILE* rf = fopen(path, "rb");
    CHECK(rf != NULL, "cannot open %s", path);
    if (!rf) {
      free(ours);
      continue;
    }
    char* ref = slurp(rf, &len_ref);
    fclose(rf);
    compare_tokens(c.file, ours, ref);
    free(ours);
    free(ref);

    /* 2. triangles only (the paper's rule) */
    NffReadOptions ro;
    memset(&ro, 0, sizeof ro);
    ro.triangles_only = 1;
    Scene ref_tris, gen;
    scene_init(&ref_tris);
    scene_init(&gen);
    CHECK(nff_read(path, &ref_tris, &ro, err, sizeof err) == 0, "%s", err);
    CHECK(spd_generate(c.scene, c.sf, NULL, &gen, err, sizeof err) == 0, "%s", err);
    char what[128];
    snprintf(what, sizeof what, "%s (triangles only)", c.file);
    compare_scenes(what, &gen, &ref_tris);

    /* 3. everything, the reader tessellating SPD's spheres and quads */
    Scene ref_all;
    scene_init(&ref_all);
    CHECK(nff_read(path, &ref_all, NULL, err, sizeof err) == 0, "%s", err);
    CHECK(spd_generate(c.scene, c.sf, &extras, &gen, err, sizeof err) == 0, "%s", err);
    snprintf(what, sizeof what, "%s (with extras)", c.file);
    compare_scenes(what, &gen, &ref_all);
    scene_free(&ref_tris);
    scene_free(&ref_all);
    scene_free(&gen);
  }
  return check_report("spd.reference");
}
