/* A .tri file that shrinks while node 0 streams it (§3.1's reader, tri_read_records): the short
 * read is reported with the byte offset and record where the data ends, never as zeros or a
 * silent short scene. Usage: test_tri_shrink TMP_DIR */
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "spd_check.h"
#include "spd_generators.h"
#include "tri_format.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    fprintf(stderr, "usage: %s TMP_DIR\n", argv[0]);
    return 2;
  }
  char path[1024], err[512] = "";
  snprintf(path, sizeof path, "%s/shrink.tri", argv[1]);
  Scene s, h;
  scene_init(&s);
  scene_init(&h);
  CHECK(spd_generate("tetra", 5, NULL, &s, err, sizeof err) == 0, "%s", err);
  CHECK(tri_write(path, &s, err, sizeof err) == 0, "%s", err);
  TriReader* r = tri_open(path, &h, err, sizeof err);
  CHECK(r != NULL && h.num_triangles == 1024, "open: %s", err);
  if (r) {
    static Triangle got[1024];
    CHECK(tri_read_records(r, got, 3, err, sizeof err) == 3, "first 3 records: %s", err);
    /* the file loses its tail after the header was checked: records up to 499 remain whole
     * (beyond what stdio has buffered), record 500 is cut after 10 bytes */
    CHECK(truncate(path, TRI_HEADER_SIZE + 500 * TRI_RECORD_SIZE + 10) == 0, "truncate");
    err[0] = 0;
    long n = tri_read_records(r, got + 3, 1021, err, sizeof err);
    CHECK(n == -1, "read past the new end returned %ld", n);
    char want[1100];
    snprintf(want, sizeof want, "%s: byte %d: file ends inside record 500 (truncated)", path,
             TRI_HEADER_SIZE + 500 * TRI_RECORD_SIZE);
    CHECK(strcmp(err, want) == 0, "message '%s', expected '%s'", err, want);
    CHECK(memcmp(got, s.tris, 3 * sizeof(Triangle)) == 0, "the records read before are intact");
    tri_close(r);
  }
  /* and a whole read of the shrunk file is refused at the header */
  Scene t;
  scene_init(&t);
  CHECK(tri_read(path, &t, err, sizeof err) == -1 && strstr(err, "byte 16: triangle count 1024") &&
            strstr(err, "(truncated?)"),
        "tri_read of the shrunk file: %s", err);
  scene_free(&t);
  scene_free(&s);
  remove(path);
  return check_report("hardening.tri_shrink");
}
