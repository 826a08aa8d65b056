/* nff_read.cpp: the NFF reader (grammar in SPD.md §4, SPD's NFF.TXT). Token-based, so line
 * breaks inside an entity do not matter; every error names the file and line. */
#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "nff.h"
#include "spd_emit.h"
#include "spd_util.h"
#include "tessellate.h"

#define NFF_MAX_POLY 1000000 /* vertices in one polygon; beyond that the file is broken */

struct NffParser {
  const char* path;
  char* text;       /* whole file, NUL-terminated */
  char* pos;
  int line;         /* line of the current position */
  int token_line;   /* line of the last token returned */
  int in_comment;   /* the last token ended at a '#': skip to the end of that line first */
  char* err;
  size_t errlen;
};

static int is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

/* Next whitespace-separated token (skipping # comments), NUL-terminated in place; NULL at end. */
static char* next_token(NffParser* p) {
  if (p->in_comment) {
    while (*p->pos && *p->pos != '\n') p->pos++;
    p->in_comment = 0;
  }
  for (;;) {
    while (is_space(*p->pos)) {
      if (*p->pos == '\n') p->line++;
      p->pos++;
    }
    if (*p->pos != '#') break;
    while (*p->pos && *p->pos != '\n') p->pos++;
  }
  if (!*p->pos) return NULL;
  char* start = p->pos;
  while (*p->pos && !is_space(*p->pos) && *p->pos != '#') p->pos++;
  p->token_line = p->line;
  if (*p->pos) {
    if (*p->pos == '\n') p->line++;
    if (*p->pos == '#') p->in_comment = 1; /* a comment glued to the token */
    *p->pos++ = 0;
  }
  return start;
}

/* Peek: is the next token a number (so an optional field is present)? */
static int next_is_number(NffParser* p) {
  if (p->in_comment) return 0;
  char* q = p->pos;
  while (is_space(*q)) q++;
  if (*q == '#' || !*q) return 0;
  char* end;
  strtod(q, &end);
  return end != q && (*end == 0 || is_space(*end) || *end == '#');
}

static int read_numbers(NffParser* p, double* out, int count, const char* what) {
  for (int i = 0; i < count; i++) {
    char* t = next_token(p);
    if (!t)
      return spd_fail(p->err, p->errlen, "%s:%d: file ends inside '%s' (expected %d numbers, got %d)",
                      p->path, p->token_line, what, count, i);
    char* end;
    errno = 0;
    out[i] = strtod(t, &end);
    if (end == t || *end)
      return spd_fail(p->err, p->errlen, "%s:%d: '%s': expected a number, got '%s'", p->path,
                      p->token_line, what, t);
    if (!isfinite(out[i]))
      return spd_fail(p->err, p->errlen, "%s:%d: '%s': value '%s' is not finite", p->path,
                      p->token_line, what, t);
    /* every NFF number is stored as float32: beyond its range it would become infinite */
    if (fabs(out[i]) > FLT_MAX)
      return spd_fail(p->err, p->errlen, "%s:%d: '%s': value '%s' is beyond the float range",
                      p->path, p->token_line, what, t);
  }
  return 0;
}

/* A value computed from in-range numbers (Kd x colour, a tessellated vertex) can still leave
 * the float range; such a scene is refused rather than stored with infinities. */
static int fits_float(double v) { return fabs(v) <= FLT_MAX; }

static int triangles_fit_float(const TessTriangle* t, int count) {
  for (int k = 0; k < count; k++)
    for (int v = 0; v < 3; v++)
      for (int i = 0; i < 3; i++)
        if (!fits_float(t[k].p[v][i])) return 0;
  return 1;
}

static int expect_keyword(NffParser* p, const char* kw) {
  char* t = next_token(p);
  if (!t || strcmp(t, kw) != 0)
    return spd_fail(p->err, p->errlen, "%s:%d: in 'v': expected '%s', got '%s'", p->path,
                    t ? p->token_line : p->line, kw, t ? t : "end of file");
  return 0;
}

static int read_count(NffParser* p, const char* what, int* n) {
  double v;
  if (read_numbers(p, &v, 1, what) != 0) return -1;
  if (v != floor(v) || v < 3 || v > NFF_MAX_POLY)
    return spd_fail(p->err, p->errlen, "%s:%d: '%s': vertex count %g must be an integer 3..%d",
                    p->path, p->token_line, what, v, NFF_MAX_POLY);
  *n = (int)v;
  return 0;
}

static int push_tess(Scene* s, int64_t* cap, const TessTriangle* t, int count, const float rgb[3]) {
  for (int i = 0; i < count; i++)
    if (scene_push_triangle(s, cap, t[i].p, rgb) != 0) return -1;
  return 0;
}

