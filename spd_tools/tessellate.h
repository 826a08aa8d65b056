/* tessellate.h: SPD 3.6's polygonal mode (libply.c of SPD <= 3.8, described in SPD.md §0):
 * spheres as cube-spheres of 12 U^2 triangles, cones/cylinders as 2U-sided uncapped tubes of
 * 4U triangles. Both emit triangles CCW seen from outside, with SPD's per-vertex normals. */
#ifndef SPD_TESSELLATE_H
#define SPD_TESSELLATE_H

/* One tessellated triangle: positions and per-vertex unit normals. */
struct TessTriangle {
  double p[3][3];
  double n[3][3];
};

int tess_sphere_count(int res);
int tess_cone_count(int res);

/* Fill out[] (tess_sphere_count(res) entries); returns the count. r < 0 (inside-visible)
 * reverses the winding and the normals. */
int tess_sphere(const double center[3], double radius, int res, TessTriangle* out);

/* Fill out[] (tess_cone_count(res) entries); returns the count, 0 for a zero-length axis. */
int tess_cone(const double base[3], double base_r, const double apex[3], double apex_r, int res,
              TessTriangle* out);

#endif
