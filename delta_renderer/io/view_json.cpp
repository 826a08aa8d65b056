/* view_json.cpp: the per-frame view of §3.2 step 0 as JSON, for other renderers. */
#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "json_text.h"
#include "safe_output.h"
#include "view_json.h"

static void append(ViewJson* vj, const char* format, ...) __attribute__((format(printf, 2, 3)));

static void append(ViewJson* vj, const char* format, ...) {
  if (vj->failed) return;
  for (;;) {
    va_list args;
    va_start(args, format);
    size_t room = vj->capacity - vj->length;
    int n = vsnprintf(vj->text ? vj->text + vj->length : NULL, vj->text ? room : 0, format, args);
    va_end(args);
    if (n < 0) {
      vj->failed = 1;
      return;
    }
    if (vj->text && (size_t)n < room) {
      vj->length += (size_t)n;
      return;
    }
    size_t want = vj->capacity * 2 + (size_t)n + 4096;
    char* grown = (char*)realloc(vj->text, want);
    if (!grown) {
      vj->failed = 1;
      return;
    }
    vj->text = grown;
    vj->capacity = want;
  }
}

static void append_floats(ViewJson* vj, const char* name, const float* v, int n, const char* after) {
  append(vj, "\"%s\": [", name);
  for (int i = 0; i < n; i++) append(vj, "%s%.9g", i ? ", " : "", (double)v[i]);
  append(vj, "]%s", after);
}

static void append_string(ViewJson* vj, const char* s) {
  char escaped[4096];
  append(vj, "\"%s\"", json_escape(s, escaped, sizeof escaped));
}

void view_json_begin(ViewJson* vj, const Scene* scene, const RenderSettings* settings) {
  memset(vj, 0, sizeof *vj);
  append(vj, "{\n  \"scene\": ");
  append_string(vj, scene->name);
  append(vj, ",\n  \"triangles\": %lld,\n  \"width\": %d,\n  \"height\": %d,\n",
         (long long)scene->num_triangles, settings->width, settings->height);
  append(vj,
         "  \"conventions\": \"OpenGL 1.x fixed function; matrices column-major as glLoadMatrixf; "
         "glViewport(viewport); glDepthRange(0,1); depth test: nearer wins, ties to the smaller "
         "packed RGBA; front faces CCW; lighting: GL_LIGHT_MODEL_AMBIENT (ambient, ambient, ambient, 1), "
         "positional lights (position_eye) with GL_DIFFUSE = rgb, no light ambient or specular, "
         "GL_COLOR_MATERIAL GL_AMBIENT_AND_DIFFUSE = triangle rgb, the face normal at every vertex, "
         "one-sided; Gouraud shading\",\n");
  append(vj, "  \"frames\": [");
}

void view_json_add_frame(ViewJson* vj, const FrameSetup* f) {
  append(vj, "%s\n    {\"frame\": %d, \"num_frames\": %d,\n      ", vj->frames ? "," : "", f->frame, f->num_frames);
  append_floats(vj, "modelview", f->modelview, 16, ",\n      ");
  append_floats(vj, "projection", f->projection, 16, ",\n      ");
  append_floats(vj, "viewport", f->viewport, 4, ",\n      ");
  append_floats(vj, "eye", f->eye_world, 3, ", ");
  append_floats(vj, "at", f->at_world, 3, ", ");
  append_floats(vj, "up", f->up_world, 3, ",\n      ");
  append(vj, "\"fov_y_deg\": %.9g, \"near\": %.9g, \"far\": %.9g,\n      ", (double)f->fov_deg,
         (double)f->near_z, (double)f->far_z);
  append(vj, "\"lights\": [");
  for (int l = 0; l < f->num_lights; l++) {
    append(vj, "%s{", l ? ", " : "");
    append_floats(vj, "position_world", f->light_world[l], 3, ", ");
    append_floats(vj, "position_eye", f->light_eye[l], 3, ", ");
    append_floats(vj, "rgb", f->light_rgb[l], 3, "}");
  }
  append(vj, "],\n      \"ambient\": %.9g, ", (double)f->ambient);
  append_floats(vj, "background", f->background, 3, ",\n      ");
  append(vj, "\"cull_backfaces\": %s, \"front_face\": \"ccw\", \"subpixel\": \"%s\"}",
         f->cull_backfaces ? "true" : "false", f->subpixel_mode == SUBPIXEL_DISCARD ? "discard" : "keep");
  vj->frames++;
}

int view_json_write(ViewJson* vj, const char* path, char* err, size_t errlen) {
  append(vj, "\n  ]\n}\n");
  if (vj->failed) {
    snprintf(err, errlen, "%s: out of memory building the view JSON", path);
    return -1;
  }
  SafeOutput out;
  if (safe_output_open(&out, path, "w", err, errlen) != 0) return -1;
  const int ok = fwrite(vj->text, 1, vj->length, out.f) == vj->length;
  return safe_output_close(&out, ok, err, errlen);
}

void view_json_free(ViewJson* vj) {
  free(vj->text);
  memset(vj, 0, sizeof *vj);
}
