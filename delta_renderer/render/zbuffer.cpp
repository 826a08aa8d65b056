/* zbuffer.cpp: the local Z-buffer of §3.2 (step 0 allocates, step 9 clears). Allocated once per
 * run: freeing and re-allocating per frame costs a page fault per 4 KiB page. */
#include <stdio.h>
#include <stdlib.h>

#include "render.h"

int zbuf_alloc(ZBuffer* zbuf, int width, int height, char* err, size_t errlen) {
  zbuf->width = zbuf->height = 0;
  zbuf->pixels = NULL;
  if (width < RENDER_MIN_RES || width > RENDER_MAX_RES || height < RENDER_MIN_RES ||
      height > RENDER_MAX_RES) {
    snprintf(err, errlen, "Z-buffer size %d x %d out of range (%d to %d)", width, height,
             RENDER_MIN_RES, RENDER_MAX_RES);
    return -1;
  }
  size_t bytes = (size_t)width * height * sizeof(pixel_t);
  pixel_t* pixels = (pixel_t*)aligned_alloc(64, (bytes + 63) / 64 * 64);
  if (!pixels) {
    snprintf(err, errlen, "out of memory for a %d x %d Z-buffer (%zu bytes)", width, height, bytes);
    return -1;
  }
  zbuf->width = width;
  zbuf->height = height;
  zbuf->pixels = pixels;
  zbuf_clear(zbuf); /* touches every page now, not in the first frame */
  return 0;
}

void zbuf_clear(ZBuffer* zbuf) {
  const size_t n = (size_t)zbuf->width * zbuf->height;
  pixel_t* p = zbuf->pixels;
  for (size_t i = 0; i < n; i++) p[i] = PIXEL_EMPTY;
}

void zbuf_free(ZBuffer* zbuf) {
  free(zbuf->pixels);
  zbuf->pixels = NULL;
  zbuf->width = zbuf->height = 0;
}
