/* keys_bench.cpp: what turning another renderer's image into pixel keys costs on this machine
 * (docs/COMPOSITION.md, "Composing another renderer's images"): the conversion of every pixel
 * (compose_keys_from_depth_rgba, the schemes that take a whole key image) against the listed
 * one (compose_keys_listed: only the drawn pixels, into an empty image, and their reset after),
 * and what direct send does instead of either (direct_buffers.h: the runs packed from the buffers,
 * rank 0's picture painted from them),
 * on one process. Prints figures; never fails on speed.
 *
 *   keys_bench [FILE.zc --size WxH] [--repeat K]
 * FILE.zc: a rank file of delta_render --dump-subimages (float32 depth, then RGBA8); without
 * one, a synthetic 512 x 512 image (a disc over a quarter of the screen). Per conversion, the
 * median and the best of K runs (default 200), in ms. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "compose.h"
#include "direct_buffers.h"
#include "span_image.h"
#include "nx.h"

static int cmp_double(const void* a, const void* b) {
  const double x = *(const double*)a, y = *(const double*)b;
  return x < y ? -1 : x > y;
}

static void print_times(const char* what, double* v, int n) {
  qsort(v, (size_t)n, sizeof(double), cmp_double);
  printf("keys_bench: %-34s median %.3f ms, best %.3f ms\n", what, v[n / 2] * 1e3, v[0] * 1e3);
}

int main(int argc, char** argv) {
  nx_init(&argc, &argv);
  const char* file = NULL;
  int width = 512, height = 512, repeat = 200;
  for (int k = 1; k < argc; k++) {
    if (!strcmp(argv[k], "--size") && k + 1 < argc && sscanf(argv[k + 1], "%dx%d", &width, &height) == 2) {
      k++;
    } else if (!strcmp(argv[k], "--repeat") && k + 1 < argc && atoi(argv[k + 1]) > 0) {
      repeat = atoi(argv[++k]);
    } else if (argv[k][0] != '-' && !file) {
      file = argv[k];
    } else {
      fprintf(stderr, "usage: keys_bench [FILE.zc --size WxH] [--repeat K]\n");
      return 2;
    }
  }
  if (width < 1 || height < 1 || (int64_t)width * height > ((int64_t)1 << 28)) {
    fprintf(stderr, "keys_bench: --size %dx%d is out of range\n", width, height);
    return 2;
  }
  const int64_t pixels = (int64_t)width * height;
  float* depth = (float*)malloc(sizeof(float) * (size_t)pixels);
  uint8_t* rgba = (uint8_t*)malloc(4 * (size_t)pixels);
  pixel_t* keys = (pixel_t*)malloc(sizeof(pixel_t) * (size_t)pixels);
  uint32_t* active = (uint32_t*)malloc(sizeof(uint32_t) * (size_t)pixels);
  double* t_full = (double*)malloc(sizeof(double) * (size_t)repeat);
  double* t_listed = (double*)malloc(sizeof(double) * (size_t)repeat);
  double* t_pack = (double*)malloc(sizeof(double) * (size_t)repeat);
  double* t_paint = (double*)malloc(sizeof(double) * (size_t)repeat);
  unsigned char* msg = (unsigned char*)malloc((size_t)span_message_capacity(pixels));
  SpanRun* runs = (SpanRun*)malloc(sizeof(SpanRun) * ((size_t)pixels / 2 + 2));
  uint8_t* picture = (uint8_t*)malloc(3 * (size_t)pixels);
  if (!depth || !rgba || !keys || !active || !t_full || !t_listed || !t_pack || !t_paint || !msg || !runs || !picture) {
    fprintf(stderr, "keys_bench: out of memory\n");
    return 1;
  }
  if (file) {
    FILE* f = fopen(file, "rb");
    const int ok = f && fread(depth, sizeof(float), (size_t)pixels, f) == (size_t)pixels &&
                   fread(rgba, 4, (size_t)pixels, f) == (size_t)pixels;
    if (f) fclose(f);
    if (!ok) {
      fprintf(stderr, "keys_bench: %s: cannot read a %d x %d sub-image\n", file, width, height);
      return 2;
    }
  } else {
    for (int y = 0; y < height; y++)
      for (int x = 0; x < width; x++) {
        const int64_t t = (int64_t)y * width + x;
        const double dx = x - width / 2.0, dy = y - height / 2.0, r = 0.28 * (width < height ? width : height);
        depth[t] = dx * dx + dy * dy <= r * r ? 0.5f + (float)(dx / (4 * r)) : 1.0f;
        memset(rgba + 4 * t, (int)(t & 255), 4);
      }
  }
  for (int64_t t = 0; t < pixels; t++) keys[t] = PIXEL_EMPTY;
  int64_t drawn = 0;
  for (int k = 0; k < repeat; k++) {
    double t0 = dclock();
    compose_keys_from_depth_rgba(depth, rgba, pixels, keys);
    t_full[k] = dclock() - t0;
    for (int64_t t = 0; t < pixels; t++) keys[t] = PIXEL_EMPTY; /* untimed: the listed one starts empty */
    t0 = dclock();
    compose_keys_listed(depth, rgba, pixels, keys, active, &drawn);
    for (int64_t i = 0; i < drawn; i++) keys[active[i]] = PIXEL_EMPTY;
    t_listed[k] = dclock() - t0;
    int64_t packed = 0, bad = -1;
    t0 = dclock();
    span_pack_buffers(depth, rgba, 0, pixels, msg, runs, &packed, &bad);
    t_pack[k] = dclock() - t0;
    const uint8_t background[3] = {0, 0, 0};
    t0 = dclock();
    direct_paint_picture(depth, rgba, pixels, background, picture);
    t_paint[k] = dclock() - t0;
  }
  printf("keys_bench: %s, %d x %d, %lld pixels drawn (%.1f%%), %d runs each\n", file ? file : "synthetic disc",
         width, height, (long long)drawn, 100.0 * (double)drawn / (double)pixels, repeat);
  print_times("every pixel (full conversion):", t_full, repeat);
  print_times("drawn pixels (listed, and reset):", t_listed, repeat);
  print_times("runs from the buffers (direct's):", t_pack, repeat);
  print_times("picture from the buffers (rank 0):", t_paint, repeat);
  free(depth);
  free(rgba);
  free(keys);
  free(active);
  free(t_full);
  free(t_listed);
  free(t_pack);
  free(t_paint);
  free(msg);
  free(runs);
  free(picture);
  return 0;
}
