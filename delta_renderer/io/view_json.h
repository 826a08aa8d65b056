/* view_json.h: every frame's view as JSON (--view-json), so that another renderer (an OpenGL
 * program, say) can draw the same frame from the same triangles: matrices, viewport, near/far,
 * lights, the lighting model, background, culling. */
#ifndef DELTA_VIEW_JSON_H
#define DELTA_VIEW_JSON_H

#include <stddef.h>

#include "render.h"

struct ViewJson {
  char* text;
  size_t length, capacity;
  int frames;
  int failed; /* out of memory while building */
};

void view_json_begin(ViewJson* vj, const Scene* scene, const RenderSettings* settings);
void view_json_add_frame(ViewJson* vj, const FrameSetup* setup);
/* Close the document and write it via a temporary file renamed into place. 0, or -1 with a message. */
int view_json_write(ViewJson* vj, const char* path, char* err, size_t errlen);
void view_json_free(ViewJson* vj);

#endif
