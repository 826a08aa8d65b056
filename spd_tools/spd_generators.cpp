/* spd_generators.cpp: the scene table (names, size factors, count formulas), the shared SPD
 * header, and the two ways out: a Scene in memory or SPD-style NFF. */
#include "spd_generators.h"

#include <string.h>

#include "nff.h"
#include "spd_scenes.h"
#include "safe_output.h"
#include "spd_util.h"

typedef void (*GenFn)(int, const SpdOptions*, Scene*, SpdSink*);

struct SceneEntry {
  const char* name;
  int default_sf, min_sf, max_sf;
  const char* formula;
  GenFn gen;
};

/* Bounds keep a scene within a few GB of memory; teapot starts at 2 because at n = 1 some
 * patches' corner triangles are collinear (dropped), so the formula would overcount. */
static const SceneEntry kScenes[] = {
    {"teapot", 50, 2, 400, "64 n^2 - 8 n  (+ 2 n^2 with the checkerboard)", gen_teapot},
    {"lattice", 9, 1, 40, "(n+1)^3 * 12 U^2 + 3 n (n+1)^2 * 4 C  (U = C = 4: 192 and 16)", gen_lattice},
    {"tetra", 9, 1, 12, "4^SF", gen_tetra},
    {"tree", 10, 1, 14, "(2^(SF+1) - 1) * (12 U^2 + 4 C)  (+ 2 with the ground)", gen_tree},
    {"mountain", 9, 1, 11, "2 * 4^SF  (+ 4 * 12 U^2 with the spheres)", gen_mountain},
};
static const int kNumScenes = 5;
static const char* const kNames[] = {"teapot", "lattice", "tetra", "tree", "mountain", NULL};

static const SceneEntry* find_scene(const char* name) {
  if (!name) return NULL;
  for (int i = 0; i < kNumScenes; i++)
    if (strcmp(name, kScenes[i].name) == 0) return &kScenes[i];
  return NULL;
}

void spd_options_default(SpdOptions* o) { memset(o, 0, sizeof *o); }
const char* const* spd_scene_names(void) { return kNames; }
int spd_is_scene(const char* name) { return find_scene(name) != NULL; }

int spd_default_size_factor(const char* name) {
  const SceneEntry* e = find_scene(name);
  return e ? e->default_sf : -1;
}

int spd_size_factor_range(const char* name, int* min_sf, int* max_sf) {
  const SceneEntry* e = find_scene(name);
  if (!e) return -1;
  if (min_sf) *min_sf = e->min_sf;
  if (max_sf) *max_sf = e->max_sf;
  return 0;
}

static int resolved_res(int r) { return r == 0 ? 4 : r; }

int64_t spd_triangle_count(const char* name, int sf, const SpdOptions* opts, const char** formula) {
  const SceneEntry* e = find_scene(name);
  if (!e) return -1;
  if (formula) *formula = e->formula;
  SpdOptions o;
  if (opts) o = *opts; else spd_options_default(&o);
  if (sf == 0) sf = e->default_sf;
  if (sf < e->min_sf || sf > e->max_sf) return -1;
  int64_t u = resolved_res(o.sphere_resolution), c = resolved_res(o.cone_resolution);
  if (u < 1 || u > 64 || c < 1 || c > 64) return -1;
  int64_t sphere = 12 * u * u, cone = 4 * c, n = sf;
  if (!strcmp(name, "tetra")) return (int64_t)1 << (2 * sf);
  if (!strcmp(name, "mountain")) return ((int64_t)2 << (2 * sf)) + (o.mountain_spheres ? 4 * sphere : 0);
  if (!strcmp(name, "tree"))
    return (((int64_t)2 << sf) - 1) * (sphere + cone) + (o.tree_ground ? 2 : 0);
  if (!strcmp(name, "lattice")) return (n + 1) * (n + 1) * (n + 1) * sphere + 3 * n * (n + 1) * (n + 1) * cone;
  if (!strcmp(name, "teapot")) return 64 * n * n - 8 * n + (o.teapot_checkerboard ? 2 * n * n : 0);
  return -1;
}

void spd_common_header(Scene* s, const char* name) {
  scene_init(s);
  snprintf(s->name, sizeof s->name, "%s", name);
  s->background[0] = 0.078f;
  s->background[1] = 0.361f;
  s->background[2] = 0.753f;
  s->view.xres = s->view.yres = 512;
}

