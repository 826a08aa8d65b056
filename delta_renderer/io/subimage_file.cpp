/* subimage_file.cpp: a node's sub-image as a file (subimage_file.h). */
#include "subimage_file.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>

#define SUBIMAGE_PATH_LEN 1024 /* options.h's OPTIONS_PATH_LEN: the longest DIR the options take */

/* DIR/rank-NNN.zc: float32 window depth (1.0 where empty), then RGBA8, both top row first,
 * little-endian; via a temporary renamed into place. */
int subimage_write(const char* dir, int rank, const ZBuffer* z, char* err, size_t errlen) {
  char path[SUBIMAGE_PATH_LEN + 32], tmp[SUBIMAGE_PATH_LEN + 48];
  snprintf(path, sizeof path, "%s/rank-%03d.zc", dir, rank);
  snprintf(tmp, sizeof tmp, "%s.tmp%d", path, rank);
  FILE* f = fopen(tmp, "wb");
  if (!f) {
    snprintf(err, errlen, "--dump-subimages: cannot write %s: %s", tmp, strerror(errno));
    return -1;
  }
  const int64_t n = (int64_t)z->width * z->height;
  int ok = 1;
  for (int64_t t = 0; t < n && ok; t++) {
    float d = z->pixels[t] == PIXEL_EMPTY ? 1.0f : pixel_depth(z->pixels[t]);
    unsigned char b[4];
    uint32_t bits;
    memcpy(&bits, &d, 4);
    for (int k = 0; k < 4; k++) b[k] = (unsigned char)(bits >> (8 * k));
    ok = fwrite(b, 1, 4, f) == 4;
  }
  for (int64_t t = 0; t < n && ok; t++) {
    uint32_t c = z->pixels[t] == PIXEL_EMPTY ? 0u : pixel_rgba(z->pixels[t]);
    unsigned char b[4] = {(unsigned char)c, (unsigned char)(c >> 8), (unsigned char)(c >> 16),
                          (unsigned char)(c >> 24)};
    ok = fwrite(b, 1, 4, f) == 4;
  }
  if (fclose(f) != 0) ok = 0;
  if (!ok || rename(tmp, path) != 0) {
    remove(tmp);
    snprintf(err, errlen, "--dump-subimages: writing %s failed", path);
    return -1;
  }
  return 0;
}
