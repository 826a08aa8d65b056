/* frame_setup.cpp: §3.2 step 0 (view and transform matrices) and the 20-frame zoom-in of §5.
 *
 * The zoom-in path, a formula of the scene's SPD view (from, at, up, angle) and its bounding box:
 *     c      = the centre of the bounding box, r = its half diagonal (the bounding sphere)
 *     u      = (from - at) / |from - at|          SPD's line of sight, reversed
 *     D      = r / sin(angle / 2)                 the distance at which the sphere fills the view
 *     t      = (k - 1) / (K - 1)                  frame k of K (t = 1 when K = 1)
 *     s_k    = s_start * (s_end / s_start) ^ t    geometric: the same growth every frame
 *     eye_k  = c + s_k * D * u,  looking at c with SPD's up and angle:
 *     gluLookAt(eye_k, c, up), gluPerspective(angle, width / height, near, far).
 * So every frame looks at the object from SPD's direction, from a distance that shrinks by the
 * same factor each frame: frame 1 the object near the centre of the screen, the last frame filling
 * most of it. s_start and s_end are per scene (zoom_defaults below), chosen so that the depth
 * complexity over the 20 frames spans Table 3's range for that scene as far as our renderer
 * (back faces culled) can reach it: see docs/RENDERER.md for what comes out.
 *
 * Near and far, fitted per frame: d_min, d_max = the least and greatest eye-space depth (-z) of
 * the 8 corners of the bounding box; far = 1.01 d_max; near = max(0.99 d_min, far / 4096). Every
 * vertex then lies strictly inside [near, far] unless the eye is inside the box, where the near
 * plane clips. NFF's hither is not used: it is 0 for Lattice, and it belongs to SPD's camera,
 * while the zoom-in comes closer (Tetra's hither 1 would cut the object open in the last frames).
 * Matrices are computed in double and stored as float; every step scales exactly with the scene,
 * so a scene and view scaled by a power of two render the same bits.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "render.h"
#include "spd_util.h"

/* (s_start, s_end) per SPD scene, from the depth complexity of Table 3 (docs/RENDERER.md):
 * frame 1 at the table's lower value; the last frame at its upper value, or where the depth
 * complexity peaks when the upper value is beyond reach with back faces culled (mountain, tree). */
struct ZoomDefault {
  const char* scene;
  float start, end;
};
static const ZoomDefault zoom_table[] = {
    {"tetra", 1.40f, 0.47f},    {"teapot", 1.44f, 0.41f}, {"mountain", 1.02f, 0.35f},
    {"tree", 1.33f, 0.36f},     {"lattice", 2.81f, 0.915f},
};
#define ZOOM_OTHER_START 1.4f
#define ZOOM_OTHER_END 0.45f

void zoom_defaults(const char* scene_name, float* start, float* end) {
  *start = ZOOM_OTHER_START;
  *end = ZOOM_OTHER_END;
  for (size_t i = 0; i < sizeof zoom_table / sizeof zoom_table[0]; i++)
    if (!strcmp(scene_name, zoom_table[i].scene)) {
      *start = zoom_table[i].start;
      *end = zoom_table[i].end;
    }
}

void render_settings_default(RenderSettings* settings) {
  memset(settings, 0, sizeof *settings);
  settings->width = settings->height = 512;
  settings->subpixel_mode = SUBPIXEL_KEEP;
  settings->cull_backfaces = 1;
  settings->lights = 1;
  settings->ambient = 0.2f;
  settings->zoom_start = 0.0f; /* the scene's own (zoom_defaults) */
  settings->zoom_end = 0.0f;
  /* what the fast pipeline does (accuracy_config_fast says the same; accuracy.trades_options) */
  settings->trades.subpixel_bits = 8;
  settings->trades.depth_format = ACC_DEPTH_FLOAT32;
  settings->trades.float_transform = 1;
  settings->render_fn = 0;
}

