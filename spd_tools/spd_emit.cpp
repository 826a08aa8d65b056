/* spd_emit.cpp: the two destinations of the generators' primitives (see spd_emit.h). */
#include "spd_emit.h"

#include <stdlib.h>
#include <string.h>

#include "nff.h"
#include "tessellate.h"

void sink_init_scene(SpdSink* k, Scene* s, int64_t expected, int sphere_res, int cone_res) {
  memset(k, 0, sizeof *k);
  k->scene = s;
  k->sphere_res = sphere_res;
  k->cone_res = cone_res;
  free(s->tris);
  s->num_triangles = 0;
  k->capacity = expected > 0 ? expected : 1;
  s->tris = (Triangle*)malloc((size_t)k->capacity * sizeof(Triangle));
  if (!s->tris) {
    k->capacity = 0;
    k->out_of_memory = 1;
  }
}

void sink_init_nff(SpdSink* k, FILE* f, int tessellate, int sphere_res, int cone_res) {
  memset(k, 0, sizeof *k);
  k->nff = f;
  k->nff_tessellate = tessellate;
  k->sphere_res = sphere_res;
  k->cone_res = cone_res;
}

/* Degenerate in the stored precision (float): no area to draw, and it would break edge
 * pairing. Both outputs drop the same triangles, so NFF and the Scene agree. */
static int float_degenerate(const Triangle* t) {
  float e1[3], e2[3];
  for (int i = 0; i < 3; i++) {
    e1[i] = t->v[1][i] - t->v[0][i];
    e2[i] = t->v[2][i] - t->v[0][i];
  }
  float cx = e1[1] * e2[2] - e1[2] * e2[1], cy = e1[2] * e2[0] - e1[0] * e2[2],
        cz = e1[0] * e2[1] - e1[1] * e2[0];
  return cx == 0.0f && cy == 0.0f && cz == 0.0f;
}

int triangle_is_degenerate(const double p[3][3]) {
  Triangle t;
  for (int v = 0; v < 3; v++)
    for (int i = 0; i < 3; i++) t.v[v][i] = (float)p[v][i];
  return float_degenerate(&t);
}

int scene_push_triangle(Scene* s, int64_t* capacity, const double p[3][3], const float rgb[3]) {
  Triangle t;
  for (int v = 0; v < 3; v++)
    for (int i = 0; i < 3; i++) t.v[v][i] = (float)p[v][i];
  if (float_degenerate(&t)) return 0;
  memcpy(t.rgb, rgb, sizeof t.rgb);
  if (s->num_triangles >= *capacity) {
    int64_t cap = *capacity > 0 ? *capacity * 2 : 1024;
    Triangle* grown = (Triangle*)realloc(s->tris, (size_t)cap * sizeof(Triangle));
    if (!grown) return -1;
    s->tris = grown;
    *capacity = cap;
  }
  s->tris[s->num_triangles++] = t;
  return 0;
}

static void push(SpdSink* k, const double p[3][3]) {
  if (k->out_of_memory) return;
  if (scene_push_triangle(k->scene, &k->capacity, p, k->rgb) != 0) k->out_of_memory = 1;
}

/* NFF output starts with the scene's header, which the generator has filled by now. */
static void nff_begin(SpdSink* k) {
  if (k->header && !k->header_written) nff_write_header(k->nff, k->header);
  k->header_written = 1;
}

void sink_material(SpdSink* k, double r, double g, double b, double kd, double ks, double shine,
                   double t, double ior) {
  if (k->nff) nff_begin(k);
  k->rgb[0] = (float)(kd * r);
  k->rgb[1] = (float)(kd * g);
  k->rgb[2] = (float)(kd * b);
  if (k->nff) nff_write_material(k->nff, r, g, b, kd, ks, shine, t, ior);
}

void sink_polygon(SpdSink* k, int n, const double (*v)[3]) {
  if (k->nff) {
    if (n == 3 && triangle_is_degenerate(v)) return;
    nff_begin(k);
    fprintf(k->nff, "p %d\n", n);
    for (int i = 0; i < n; i++) fprintf(k->nff, "%g %g %g\n", v[i][0], v[i][1], v[i][2]);
    return;
  }
  for (int i = 1; i + 1 < n; i++) {
    double t[3][3];
    memcpy(t[0], v[0], sizeof t[0]);
    memcpy(t[1], v[i], sizeof t[1]);
    memcpy(t[2], v[i + 1], sizeof t[2]);
    push(k, t);
  }
}

static void nff_patch_triangle(FILE* f, const double p[3][3], const double n[3][3]) {
  fprintf(f, "pp 3\n");
  for (int v = 0; v < 3; v++)
    fprintf(f, "%g %g %g %g %g %g\n", p[v][0], p[v][1], p[v][2], n[v][0], n[v][1], n[v][2]);
}

void sink_patch_triangle(SpdSink* k, const double p[3][3], const double n[3][3]) {
  if (k->nff) {
    if (triangle_is_degenerate(p)) return;
    nff_begin(k);
    nff_patch_triangle(k->nff, p, n);
  } else
    push(k, p);
}

/* Tessellated primitives are small (192 and 16 triangles at resolution 4). */
static void emit_tess(SpdSink* k, const TessTriangle* t, int count) {
  for (int i = 0; i < count; i++) sink_patch_triangle(k, t[i].p, t[i].n);
}

void sink_sphere(SpdSink* k, const double c[3], double r) {
  if (k->nff && !k->nff_tessellate) {
    nff_begin(k);
    fprintf(k->nff, "s %g %g %g %g\n", c[0], c[1], c[2], r);
    return;
  }
  int count = tess_sphere_count(k->sphere_res);
  TessTriangle* t = (TessTriangle*)malloc((size_t)count * sizeof *t);
  if (!t) { k->out_of_memory = 1; return; }
  emit_tess(k, t, tess_sphere(c, r, k->sphere_res, t));
  free(t);
}

void sink_cone(SpdSink* k, const double b[3], double rb, const double a[3], double ra) {
  if (k->nff && !k->nff_tessellate) {
    nff_begin(k);
    fprintf(k->nff, "c %g %g %g %g %g %g %g %g\n", b[0], b[1], b[2], rb, a[0], a[1], a[2], ra);
    return;
  }
  int count = tess_cone_count(k->cone_res);
  TessTriangle* t = (TessTriangle*)malloc((size_t)count * sizeof *t);
  if (!t) { k->out_of_memory = 1; return; }
  emit_tess(k, t, tess_cone(b, rb, a, ra, k->cone_res, t));
  free(t);
}
