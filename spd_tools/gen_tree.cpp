/* gen_tree.cpp: SPD "tree", after Aono & Kunii (1984) (paper §5 Table 2: 425,776 triangles at
 * size factor 10; SPD.md §1). Each branch is an uncapped cone with a sphere at its apex and
 * two children: (2^(SF+1) - 1) branches of 16 + 192 triangles. */
#include <math.h>
#include <string.h>

#include "spd_scenes.h"

/* A frame as 4x3 row-vector affine matrix: world = (x y z 1) * M. */
struct Frame {
  double m[4][3];
};

static void frame_apply(const Frame* f, const double p[3], double out[3]) {
  for (int c = 0; c < 3; c++)
    out[c] = p[0] * f->m[0][c] + p[1] * f->m[1][c] + p[2] * f->m[2][c] + f->m[3][c];
}

/* child = local * parent, local = Rx(angle) Rz(divergence) Scale(c) Translate(0,0,1) */
static void child_frame(const Frame* parent, double angle_deg, double divergence_deg,
                        double contraction, Frame* child) {
  const double deg = atan(1.0) / 45.0;
  double ca = cos(angle_deg * deg), sa = sin(angle_deg * deg);
  double cd = cos(divergence_deg * deg), sd = sin(divergence_deg * deg);
  const double rx[3][3] = {{1, 0, 0}, {0, ca, sa}, {0, -sa, ca}};
  const double rz[3][3] = {{cd, sd, 0}, {-sd, cd, 0}, {0, 0, 1}};
  Frame local;
  for (int r = 0; r < 3; r++)
    for (int c = 0; c < 3; c++) {
      double s = 0.0;
      for (int i = 0; i < 3; i++) s += rx[r][i] * rz[i][c];
      local.m[r][c] = s * contraction;
    }
  local.m[3][0] = 0.0;
  local.m[3][1] = 0.0;
  local.m[3][2] = 1.0;
  for (int r = 0; r < 4; r++)
    for (int c = 0; c < 3; c++) {
      double s = r == 3 ? parent->m[3][c] : 0.0;
      for (int i = 0; i < 3; i++) s += local.m[r][i] * parent->m[i][c];
      child->m[r][c] = s;
    }
}

static void tree_recurse(SpdSink* k, const Frame* f, double base_r, int depth) {
  const double o[3] = {0, 0, 0}, tip[3] = {0, 0, 1};
  double base[3], apex[3];
  frame_apply(f, o, base);
  frame_apply(f, tip, apex);
  double apex_r = base_r * 0.67;
  sink_cone(k, base, base_r, apex, apex_r);
  sink_sphere(k, apex, apex_r);
  if (depth > 0) {
    Frame c0, c1;
    child_frame(f, 40.0, 90.0, 0.65, &c0);
    tree_recurse(k, &c0, apex_r, depth - 1);
    child_frame(f, 25.0, 230.0, 0.70, &c1);
    tree_recurse(k, &c1, apex_r, depth - 1);
  }
}

void gen_tree(int sf, const SpdOptions* o, Scene* h, SpdSink* k) {
  spd_common_header(h, "tree");
  const double from[3] = {4.5, 0.4, 2}, at[3] = {0, 0, 1.5}, up[3] = {0, 0, 1};
  spd_set_view(h, from, at, up, 45.0, 1.0);
  static const double kLights[7][3] = {{-5, 5, 50},   {30, -30, 30}, {-40, -30, 20}, {10, 30, 40},
                                       {-30, 40, 10}, {50, 25, 20},  {-10, -60, 30}};
  for (int i = 0; i < 7; i++) spd_add_light(h, kLights[i][0], kLights[i][1], kLights[i][2]);
  if (o->tree_ground) {
    sink_material(k, 0.2, 0.7, 0.2, 1.0, 0.0, 100000.0, 0.0, 0.0);
    const double ground[4][3] = {{50, 50, 0}, {-50, 50, 0}, {-50, -50, 0}, {50, -50, 0}};
    sink_polygon(k, 4, ground);
  }
  sink_material(k, 0.55, 0.4, 0.2, 1.0, 0.0, 100000.0, 0.0, 0.0);
  Frame trunk;
  memset(&trunk, 0, sizeof trunk);
  trunk.m[0][0] = trunk.m[1][1] = trunk.m[2][2] = 1.0;
  tree_recurse(k, &trunk, 0.15, sf);
}
