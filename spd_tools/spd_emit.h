/* spd_emit.h: where the generators put SPD's primitives. One generator run feeds either a Scene
 * (primitives tessellated into CCW triangles, colour = Kd x surface colour) or an SPD-style NFF
 * stream (the same primitives as SPD 3.6 prints them), so both outputs come from one code path. */
#ifndef SPD_EMIT_H
#define SPD_EMIT_H

#include <stdint.h>
#include <stdio.h>

#include "scene.h"

struct SpdSink {
  Scene* scene;       /* triangles go here (capacity preallocated), or NULL */
  int64_t capacity;
  FILE* nff;          /* or SPD-style NFF text goes here, or NULL */
  int nff_tessellate; /* 1: spheres and cones as 'pp 3' (SPD's -t); 0: as 's' and 'c' lines */
  int sphere_res, cone_res;
  float rgb[3];       /* current Kd x colour */
  int out_of_memory;
  const Scene* header; /* NFF: written before the first primitive (the generators fill it first) */
  int header_written;
};

void sink_init_scene(SpdSink* k, Scene* s, int64_t expected_triangles, int sphere_res, int cone_res);
void sink_init_nff(SpdSink* k, FILE* f, int tessellate, int sphere_res, int cone_res);

void sink_material(SpdSink* k, double r, double g, double b, double kd, double ks, double shine,
                   double t, double ior);
/* 'p n': a planar convex polygon, CCW seen from its front; fanned from vertex 0. */
void sink_polygon(SpdSink* k, int n, const double (*v)[3]);
/* 'pp 3': one triangle with per-vertex normals. */
void sink_patch_triangle(SpdSink* k, const double p[3][3], const double n[3][3]);
void sink_sphere(SpdSink* k, const double center[3], double radius);
void sink_cone(SpdSink* k, const double base[3], double base_r, const double apex[3], double apex_r);

/* 1 if the triangle has no area once stored as float (such triangles are never emitted). */
int triangle_is_degenerate(const double p[3][3]);

/* Append one triangle to a scene (dropping it if degenerate in float); 0, or -1 out of memory. */
int scene_push_triangle(Scene* s, int64_t* capacity, const double p[3][3], const float rgb[3]);

#endif
