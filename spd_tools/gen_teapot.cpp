/* gen_teapot.cpp: SPD "teapot", the Utah teapot with Crow's bottom (paper §5 Table 2: 159,600
 * triangles at size factor 50; SPD.md §1, §5). 32 bicubic Bezier patches, each evaluated on an
 * n x n grid of quads, 2 triangles a quad; the 8 patches whose first control row collapses to
 * a point on the z axis lose one triangle per quad of that row: 64 n^2 - 8 n triangles. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "spd_scenes.h"
#include "teapot_data.h"

/* Orientation. SPD emits each quad as (P[a][b], P[a][b+1], P[a+1][b+1]) and
 * (P[a+1][b+1], P[a+1][b], P[a][b]), s = a/n down the control rows, t = b/n along them, with
 * normal dP/dt x dP/ds. Checked for all 32 patches of this data (tests/spd/test_spd_winding.cpp):
 * every seam between patches is traversed in opposite directions by its two triangles, and each
 * part (body+rim+bottom, handle, spout, lid) encloses a positive volume about its centroid, so
 * SPD's order is already counter-clockwise seen from outside and no patch needs reversing. The
 * teapot is open (the inside shows through the rim and past the lid), which is why SPD asks for
 * two-sided rendering; the renderer's back-face culling hides the inside, as the paper's did. */
int teapot_patch_count(void) { return kTeapotPatchCount; }

/* The lid's knob and the bottom have their first control row collapsed onto the z axis. */
static int first_row_collapsed(int patch) {
  const int* idx = kTeapotPatches[patch].index;
  return idx[0] == idx[1] && idx[1] == idx[2] && idx[2] == idx[3];
}

int teapot_patch_triangles(int patch, int n) {
  if (patch < 0 || patch >= kTeapotPatchCount) return 0;
  return 2 * n * n - (first_row_collapsed(patch) ? n : 0);
}

/* Bezier basis in power form: P(s) = [s^3 s^2 s 1] M G */
static const double kBezier[4][4] = {{-1, 3, -3, 1}, {3, -6, 3, 0}, {-3, 3, 0, 0}, {1, 0, 0, 0}};

static int is_cusp(const double p[3]) { return fabs(p[0]) < 1e-4 && fabs(p[1]) < 1e-4; }

static void normalize3(double v[3]) {
  double len = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (len > 0.0)
    for (int c = 0; c < 3; c++) v[c] /= len;
}

