/* scene.h: a scene as the renderer sees it, shared by spd_tools and delta_renderer.
 *
 * A scene is a flat array of triangles (48 bytes each, the paper's record size, §5 Table 2),
 * the SPD view, the lights and the background. The .tri file is this struct on disk
 * (tri_format.h); NFF is read into it (nff.h); the generators fill it (spd_generators.h).
 *
 * Conventions (DESIGN.md, Renderer):
 *  - world coordinates exactly as SPD writes them (z up except in Tetra);
 *  - every triangle wound counter-clockwise seen from its front (outside of closed objects),
 *    so the renderer may cull back faces; degenerate triangles are never stored;
 *  - rgb is the surface's diffuse reflectance: the NFF colour already multiplied by Kd.
 */
#ifndef SPD_SCENE_H
#define SPD_SCENE_H

#include <stdint.h>

#define SCENE_NAME_LEN 32
#define SCENE_MAX_LIGHTS 8

struct Triangle {
  float v[3][3]; /* three vertices, x y z */
  float rgb[3];  /* Kd * surface colour */
};

struct SceneView {
  float from[3];
  float at[3];
  float up[3];
  float angle_deg; /* NFF 'angle': full field of view, degrees */
  float hither;    /* NFF 'hither': near-plane distance (0 allowed in NFF; the renderer fits its own) */
  int32_t xres, yres;
};

struct SceneLight {
  float pos[3];
  float rgb[3]; /* 1 1 1 when NFF gave no colour */
};

struct Scene {
  char name[SCENE_NAME_LEN]; /* "tetra", "mountain", ... or the file's base name */
  SceneView view;
  int32_t num_lights;
  SceneLight lights[SCENE_MAX_LIGHTS];
  float background[3];
  int64_t num_triangles;
  Triangle* tris; /* malloc'd, num_triangles entries; scene_free() releases */
};

static_assert(sizeof(Triangle) == 48, "a triangle record is 48 bytes (paper, Table 2)");

void scene_init(Scene* s);  /* zero, default view, no triangles */
void scene_free(Scene* s);

#endif
