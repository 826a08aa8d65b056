/* spd_generators.h: Haines's Standard Procedural Databases, the five scenes of the paper's §5
 * (Table 2), generated in memory exactly as SPD 3.6 (1995) does in its polygonal mode.
 *
 * Default size factors give the paper's counts: mountain 9 (524,288), tree 10 (425,776),
 * tetra 9 (262,144), lattice 9 (235,200), teapot 50 (159,600). The parts the paper did not
 * count (mountain's glass spheres, tree's ground, teapot's checkerboard) are options, off by
 * default. Every triangle is counter-clockwise seen from outside; degenerate ones are dropped.
 */
#ifndef SPD_GENERATORS_H
#define SPD_GENERATORS_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "scene.h"

/* The extras and tessellation of SPD's polygonal mode. Zero-initialised means the paper's
 * scenes (spd_options_default gives the same). */
struct SpdOptions {
  int mountain_spheres;    /* 1: add the 4 glass spheres (tessellated) before the mountain */
  int tree_ground;         /* 1: add the ground square (2 triangles) before the tree */
  int teapot_checkerboard; /* 1: add the n x n checkerboard (2 triangles per square) */
  int sphere_resolution;   /* cube-sphere cells per face edge, 12*U*U triangles; 0 = 4 (SPD <= 3.8) */
  int cone_resolution;     /* U: 2U sides, 4U triangles per cone; 0 = 4 */
};

void spd_options_default(SpdOptions* opts);

/* NULL-terminated list: "teapot", "lattice", "tetra", "tree", "mountain". */
const char* const* spd_scene_names(void);

/* 1 if scene_name is one of the five. */
int spd_is_scene(const char* scene_name);

/* The paper's size factor for the scene (9, 10, 9, 9, 50), or -1 for an unknown name. */
int spd_default_size_factor(const char* scene_name);

/* The accepted size factors [min, max]: mountain 1..11, tree 1..14, tetra 1..12, lattice 1..40,
 * teapot 2..400 (bounded so the scene fits in memory); 0 on success, -1 for an unknown name. */
int spd_size_factor_range(const char* scene_name, int* min_sf, int* max_sf);

/* Triangles spd_generate emits for these inputs (size_factor 0 = default, opts NULL =
 * defaults), from the closed formula of the scene; -1 for an unknown name or bad size factor.
 * The formula as text (e.g. "4^SF") goes to formula_out if non-NULL. */
int64_t spd_triangle_count(const char* scene_name, int size_factor, const SpdOptions* opts,
                           const char** formula_out);

/* Generate the scene into out (scene_init'ed or empty; replaced). 0, or -1 with a message in err. */
int spd_generate(const char* scene_name, int size_factor, const SpdOptions* opts, Scene* out,
                 char* err, size_t errlen);

/* Write the scene as SPD-style NFF text to an open stream: the same header and materials as
 * SPD 3.6; tessellated_primitives = 1 writes spheres and cones as "pp 3" triangles with normals
 * (SPD's -t), 0 writes them as "s" and "c" lines (SPD's default). Triangles of the mountain and
 * tetra are "p 3", teapot's "pp 3". 0, or -1 with a message. */
int spd_write_nff_stream(FILE* f, const char* scene_name, int size_factor, const SpdOptions* opts,
                         int tessellated_primitives, char* err, size_t errlen);

/* The same into a file, written to a temporary and renamed, so no half-written output. */
int spd_write_nff(const char* path, const char* scene_name, int size_factor,
                  const SpdOptions* opts, int tessellated_primitives, char* err, size_t errlen);

#endif