static void teapot_patch(SpdSink* k, int patch, int n, double (*pos)[3], double (*nrm)[3]) {
  /* coef = M G M^T per coordinate */
  double coef[3][4][4];
  for (int c = 0; c < 3; c++) {
    double g[4][4], mg[4][4];
    for (int i = 0; i < 4; i++)
      for (int j = 0; j < 4; j++) g[i][j] = kTeapotVertices[kTeapotPatches[patch].index[4 * i + j]][c];
    for (int i = 0; i < 4; i++)
      for (int j = 0; j < 4; j++) {
        double s = 0.0;
        for (int l = 0; l < 4; l++) s += kBezier[i][l] * g[l][j];
        mg[i][j] = s;
      }
    for (int i = 0; i < 4; i++)
      for (int j = 0; j < 4; j++) {
        double s = 0.0;
        for (int l = 0; l < 4; l++) s += mg[i][l] * kBezier[j][l];
        coef[c][i][j] = s;
      }
  }
  /* grid of (n+1)^2 points and normals */
  for (int a = 0; a <= n; a++) {
    double s = (double)a / n;
    const double sv[4] = {s * s * s, s * s, s, 1.0}, ds[4] = {3.0 * s * s, 2.0 * s, 1.0, 0.0};
    double row[3][4], drow[3][4]; /* S C and dS C */
    for (int c = 0; c < 3; c++)
      for (int j = 0; j < 4; j++) {
        row[c][j] = sv[0] * coef[c][0][j] + sv[1] * coef[c][1][j] + sv[2] * coef[c][2][j] + coef[c][3][j];
        drow[c][j] = ds[0] * coef[c][0][j] + ds[1] * coef[c][1][j] + ds[2] * coef[c][2][j];
      }
    for (int b = 0; b <= n; b++) {
      double t = (double)b / n;
      const double tv[4] = {t * t * t, t * t, t, 1.0}, dt[4] = {3.0 * t * t, 2.0 * t, 1.0, 0.0};
      double* p = pos[a * (n + 1) + b];
      double dps[3], dpt[3];
      for (int c = 0; c < 3; c++) {
        p[c] = row[c][0] * tv[0] + row[c][1] * tv[1] + row[c][2] * tv[2] + row[c][3];
        dps[c] = drow[c][0] * tv[0] + drow[c][1] * tv[1] + drow[c][2] * tv[2] + drow[c][3];
        dpt[c] = row[c][0] * dt[0] + row[c][1] * dt[1] + row[c][2] * dt[2];
      }
      double* q = nrm[a * (n + 1) + b];
      q[0] = dpt[1] * dps[2] - dpt[2] * dps[1];
      q[1] = dpt[2] * dps[0] - dpt[0] * dps[2];
      q[2] = dpt[0] * dps[1] - dpt[1] * dps[0];
      normalize3(q);
      if (is_cusp(p)) {
        q[0] = q[1] = 0.0;
        q[2] = p[2] > 1.5 ? 1.0 : -1.0;
      }
    }
  }
  for (int a = 0; a < n; a++)
    for (int b = 0; b < n; b++) {
      const int i00 = a * (n + 1) + b, i01 = i00 + 1, i10 = i00 + n + 1, i11 = i10 + 1;
      const int tri[2][3] = {{i00, i01, i11}, {i11, i10, i00}};
      for (int h = 0; h < 2; h++) {
        int cusps = 0;
        for (int v = 0; v < 3; v++) cusps += is_cusp(pos[tri[h][v]]);
        if (cusps >= 2) continue; /* the collapsed row: no area */
        double tp[3][3], tn[3][3];
        for (int v = 0; v < 3; v++) {
          int src = tri[h][v];
          for (int c = 0; c < 3; c++) {
            tp[v][c] = pos[src][c];
            tn[v][c] = nrm[src][c];
          }
        }
        sink_patch_triangle(k, tp, tn);
      }
    }
}

void gen_teapot(int n, const SpdOptions* o, Scene* h, SpdSink* k) {
  spd_common_header(h, "teapot");
  const double from[3] = {4.86, 7.2, 5.4}, at[3] = {0, 0, 0}, up[3] = {0, 0, 1};
  spd_set_view(h, from, at, up, 45.0, 1.0);
  spd_add_light(h, -3.1, 9.8, 12.1);
  spd_add_light(h, 11.3, 5.1, 8.8);
  if (o->teapot_checkerboard) {
    /* n x n squares over [-4,4]^2 on z = 0: the white ones ((s+t) odd) first, then the grey */
    for (int pass = 0; pass < 2; pass++) {
      double grey = pass == 0 ? 1.0 : 0.5;
      sink_material(k, grey, grey, grey, 0.5, 0.5, 4.81884, 0.0, 0.0);
      for (int s = 0; s < n; s++)
        for (int t = 0; t < n; t++) {
          if (((s + t) & 1) != (pass == 0 ? 1 : 0)) continue;
          double x0 = -4.0 + 8.0 * s / n, x1 = -4.0 + 8.0 * (s + 1) / n;
          double y0 = -4.0 + 8.0 * t / n, y1 = -4.0 + 8.0 * (t + 1) / n;
          const double sq[4][3] = {{x0, y0, 0}, {x1, y0, 0}, {x1, y1, 0}, {x0, y1, 0}};
          sink_polygon(k, 4, sq);
        }
    }
  }
  sink_material(k, 1.0, 0.5, 0.1, 0.75, 0.25, 45.2776, 0.0, 0.0);
  size_t cells = (size_t)(n + 1) * (size_t)(n + 1);
  double(*pos)[3] = (double(*)[3])malloc(cells * sizeof *pos);
  double(*nrm)[3] = (double(*)[3])malloc(cells * sizeof *nrm);
  if (!pos || !nrm) {
    k->out_of_memory = 1;
  } else {
    for (int p = 0; p < kTeapotPatchCount; p++) teapot_patch(k, p, n, pos, nrm);
  }
  free(pos);
  free(nrm);
}
