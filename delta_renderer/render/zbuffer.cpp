/* zbuffer.cpp: the local Z-buffer of §3.2 (step 0 allocates, step 9 clears). Allocated once per
 * run: freeing and re-allocating per frame costs a page fault per 4 KiB page. A tracked buffer
 * (zbuf_track) is cleared by its list of drawn pixels, so the clear costs what was drawn. */
#include <stdio.h>
#include <stdlib.h>
#include <sys/mman.h>

#include "render.h"

/* The active-pixel list is sized for a full screen and filled from its start, so it is mapped
 * apart from malloc's heap and only the pages a frame reaches are backed: the simulated Delta's
 * heap is in 2 MiB huge pages, where 512 nodes' 1 MiB lists of a few thousand pixels each took
 * 512 MiB (compose/sparse_buffer.h does the same for DPF's queues). Under AddressSanitizer it
 * stays on the heap, where overruns are caught. */
#if defined(__SANITIZE_ADDRESS__)
#define ZBUF_LIST_MAPPED 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define ZBUF_LIST_MAPPED 0
#endif
#endif
#ifndef ZBUF_LIST_MAPPED
#define ZBUF_LIST_MAPPED 1
#endif

static size_t list_bytes(const ZBuffer* zbuf) { return ((size_t)zbuf->width * zbuf->height + 1) * sizeof(uint32_t); }

static uint32_t* list_alloc(size_t bytes) {
  if (!ZBUF_LIST_MAPPED) return (uint32_t*)malloc(bytes);
  void* p = mmap(NULL, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  return p == MAP_FAILED ? NULL : (uint32_t*)p;
}

static void list_free(uint32_t* list, size_t bytes) {
  if (!list) return;
  if (ZBUF_LIST_MAPPED) munmap(list, bytes);
  else free(list);
}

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
  zbuf->active = list_alloc(list_bytes(zbuf));
  if (!zbuf->active) {
    snprintf(err, errlen, "out of memory for the active-pixel list of a %d x %d Z-buffer", zbuf->width,
             zbuf->height);
    return -1;
  }
  /* the buffer may hold pixels drawn before tracking began, which no list names */
  zbuf->active_count = 0;
  const size_t z = (size_t)zbuf->width * zbuf->height;
  for (size_t i = 0; i < z; i++) zbuf->pixels[i] = PIXEL_EMPTY;
  return 0;
}

void zbuf_untrack(ZBuffer* zbuf) {
  list_free(zbuf->active, list_bytes(zbuf));
  zbuf->active = NULL;
  zbuf->active_count = 0;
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
  list_free(zbuf->active, list_bytes(zbuf));
  zbuf->pixels = NULL;
  zbuf->active = NULL;
  zbuf->active_count = 0;
  zbuf->width = zbuf->height = 0;
}
