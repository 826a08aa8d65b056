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
#include <stdint.h>

#include "render.h"

typedef float light_v4f __attribute__((vector_size(16)));
typedef int32_t light_v4i __attribute__((vector_size(16)));

/* The three vertex colours of a triangle, scaled to 0..255, into rgb[vertex][channel]; p[k] is
 * vertex k, normal the (unnormalised) face normal. The vertices are the lanes of 4-wide vectors
 * (lane 3 repeats vertex 0), so the square roots and divisions of the three run together. */
static inline void light_triangle(const FrameSetup* setup, const float normal[3], const float* p0,
                                  const float* p1, const float* p2, const float kd[3],
                                  float rgb[3][3]) {
  const float inv_len = 1.0f / sqrtf(normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2]);
  const float nx = normal[0] * inv_len, ny = normal[1] * inv_len, nz = normal[2] * inv_len;
  const light_v4f px = {p0[0], p1[0], p2[0], p0[0]};
  const light_v4f py = {p0[1], p1[1], p2[1], p0[1]};
  const light_v4f pz = {p0[2], p1[2], p2[2], p0[2]};
  const float a = setup->ambient;
  light_v4f sum_r = {a, a, a, a}, sum_g = sum_r, sum_b = sum_r;
  const light_v4f zero = {0.0f, 0.0f, 0.0f, 0.0f};
  for (int l = 0; l < setup->num_lights; l++) {
    const light_v4f lx = setup->light_world[l][0] - px;
    const light_v4f ly = setup->light_world[l][1] - py;
    const light_v4f lz = setup->light_world[l][2] - pz;
    const light_v4f len2 = lx * lx + ly * ly + lz * lz;
    const light_v4f n_dot_l = nx * lx + ny * ly + nz * lz;
    light_v4f len;
    for (int k = 0; k < 4; k++) len[k] = sqrtf(len2[k]);
    /* max(0, n.L): a light behind the face (or on the vertex, len 0) adds nothing */
    const light_v4i lit = n_dot_l > zero;
    const light_v4f diffuse = (light_v4f)((light_v4i)(n_dot_l / len) & lit);
    sum_r += setup->light_rgb[l][0] * diffuse;
    sum_g += setup->light_rgb[l][1] * diffuse;
    sum_b += setup->light_rgb[l][2] * diffuse;
  }
  const light_v4f one = {1.0f, 1.0f, 1.0f, 1.0f};
  light_v4f r = kd[0] * sum_r, g = kd[1] * sum_g, b = kd[2] * sum_b;
  r = (r > one ? one : r) * 255.0f;
  g = (g > one ? one : g) * 255.0f;
  b = (b > one ? one : b) * 255.0f;
  for (int k = 0; k < 3; k++) {
    rgb[k][0] = r[k];
    rgb[k][1] = g[k];
    rgb[k][2] = b[k];
  }
}

#endif
