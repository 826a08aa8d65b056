/* image_resolve.cpp: the final picture of a Z-buffer: the background into empty pixels, the
 * colours as 3 or 4 bytes a pixel (what the PNG writer and the gather take). */
#include <string.h>

#include "render.h"

static uint8_t to_byte(float v) {
  v = v < 0.0f ? 0.0f : (v > 1.0f ? 1.0f : v);
  return (uint8_t)(v * 255.0f + 0.5f);
}

void image_background_rgb8(const float background[3], uint8_t out[3]) {
  for (int k = 0; k < 3; k++) out[k] = to_byte(background[k]);
}

void image_resolve(const ZBuffer* zbuf, const float background[3], int channels, uint8_t* out) {
  uint8_t bg[3];
  image_background_rgb8(background, bg);
  const size_t n = (size_t)zbuf->width * zbuf->height;
  for (size_t i = 0; i < n; i++) {
    uint8_t* o = out + i * channels;
    pixel_to_rgb8(zbuf->pixels[i], bg, o);
    if (channels == 4) o[3] = 255;
  }
}

void image_rgb_to_channels(const uint8_t* rgb, int64_t pixels, int channels, uint8_t* out) {
  if (channels == 3) {
    memcpy(out, rgb, (size_t)pixels * 3);
    return;
  }
  for (int64_t i = 0; i < pixels; i++) {
    out[4 * i] = rgb[3 * i];
    out[4 * i + 1] = rgb[3 * i + 1];
    out[4 * i + 2] = rgb[3 * i + 2];
    out[4 * i + 3] = 255;
  }
}
