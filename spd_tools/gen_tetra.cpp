/* gen_tetra.cpp: SPD "tetra", the recursive Sierpinski tetrahedron (paper §5 Table 2:
 * 262,144 triangles at size factor 9; SPD.md §1). 4^SF triangles. */
#include "spd_scenes.h"

/* The four cube corners with sx*sy*sz = +1, in SPD's order. */
static const double kCorner[4][3] = {{-1, -1, 1}, {-1, 1, -1}, {1, -1, -1}, {1, 1, 1}};

static void tetra_recurse(SpdSink* k, const double c[3], double w, int depth) {
  if (depth > 1) {
    for (int i = 0; i < 4; i++) {
      double child[3] = {c[0] + 0.5 * w * kCorner[i][0], c[1] + 0.5 * w * kCorner[i][1],
                         c[2] + 0.5 * w * kCorner[i][2]};
      tetra_recurse(k, child, 0.5 * w, depth - 1);
    }
    return;
  }
  double p[4][3];
  for (int i = 0; i < 4; i++)
    for (int a = 0; a < 3; a++) p[i][a] = c[a] + w * kCorner[i][a];
  /* faces (f, f+1, f+2) mod 4, reversed for odd f: 012, 321, 230, 103, CCW from outside */
  static const int kFace[4][3] = {{0, 1, 2}, {3, 2, 1}, {2, 3, 0}, {1, 0, 3}};
  for (int f = 0; f < 4; f++) {
    double t[3][3];
    for (int v = 0; v < 3; v++)
      for (int a = 0; a < 3; a++) t[v][a] = p[kFace[f][v]][a];
    sink_polygon(k, 3, t);
  }
}

void gen_tetra(int sf, const SpdOptions*, Scene* h, SpdSink* k) {
  spd_common_header(h, "tetra");
  const double from[3] = {1.022846, -3.177154, -2.174512};
  const double at[3] = {-0.004103, -0.004103, 0.216539};
  const double up[3] = {-0.816497, -0.816497, 0.816497};
  spd_set_view(h, from, at, up, 45.0, 1.0);
  spd_add_light(h, 1.876066, -18.123936, -5.000422); /* SPD 3.6's light */
  sink_material(k, 1.0, 0.2, 0.2, 1.0, 0.0, 100000.0, 0.0, 0.0);
  const double center[3] = {0.0, 0.0, 0.0};
  tetra_recurse(k, center, 1.0, sf);
}