/* What the entities of one file share: the current material, the tessellation settings and
 * buffers, the scene's triangle capacity. */
struct NffState {
  const NffReadOptions* o;
  int64_t cap;
  float rgb[3];
  int sphere_res, cone_res;
  TessTriangle* tess; /* room for one sphere or cone */
  double* poly;       /* one polygon's vertices */
  size_t poly_cap;
};

static int out_of_memory(NffParser* p) {
  return spd_fail(p->err, p->errlen, "%s:%d: out of memory", p->path, p->token_line);
}

/* 'v': from, at, up, angle, hither, resolution, each after its keyword. */
static int parse_view(NffParser* p, Scene* s) {
  double v[8];
  if (expect_keyword(p, "from") != 0 || read_numbers(p, v, 3, "from") != 0) return -1;
  for (int i = 0; i < 3; i++) s->view.from[i] = (float)v[i];
  if (expect_keyword(p, "at") != 0 || read_numbers(p, v, 3, "at") != 0) return -1;
  for (int i = 0; i < 3; i++) s->view.at[i] = (float)v[i];
  if (expect_keyword(p, "up") != 0 || read_numbers(p, v, 3, "up") != 0) return -1;
  for (int i = 0; i < 3; i++) s->view.up[i] = (float)v[i];
  if (expect_keyword(p, "angle") != 0 || read_numbers(p, v, 1, "angle") != 0) return -1;
  if (!(v[0] > 0.0 && v[0] < 180.0))
    return spd_fail(p->err, p->errlen, "%s:%d: angle %g outside (0, 180) degrees", p->path, p->token_line, v[0]);
  s->view.angle_deg = (float)v[0];
  if (expect_keyword(p, "hither") != 0 || read_numbers(p, v, 1, "hither") != 0) return -1;
  if (v[0] < 0.0) return spd_fail(p->err, p->errlen, "%s:%d: negative hither %g", p->path, p->token_line, v[0]);
  s->view.hither = (float)v[0];
  if (expect_keyword(p, "resolution") != 0 || read_numbers(p, v, 2, "resolution") != 0) return -1;
  if (v[0] != floor(v[0]) || v[1] != floor(v[1]) || v[0] < 1 || v[1] < 1 || v[0] > 65536 || v[1] > 65536)
    return spd_fail(p->err, p->errlen, "%s:%d: resolution %g %g must be integers 1..65536", p->path,
                    p->token_line, v[0], v[1]);
  s->view.xres = (int32_t)v[0];
  s->view.yres = (int32_t)v[1];
  return 0;
}

/* 'b': the background colour. */
static int parse_background(NffParser* p, Scene* s) {
  double v[3];
  if (read_numbers(p, v, 3, "b") != 0) return -1;
  for (int i = 0; i < 3; i++) s->background[i] = (float)v[i];
  return 0;
}

/* 'l': a position and an optional colour (white when absent). */
static int parse_light(NffParser* p, Scene* s, int line) {
  double v[8];
  if (read_numbers(p, v, 3, "l") != 0) return -1;
  v[3] = v[4] = v[5] = 1.0;
  if (next_is_number(p) && read_numbers(p, v + 3, 3, "l (colour)") != 0) return -1;
  if (s->num_lights >= SCENE_MAX_LIGHTS)
    return spd_fail(p->err, p->errlen, "%s:%d: more than %d lights", p->path, line, SCENE_MAX_LIGHTS);
  SceneLight* l = &s->lights[s->num_lights++];
  for (int i = 0; i < 3; i++) {
    l->pos[i] = (float)v[i];
    l->rgb[i] = (float)v[3 + i];
  }
  return 0;
}

/* 'f': the material of what follows; only Kd x colour is kept. */
static int parse_fill(NffParser* p, NffState* st, int line) {
  double v[8];
  if (read_numbers(p, v, 8, "f") != 0) return -1;
  for (int i = 0; i < 3; i++) {
    if (!fits_float(v[3] * v[i]))
      return spd_fail(p->err, p->errlen, "%s:%d: 'f': Kd x colour is beyond the float range", p->path, line);
    st->rgb[i] = (float)(v[3] * v[i]);
  }
  return 0;
}

/* 's': centre and radius, tessellated (checked only, with triangles_only). */
static int parse_sphere(NffParser* p, Scene* s, NffState* st, int line) {
  double v[8];
  if (read_numbers(p, v, 4, "s") != 0) return -1;
  if (v[3] == 0.0) return spd_fail(p->err, p->errlen, "%s:%d: sphere of radius 0", p->path, line);
  if (st->o->triangles_only) return 0;
  int n = tess_sphere(v, v[3], st->sphere_res, st->tess);
  if (!triangles_fit_float(st->tess, n))
    return spd_fail(p->err, p->errlen, "%s:%d: 's': the sphere reaches beyond the float range", p->path, line);
  if (push_tess(s, &st->cap, st->tess, n, st->rgb) != 0) return out_of_memory(p);
  return 0;
}

