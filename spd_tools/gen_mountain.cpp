/* gen_mountain.cpp: SPD "mount", Carpenter midpoint-displacement fractal mountain (paper §5
 * Table 2: 524,288 triangles at size factor 9; algorithm in SPD.md §3). The seeding, the old
 * hash (with its SF >= 8 rule) and SPD's Gaussian generator are reproduced exactly, so the
 * heights equal SPD's own output (tests/data/mount.nff). 2 * 4^SF triangles. */
#include <math.h>

#include "spd_scenes.h"

static const double kRoughness = 0.5098245; /* sqrt(ratio^2 - 1), ratio = 2^(1/6), D = 2.2 */
static const long kMountainNo = 21;

long mountain_seed(long x, long y, int sf) {
  long h = (x << (23 - sf)) + (y << (15 - sf));
  /* SPD's third term x << (7 - SF) has a negative shift for SF >= 8; its low 16 bits are 0 on
   * the hardware SPD's reference was made on, so it contributes nothing there. */
  if (sf < 8) h += x << (7 - sf);
  return kMountainNo + (h & 0xFFFF);
}

double mountain_gauss_rand(long seed) {
  long ix1, ix2 = seed;
  double v1, v2, r;
  do {
    ix1 = (28411 + ix2 * 8121) % 134456;
    ix2 = (28411 + ix1 * 8121) % 134456;
    v1 = (ix1 * 2.0) / 134456 - 1.0;
    v2 = (ix2 * 2.0) / 134456 - 1.0;
    r = v1 * v1 + v2 * v2;
  } while (r >= 1.0);
  return v1 * sqrt(-2.0 * log(r) / r);
}

struct MountainRun {
  SpdSink* sink;
  int sf;
  long n; /* grid cells per side, 2^SF */
};

/* Corner heights in ll, lr, ur, ul order; (x, y) the lower-left grid point; w the width. */
static void mountain_recurse(MountainRun* m, long x, long y, long w, double ll, double lr,
                             double ur, double ul) {
  if (w > 1) {
    long h = w / 2;
    double rise = h * (2.0 / m->n) * kRoughness;
    double bottom = (ll + lr) / 2.0 + rise * mountain_gauss_rand(mountain_seed(x + h, y, m->sf));
    double right = (lr + ur) / 2.0 + rise * mountain_gauss_rand(mountain_seed(x + w, y + h, m->sf));
    double top = (ur + ul) / 2.0 + rise * mountain_gauss_rand(mountain_seed(x + h, y + w, m->sf));
    double left = (ul + ll) / 2.0 + rise * mountain_gauss_rand(mountain_seed(x, y + h, m->sf));
    double centre = (ll + lr + ur + ul) / 4.0 +
                    1.4142136 * rise * mountain_gauss_rand(mountain_seed(x + h, y + h, m->sf));
    mountain_recurse(m, x, y, h, ll, bottom, centre, left);
    mountain_recurse(m, x + h, y, h, bottom, lr, right, centre);
    mountain_recurse(m, x + h, y + h, h, centre, right, ur, top);
    mountain_recurse(m, x, y + h, h, left, centre, top, ul);
    return;
  }
  double x0 = -1.0 + 2.0 * x / m->n, x1 = -1.0 + 2.0 * (x + 1) / m->n;
  double y0 = -1.0 + 2.0 * y / m->n, y1 = -1.0 + 2.0 * (y + 1) / m->n;
  const double t1[3][3] = {{x0, y0, ll}, {x1, y0, lr}, {x1, y1, ur}};
  const double t2[3][3] = {{x1, y1, ur}, {x0, y1, ul}, {x0, y0, ll}};
  sink_polygon(m->sink, 3, t1);
  sink_polygon(m->sink, 3, t2);
}

void gen_mountain(int sf, const SpdOptions* o, Scene* h, SpdSink* k) {
  spd_common_header(h, "mountain");
  const double from[3] = {-1.6, 1.6, 1.7}, at[3] = {0, 0, 0}, up[3] = {0, 0, 1};
  spd_set_view(h, from, at, up, 45.0, 0.01);
  spd_add_light(h, -100, -100, 100);
  if (o->mountain_spheres) {
    /* four touching glass balls: one on top, three below it rotated 0, 120, 240 degrees */
    const double radius = 0.17, cx = -0.8, cy = 0.8, cz = 1.0;
    const double d = radius * sqrt(1.5);
    sink_material(k, 1, 1, 1, 0.1, 0.1, 45.2776, 0.9, 1.5);
    const double top[3] = {cx, cy, cz + d};
    sink_sphere(k, top, radius);
    /* the offset (0, 0, d) turned about (1,1,0)/sqrt2 by acos(-1/3) */
    double ox = d * (2.0 / 3.0), oy = -d * (2.0 / 3.0), oz = -d / 3.0;
    const double pi = 4.0 * atan(1.0);
    for (int i = 0; i < 3; i++) {
      double a = i * 2.0 * pi / 3.0;
      const double c[3] = {cx + ox * cos(a) - oy * sin(a), cy + ox * sin(a) + oy * cos(a), cz + oz};
      sink_sphere(k, c, radius);
    }
  }
  sink_material(k, 0.5, 0.45, 0.35, 1.0, 0.0, 100000.0, 0.0, 0.0);
  MountainRun m = {k, sf, 1L << sf};
  mountain_recurse(&m, 0, 0, m.n, 0.0, 0.0, 0.0, 0.0);
}
