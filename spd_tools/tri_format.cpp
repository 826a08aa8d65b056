/* tri_format.cpp: the .tri binary scene file (layout in tri_format.h). Values are encoded
 * byte by byte as little-endian, so the file is the same on any host. */
#include "tri_format.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "safe_output.h"
#include "spd_util.h"

#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
#define TRI_HOST_LITTLE_ENDIAN 1
#else
#define TRI_HOST_LITTLE_ENDIAN 0
#endif
static_assert(sizeof(Triangle) == TRI_RECORD_SIZE, "a record is one Triangle");

static void put_u32(unsigned char* p, uint32_t v) {
  p[0] = (unsigned char)v; p[1] = (unsigned char)(v >> 8);
  p[2] = (unsigned char)(v >> 16); p[3] = (unsigned char)(v >> 24);
}
static uint32_t get_u32(const unsigned char* p) {
  return (uint32_t)p[0] | ((uint32_t)p[1] << 8) | ((uint32_t)p[2] << 16) | ((uint32_t)p[3] << 24);
}
static void put_f32(unsigned char* p, float f) { uint32_t v; memcpy(&v, &f, 4); put_u32(p, v); }
static float get_f32(const unsigned char* p) { uint32_t v = get_u32(p); float f; memcpy(&f, &v, 4); return f; }
static void put_i64(unsigned char* p, int64_t v) {
  put_u32(p, (uint32_t)(uint64_t)v); put_u32(p + 4, (uint32_t)((uint64_t)v >> 32));
}
static int64_t get_i64(const unsigned char* p) {
  return (int64_t)((uint64_t)get_u32(p) | ((uint64_t)get_u32(p + 4) << 32));
}

void tri_encode_header(const Scene* s, unsigned char* b) {
  memset(b, 0, TRI_HEADER_SIZE);
  memcpy(b, TRI_MAGIC, 8);
  put_u32(b + 8, TRI_VERSION);
  put_u32(b + 12, TRI_HEADER_SIZE);
  put_i64(b + 16, s->num_triangles);
  size_t name_len = strnlen(s->name, SCENE_NAME_LEN - 1);
  memcpy(b + 24, s->name, name_len);
  for (int i = 0; i < 3; i++) {
    put_f32(b + 56 + 4 * i, s->view.from[i]);
    put_f32(b + 68 + 4 * i, s->view.at[i]);
    put_f32(b + 80 + 4 * i, s->view.up[i]);
    put_f32(b + 108 + 4 * i, s->background[i]);
  }
  put_f32(b + 92, s->view.angle_deg);
  put_f32(b + 96, s->view.hither);
  put_u32(b + 100, (uint32_t)s->view.xres);
  put_u32(b + 104, (uint32_t)s->view.yres);
  put_u32(b + 120, (uint32_t)s->num_lights);
  for (int l = 0; l < s->num_lights && l < SCENE_MAX_LIGHTS; l++)
    for (int i = 0; i < 3; i++) {
      put_f32(b + 124 + 24 * l + 4 * i, s->lights[l].pos[i]);
      put_f32(b + 124 + 24 * l + 12 + 4 * i, s->lights[l].rgb[i]);
    }
}

