/* nff_write.cpp: NFF output (SPD's NFF.TXT): the header SPD prints, and a Scene as 'p 3's. */
#include <string.h>

#include "nff.h"
#include "safe_output.h"
#include "spd_util.h"

void nff_write_header(FILE* f, const Scene* s) {
  fprintf(f, "b %g %g %g\n", s->background[0], s->background[1], s->background[2]);
  fprintf(f, "v\nfrom %g %g %g\nat %g %g %g\nup %g %g %g\nangle %g\nhither %g\nresolution %d %d\n",
          s->view.from[0], s->view.from[1], s->view.from[2], s->view.at[0], s->view.at[1],
          s->view.at[2], s->view.up[0], s->view.up[1], s->view.up[2], s->view.angle_deg,
          s->view.hither, s->view.xres, s->view.yres);
  for (int i = 0; i < s->num_lights; i++) {
    const SceneLight* l = &s->lights[i];
    fprintf(f, "l %g %g %g", l->pos[0], l->pos[1], l->pos[2]);
    if (l->rgb[0] != 1.0f || l->rgb[1] != 1.0f || l->rgb[2] != 1.0f)
      fprintf(f, " %g %g %g", l->rgb[0], l->rgb[1], l->rgb[2]);
    fputc('\n', f);
  }
}

void nff_write_material(FILE* f, double r, double g, double b, double kd, double ks, double shine,
                        double t, double ior) {
  fprintf(f, "f %g %g %g %g %g %g %g %g\n", r, g, b, kd, ks, shine, t, ior);
}

int nff_write(const char* path, const Scene* s, char* err, size_t errlen) {
  SafeOutput out;
  if (safe_output_open(&out, path, "w", err, errlen) != 0) return -1;
  FILE* f = out.f;
  static char buf[1 << 16];
  setvbuf(f, buf, _IOFBF, sizeof buf);
  nff_write_header(f, s);
  /* %.9g: a float prints and reads back to the same bits, so .tri -> NFF -> .tri is exact.
   * The colour is already Kd x colour, so it goes out with Kd = 1. */
  float last[3] = {-1.0f, -1.0f, -1.0f};
  for (int64_t t = 0; t < s->num_triangles; t++) {
    const Triangle* tr = &s->tris[t];
    if (memcmp(tr->rgb, last, sizeof last) != 0) {
      fprintf(f, "f %.9g %.9g %.9g 1 0 100000 0 0\n", tr->rgb[0], tr->rgb[1], tr->rgb[2]);
      memcpy(last, tr->rgb, sizeof last);
    }
    fprintf(f, "p 3\n");
    for (int v = 0; v < 3; v++)
      fprintf(f, "%.9g %.9g %.9g\n", tr->v[v][0], tr->v[v][1], tr->v[v][2]);
  }
  return safe_output_close(&out, 1, err, errlen);
}
