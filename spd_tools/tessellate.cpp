/* tessellate.cpp: SPD 3.6's polygonal mode for spheres and cones (SPD.md §0; SPD <= 3.8).
 * The vertex orders reproduce SPD 3.6's own output (tests/data/lattice.nff, tree.nff), which is
 * counter-clockwise seen from outside. */
#include "tessellate.h"

#include <math.h>
#include <string.h>

int tess_sphere_count(int res) { return 12 * res * res; }
int tess_cone_count(int res) { return 4 * res; }

static void normalize3(double v[3]) {
  double len = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (len > 0.0) {
    v[0] /= len;
    v[1] /= len;
    v[2] /= len;
  }
}

static void cross3(const double a[3], const double b[3], double out[3]) {
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}

/* The cube faces in SPD's order -X, -Y, -Z, +X, +Y, +Z, as maps of the +Z face's local
 * (u, v, w) = (tan a, -tan b, 1): each row says which local component (1-based, signed) gives
 * world x, y, z. All six are proper rotations, so every face keeps the +Z face's winding. */
static const int kFaceMap[6][3] = {
    {-3, 2, 1}, {-2, -3, 1}, {-2, -1, -3}, {3, -1, -2}, {1, 3, -2}, {1, 2, 3}};

int tess_sphere(const double center[3], double radius, int res, TessTriangle* out) {
  const int n = res;
  const double quarter_pi = atan(1.0);
  double tan_a[65];
  if (n < 1 || n > 64) return 0;
  for (int i = 0; i <= n; i++) tan_a[i] = tan(quarter_pi * (2.0 * i / n - 1.0));
  double r = fabs(radius);
  int inside = radius < 0.0;
  int count = 0;
  for (int face = 0; face < 6; face++) {
    /* unit grid points of this face, (n+1)^2 */
    double unit[65 * 65][3];
    for (int i = 0; i <= n; i++)
      for (int j = 0; j <= n; j++) {
        double local[3] = {tan_a[i], -tan_a[j], 1.0};
        double* u = unit[i * (n + 1) + j];
        for (int c = 0; c < 3; c++) {
          int m = kFaceMap[face][c];
          u[c] = m > 0 ? local[m - 1] : -local[-m - 1];
        }
        normalize3(u);
      }
    for (int i = 0; i < n; i++)
      for (int j = 0; j < n; j++) {
        const double* q00 = unit[i * (n + 1) + j];
        const double* q01 = unit[i * (n + 1) + j + 1];
        const double* q11 = unit[(i + 1) * (n + 1) + j + 1];
        const double* q10 = unit[(i + 1) * (n + 1) + j];
        const double* tri[2][3] = {{q00, q01, q11}, {q11, q10, q00}};
        for (int t = 0; t < 2; t++) {
          TessTriangle* o = &out[count++];
          for (int v = 0; v < 3; v++) {
            const double* q = tri[t][inside ? 2 - v : v];
            for (int c = 0; c < 3; c++) {
              o->p[v][c] = center[c] + r * q[c];
              o->n[v][c] = inside ? -q[c] : q[c];
            }
          }
        }
      }
  }
  return count;
}

int tess_cone(const double base[3], double base_r, const double apex[3], double apex_r, int res,
              TessTriangle* out) {
  double axis[3] = {apex[0] - base[0], apex[1] - base[1], apex[2] - base[2]};
  double len = sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
  if (len == 0.0 || res < 1) return 0;
  for (int c = 0; c < 3; c++) axis[c] /= len;
  /* The ring's start direction: axis x z, or axis x x when the axis is along z. */
  double start[3], side[3];
  const double zdir[3] = {0.0, 0.0, 1.0}, xdir[3] = {1.0, 0.0, 0.0};
  cross3(axis, zdir, start);
  if (start[0] * start[0] + start[1] * start[1] + start[2] * start[2] < 1e-12)
    cross3(axis, xdir, start);
  normalize3(start);
  cross3(axis, start, side);
  int inside = base_r < 0.0; /* NFF: negative radii mean inside-visible */
  double rb = fabs(base_r), ra = fabs(apex_r);
  const int segments = 2 * res;
  const double two_pi = 8.0 * atan(1.0);
  double prev_dir[3];
  memcpy(prev_dir, start, sizeof prev_dir);
  int count = 0;
  for (int k = 1; k <= segments; k++) {
    double ang = two_pi * k / segments;
    double cs = cos(ang), sn = sin(ang);
    double dir[3];
    for (int c = 0; c < 3; c++) dir[c] = cs * start[c] + sn * side[c];
    double b0[3], a0[3], b1[3], a1[3];
    for (int c = 0; c < 3; c++) {
      b0[c] = base[c] + rb * prev_dir[c];
      a0[c] = apex[c] + ra * prev_dir[c];
      b1[c] = base[c] + rb * dir[c];
      a1[c] = apex[c] + ra * dir[c];
    }
    /* SPD 3.6's order per segment: (apex_k, apex_k-1, base_k-1), (base_k, apex_k, base_k-1) */
    const double* pts[2][3] = {{a1, a0, b0}, {b1, a1, b0}};
    const double* nrm[2][3] = {{dir, prev_dir, prev_dir}, {dir, dir, prev_dir}};
    for (int t = 0; t < 2; t++) {
      TessTriangle* o = &out[count++];
      for (int v = 0; v < 3; v++) {
        int src = inside ? 2 - v : v;
        for (int c = 0; c < 3; c++) {
          o->p[v][c] = pts[t][src][c];
          o->n[v][c] = inside ? -nrm[t][src][c] : nrm[t][src][c];
        }
      }
    }
    memcpy(prev_dir, dir, sizeof prev_dir);
  }
  return count;
}
