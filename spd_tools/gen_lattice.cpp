/* gen_lattice.cpp: SPD "lattice" (A. Costa 1993; paper §5 Table 2: 235,200 triangles at size
 * factor 9; SPD.md §1). An n x n x n cubic lattice in [0,1]^3: (n+1)^3 balls joined by
 * 3 n (n+1)^2 rods whose ends sink into the balls. */
#include <math.h>

#include "spd_scenes.h"

void gen_lattice(int n, const SpdOptions*, Scene* h, SpdSink* k) {
  spd_common_header(h, "lattice");
  double fx = (n / 2 + 0.5) / n, fz = 1.0 - 1.0 / (2.0 * n);
  const double from[3] = {fx, 1.0, fz}, at[3] = {fx, -1.0, -1.0 - 1.0 / (2.0 * n)};
  const double up[3] = {0.2, 1.0, 0.0};
  spd_set_view(h, from, at, up, 60.0, 0.0);
  static const double kLights[6][3] = {{2, .5, .5}, {-1, .5, .5}, {.5, 2, .5},
                                       {.5, -1, .5}, {.5, .5, 2}, {.5, .5, -1}};
  for (int i = 0; i < 6; i++) spd_add_light(h, kLights[i][0], kLights[i][1], kLights[i][2]);
  const double ball_r = 0.25 / n, rod_r = (1.0 / 16.0) / n;
  /* rods start inside the ball: delta = 0.99 r1 (1 - sqrt(r2 / r1)), r2/r1 = 1/4 */
  const double delta = 0.99 * ball_r * (1.0 - sqrt(rod_r / ball_r));
  static const double kRodColour[3][3] = {{0.9, 0.1, 0.1}, {0.1, 0.9, 0.1}, {0.1, 0.1, 0.9}};
  for (int i = 0; i <= n; i++)
    for (int j = 0; j <= n; j++)
      for (int l = 0; l <= n; l++) {
        const double p[3] = {(double)i / n, (double)j / n, (double)l / n};
        const int idx[3] = {i, j, l};
        sink_material(k, 0.9, 0.9, 0.9, 0.5, 0.5, 45.2776, 0.0, 0.0);
        sink_sphere(k, p, ball_r);
        for (int axis = 0; axis < 3; axis++) {
          if (idx[axis] == n) continue;
          double b[3] = {p[0], p[1], p[2]}, a[3] = {p[0], p[1], p[2]};
          b[axis] += delta;
          a[axis] += 1.0 / n - delta;
          sink_material(k, kRodColour[axis][0], kRodColour[axis][1], kRodColour[axis][2], 0.99,
                        0.0, 100000.0, 0.0, 0.0);
          sink_cone(k, b, rod_r, a, rod_r);
        }
      }
}