void scene_bounds(const Triangle* tris, long count, float lo[3], float hi[3]) {
  for (int c = 0; c < 3; c++) {
    lo[c] = INFINITY;
    hi[c] = -INFINITY;
  }
  for (long t = 0; t < count; t++)
    for (int v = 0; v < 3; v++)
      for (int c = 0; c < 3; c++) {
        float x = tris[t].v[v][c];
        lo[c] = x < lo[c] ? x : lo[c];
        hi[c] = x > hi[c] ? x : hi[c];
      }
}

static int finite3(const float v[3]) { return isfinite(v[0]) && isfinite(v[1]) && isfinite(v[2]); }

static void store(const glm::dmat4& m, float out[16]) {
  for (int c = 0; c < 4; c++)
    for (int r = 0; r < 4; r++) out[c * 4 + r] = (float)m[c][r];
}

/* The request and SPD's view values, before anything is computed from them. 0, or -1 with a
 * message. */
static int check_request(const Scene* scene, int frame, int num_frames, const RenderSettings* settings,
                         char* err, size_t errlen) {
  const SceneView* view = &scene->view;
  if (num_frames < 1 || frame < 1 || frame > num_frames) {
    snprintf(err, errlen, "frame %d of %d: frames are numbered 1 to the number of frames", frame, num_frames);
    return -1;
  }
  if (settings->width < RENDER_MIN_RES || settings->width > RENDER_MAX_RES ||
      settings->height < RENDER_MIN_RES || settings->height > RENDER_MAX_RES) {
    snprintf(err, errlen, "resolution %d x %d out of range (%d to %d)", settings->width,
             settings->height, RENDER_MIN_RES, RENDER_MAX_RES);
    return -1;
  }
  if (!finite3(view->from) || !finite3(view->at) || !finite3(view->up) || !isfinite(view->angle_deg) ||
      !isfinite(view->hither)) {
    snprintf(err, errlen, "scene '%s': the view (from, at, up, angle, hither) has a NaN or infinite value", scene->name);
    return -1;
  }
  if (!(view->angle_deg > 0.0f && view->angle_deg < 180.0f)) {
    snprintf(err, errlen, "scene '%s': view angle %g degrees is not in (0, 180)", scene->name, view->angle_deg);
    return -1;
  }
  if (view->hither < 0.0f) {
    snprintf(err, errlen, "scene '%s': view hither %g is negative", scene->name, view->hither);
    return -1;
  }
  return 0;
}

/* s_start and s_end: the scene's own unless the settings give them. 0, or -1 with a message. */
static int zoom_range(const Scene* scene, const RenderSettings* settings, float* zoom_start, float* zoom_end,
                      char* err, size_t errlen) {
  zoom_defaults(scene->name, zoom_start, zoom_end);
  if (settings->zoom_start != 0.0f) *zoom_start = settings->zoom_start;
  if (settings->zoom_end != 0.0f) *zoom_end = settings->zoom_end;
  if (!(*zoom_start >= 1.0f / 64.0f && *zoom_start <= 64.0f) || !(*zoom_end >= 1.0f / 64.0f && *zoom_end <= 64.0f)) {
    snprintf(err, errlen, "zoom start %g or end %g is not in [1/64, 64]", *zoom_start, *zoom_end);
    return -1;
  }
  return 0;
}

/* SPD's line of sight, in double. */
struct Sight {
  glm::dvec3 sight, up; /* from - at; up */
  double distance;      /* |from - at| */
};

/* The line of sight, which must have a length and not be parallel to up. 0, or -1 with a message. */
static int line_of_sight(const Scene* scene, Sight* g, char* err, size_t errlen) {
  const SceneView* view = &scene->view;
  const glm::dvec3 from(view->from[0], view->from[1], view->from[2]);
  const glm::dvec3 at(view->at[0], view->at[1], view->at[2]);
  g->up = glm::dvec3(view->up[0], view->up[1], view->up[2]);
  g->sight = from - at;
  g->distance = glm::length(g->sight);
  if (!(g->distance > 0.0) || !isfinite(g->distance)) {
    snprintf(err, errlen, "scene '%s': view 'from' and 'at' are the same point", scene->name);
    return -1;
  }
  const glm::dvec3 side = glm::cross(g->sight, g->up);
  if (!(glm::length(side) > 1e-6 * g->distance * glm::length(g->up))) { /* float precision */
    snprintf(err, errlen, "scene '%s': view 'up' is zero or parallel to the line of sight", scene->name);
    return -1;
  }
  return 0;
}

