/* image_io.cpp: PNG out (via a temporary file renamed into place, so no half-written picture is
 * ever left) and PNG in (for imgdiff). */
#include <errno.h>
#include <png.h>
#include <setjmp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "image_io.h"
#include "safe_output.h"

struct PngErrorContext {
  char* err;
  size_t errlen;
  const char* path;
};

static void png_error_to_message(png_structp png, png_const_charp msg) {
  PngErrorContext* ctx = (PngErrorContext*)png_get_error_ptr(png);
  snprintf(ctx->err, ctx->errlen, "%s: PNG error: %s", ctx->path, msg);
  png_longjmp(png, 1);
}

static void png_warning_ignored(png_structp, png_const_charp) {}

int image_write_png(const char* path, const uint8_t* pixels, int width, int height, int channels,
                    char* err, size_t errlen) {
  if (channels != 3 && channels != 4) {
    snprintf(err, errlen, "%s: %d channels asked for; PNG output is RGB (3) or RGBA (4)", path, channels);
    return -1;
  }
  SafeOutput out;
  if (safe_output_open(&out, path, "wb", err, errlen) != 0) return -1;
  FILE* f = out.f;
  PngErrorContext ctx = {err, errlen, path};
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &ctx, png_error_to_message, png_warning_ignored);
  png_infop info = png ? png_create_info_struct(png) : NULL;
  int ok = 0;
  if (png && info) {
    if (setjmp(png_jmpbuf(png)) == 0) {
      png_init_io(png, f);
      png_set_IHDR(png, info, (png_uint_32)width, (png_uint_32)height, 8,
                   channels == 4 ? PNG_COLOR_TYPE_RGBA : PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                   PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
      png_write_info(png, info);
      for (int y = 0; y < height; y++) png_write_row(png, pixels + (size_t)y * width * channels);
      png_write_end(png, info);
      ok = 1;
    }
  } else {
    snprintf(err, errlen, "%s: cannot set up libpng", path);
  }
  png_destroy_write_struct(png ? &png : NULL, info ? &info : NULL);
  return safe_output_close(&out, ok, err, errlen);
}

int image_read_png(const char* path, uint8_t** pixels, int* width, int* height, char* err, size_t errlen) {
  *pixels = NULL;
  FILE* f = fopen(path, "rb");
  if (!f) {
    snprintf(err, errlen, "%s: %s", path, strerror(errno));
    return -1;
  }
  unsigned char sig[8];
  if (fread(sig, 1, 8, f) != 8 || png_sig_cmp(sig, 0, 8) != 0) {
    snprintf(err, errlen, "%s: not a PNG file (bad signature at byte 0)", path);
    fclose(f);
    return -1;
  }
  PngErrorContext ctx = {err, errlen, path};
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &ctx, png_error_to_message, png_warning_ignored);
  png_infop info = png ? png_create_info_struct(png) : NULL;
  uint8_t* volatile data = NULL;
  int ok = 0;
  if (png && info) {
    if (setjmp(png_jmpbuf(png)) == 0) {
      png_init_io(png, f);
      png_set_sig_bytes(png, 8);
      png_read_info(png, info);
      png_uint_32 w = png_get_image_width(png, info), h = png_get_image_height(png, info);
      int bit_depth = png_get_bit_depth(png, info), color_type = png_get_color_type(png, info);
      if (w == 0 || h == 0 || w > 65536 || h > 65536) {
        snprintf(err, errlen, "%s: image size %u x %u not supported", path, (unsigned)w, (unsigned)h);
      } else {
        if (bit_depth == 16) png_set_strip_16(png);
        if (color_type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
        if (color_type == PNG_COLOR_TYPE_GRAY && bit_depth < 8) png_set_expand_gray_1_2_4_to_8(png);
        if (png_get_valid(png, info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(png);
        if (color_type == PNG_COLOR_TYPE_GRAY || color_type == PNG_COLOR_TYPE_GRAY_ALPHA) png_set_gray_to_rgb(png);
        png_set_filler(png, 0xFF, PNG_FILLER_AFTER);
        const int passes = png_set_interlace_handling(png);
        png_read_update_info(png, info);
        data = (uint8_t*)malloc((size_t)w * h * 4);
        if (!data) {
          snprintf(err, errlen, "%s: out of memory", path);
        } else {
          for (int pass = 0; pass < passes; pass++)
            for (png_uint_32 y = 0; y < h; y++) png_read_row(png, data + (size_t)y * w * 4, NULL);
          png_read_end(png, NULL);
          *width = (int)w;
          *height = (int)h;
          ok = 1;
        }
      }
    }
  } else {
    snprintf(err, errlen, "%s: cannot set up libpng", path);
  }
  png_destroy_read_struct(png ? &png : NULL, info ? &info : NULL, NULL);
  fclose(f);
  if (!ok) {
    free(data);
    return -1;
  }
  *pixels = data;
  return 0;
}
