/* nff.h: Haines's Neutral File Format (SPD's NFF.TXT), read into a Scene and written from one.
 *
 * The reader knows v (from at up angle hither resolution), b, l, f, c, s, p, pp and '#'
 * comments; it parses by tokens, so SPD's one-line 'c' and the spec's three-line form both
 * read. Spheres and cones are tessellated as SPD 3.6's polygonal mode does (192-triangle
 * cube-spheres, 16-triangle uncapped cones at resolution 4); polygons with n > 3 vertices are
 * fanned into n - 2 triangles from vertex 0 (NFF requires a convex corner there; SPD's polygons
 * are convex). Triangle colour = Kd x the current 'f' colour.
 */
#ifndef SPD_NFF_H
#define SPD_NFF_H

#include <stddef.h>
#include <stdio.h>

#include "scene.h"

struct NffReadOptions {
  int sphere_resolution; /* 0 = 4 */
  int cone_resolution;   /* 0 = 4 */
  int triangles_only;    /* 1: keep only 'p 3'/'pp 3' (the paper's rule), skip s, c, n > 3 */
};

/* opts NULL = defaults (everything tessellated). 0, or -1 with "file:line: problem" in err. */
int nff_read(const char* path, Scene* out, const NffReadOptions* opts, char* err, size_t errlen);

/* The same on text in memory (len bytes, no NUL needed); name stands for the file in messages
 * and gives the scene's name. nff_read shares its parser (without this copy). */
int nff_read_text(const char* name, const char* data, size_t len, Scene* out,
                  const NffReadOptions* opts, char* err, size_t errlen);

/* Write a Scene as NFF: its view, lights, background, then one 'f' line per colour change
 * (colour as given, Kd 1) and a 'p 3' per triangle. Temporary + rename. 0 or -1. */
int nff_write(const char* path, const Scene* s, char* err, size_t errlen);

/* The pieces SPD-style writers share (spd_write_nff uses them): %g formatting as SPD prints. */
void nff_write_header(FILE* f, const Scene* s);
void nff_write_material(FILE* f, double r, double g, double b, double kd, double ks, double shine,
                        double t, double ior);

#endif