/* How many of the scene's lights are used; they and the background must be finite. 0, or -1 with
 * a message. */
static int choose_lights(const Scene* scene, const RenderSettings* settings, int* num_lights, char* err,
                         size_t errlen) {
  *num_lights = settings->lights == RENDER_LIGHTS_ALL ? scene->num_lights : settings->lights;
  if (scene->num_lights < 1) {
    snprintf(err, errlen, "scene '%s' has no light", scene->name);
    return -1;
  }
  if (*num_lights < 1 || *num_lights > scene->num_lights || *num_lights > RENDER_MAX_LIGHTS) {
    snprintf(err, errlen, "scene '%s' has %d light(s); %d asked for", scene->name, scene->num_lights, *num_lights);
    return -1;
  }
  for (int l = 0; l < *num_lights; l++)
    if (!finite3(scene->lights[l].pos) || !finite3(scene->lights[l].rgb)) {
      snprintf(err, errlen, "scene '%s': light %d has a NaN or infinite value", scene->name, l + 1);
      return -1;
    }
  if (!finite3(scene->background)) {
    snprintf(err, errlen, "scene '%s': the background colour has a NaN or infinite value", scene->name);
    return -1;
  }
  return 0;
}

/* The bounding box the view is fitted to: the settings' (on N nodes, the whole scene's) or the
 * scene's own. 0, or -1 with a message. */
static int frame_bounds(const Scene* scene, const RenderSettings* settings, float lo[3], float hi[3], char* err,
                        size_t errlen) {
  if (settings->have_bounds) {
    memcpy(lo, settings->bounds_lo, 3 * sizeof lo[0]);
    memcpy(hi, settings->bounds_hi, 3 * sizeof hi[0]);
  } else {
    scene_bounds(scene->tris, (long)scene->num_triangles, lo, hi);
  }
  if (!finite3(lo) || !finite3(hi) || lo[0] > hi[0] || lo[1] > hi[1] || lo[2] > hi[2]) {
    snprintf(err, errlen, "scene '%s': no triangles, or a bounding box that is not finite", scene->name);
    return -1;
  }
  return 0;
}

/* The camera of one frame, in double. */
struct FrameView {
  glm::dvec3 eye, centre;
  glm::dmat4 modelview, projection;
  double near_z, far_z;
};

/* The zoom-in (the formula at the top): the eye of frame k of K and the modelview. Returns
 * s_k * D, the eye's distance from the centre. */
static double zoom_in(const SceneView* view, const Sight* g, const float lo[3], const float hi[3], int frame,
                      int num_frames, float zoom_start, float zoom_end, FrameView* fv) {
  fv->centre = glm::dvec3(0.5 * ((double)lo[0] + hi[0]), 0.5 * ((double)lo[1] + hi[1]), 0.5 * ((double)lo[2] + hi[2]));
  const glm::dvec3 half(0.5 * ((double)hi[0] - lo[0]), 0.5 * ((double)hi[1] - lo[1]), 0.5 * ((double)hi[2] - lo[2]));
  double radius = glm::length(half);
  if (!(radius > 0.0)) radius = 1e-30 + 1e-6 * glm::length(fv->centre);
  const double fill_distance = radius / sin(glm::radians(0.5 * (double)view->angle_deg));
  const double t = num_frames > 1 ? (double)(frame - 1) / (double)(num_frames - 1) : 1.0;
  const double s = (double)zoom_start * pow((double)zoom_end / (double)zoom_start, t);
  fv->eye = fv->centre + (s * fill_distance / g->distance) * g->sight;
  fv->modelview = glm::lookAtRH(fv->eye, fv->centre, g->up);
  return s * fill_distance;
}

