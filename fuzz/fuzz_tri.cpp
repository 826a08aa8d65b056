/* fuzz_tri.cpp: libFuzzer harness for the .tri reader. The input is written to a file (the
 * readers take a path) and read whole (tri_read) and streamed (tri_open + tri_read_records in
 * chunks of 7 records); both must agree: the same verdict and, on success, the same triangles. */
#include <stddef.h>
#include <stdint.h>
#include <unistd.h>

#include "fuzz_check.h"
#include "tri_format.h"

static const char* scratch_path(void) {
  static char path[256];
  if (!path[0]) {
    const char* dir = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
    snprintf(path, sizeof path, "%s/fuzz_tri.%ld.tri", dir, (long)getpid());
  }
  return path;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const char* path = scratch_path();
  FILE* f = fopen(path, "wb");
  FUZZ_REQUIRE(f != NULL, "cannot write %s", path);
  FUZZ_REQUIRE(fwrite(data, 1, size, f) == size && fclose(f) == 0, "cannot write %s", path);

  char err[512] = "";
  Scene whole;
  scene_init(&whole);
  int rc_whole = tri_read(path, &whole, err, sizeof err);
  if (rc_whole == 0) fuzz_check_scene(&whole);
  else fuzz_check_error(err, path);

  char serr[512] = "";
  Scene header;
  scene_init(&header);
  TriReader* r = tri_open(path, &header, serr, sizeof serr);
  int rc_stream = 0;
  if (!r) {
    rc_stream = -1;
  } else {
    FUZZ_REQUIRE(header.tris == NULL && header.num_triangles >= 0, "header with triangles");
    Triangle chunk[7];
    int64_t seen = 0;
    for (;;) {
      long n = tri_read_records(r, chunk, 7, serr, sizeof serr);
      if (n < 0) {
        rc_stream = -1;
        break;
      }
      if (n == 0) break;
      FUZZ_REQUIRE(n <= 7 && seen + n <= header.num_triangles, "read %ld past the count", n);
      if (rc_whole == 0)
        FUZZ_REQUIRE(memcmp(chunk, whole.tris + seen, (size_t)n * sizeof(Triangle)) == 0,
                     "streamed records %lld.. differ from tri_read's", (long long)seen);
      seen += n;
    }
    if (rc_stream == 0)
      FUZZ_REQUIRE(seen == header.num_triangles, "stream ended at %lld of %lld", (long long)seen,
                   (long long)header.num_triangles);
    tri_close(r);
  }
  if (rc_stream != 0) fuzz_check_error(serr, path);
  FUZZ_REQUIRE(rc_whole == rc_stream, "tri_read says %d, the stream says %d (%s | %s)", rc_whole,
               rc_stream, err, serr);
  if (rc_whole == 0) {
    FUZZ_REQUIRE(header.num_triangles == whole.num_triangles, "counts differ");
    FUZZ_REQUIRE(memcmp(&header.view, &whole.view, sizeof header.view) == 0, "views differ");
  } else {
    FUZZ_REQUIRE(strcmp(err, serr) == 0, "messages differ: '%s' vs '%s'", err, serr);
  }
  scene_free(&whole);
  scene_free(&header);
  unlink(path);
  return 0;
}
