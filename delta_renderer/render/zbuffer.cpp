/* zbuffer.cpp: the local Z-buffer of §3.2 (step 0 allocates, step 9 clears). Allocated once per
 * run: freeing and re-allocating per frame costs a page fault per 4 KiB page. A tracked buffer
 * (zbuf_track) is cleared by its list of drawn pixels, so the clear costs what was drawn. */
#include <stdio.h>
#include <stdlib.h>

#include "render.h"

int zbuf_alloc(ZBuffer* zbuf, int width, int height, char* err, size_t errlen) {
  zbuf->width = zbuf->height = 0;
  zbuf->pixels = NULL;
  zbuf->active = NULL;
  zbuf->active_count = 0;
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

int zbuf_track(ZBuffer* zbuf, char* err, size_t errlen) {
  if (zbuf->active) return 0;
  const size_t n = (size_t)zbuf->width * zbuf->height + 1;
  zbuf->active = (uint32_t*)malloc(n * sizeof(uint32_t));
  if (!zbuf->active) {
    snprintf(err, errlen, "out of memory for the active-pixel list of a %d x %d Z-buffer", zbuf->width,
             zbuf->height);
    return -1;
  }
  /* the buffer may hold pixels drawn before tracking began, which no list names */
  zbuf->active_count = 0;
  const size_t z = n - 1;
  for (size_t i = 0; i < z; i++) zbuf->pixels[i] = PIXEL_EMPTY;
  return 0;
}

int64_t zbuf_clear(ZBuffer* zbuf) {
  pixel_t* p = zbuf->pixels;
  if (zbuf->active) {
    const int64_t n = zbuf->active_count;
    const uint32_t* list = zbuf->active;
    for (int64_t k = 0; k < n; k++) p[list[k]] = PIXEL_EMPTY;
    zbuf->active_count = 0;
    return n;
  }
  const size_t n = (size_t)zbuf->width * zbuf->height;
  for (size_t i = 0; i < n; i++) p[i] = PIXEL_EMPTY;
  return (int64_t)n;
}

void zbuf_free(ZBuffer* zbuf) {
  free(zbuf->pixels);
  free(zbuf->active);
  zbuf->pixels = NULL;
  zbuf->active = NULL;
  zbuf->active_count = 0;
  zbuf->width = zbuf->height = 0;
}