/* 'c': base centre and radius, apex centre and radius, tessellated (checked only, with
 * triangles_only). */
static int parse_cone(NffParser* p, Scene* s, NffState* st, int line) {
  double v[8];
  if (read_numbers(p, v, 8, "c") != 0) return -1;
  if (v[0] == v[4] && v[1] == v[5] && v[2] == v[6])
    return spd_fail(p->err, p->errlen, "%s:%d: cone with base = apex", p->path, line);
  if (st->o->triangles_only) return 0;
  int n = tess_cone(v, v[3], v + 4, v[7], st->cone_res, st->tess);
  if (!triangles_fit_float(st->tess, n))
    return spd_fail(p->err, p->errlen, "%s:%d: 'c': the cone reaches beyond the float range", p->path, line);
  if (push_tess(s, &st->cap, st->tess, n, st->rgb) != 0) return out_of_memory(p);
  return 0;
}

/* 'p' or 'pp' (with normals, which are read and dropped): a vertex count and the vertices, as
 * a fan of triangles (only triangles are kept, with triangles_only). */
static int parse_polygon(NffParser* p, Scene* s, NffState* st, int with_normals) {
  double v[8];
  const char* what = with_normals ? "pp" : "p";
  int n = 0;
  if (read_count(p, what, &n) != 0) return -1;
  int per = with_normals ? 6 : 3;
  if ((size_t)n * 3 > st->poly_cap) {
    st->poly_cap = (size_t)n * 3;
    double* grown = (double*)realloc(st->poly, st->poly_cap * sizeof(double));
    if (!grown) return out_of_memory(p);
    st->poly = grown;
  }
  for (int i = 0; i < n; i++) {
    if (read_numbers(p, v, per, what) != 0) return -1;
    memcpy(st->poly + 3 * i, v, 3 * sizeof(double));
  }
  if (st->o->triangles_only && n > 3) return 0;
  /* fan from vertex 0 (NFF: convex, CCW as seen from the front) */
  for (int i = 1; i + 1 < n; i++) {
    double tri[3][3];
    memcpy(tri[0], st->poly, sizeof tri[0]);
    memcpy(tri[1], st->poly + 3 * i, sizeof tri[1]);
    memcpy(tri[2], st->poly + 3 * (i + 1), sizeof tri[2]);
    if (scene_push_triangle(s, &st->cap, tri, st->rgb) != 0) return out_of_memory(p);
  }
  return 0;
}

/* The file's 's' and 'c' entities, counted on the text before it is parsed (comments skipped). */
static void count_primitives(const char* text, int64_t* spheres, int64_t* cones) {
  *spheres = *cones = 0;
  const char* q = text;
  while (*q) {
    if (*q == '#') {
      while (*q && *q != '\n') q++;
      continue;
    }
    if (is_space(*q)) {
      q++;
      continue;
    }
    const char* start = q;
    while (*q && !is_space(*q) && *q != '#') q++;
    if (q - start == 1 && (*start == 's' || *start == 'c')) ++*(*start == 's' ? spheres : cones);
  }
}

/* Before anything is tessellated: the triangles the spheres and cones become must fit the
 * machine (spd_triangle_budget), else the file is refused with the numbers. 0, or -1. */
static int check_budget(NffParser* p, const NffState* st) {
  if (st->o->triangles_only) return 0; /* spheres and cones are skipped */
  int64_t spheres, cones;
  count_primitives(p->pos, &spheres, &cones);
  const int64_t triangles = spheres * tess_sphere_count(st->sphere_res) + cones * tess_cone_count(st->cone_res);
  const int64_t budget = spd_triangle_budget();
  if (triangles <= budget) return 0;
  return spd_fail(p->err, p->errlen,
                  "%s: %lld spheres and %lld cones tessellate to %lld triangles (%.1f GiB), more than this machine"
                  " holds for a scene: at most %lld triangles, a quarter of its memory",
                  p->path, (long long)spheres, (long long)cones, (long long)triangles,
                  (double)triangles * sizeof(Triangle) / (1 << 30), (long long)budget);
}

