/* imgdiff.cpp: compare two PNG pictures: differing pixels, max and mean channel difference,
 * PSNR. Exit 0 when within the thresholds (by default: identical), 1 when not, 2 on an error. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "image_io.h"

static void usage(FILE* f) {
  fprintf(f,
          "usage: imgdiff A.png B.png [--max-differing N] [--max-channel D] [--min-psnr P]\n"
          "  compares the RGB channels of two pictures of the same size; prints the differing\n"
          "  pixels, the max and mean channel difference and the PSNR (dB).\n"
          "  exit 0 when differing pixels <= N (default 0), max channel difference <= D\n"
          "  (default 255) and PSNR >= P (default: none); 1 otherwise; 2 on an error\n");
}

static int number(const char* option, const char* text, double lo, double* out) {
  char* end = NULL;
  double v = text ? strtod(text, &end) : 0.0;
  if (!text || end == text || *end || !isfinite(v) || v < lo) {
    fprintf(stderr, "imgdiff: %s needs a number >= %g, got '%s'\n", option, lo, text ? text : "");
    return -1;
  }
  *out = v;
  return 0;
}

int main(int argc, char** argv) {
  const char* files[2] = {NULL, NULL};
  int nfiles = 0;
  double max_differing = 0, max_channel = 255, min_psnr = -1;
  for (int i = 1; i < argc; i++) {
    const char* v = i + 1 < argc ? argv[i + 1] : NULL;
    if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
      usage(stdout);
      return 0;
    } else if (!strcmp(argv[i], "--max-differing")) {
      if (number(argv[i], v, 0, &max_differing)) return 2;
      i++;
    } else if (!strcmp(argv[i], "--max-channel")) {
      if (number(argv[i], v, 0, &max_channel)) return 2;
      i++;
    } else if (!strcmp(argv[i], "--min-psnr")) {
      if (number(argv[i], v, 0, &min_psnr)) return 2;
      i++;
    } else if (argv[i][0] == '-' && argv[i][1]) {
      fprintf(stderr, "imgdiff: unknown option '%s'\n", argv[i]);
      usage(stderr);
      return 2;
    } else if (nfiles < 2) {
      files[nfiles++] = argv[i];
    } else {
      fprintf(stderr, "imgdiff: more than two pictures given ('%s')\n", argv[i]);
      return 2;
    }
  }
  if (nfiles != 2) {
    usage(stderr);
    return 2;
  }
  uint8_t* img[2] = {NULL, NULL};
  int w[2], h[2];
  char err[1024];
  for (int k = 0; k < 2; k++)
    if (image_read_png(files[k], &img[k], &w[k], &h[k], err, sizeof err) != 0) {
      fprintf(stderr, "imgdiff: %s\n", err);
      free(img[0]);
      return 2;
    }
  if (w[0] != w[1] || h[0] != h[1]) {
    fprintf(stderr, "imgdiff: sizes differ: %s is %d x %d, %s is %d x %d\n", files[0], w[0], h[0], files[1], w[1], h[1]);
    free(img[0]);
    free(img[1]);
    return 1;
  }
  long long differing = 0;
  int max_diff = 0;
  double sum = 0, sum2 = 0;
  const size_t n = (size_t)w[0] * h[0];
  for (size_t i = 0; i < n; i++) {
    int any = 0;
    for (int c = 0; c < 3; c++) {
      int d = abs((int)img[0][i * 4 + c] - (int)img[1][i * 4 + c]);
      any |= d;
      max_diff = d > max_diff ? d : max_diff;
      sum += d;
      sum2 += (double)d * d;
    }
    differing += any != 0;
  }
  double mean = sum / (3.0 * n), mse = sum2 / (3.0 * n);
  double psnr = mse > 0 ? 10.0 * log10(255.0 * 255.0 / mse) : INFINITY;
  printf("%s vs %s: %d x %d, %lld pixels differ (%.4f%%), max channel diff %d, mean %.6f, PSNR %s%.2f dB\n",
         files[0], files[1], w[0], h[0], differing, 100.0 * differing / n, max_diff, mean,
         isinf(psnr) ? "inf " : "", isinf(psnr) ? 0.0 : psnr);
  free(img[0]);
  free(img[1]);
  int ok = differing <= max_differing && max_diff <= max_channel && (min_psnr < 0 || psnr >= min_psnr);
  return ok ? 0 : 1;
}
