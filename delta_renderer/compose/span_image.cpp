/* span_image.cpp: active pixels as runs (span_image.h). */
#include "span_image.h"
#include "compose_fatal.h"

#include <string.h>

int64_t span_pack(const pixel_t* zbuf, int64_t begin, int64_t end, unsigned char* msg, int64_t* active) {
  /* runs first: a pass that finds them, then the keys copied run by run */
  SpanRun* runs = (SpanRun*)(msg + sizeof(SpanHeader));
  uint32_t spans = 0;
  int64_t pixels = 0;
  int64_t t = begin;
  while (t < end) {
    while (t < end && zbuf[t] == PIXEL_EMPTY) t++;
    if (t == end) break;
    const int64_t start = t;
    while (t < end && zbuf[t] != PIXEL_EMPTY) t++;
    runs[spans].start = (uint32_t)start;
    runs[spans].length = (uint32_t)(t - start);
    spans++;
    pixels += t - start;
  }
  unsigned char* keys = msg + sizeof(SpanHeader) + sizeof(SpanRun) * spans;
  for (uint32_t k = 0; k < spans; k++) {
    memcpy(keys, zbuf + runs[k].start, 8 * (size_t)runs[k].length);
    keys += 8 * (size_t)runs[k].length;
  }
  SpanHeader h = {spans, (uint32_t)pixels};
  memcpy(msg, &h, sizeof h);
  *active = pixels;
  return (int64_t)sizeof h + (int64_t)sizeof(SpanRun) * spans + 8 * pixels;
}

int64_t span_check(const unsigned char* msg, long bytes, int64_t begin, int64_t end, long node, long type) {
  SpanHeader h;
  if (bytes < (long)sizeof h) compose_fatal(type, node, "%ld bytes, shorter than a span header", bytes);
  memcpy(&h, msg, sizeof h);
  if ((int64_t)bytes != (int64_t)sizeof h + (int64_t)sizeof(SpanRun) * h.spans + 8 * (int64_t)h.pixels)
    compose_fatal(type, node, "%u spans of %u pixels do not fill its %ld bytes", h.spans, h.pixels, bytes);
  const SpanRun* runs = (const SpanRun*)(msg + sizeof h);
  int64_t at = begin, pixels = 0;
  for (uint32_t k = 0; k < h.spans; k++) {
    SpanRun r;
    memcpy(&r, runs + k, sizeof r);
    if ((int64_t)r.start < at || r.length == 0 || (int64_t)r.start + r.length > end)
      compose_fatal(type, node, "span %u (%u pixels at %u) lies outside [%lld, %lld) or before the span before it",
                    k, r.length, r.start, (long long)at, (long long)end);
    at = (int64_t)r.start + r.length;
    pixels += r.length;
  }
  if (pixels != (int64_t)h.pixels) compose_fatal(type, node, "its spans hold %lld pixels; its header says %u",
                                                 (long long)pixels, h.pixels);
  return pixels;
}

int64_t span_composite(pixel_t* zbuf, const unsigned char* msg) {
  SpanHeader h;
  memcpy(&h, msg, sizeof h);
  const SpanRun* runs = (const SpanRun*)(msg + sizeof h);
  const unsigned char* keys = msg + sizeof h + sizeof(SpanRun) * h.spans;
  for (uint32_t k = 0; k < h.spans; k++) {
    pixel_t* dst = zbuf + runs[k].start;
    const uint32_t n = runs[k].length;
    for (uint32_t i = 0; i < n; i++) {
      pixel_t key;
      memcpy(&key, keys + 8 * (size_t)i, 8);
      dst[i] = pixel_min(dst[i], key);
    }
    keys += 8 * (size_t)n;
  }
  return h.pixels;
}