/* Near and far from the bounding box's corners (the rule at the top), then the projection.
 * eye_distance is the far plane when the whole box is behind the eye (any range will do). */
static void fit_near_far(const SceneView* view, const RenderSettings* settings, const float lo[3], const float hi[3],
                         double eye_distance, FrameView* fv) {
  double d_min = INFINITY, d_max = -INFINITY;
  for (int c = 0; c < 8; c++) {
    glm::dvec4 corner(c & 1 ? hi[0] : lo[0], c & 2 ? hi[1] : lo[1], c & 4 ? hi[2] : lo[2], 1.0);
    double d = -(fv->modelview * corner).z;
    d_min = d < d_min ? d : d_min;
    d_max = d > d_max ? d : d_max;
  }
  double far_z = d_max > 0.0 ? 1.01 * d_max : eye_distance;
  double near_z = 0.99 * d_min;
  if (near_z < far_z / 4096.0) near_z = far_z / 4096.0;
  const double aspect = (double)settings->width / (double)settings->height;
  fv->projection = glm::perspectiveRH_NO(glm::radians((double)view->angle_deg), aspect, near_z, far_z);
  fv->near_z = near_z;
  fv->far_z = far_z;
}

/* Everything the renderer reads of the frame: the matrices in float (and in double for the
 * accurate renderer), the viewport, the camera, the lights in world and eye space, the settings. */
static void fill_setup(const Scene* scene, int frame, int num_frames, const RenderSettings* settings,
                       int num_lights, const FrameView* fv, FrameSetup* setup) {
  const SceneView* view = &scene->view;
  setup->width = settings->width;
  setup->height = settings->height;
  setup->frame = frame;
  setup->num_frames = num_frames;
  store(fv->modelview, setup->modelview);
  store(fv->projection, setup->projection);
  store(fv->projection * fv->modelview, setup->mvp);
  setup->viewport[0] = 0.0f;
  setup->viewport[1] = 0.0f;
  setup->viewport[2] = (float)settings->width;
  setup->viewport[3] = (float)settings->height;
  for (int c = 0; c < 3; c++) {
    setup->eye_world[c] = (float)fv->eye[c];
    setup->at_world[c] = (float)fv->centre[c];
    setup->up_world[c] = view->up[c];
  }
  setup->fov_deg = view->angle_deg;
  setup->near_z = (float)fv->near_z;
  setup->far_z = (float)fv->far_z;
  setup->num_lights = num_lights;
  for (int l = 0; l < num_lights; l++) {
    glm::dvec4 p(scene->lights[l].pos[0], scene->lights[l].pos[1], scene->lights[l].pos[2], 1.0);
    glm::dvec4 pe = fv->modelview * p;
    for (int c = 0; c < 3; c++) {
      setup->light_world[l][c] = scene->lights[l].pos[c];
      setup->light_eye[l][c] = (float)pe[c];
      setup->light_rgb[l][c] = scene->lights[l].rgb[c];
    }
  }
  setup->ambient = settings->ambient;
  memcpy(setup->background, scene->background, sizeof setup->background);
  setup->cull_backfaces = settings->cull_backfaces;
  setup->subpixel_mode = settings->subpixel_mode;
  setup->geometry_only = settings->geometry_only;
  setup->accurate = settings->accurate;
  setup->trades = settings->trades;
  setup->render_fn = settings->render_fn;
  const glm::dmat4 mvp_double = fv->projection * fv->modelview;
  for (int c = 0; c < 4; c++)
    for (int r = 0; r < 4; r++) setup->mvp_double[c * 4 + r] = mvp_double[c][r];
  for (int c = 0; c < 3; c++) {
    setup->eye_double[c] = fv->eye[c];
    setup->centre_double[c] = fv->centre[c];
  }
  setup->near_double = fv->near_z;
  setup->far_double = fv->far_z;
}

/* The vertex that reaches the bounding box's largest magnitude, for the message below: "triangle
 * T, vertex V, at (x, y, z)"; on N nodes it may lie in another node's share. */