void spd_set_view(Scene* s, const double from[3], const double at[3], const double up[3],
                  double angle, double hither) {
  for (int i = 0; i < 3; i++) {
    s->view.from[i] = (float)from[i];
    s->view.at[i] = (float)at[i];
    s->view.up[i] = (float)up[i];
  }
  s->view.angle_deg = (float)angle;
  s->view.hither = (float)hither;
}

void spd_add_light(Scene* s, double x, double y, double z) {
  if (s->num_lights >= SCENE_MAX_LIGHTS) return;
  SceneLight* l = &s->lights[s->num_lights++];
  l->pos[0] = (float)x;
  l->pos[1] = (float)y;
  l->pos[2] = (float)z;
  l->rgb[0] = l->rgb[1] = l->rgb[2] = 1.0f;
}

/* Common argument checks; fills *e, *sf and *o. */
static int check_args(const char* name, int size_factor, const SpdOptions* opts,
                      const SceneEntry** e, int* sf, SpdOptions* o, char* err, size_t errlen) {
  *e = find_scene(name);
  if (!*e) {
    return spd_fail(err, errlen,
                    "unknown scene '%s' (the SPD scenes are teapot, lattice, tetra, tree, mountain)",
                    name ? name : "(null)");
  }
  *sf = size_factor == 0 ? (*e)->default_sf : size_factor;
  if (*sf < (*e)->min_sf || *sf > (*e)->max_sf)
    return spd_fail(err, errlen, "%s: size factor %d out of range %d..%d", name, size_factor,
                    (*e)->min_sf, (*e)->max_sf);
  if (opts) *o = *opts; else spd_options_default(o);
  o->sphere_resolution = resolved_res(o->sphere_resolution);
  o->cone_resolution = resolved_res(o->cone_resolution);
  if (o->sphere_resolution < 1 || o->sphere_resolution > 64)
    return spd_fail(err, errlen, "%s: sphere resolution %d out of range 1..64", name,
                    o->sphere_resolution);
  if (o->cone_resolution < 1 || o->cone_resolution > 64)
    return spd_fail(err, errlen, "%s: cone resolution %d out of range 1..64", name,
                    o->cone_resolution);
  return 0;
}

int spd_generate(const char* name, int size_factor, const SpdOptions* opts, Scene* out, char* err,
                 size_t errlen) {
  const SceneEntry* e;
  int sf;
  SpdOptions o;
  if (check_args(name, size_factor, opts, &e, &sf, &o, err, errlen) != 0) return -1;
  Scene s;
  scene_init(&s);
  SpdSink k;
  sink_init_scene(&k, &s, spd_triangle_count(name, sf, &o, NULL), o.sphere_resolution,
                  o.cone_resolution);
  Scene header;
  if (!k.out_of_memory) e->gen(sf, &o, &header, &k);
  if (k.out_of_memory) {
    scene_free(&s);
    return spd_fail(err, errlen, "%s: out of memory at size factor %d", name, sf);
  }
  header.tris = s.tris;
  header.num_triangles = s.num_triangles;
  scene_free(out);
  *out = header;
  return 0;
}

int spd_write_nff_stream(FILE* f, const char* name, int size_factor, const SpdOptions* opts,
                         int tessellated, char* err, size_t errlen) {
  const SceneEntry* e;
  int sf;
  SpdOptions o;
  if (check_args(name, size_factor, opts, &e, &sf, &o, err, errlen) != 0) return -1;
  Scene header;
  SpdSink k;
  sink_init_nff(&k, f, tessellated, o.sphere_resolution, o.cone_resolution);
  k.header = &header;
  e->gen(sf, &o, &header, &k);
  if (!k.header_written) nff_write_header(f, &header);
  if (ferror(f)) return spd_fail(err, errlen, "%s: write error", name);
  return 0;
}

int spd_write_nff(const char* path, const char* name, int size_factor, const SpdOptions* opts,
                  int tessellated, char* err, size_t errlen) {
  SafeOutput out;
  if (safe_output_open(&out, path, "w", err, errlen) != 0) return -1;
  static char buf[1 << 16];
  setvbuf(out.f, buf, _IOFBF, sizeof buf);
  int ok = spd_write_nff_stream(out.f, name, size_factor, opts, tessellated, err, errlen) == 0;
  return safe_output_close(&out, ok, err, errlen); /* on !ok the temporary goes, the message stays */
}
