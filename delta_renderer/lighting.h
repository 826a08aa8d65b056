/* lighting.h: §3.2 step 3, per-vertex lighting with the face normal (OpenGL 1.x fixed function).
 *
 * The formula, for a vertex at world position p of a triangle with unit face normal n and
 * diffuse reflectance kd (the scene's rgb, already Kd * colour):
 *
 *     colour = kd * ( A + sum over lights l of  light_rgb_l * max(0, n . normalize(light_l - p)) )
 *
 * each channel clamped to [0, 1]. A is the global ambient (RenderSettings::ambient, 0.2 as
 * OpenGL's default light-model ambient), lights have no ambient or specular part, and the
 * material's ambient and diffuse colours are both kd. In OpenGL terms: GL_LIGHT_MODEL_AMBIENT
 * (A, A, A, 1), positional GL_LIGHTi with GL_DIFFUSE = light_rgb and GL_AMBIENT/GL_SPECULAR 0,
 * GL_COLOR_MATERIAL on GL_AMBIENT_AND_DIFFUSE, one-sided lighting, no attenuation.
 * It is evaluated in world space: the modelview of gluLookAt is a rotation plus a translation, so
 * dot products and lengths are those of eye space.
 */
#ifndef DELTA_LIGHTING_H
#define DELTA_LIGHTING_H

#include <math.h>

#include "render.h"

/* out = the vertex colour scaled to 0..255 */
static inline void light_vertex(const FrameSetup* setup, const float n[3], const float p[3],
                                const float kd[3], float out[3]) {
  float sum_r = setup->ambient, sum_g = setup->ambient, sum_b = setup->ambient;
  for (int l = 0; l < setup->num_lights; l++) {
    float lx = setup->light_world[l][0] - p[0];
    float ly = setup->light_world[l][1] - p[1];
    float lz = setup->light_world[l][2] - p[2];
    float len2 = lx * lx + ly * ly + lz * lz;
    float n_dot_l = n[0] * lx + n[1] * ly + n[2] * lz;
    if (n_dot_l > 0.0f && len2 > 0.0f) {
      float diffuse = n_dot_l / sqrtf(len2);
      sum_r += setup->light_rgb[l][0] * diffuse;
      sum_g += setup->light_rgb[l][1] * diffuse;
      sum_b += setup->light_rgb[l][2] * diffuse;
    }
  }
  float r = kd[0] * sum_r, g = kd[1] * sum_g, b = kd[2] * sum_b;
  out[0] = (r > 1.0f ? 1.0f : r) * 255.0f;
  out[1] = (g > 1.0f ? 1.0f : g) * 255.0f;
  out[2] = (b > 1.0f ? 1.0f : b) * 255.0f;
}

#endif
