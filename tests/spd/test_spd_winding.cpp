/* Winding: every triangle counter-clockwise seen from outside (the renderer culls back faces,
 * §3.2 step 2). Closed parts (tetra's tetrahedra, the cube-spheres of lattice and tree) have
 * every edge shared by exactly two triangles in opposite directions and a positive signed
 * volume; cones face away from their axis; the mountain faces up (+z); the teapot, which is
 * open, is consistent across every seam between its 32 patches and each of its four parts
 * (body with rim and bottom, handle, spout, lid) encloses a positive volume. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <map>
#include <unordered_map>
#include <utility>
#include <vector>

#include "spd_check.h"
#include "spd_generators.h"

struct Mesh {
  std::vector<int> ids; /* 3 per triangle, welded vertex ids */
  std::vector<double> pos; /* 3 per welded vertex */
};

/* Weld vertices closer than tol (spatial hash with cells of tol * 4). */
static Mesh weld(const Triangle* t, int64_t n, double tol) {
  Mesh m;
  std::unordered_map<int64_t, std::vector<int>> grid;
  double cell = tol * 4.0;
  auto key = [](int64_t x, int64_t y, int64_t z) { return (x * 73856093) ^ (y * 19349663) ^ (z * 83492791); };
  for (int64_t i = 0; i < n; i++)
    for (int v = 0; v < 3; v++) {
      const float* p = t[i].v[v];
      int64_t cx = (int64_t)floor(p[0] / cell), cy = (int64_t)floor(p[1] / cell), cz = (int64_t)floor(p[2] / cell);
      int found = -1;
      for (int dx = -1; dx <= 1 && found < 0; dx++)
        for (int dy = -1; dy <= 1 && found < 0; dy++)
          for (int dz = -1; dz <= 1 && found < 0; dz++) {
            auto it = grid.find(key(cx + dx, cy + dy, cz + dz));
            if (it == grid.end()) continue;
            for (int id : it->second) {
              const double* q = &m.pos[3 * (size_t)id];
              if (fabs(q[0] - p[0]) <= tol && fabs(q[1] - p[1]) <= tol && fabs(q[2] - p[2]) <= tol) {
                found = id;
                break;
              }
            }
          }
      if (found < 0) {
        found = (int)(m.pos.size() / 3);
        m.pos.push_back(p[0]);
        m.pos.push_back(p[1]);
        m.pos.push_back(p[2]);
        grid[key(cx, cy, cz)].push_back(found);
      }
      m.ids.push_back(found);
    }
  return m;
}

struct EdgeStats {
  long boundary;   /* used by one triangle */
  long same_dir;   /* shared by two triangles running the same way: inconsistent winding */
  long over_used;  /* shared by more than two */
  long shared_ok;  /* shared by two, opposite directions */
};

static EdgeStats edge_stats(const Mesh& m) {
  std::map<std::pair<int, int>, std::vector<int>> edges; /* (lo, hi) -> +1 for lo->hi, -1 back */
  size_t nt = m.ids.size() / 3;
  for (size_t t = 0; t < nt; t++)
    for (int e = 0; e < 3; e++) {
      int a = m.ids[3 * t + e], b = m.ids[3 * t + (e + 1) % 3];
      edges[std::make_pair(a < b ? a : b, a < b ? b : a)].push_back(a < b ? 1 : -1);
    }
  EdgeStats s = {0, 0, 0, 0};
  for (auto& kv : edges) {
    if (kv.second.size() == 1) s.boundary++;
    else if (kv.second.size() > 2) s.over_used++;
    else if (kv.second[0] == kv.second[1]) s.same_dir++;
    else s.shared_ok++;
  }
  return s;
}

/* Six times the signed volume enclosed, about point c. */
static double signed_volume6(const Triangle* t, int64_t n, const double c[3]) {
  double vol = 0.0;
  for (int64_t i = 0; i < n; i++) {
    double a[3], b[3], d[3];
    for (int k = 0; k < 3; k++) {
      a[k] = t[i].v[0][k] - c[k];
      b[k] = t[i].v[1][k] - c[k];
      d[k] = t[i].v[2][k] - c[k];
    }
    vol += a[0] * (b[1] * d[2] - b[2] * d[1]) - a[1] * (b[0] * d[2] - b[2] * d[0]) +
           a[2] * (b[0] * d[1] - b[1] * d[0]);
  }
  return vol;
}

