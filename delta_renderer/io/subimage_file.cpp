/* subimage_file.cpp: a node's sub-image as a file (subimage_file.h). */
#include "subimage_file.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "safe_output.h"
#include "spd_util.h"

#define SUBIMAGE_PATH_LEN 1024 /* options.h's OPTIONS_PATH_LEN: the longest DIR the options take */

/* DIR/rank-NNN.zc: float32 window depth (1.0 where empty), then RGBA8, both top row first,
 * little-endian; via a temporary renamed into place. */
int subimage_write(const char* dir, int rank, const ZBuffer* z, char* err, size_t errlen) {
  char path[SUBIMAGE_PATH_LEN + 32];
  snprintf(path, sizeof path, "%s/rank-%03d.zc", dir, rank);
  SafeOutput out;
  if (safe_output_open(&out, path, "wb", err, errlen) != 0) return -1;
  const int64_t n = (int64_t)z->width * z->height;
  int ok = 1;
  for (int64_t t = 0; t < n && ok; t++) {
    float d = z->pixels[t] == PIXEL_EMPTY ? 1.0f : pixel_depth(z->pixels[t]);
    unsigned char b[4];
    uint32_t bits;
    memcpy(&bits, &d, 4);
    for (int k = 0; k < 4; k++) b[k] = (unsigned char)(bits >> (8 * k));
    ok = fwrite(b, 1, 4, out.f) == 4;
  }
  for (int64_t t = 0; t < n && ok; t++) {
    uint32_t c = z->pixels[t] == PIXEL_EMPTY ? 0u : pixel_rgba(z->pixels[t]);
    unsigned char b[4] = {(unsigned char)c, (unsigned char)(c >> 8), (unsigned char)(c >> 16),
                          (unsigned char)(c >> 24)};
    ok = fwrite(b, 1, 4, out.f) == 4;
  }
  if (safe_output_close(&out, ok, err, errlen) != 0) {
    char why[512];
    snprintf(why, sizeof why, "%s", err);
    snprintf(err, errlen, "--dump-subimages: %s", why);
    return -1;
  }
  return 0;
}

int subimage_meta_write(const char* dir, const SubimageMeta* m, char* err, size_t errlen) {
  char path[SUBIMAGE_PATH_LEN + 32];
  snprintf(path, sizeof path, "%s/subimages.txt", dir);
  SafeOutput out;
  if (safe_output_open(&out, path, "w", err, errlen) != 0) return -1;
  const int ok = fprintf(out.f, "delta-subimages 1\nwidth %d\nheight %d\nbackground %d %d %d\nranks %d\n", m->width,
                         m->height, m->background[0], m->background[1], m->background[2], m->ranks) > 0;
  return safe_output_close(&out, ok, err, errlen);
}

/* spd_open_regular (never blocks on a FIFO), and the file's size. */
static FILE* open_regular(const char* path, int64_t* bytes, char* err, size_t errlen) {
  FILE* f = spd_open_regular(path, err, errlen);
  struct stat st;
  if (f && bytes) *bytes = fstat(fileno(f), &st) == 0 ? (int64_t)st.st_size : -1;
  return f;
}

int subimage_meta_read(const char* dir, SubimageMeta* m, char* err, size_t errlen) {
  char path[SUBIMAGE_PATH_LEN + 32];
  snprintf(path, sizeof path, "%s/subimages.txt", dir);
  struct stat st;
  if (stat(path, &st) != 0 && errno == ENOENT) return 0;
  FILE* f = open_regular(path, NULL, err, errlen);
  if (!f) return -1;
  int version = 0;
  int n = fscanf(f, "delta-subimages %d width %d height %d background %d %d %d ranks %d", &version, &m->width,
                 &m->height, &m->background[0], &m->background[1], &m->background[2], &m->ranks);
  fclose(f);
  int ok = n == 7 && version == 1 && m->width > 0 && m->height > 0 && m->ranks > 0;
  for (int k = 0; k < 3; k++) ok = ok && m->background[k] >= 0 && m->background[k] <= 255;
  if (!ok) {
    snprintf(err, errlen, "%s: not a delta-subimages 1 description (width, height, background R G B, ranks)", path);
    return -1;
  }
  return 1;
}

int subimage_count(const char* dir, int* count, char* err, size_t errlen) {
  DIR* d = opendir(dir);
  if (!d) {
    snprintf(err, errlen, "%s: %s", dir, strerror(errno));
    return -1;
  }
  int files = 0, highest = -1;
  struct dirent* e;
  while ((e = readdir(d)) != NULL) {
    if (strncmp(e->d_name, "rank-", 5) != 0) continue;
    const size_t len = strlen(e->d_name);
    if (len < 8 || strcmp(e->d_name + len - 3, ".zc") != 0) continue;
    char* end = NULL;
    long r = strtol(e->d_name + 5, &end, 10);
    if (end != e->d_name + len - 3 || r < 0 || r > 1000000) {
      snprintf(err, errlen, "%s/%s: not a rank file name (rank-NNN.zc)", dir, e->d_name);
      closedir(d);
      return -1;
    }
    files++;
    if (r > highest) highest = (int)r;
  }
  closedir(d);
  if (files != highest + 1) {
    snprintf(err, errlen, "%s: %d rank files, but the highest is rank-%03d.zc: a rank is missing", dir, files,
             highest);
    return -1;
  }
  *count = files;
  return 0;
}

int64_t subimage_file_bytes(const char* dir, int rank, char* err, size_t errlen) {
  char path[SUBIMAGE_PATH_LEN + 32];
  snprintf(path, sizeof path, "%s/rank-%03d.zc", dir, rank);
  int64_t bytes = -1;
  FILE* f = open_regular(path, &bytes, err, errlen);
  if (!f) return -1;
  fclose(f);
  return bytes;
}

int subimage_read(const char* dir, int rank, int width, int height, float* depth, uint8_t* rgba, char* err,
                  size_t errlen) {
  char path[SUBIMAGE_PATH_LEN + 32];
  snprintf(path, sizeof path, "%s/rank-%03d.zc", dir, rank);
  int64_t bytes = -1;
  FILE* f = open_regular(path, &bytes, err, errlen);
  if (!f) return -1;
  const int64_t n = (int64_t)width * height;
  if (bytes != 8 * n) {
    snprintf(err, errlen, "%s: %lld bytes; a %d x %d sub-image is %lld (4 bytes of depth and 4 of RGBA a pixel)",
             path, (long long)bytes, width, height, (long long)(8 * n));
    fclose(f);
    return -1;
  }
  /* the depths as little-endian float32, then the colours */
  int ok = fread(depth, 4, (size_t)n, f) == (size_t)n && fread(rgba, 4, (size_t)n, f) == (size_t)n;
  fclose(f);
  if (!ok) {
    snprintf(err, errlen, "%s: read failed", path);
    return -1;
  }
  const uint32_t probe = 1;
  if (*(const uint8_t*)&probe != 1) /* a big-endian host: the file's floats are little-endian */
    for (int64_t t = 0; t < n; t++) {
      uint32_t b;
      memcpy(&b, depth + t, 4);
      b = (b >> 24) | ((b >> 8) & 0xFF00u) | ((b << 8) & 0xFF0000u) | (b << 24);
      memcpy(depth + t, &b, 4);
    }
  return 0;
}
