/* spd_scenes.h: the five generators (one file each), writing SPD's primitives to a sink.
 * Each also fills the scene header (name, view, lights, background) SPD 3.6 prints. */
#ifndef SPD_SCENES_H
#define SPD_SCENES_H

#include "spd_emit.h"
#include "spd_generators.h"

void gen_tetra(int size_factor, const SpdOptions* o, Scene* header, SpdSink* k);
void gen_mountain(int size_factor, const SpdOptions* o, Scene* header, SpdSink* k);
void gen_tree(int size_factor, const SpdOptions* o, Scene* header, SpdSink* k);
void gen_lattice(int size_factor, const SpdOptions* o, Scene* header, SpdSink* k);
void gen_teapot(int size_factor, const SpdOptions* o, Scene* header, SpdSink* k);

/* The header every SPD scene shares: UNC sky-blue background, 512 x 512. */
void spd_common_header(Scene* s, const char* name);
void spd_set_view(Scene* s, const double from[3], const double at[3], const double up[3],
                  double angle, double hither);
void spd_add_light(Scene* s, double x, double y, double z);

/* The mountain's random numbers (SPD.md §3), exposed for tests. */
double mountain_gauss_rand(long seed);
long mountain_seed(long x, long y, int size_factor);

/* The teapot's patches (32) and how many triangles patch p gives at size factor n. */
int teapot_patch_count(void);
int teapot_patch_triangles(int patch, int n);

#endif