static void centroid(const Triangle* t, int64_t n, double c[3]) {
  c[0] = c[1] = c[2] = 0.0;
  for (int64_t i = 0; i < n; i++)
    for (int v = 0; v < 3; v++)
      for (int k = 0; k < 3; k++) c[k] += t[i].v[v][k];
  for (int k = 0; k < 3; k++) c[k] /= 3.0 * (double)n;
}

static void face_normal(const Triangle& t, double nrm[3]) {
  double e1[3], e2[3];
  for (int k = 0; k < 3; k++) {
    e1[k] = (double)t.v[1][k] - t.v[0][k];
    e2[k] = (double)t.v[2][k] - t.v[0][k];
  }
  nrm[0] = e1[1] * e2[2] - e1[2] * e2[1];
  nrm[1] = e1[2] * e2[0] - e1[0] * e2[2];
  nrm[2] = e1[0] * e2[1] - e1[1] * e2[0];
}

/* A closed part: watertight, consistently wound, enclosing a positive volume. */
static void check_closed(const char* what, const Triangle* t, int64_t n, double tol) {
  Mesh m = weld(t, n, tol);
  EdgeStats s = edge_stats(m);
  CHECK(s.boundary == 0 && s.over_used == 0 && s.same_dir == 0 && s.shared_ok == n * 3 / 2,
        "%s: %ld boundary, %ld over-used, %ld same-direction edges of %lld", what, s.boundary,
        s.over_used, s.same_dir, (long long)(n * 3 / 2));
  double c[3];
  centroid(t, n, c);
  CHECK(signed_volume6(t, n, c) > 0.0, "%s: signed volume %g not positive", what,
        signed_volume6(t, n, c) / 6.0);
}

/* A cone/cylinder: every face points away from the axis. */
static void check_cone(const char* what, const Triangle* t, int64_t n) {
  /* the centroid of a symmetric tube lies on its axis, so outward = away from it */
  double c[3];
  centroid(t, n, c);
  for (int64_t i = 0; i < n; i++) {
    double nrm[3], fc[3];
    face_normal(t[i], nrm);
    for (int k = 0; k < 3; k++) fc[k] = (t[i].v[0][k] + t[i].v[1][k] + t[i].v[2][k]) / 3.0 - c[k];
    double d = nrm[0] * fc[0] + nrm[1] * fc[1] + nrm[2] * fc[2];
    CHECK(d > 0.0, "%s: face %lld points into the cone", what, (long long)i);
  }
}

static Scene make(const char* name, int sf) {
  Scene s;
  scene_init(&s);
  char err[256];
  CHECK(spd_generate(name, sf, NULL, &s, err, sizeof err) == 0, "%s", err);
  return s;
}