static void name_largest_vertex(const Scene* scene, const float lo[3], const float hi[3], char* out, size_t outlen) {
  float reach = 0;
  for (int c = 0; c < 3; c++) reach = fmaxf(reach, fmaxf(fabsf(lo[c]), fabsf(hi[c])));
  for (int64_t t = 0; t < scene->num_triangles; t++)
    for (int v = 0; v < 3; v++)
      for (int c = 0; c < 3; c++)
        if (fabsf(scene->tris[t].v[v][c]) == reach) {
          const float* p = scene->tris[t].v[v];
          snprintf(out, outlen, "triangle %lld, vertex %d, at (%g, %g, %g)", (long long)t + 1, v + 1, (double)p[0],
                   (double)p[1], (double)p[2]);
          return;
        }
  snprintf(out, outlen, "a vertex with a coordinate of magnitude %g (in another node's share)", (double)reach);
}

/* The view, computed in double, must fit the float pipeline: a scene of coordinates near the
 * float range (one vertex at 1e38) frames a box whose projection overflows, and a silent blank
 * picture (and -inf in --view-json) would follow. Refused with the vertex that reaches furthest
 * (on N nodes, each node knows only its share: the box is named). 0, or -1 with a message. */
static int check_float_view(const Scene* scene, const float lo[3], const float hi[3], const FrameSetup* setup,
                            char* err, size_t errlen) {
  int ok = isfinite(setup->near_z) && isfinite(setup->far_z) && finite3(setup->eye_world) && setup->near_z > 0.0f;
  for (int k = 0; k < 16; k++)
    ok = ok && isfinite(setup->modelview[k]) && isfinite(setup->projection[k]) && isfinite(setup->mvp[k]);
  for (int l = 0; l < setup->num_lights; l++) ok = ok && finite3(setup->light_eye[l]);
  if (ok) return 0;
  char where[160];
  name_largest_vertex(scene, lo, hi, where, sizeof where);
  snprintf(err, errlen,
           "scene '%s': frame %d's view does not fit in float (the bounding box (%g, %g, %g) to (%g, %g, %g)"
           " reaches too near the float range); the furthest point: %s",
           scene->name, setup->frame, (double)lo[0], (double)lo[1], (double)lo[2], (double)hi[0], (double)hi[1],
           (double)hi[2], where);
  return -1;
}

static int setup_frame(const Scene* scene, int frame, int num_frames, const RenderSettings* settings,
                       FrameSetup* setup, char* err, size_t errlen) {
  memset(setup, 0, sizeof *setup);
  /* every check before any output, in the order their messages take precedence */
  float zoom_start, zoom_end, lo[3], hi[3];
  Sight g;
  int num_lights;
  if (check_request(scene, frame, num_frames, settings, err, errlen) != 0 ||
      zoom_range(scene, settings, &zoom_start, &zoom_end, err, errlen) != 0 ||
      line_of_sight(scene, &g, err, errlen) != 0 || choose_lights(scene, settings, &num_lights, err, errlen) != 0 ||
      frame_bounds(scene, settings, lo, hi, err, errlen) != 0)
    return -1;
  FrameView fv;
  const double eye_distance = zoom_in(&scene->view, &g, lo, hi, frame, num_frames, zoom_start, zoom_end, &fv);
  fit_near_far(&scene->view, settings, lo, hi, eye_distance, &fv);
  fill_setup(scene, frame, num_frames, settings, num_lights, &fv, setup);
  return check_float_view(scene, lo, hi, setup, err, errlen);
}

int frame_setup(const Scene* scene, int frame, int num_frames, const RenderSettings* settings,
                FrameSetup* setup, char* err, size_t errlen) {
  if (setup_frame(scene, frame, num_frames, settings, setup, err, errlen) == 0) return 0;
  char raw[1024]; /* the messages quote the scene's name, which comes from its file */
  snprintf(raw, sizeof raw, "%s", err);
  spd_printable(raw, err, errlen);
  return -1;
}
