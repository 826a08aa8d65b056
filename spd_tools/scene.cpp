/* scene.cpp: scene_init / scene_free of the shared Scene contract (scene.h). */
#include "scene.h"

#include <stdlib.h>
#include <string.h>

void scene_init(Scene* s) {
  memset(s, 0, sizeof *s);
  /* NFF's defaults where a file gives none: look down -z from the origin, 45 degrees, 512^2. */
  s->view.at[2] = -1.0f;
  s->view.up[1] = 1.0f;
  s->view.angle_deg = 45.0f;
  s->view.hither = 1.0f;
  s->view.xres = 512;
  s->view.yres = 512;
}

void scene_free(Scene* s) {
  free(s->tris);
  s->tris = NULL;
  s->num_triangles = 0;
}
