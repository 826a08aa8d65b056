#include "tessellate.h"
int tess_sphere_count(int res) { return 12 * res * res; }
int tess_cone_count(int res) { return 4 * res; }
int tess_sphere(const double*, double, int, TessTriangle*) { return 0; }
int tess_cone(const double*, double, const double*, double, int, TessTriangle*) { return 0; }