/* Decode and validate a header; file_size < 0 skips the size check. */
static int decode_header(const char* path, const unsigned char* b, long long file_size, Scene* s,
                         char* err, size_t errlen) {
  if (memcmp(b, TRI_MAGIC, 8) != 0)
    return spd_fail(err, errlen, "%s: byte 0: not a .tri file (bad magic)", path);
  uint32_t version = get_u32(b + 8);
  if (version != TRI_VERSION)
    return spd_fail(err, errlen, "%s: byte 8: unsupported .tri version %u (expected %d)", path,
                    version, TRI_VERSION);
  uint32_t header_size = get_u32(b + 12);
  if (header_size != TRI_HEADER_SIZE)
    return spd_fail(err, errlen, "%s: byte 12: header size %u, expected %d", path, header_size,
                    TRI_HEADER_SIZE);
  int64_t count = get_i64(b + 16);
  if (count < 0)
    return spd_fail(err, errlen, "%s: byte 16: negative triangle count %lld", path, (long long)count);
  /* A count whose file size would not fit in 64 bits can come from no real file; checking it
   * first keeps the size arithmetic below free of overflow. */
  if (count > (INT64_MAX - TRI_HEADER_SIZE) / TRI_RECORD_SIZE)
    return spd_fail(err, errlen, "%s: byte 16: triangle count %lld is too large for any file%s",
                    path, (long long)count, file_size >= 0 ? " (truncated?)" : "");
  if (file_size >= 0) {
    long long expected = (long long)TRI_HEADER_SIZE + (long long)count * TRI_RECORD_SIZE;
    if (expected != file_size)
      return spd_fail(err, errlen,
                      "%s: byte 16: triangle count %lld needs a file of %lld bytes, but it has %lld%s",
                      path, (long long)count, expected, file_size,
                      expected > file_size ? " (truncated?)" : " (trailing bytes)");
  }
  if (memchr(b + 24, 0, SCENE_NAME_LEN) == NULL)
    return spd_fail(err, errlen, "%s: byte 24: scene name is not NUL-terminated", path);
  int32_t nl = (int32_t)get_u32(b + 120);
  if (nl < 0 || nl > SCENE_MAX_LIGHTS)
    return spd_fail(err, errlen, "%s: byte 120: light count %d out of range 0..%d", path, nl,
                    SCENE_MAX_LIGHTS);
  scene_init(s);
  memcpy(s->name, b + 24, SCENE_NAME_LEN);
  for (int i = 0; i < 3; i++) {
    s->view.from[i] = get_f32(b + 56 + 4 * i);
    s->view.at[i] = get_f32(b + 68 + 4 * i);
    s->view.up[i] = get_f32(b + 80 + 4 * i);
    s->background[i] = get_f32(b + 108 + 4 * i);
  }
  s->view.angle_deg = get_f32(b + 92);
  s->view.hither = get_f32(b + 96);
  s->view.xres = (int32_t)get_u32(b + 100);
  s->view.yres = (int32_t)get_u32(b + 104);
  s->num_lights = nl;
  for (int l = 0; l < nl; l++)
    for (int i = 0; i < 3; i++) {
      s->lights[l].pos[i] = get_f32(b + 124 + 24 * l + 4 * i);
      s->lights[l].rgb[i] = get_f32(b + 124 + 24 * l + 12 + 4 * i);
    }
  const float* fields[] = {s->view.from, s->view.at, s->view.up, s->background};
  for (int k = 0; k < 4; k++)
    for (int i = 0; i < 3; i++)
      if (!isfinite(fields[k][i]))
        return spd_fail(err, errlen, "%s: header: non-finite view or background value", path);
  if (!isfinite(s->view.angle_deg) || !(s->view.angle_deg > 0.0f && s->view.angle_deg < 180.0f))
    return spd_fail(err, errlen, "%s: byte 92: view angle %g outside (0, 180) degrees", path,
                    (double)s->view.angle_deg);
  if (!isfinite(s->view.hither) || s->view.hither < 0.0f)
    return spd_fail(err, errlen, "%s: byte 96: hither %g is negative or not finite", path,
                    (double)s->view.hither);
  if (s->view.xres <= 0 || s->view.yres <= 0 || s->view.xres > 65536 || s->view.yres > 65536)
    return spd_fail(err, errlen, "%s: byte 100: resolution %d x %d out of range 1..65536", path,
                    s->view.xres, s->view.yres);
  for (int l = 0; l < nl; l++)
    for (int i = 0; i < 3; i++)
      if (!isfinite(s->lights[l].pos[i]) || !isfinite(s->lights[l].rgb[i]))
        return spd_fail(err, errlen, "%s: byte %d: light %d is not finite", path, 124 + 24 * l, l);
  s->num_triangles = count;
  return 0;
}

struct TriReader {
  FILE* f;
  char path[512];
  int64_t total;
  int64_t next; /* index of the next record */
  unsigned char buf[TRI_RECORD_SIZE * 2000];
};

TriReader* tri_open(const char* path, Scene* header_out, char* err, size_t errlen) {
  FILE* f = spd_open_regular(path, err, errlen); /* never blocks on a FIFO */
  if (!f) return NULL;
  unsigned char b[TRI_HEADER_SIZE];
  long long size = -1;
  if (fseeko(f, 0, SEEK_END) == 0) size = (long long)ftello(f);
  rewind(f);
  size_t got = fread(b, 1, TRI_HEADER_SIZE, f);
  if (got < 8 || memcmp(b, TRI_MAGIC, 8) != 0) {
    fclose(f);
    spd_fail(err, errlen, "%s: byte 0: not a .tri file (bad magic)", path);
    return NULL;
  }
  if (got != TRI_HEADER_SIZE) {
    fclose(f);
    spd_fail(err, errlen, "%s: byte %zu: truncated header (%d bytes needed)", path, got,
             TRI_HEADER_SIZE);
    return NULL;
  }
  if (decode_header(path, b, size, header_out, err, errlen) != 0) {
    fclose(f);
    return NULL;
  }
  TriReader* r = (TriReader*)calloc(1, sizeof *r);
  if (!r) {
    fclose(f);
    spd_fail(err, errlen, "%s: out of memory", path);
    return NULL;
  }
  r->f = f;
  snprintf(r->path, sizeof r->path, "%s", path);
  r->total = header_out->num_triangles;
  return r;
}