static int parse(NffParser* p, Scene* s, const NffReadOptions* o) {
  NffState st;
  st.o = o;
  st.cap = 0;
  for (int i = 0; i < 3; i++) st.rgb[i] = 1.0f; /* NFF gives no default material; white, Kd 1 */
  st.sphere_res = o->sphere_resolution ? o->sphere_resolution : 4;
  st.cone_res = o->cone_resolution ? o->cone_resolution : 4;
  if (st.sphere_res < 1 || st.sphere_res > 64 || st.cone_res < 1 || st.cone_res > 64)
    return spd_fail(p->err, p->errlen, "%s: tessellation resolution out of range 1..64", p->path);
  st.tess = (TessTriangle*)malloc(
      sizeof(TessTriangle) * (size_t)(tess_sphere_count(st.sphere_res) > tess_cone_count(st.cone_res)
                                          ? tess_sphere_count(st.sphere_res)
                                          : tess_cone_count(st.cone_res)));
  st.poly = NULL;
  st.poly_cap = 0;
  if (!st.tess) return spd_fail(p->err, p->errlen, "%s: out of memory", p->path);
  int rc = check_budget(p, &st);
  for (char* t; rc == 0 && (t = next_token(p)) != NULL;) {
    int line = p->token_line; /* the entity's, for the messages about it as a whole */
    if (!strcmp(t, "v"))
      rc = parse_view(p, s);
    else if (!strcmp(t, "b"))
      rc = parse_background(p, s);
    else if (!strcmp(t, "l"))
      rc = parse_light(p, s, line);
    else if (!strcmp(t, "f"))
      rc = parse_fill(p, &st, line);
    else if (!strcmp(t, "s"))
      rc = parse_sphere(p, s, &st, line);
    else if (!strcmp(t, "c"))
      rc = parse_cone(p, s, &st, line);
    else if (!strcmp(t, "p") || !strcmp(t, "pp"))
      rc = parse_polygon(p, s, &st, t[1] == 'p');
    else
      rc = spd_fail(p->err, p->errlen, "%s:%d: unknown NFF entity '%s'", p->path, line, t);
  }
  free(st.tess);
  free(st.poly);
  return rc;
}

/* Parse text[0..len) in place (text[len] == 0; the tokenizer writes NULs into it). */
static int parse_in_place(const char* name, char* text, size_t len, Scene* out,
                          const NffReadOptions* opts, char* err, size_t errlen) {
  NffReadOptions o;
  if (opts) o = *opts; else memset(&o, 0, sizeof o);
  const char* nul = (const char*)memchr(text, 0, len);
  if (nul)
    return spd_fail(err, errlen, "%s: byte %zu: NUL byte in a text file (not NFF?)", name,
                    (size_t)(nul - text));
  Scene s;
  scene_init(&s);
  /* name: the file's base name without extension */
  const char* base = strrchr(name, '/');
  base = base ? base + 1 : name;
  snprintf(s.name, sizeof s.name, "%s", base);
  char* dot = strrchr(s.name, '.');
  if (dot && dot != s.name) *dot = 0;
  NffParser p = {name, text, text, 1, 1, 0, err, errlen};
  if (parse(&p, &s, &o) != 0) {
    scene_free(&s);
    return -1;
  }
  scene_free(out);
  *out = s;
  return 0;
}

int nff_read_text(const char* name, const char* data, size_t len, Scene* out,
                  const NffReadOptions* opts, char* err, size_t errlen) {
  char* text = (char*)malloc(len + 1);
  if (!text) return spd_fail(err, errlen, "%s: out of memory for %zu bytes", name, len);
  memcpy(text, data, len);
  text[len] = 0;
  int rc = parse_in_place(name, text, len, out, opts, err, errlen);
  free(text);
  return rc;
}

int nff_read(const char* path, Scene* out, const NffReadOptions* opts, char* err, size_t errlen) {
  /* a directory opens and seeks, and its "size" is meaningless; a FIFO would block the open */
  FILE* f = spd_open_regular(path, err, errlen);
  if (!f) return -1;
  if (fseek(f, 0, SEEK_END) != 0) {
    fclose(f);
    return spd_fail(err, errlen, "%s: cannot seek (not a regular file?)", path);
  }
  long size = ftell(f);
  rewind(f);
  if (size < 0) {
    fclose(f);
    return spd_fail(err, errlen, "%s: cannot tell its size (not a regular file?)", path);
  }
  char* data = (char*)malloc((size_t)size + 1);
  if (!data) {
    fclose(f);
    return spd_fail(err, errlen, "%s: out of memory for %ld bytes", path, size);
  }
  size_t got = fread(data, 1, (size_t)size, f);
  int read_failed = ferror(f);
  fclose(f);
  if (read_failed || (long)got != size) {
    free(data);
    return spd_fail(err, errlen, "%s: byte %zu: read error", path, got);
  }
  data[got] = 0;
  int rc = parse_in_place(path, data, got, out, opts, err, errlen);
  free(data);
  return rc;
}
