/* accuracy_extremes.cpp: the z-fighting probe of accuracy_extremes.h and its measure.
 * The view is built as frame_setup builds it (gluLookAt, gluPerspective in double, stored as
 * float), but with near and far given, so that their ratio can be pushed to the extremes.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "accuracy_extremes.h"

#define PROBE_FOV_DEG 45.0

const ExtremeCase extreme_cases[NUM_EXTREME_CASES] = {
    {1.1, 0, 1},   {1e1, 0, 1},      {1e3, 0, 1},     {1e5, 0, 1},    {1e7, 0, 1},
    {10, 1e4, 2},  {1e7, 1e4, 100},  {10, 1e6, 100},  {1e7, 1e6, 1e4},
    {1e3, 0, 1e-6}, {1e7, 0, 1e-6},  {1e3, 0, 1e6},   {1e7, 0, 1e6},
};
const char* const extreme_case_names[NUM_EXTREME_CASES] = {
    "ratio_1.1",          "ratio_1e1",          "ratio_1e3",         "ratio_1e5",
    "ratio_1e7",          "translate_1e4",      "translate_1e4_ratio_1e7", "translate_1e6",
    "translate_1e6_ratio_1e7", "tiny_1e-6",     "tiny_1e-6_ratio_1e7", "huge_1e6",
    "huge_1e6_ratio_1e7",
};

void accuracy_config_remedy(AccuracyConfig* c) {
  accuracy_config_fast(c);
  c->depth_reversed = 1;
  c->eye_relative = 1;
}

static void put_vertex(Triangle* t, int k, const ExtremeCase* c, double x, double y, double z) {
  t->v[k][0] = (float)(c->scale * x + c->translate);
  t->v[k][1] = (float)(c->scale * y + c->translate);
  t->v[k][2] = (float)(c->scale * z + c->translate);
}

int probe_build(const ExtremeCase* c, int res, Scene* scene, FrameSetup* setup, char* err, size_t errlen) {
  if (!(c->near_far_ratio > 1.0) || !(c->scale > 0.0) || !isfinite(c->translate) || !isfinite(c->scale)) {
    snprintf(err, errlen, "probe: near/far ratio %g must be > 1 and scale %g positive", c->near_far_ratio, c->scale);
    return -1;
  }
  scene_free(scene);
  scene_init(scene);
  snprintf(scene->name, sizeof scene->name, "zprobe");
  scene->num_triangles = 4 * PROBE_STRIPS;
  scene->tris = (Triangle*)calloc((size_t)scene->num_triangles, sizeof(Triangle));
  if (!scene->tris) {
    snprintf(err, errlen, "probe: out of memory");
    return -1;
  }
  const double near_local = 1.0, far_local = c->near_far_ratio;
  const double tan_half = tan(glm::radians(0.5 * PROBE_FOV_DEG));
  for (int i = 0; i < PROBE_STRIPS; i++) {
    /* the strip's depth, strictly inside (near, far) with the front plate */
    const double d = near_local * pow(c->near_far_ratio, (i + 0.5) / PROBE_STRIPS);
    const double x0 = -1.0 + (2.0 * i + 0.2) / PROBE_STRIPS, x1 = -1.0 + (2.0 * i + 1.8) / PROBE_STRIPS;
    const double y0 = -0.8, y1 = 0.8;
    for (int plate = 0; plate < 2; plate++) {
      const double depth = plate ? d * (1.0 - PROBE_GAP) : d; /* plate 1 is the front one */
      const double s = depth * tan_half;                       /* ndc to eye x, y at this depth */
      Triangle* t = &scene->tris[4 * i + 2 * plate];
      put_vertex(&t[0], 0, c, x0 * s, y0 * s, -depth);
      put_vertex(&t[0], 1, c, x1 * s, y0 * s, -depth);
      put_vertex(&t[0], 2, c, x1 * s, y1 * s, -depth);
      put_vertex(&t[1], 0, c, x0 * s, y0 * s, -depth);
      put_vertex(&t[1], 1, c, x1 * s, y1 * s, -depth);
      put_vertex(&t[1], 2, c, x0 * s, y1 * s, -depth);
      for (int k = 0; k < 2; k++) {
        t[k].rgb[0] = plate ? 0.1f : 0.9f;
        t[k].rgb[1] = plate ? 0.9f : 0.1f;
        t[k].rgb[2] = 0.2f;
      }
    }
  }
  const glm::dvec3 eye(c->translate, c->translate, c->translate);
  const glm::dvec3 centre = eye + glm::dvec3(0.0, 0.0, -c->scale * sqrt(near_local * far_local));
  const glm::dvec3 up(0.0, 1.0, 0.0);
  const glm::dmat4 modelview = glm::lookAtRH(eye, centre, up);
  const glm::dmat4 projection =
      glm::perspectiveRH_NO(glm::radians(PROBE_FOV_DEG), 1.0, c->scale * near_local, c->scale * far_local);
  const glm::dmat4 mvp = projection * modelview;
  memset(setup, 0, sizeof *setup);
  setup->width = setup->height = res;
  setup->frame = setup->num_frames = 1;
  for (int col = 0; col < 4; col++)
    for (int r = 0; r < 4; r++) {
      setup->modelview[col * 4 + r] = (float)modelview[col][r];
      setup->projection[col * 4 + r] = (float)projection[col][r];
      setup->mvp[col * 4 + r] = (float)mvp[col][r];
      setup->mvp_double[col * 4 + r] = mvp[col][r];
    }
  setup->viewport[2] = setup->viewport[3] = (float)res;
  for (int k = 0; k < 3; k++) {
    setup->eye_world[k] = (float)eye[k];
    setup->eye_double[k] = eye[k];
    setup->at_world[k] = (float)centre[k];
    setup->centre_double[k] = centre[k];
    setup->up_world[k] = (float)up[k];
  }
  setup->fov_deg = (float)PROBE_FOV_DEG;
  setup->near_double = c->scale * near_local;
  setup->far_double = c->scale * far_local;
  setup->near_z = (float)setup->near_double;
  setup->far_z = (float)setup->far_double;
  setup->num_lights = 1;
  for (int k = 0; k < 3; k++) {
    setup->light_world[0][k] = (float)eye[k];
    setup->light_rgb[0][k] = 1.0f;
  }
  setup->ambient = 0.2f;
  setup->cull_backfaces = 1;
  return 0;
}

/* Only pixels inside a visible surface of the reference (all 8 neighbours show the same plate):
 * at a plate's edge the snap of the coverage decides, which is not a depth error. */
double visible_surface_error(const AccBuffer* reference, const AccBuffer* test) {
  const int w = reference->width, h = reference->height;
  size_t interior = 0, wrong = 0;
  for (int y = 1; y + 1 < h; y++)
    for (int x = 1; x + 1 < w; x++) {
      const size_t i = (size_t)y * w + x;
      const int64_t id = reference->tri_id[i];
      if (id < 0) continue;
      int inside = 1;
      for (int dy = -1; dy <= 1; dy++)
        for (int dx = -1; dx <= 1; dx++) {
          const int64_t n = reference->tri_id[(size_t)(y + dy) * w + x + dx];
          inside &= n >= 0 && n / 2 == id / 2; /* the two triangles of a plate are one surface */
        }
      if (!inside) continue;
      interior++;
      wrong += test->tri_id[i] < 0 || test->tri_id[i] / 2 != id / 2;
    }
  return interior ? (double)wrong / (double)interior : 0.0;
}