int main() {
  /* Tetra: each tetrahedron (4 consecutive triangles) closed and positive, and the whole
   * object's edges each shared by exactly two triangles. */
  {
    Scene s = make("tetra", 4);
    char what[64];
    for (int64_t t = 0; t + 4 <= s.num_triangles; t += 4) {
      snprintf(what, sizeof what, "tetra tetrahedron %lld", (long long)(t / 4));
      check_closed(what, s.tris + t, 4, 1e-7);
    }
    Mesh m = weld(s.tris, s.num_triangles, 1e-7);
    EdgeStats e = edge_stats(m);
    CHECK(e.boundary == 0 && e.same_dir == 0 && e.over_used == 0, "tetra: whole-object edges");
    scene_free(&s);
  }
  /* Lattice: ball (192) then its rods (16 each, x y z, none on the far face), point by point. */
  {
    const int n = 2;
    Scene s = make("lattice", n);
    int64_t t = 0;
    char what[64];
    for (int i = 0; i <= n; i++)
      for (int j = 0; j <= n; j++)
        for (int l = 0; l <= n; l++) {
          snprintf(what, sizeof what, "lattice ball %d %d %d", i, j, l);
          check_closed(what, s.tris + t, 192, 1e-6);
          t += 192;
          const int idx[3] = {i, j, l};
          for (int a = 0; a < 3; a++)
            if (idx[a] < n) {
              snprintf(what, sizeof what, "lattice rod %d %d %d axis %d", i, j, l, a);
              check_cone(what, s.tris + t, 16);
              t += 16;
            }
        }
    CHECK(t == s.num_triangles, "lattice: walked %lld of %lld", (long long)t, (long long)s.num_triangles);
    scene_free(&s);
  }
  /* Tree: per branch a cone (16) then its apex ball (192). */
  {
    Scene s = make("tree", 3);
    char what[64];
    for (int64_t t = 0; t + 208 <= s.num_triangles; t += 208) {
      snprintf(what, sizeof what, "tree branch %lld cone", (long long)(t / 208));
      check_cone(what, s.tris + t, 16);
      snprintf(what, sizeof what, "tree branch %lld ball", (long long)(t / 208));
      check_closed(what, s.tris + t + 16, 192, 1e-7);
    }
    scene_free(&s);
  }
  /* Mountain: a height field seen from above. */
  {
    Scene s = make("mountain", 5);
    long down = 0;
    for (int64_t t = 0; t < s.num_triangles; t++) {
      double nrm[3];
      face_normal(s.tris[t], nrm);
      if (!(nrm[2] > 0.0)) down++;
    }
    CHECK(down == 0, "mountain: %ld triangles face down", down);
    Mesh m = weld(s.tris, s.num_triangles, 1e-7);
    EdgeStats e = edge_stats(m);
    CHECK(e.same_dir == 0 && e.over_used == 0 && e.boundary == 4 * 32, "mountain: edges");
    scene_free(&s);
  }
  /* Teapot: seams consistent, four parts, each enclosing a positive volume. */
  {
    Scene s = make("teapot", 8);
    Mesh m = weld(s.tris, s.num_triangles, 1e-5);
    EdgeStats e = edge_stats(m);
    CHECK(e.same_dir == 0 && e.over_used == 0, "teapot: %ld same-direction, %ld over-used edges",
          e.same_dir, e.over_used);
    /* parts = connected components over shared edges */
    size_t nt = (size_t)s.num_triangles;
    std::vector<int> part(nt, -1);
    std::map<std::pair<int, int>, std::vector<int>> by_edge;
    for (size_t t = 0; t < nt; t++)
      for (int k = 0; k < 3; k++) {
        int a = m.ids[3 * t + k], b = m.ids[3 * t + (k + 1) % 3];
        by_edge[std::make_pair(a < b ? a : b, a < b ? b : a)].push_back((int)t);
      }
    std::vector<std::vector<int>> tri_edges(nt);
    int parts = 0;
    for (size_t seed = 0; seed < nt; seed++) {
      if (part[seed] >= 0) continue;
      std::vector<int> stack(1, (int)seed);
      part[seed] = parts;
      while (!stack.empty()) {
        int t = stack.back();
        stack.pop_back();
        for (int k = 0; k < 3; k++) {
          int a = m.ids[3 * t + k], b = m.ids[3 * t + (k + 1) % 3];
          for (int u : by_edge[std::make_pair(a < b ? a : b, a < b ? b : a)])
            if (part[u] < 0) {
              part[u] = parts;
              stack.push_back(u);
            }
        }
      }
      parts++;
    }
    CHECK(parts == 4, "teapot: %d parts, expected 4 (body, handle, spout, lid)", parts);
    for (int p = 0; p < parts; p++) {
      std::vector<Triangle> tris;
      for (size_t t = 0; t < nt; t++)
        if (part[t] == p) tris.push_back(s.tris[t]);
      double c[3];
      centroid(tris.data(), (int64_t)tris.size(), c);
      double v6 = signed_volume6(tris.data(), (int64_t)tris.size(), c);
      CHECK(v6 > 0.0, "teapot part %d (%zu triangles, centre %g %g %g): volume %g not positive", p,
            tris.size(), c[0], c[1], c[2], v6 / 6.0);
    }
    scene_free(&s);
  }
  return check_report("spd.winding");
}