long tri_read_records(TriReader* r, Triangle* dst, long max_count, char* err, size_t errlen) {
  long done = 0;
  const long chunk_max = (long)(sizeof r->buf / TRI_RECORD_SIZE);
  while (done < max_count && r->next < r->total) {
    long want = max_count - done;
    if (want > chunk_max) want = chunk_max;
    if (want > r->total - r->next) want = (long)(r->total - r->next);
    /* On a little-endian host the records are the structs' bytes: read them in place. */
    unsigned char* raw = TRI_HOST_LITTLE_ENDIAN ? (unsigned char*)(dst + done) : r->buf;
    size_t got = fread(raw, TRI_RECORD_SIZE, (size_t)want, r->f);
    if ((long)got != want)
      return spd_fail(err, errlen, "%s: byte %lld: file ends inside record %lld (truncated)",
                      r->path, (long long)TRI_HEADER_SIZE + (r->next + (long long)got) * 48,
                      (long long)(r->next + (long long)got));
    for (long k = 0; k < want; k++) {
      float* out = &dst[done + k].v[0][0];
      if (!TRI_HOST_LITTLE_ENDIAN) {
        const unsigned char* p = r->buf + k * TRI_RECORD_SIZE;
        for (int i = 0; i < 12; i++) out[i] = get_f32(p + 4 * i);
      }
      for (int i = 0; i < 12; i++)
        if (!isfinite(out[i]))
          return spd_fail(err, errlen, "%s: byte %lld: record %lld has %s %s", r->path,
                          (long long)TRI_HEADER_SIZE + (r->next + k) * 48 + 4 * i,
                          (long long)(r->next + k), isnan(out[i]) ? "a NaN" : "an infinite",
                          i < 9 ? "coordinate" : "colour");
    }
    r->next += want;
    done += want;
  }
  return done;
}

void tri_close(TriReader* r) {
  if (!r) return;
  fclose(r->f);
  free(r);
}

int tri_read(const char* path, Scene* out, char* err, size_t errlen) {
  Scene s;
  TriReader* r = tri_open(path, &s, err, errlen);
  if (!r) return -1;
  s.tris = (Triangle*)malloc((size_t)(s.num_triangles > 0 ? s.num_triangles : 1) * sizeof(Triangle));
  if (!s.tris) {
    tri_close(r);
    return spd_fail(err, errlen, "%s: out of memory for %lld triangles", path,
                    (long long)s.num_triangles);
  }
  int64_t done = 0;
  while (done < s.num_triangles) {
    long n = tri_read_records(r, s.tris + done, 1 << 20, err, errlen);
    if (n <= 0) {
      tri_close(r);
      scene_free(&s);
      return n < 0 ? -1 : spd_fail(err, errlen, "%s: unexpected end of records", path);
    }
    done += n;
  }
  tri_close(r);
  scene_free(out);
  *out = s;
  return 0;
}

int tri_write(const char* path, const Scene* s, char* err, size_t errlen) {
  SafeOutput out;
  if (safe_output_open(&out, path, "wb", err, errlen) != 0) return -1;
  FILE* f = out.f;
  unsigned char b[TRI_HEADER_SIZE];
  tri_encode_header(s, b);
  int ok = fwrite(b, 1, TRI_HEADER_SIZE, f) == TRI_HEADER_SIZE;
  unsigned char* buf = (unsigned char*)malloc(TRI_RECORD_SIZE * 4096);
  if (!buf) ok = 0;
  for (int64_t t = 0; ok && t < s->num_triangles; t += 4096) {
    int64_t n = s->num_triangles - t < 4096 ? s->num_triangles - t : 4096;
    for (int64_t k = 0; k < n; k++) {
      const float* in = &s->tris[t + k].v[0][0];
      for (int i = 0; i < 12; i++) put_f32(buf + k * TRI_RECORD_SIZE + 4 * i, in[i]);
    }
    ok = fwrite(buf, TRI_RECORD_SIZE, (size_t)n, f) == (size_t)n;
  }
  free(buf);
  return safe_output_close(&out, ok, err, errlen);
}
