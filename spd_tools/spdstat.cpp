/* spdstat: what a scene holds: triangle count, bounding box, total area, the view and lights. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "scene_load.h"
#include "spd_generators.h"

int main(int argc, char** argv) {
  const char* what = NULL;
  int size_factor = 0;
  for (int i = 1; i < argc; i++) {
    if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
      printf("usage: spdstat FILE.tri|FILE.nff|SCENE [--size-factor N]\n"
             "prints the triangle count, bounding box, total area, view and lights\n");
      return 0;
    } else if (!strcmp(argv[i], "-s") || !strcmp(argv[i], "--size-factor")) {
      if (i + 1 >= argc) {
        fprintf(stderr, "spdstat: %s needs a value\n", argv[i]);
        return 2;
      }
      char* end;
      errno = 0;
      long v = strtol(argv[++i], &end, 10);
      if (!argv[i][0] || *end || errno || v == 0 || v < -1000000 || v > 1000000) {
        fprintf(stderr, "spdstat: bad size factor '%s'\n", argv[i]);
        return 2;
      }
      size_factor = (int)v;
    } else if (argv[i][0] == '-') {
      fprintf(stderr, "spdstat: unknown option '%s'\n", argv[i]);
      return 2;
    } else if (what) {
      fprintf(stderr, "spdstat: more than one scene given ('%s' and '%s')\n", what, argv[i]);
      return 2;
    } else {
      what = argv[i];
    }
  }
  if (!what) {
    fprintf(stderr, "usage: spdstat FILE.tri|FILE.nff|SCENE [--size-factor N]\n");
    return 2;
  }
  if (spd_is_scene(what)) {
    int lo, hi, sf = size_factor ? size_factor : spd_default_size_factor(what);
    spd_size_factor_range(what, &lo, &hi);
    if (sf < lo || sf > hi) {
      fprintf(stderr, "spdstat: %s: size factor %d out of range %d..%d\n", what, sf, lo, hi);
      return 2;
    }
  }
  Scene s;
  scene_init(&s);
  char err[512];
  if (scene_load(what, size_factor, &s, err, sizeof err) != 0) {
    fprintf(stderr, "spdstat: %s\n", err);
    return 1;
  }
  double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  double area = 0.0;
  for (int64_t t = 0; t < s.num_triangles; t++) {
    const Triangle* tr = &s.tris[t];
    for (int v = 0; v < 3; v++)
      for (int c = 0; c < 3; c++) {
        if (tr->v[v][c] < lo[c]) lo[c] = tr->v[v][c];
        if (tr->v[v][c] > hi[c]) hi[c] = tr->v[v][c];
      }
    double e1[3], e2[3];
    for (int c = 0; c < 3; c++) {
      e1[c] = (double)tr->v[1][c] - tr->v[0][c];
      e2[c] = (double)tr->v[2][c] - tr->v[0][c];
    }
    double cx = e1[1] * e2[2] - e1[2] * e2[1], cy = e1[2] * e2[0] - e1[0] * e2[2],
           cz = e1[0] * e2[1] - e1[1] * e2[0];
    area += 0.5 * sqrt(cx * cx + cy * cy + cz * cz);
  }
  printf("scene      %s\n", s.name);
  printf("triangles  %lld (%.2f MiB of 48-byte records)\n", (long long)s.num_triangles,
         s.num_triangles * 48.0 / (1024.0 * 1024.0));
  if (s.num_triangles > 0)
    printf("bbox       [%g, %g] x [%g, %g] x [%g, %g]\n", lo[0], hi[0], lo[1], hi[1], lo[2], hi[2]);
  printf("area       %.6g\n", area);
  printf("view       from %g %g %g  at %g %g %g  up %g %g %g  angle %g  hither %g  %dx%d\n",
         s.view.from[0], s.view.from[1], s.view.from[2], s.view.at[0], s.view.at[1], s.view.at[2],
         s.view.up[0], s.view.up[1], s.view.up[2], s.view.angle_deg, s.view.hither, s.view.xres,
         s.view.yres);
  printf("background %g %g %g\n", s.background[0], s.background[1], s.background[2]);
  for (int i = 0; i < s.num_lights; i++)
    printf("light %d    %g %g %g  colour %g %g %g\n", i, s.lights[i].pos[0], s.lights[i].pos[1],
           s.lights[i].pos[2], s.lights[i].rgb[0], s.lights[i].rgb[1], s.lights[i].rgb[2]);
  scene_free(&s);
  return 0;
}
