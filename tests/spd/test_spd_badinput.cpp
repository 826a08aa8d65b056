/* Bad input: every corrupt .tri, NFF syntax error, unknown scene or size factor gets an error
 * naming the file and the byte offset or line and the problem, and a failed write leaves no
 * file behind. Usage: test_spd_badinput TMP_DIR */
#include <dirent.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "nff.h"
#include "scene_load.h"
#include "spd_check.h"
#include "spd_generators.h"
#include "tri_format.h"

static char g_dir[512];
static unsigned char* g_good;  /* a valid .tri image */
static long g_good_len;

static void write_bytes(const char* path, const void* data, long len) {
  FILE* f = fopen(path, "wb");
  if (!f) return;
  fwrite(data, 1, (size_t)len, f);
  fclose(f);
}

static void write_text(const char* path, const char* text) { write_bytes(path, text, (long)strlen(text)); }

/* tri_read and the streaming reader must both fail, with every needle in the message. */
static void expect_tri_error(const char* label, const unsigned char* data, long len,
                             const char* needle1, const char* needle2) {
  char path[1024], err[512] = "";
  snprintf(path, sizeof path, "%s/bad_%s.tri", g_dir, label);
  write_bytes(path, data, len);
  Scene s;
  scene_init(&s);
  int rc = tri_read(path, &s, err, sizeof err);
  CHECK(rc == -1, "%s: tri_read accepted a bad file", label);
  CHECK(strstr(err, path) != NULL, "%s: message does not name the file: %s", label, err);
  CHECK(strstr(err, needle1) != NULL, "%s: message lacks '%s': %s", label, needle1, err);
  if (needle2) CHECK(strstr(err, needle2) != NULL, "%s: message lacks '%s': %s", label, needle2, err);
  scene_free(&s);
  remove(path);
}

static void expect_nff_error(const char* label, const char* text, const char* where,
                             const char* problem) {
  char path[1024], err[512] = "", needle[1100];
  snprintf(path, sizeof path, "%s/bad_%s.nff", g_dir, label);
  write_text(path, text);
  Scene s;
  scene_init(&s);
  int rc = nff_read(path, &s, NULL, err, sizeof err);
  CHECK(rc == -1, "%s: nff_read accepted a bad file", label);
  snprintf(needle, sizeof needle, "%s:%s", path, where);
  CHECK(strstr(err, needle) != NULL, "%s: message lacks '%s': %s", label, needle, err);
  CHECK(strstr(err, problem) != NULL, "%s: message lacks '%s': %s", label, problem, err);
  CHECK(s.num_triangles == 0 && s.tris == NULL, "%s: output scene touched", label);
  scene_free(&s);
  remove(path);
}

static void put_u32(unsigned char* p, uint32_t v) {
  for (int i = 0; i < 4; i++) p[i] = (unsigned char)(v >> (8 * i));
}

static int temporaries_left(void) {
  DIR* d = opendir(g_dir);
  int n = 0;
  if (!d) return 0;
  for (struct dirent* e; (e = readdir(d)) != NULL;)
    if (strstr(e->d_name, ".tmp.") || strncmp(e->d_name, ".tmp-", 5) == 0) n++; /* safe_output.h's, and the old */
  closedir(d);
  return n;
}

int main(int argc, char** argv) {
  if (argc != 2) {
    fprintf(stderr, "usage: %s TMP_DIR\n", argv[0]);
    return 2;
  }
  snprintf(g_dir, sizeof g_dir, "%s", argv[1]);
  char err[512], path[1024];

  /* a good file to corrupt: tetra at SF 2, 16 triangles */
  Scene s;
  scene_init(&s);
  CHECK(spd_generate("tetra", 2, NULL, &s, err, sizeof err) == 0, "%s", err);
  snprintf(path, sizeof path, "%s/good.tri", g_dir);
  CHECK(tri_write(path, &s, err, sizeof err) == 0, "%s", err);
  FILE* f = fopen(path, "rb");
  g_good_len = TRI_HEADER_SIZE + 16 * TRI_RECORD_SIZE;
  g_good = (unsigned char*)malloc((size_t)g_good_len + 64);
  CHECK(f && fread(g_good, 1, (size_t)g_good_len + 1, f) == (size_t)g_good_len, "good file size");
  if (f) fclose(f);
  unsigned char* b = (unsigned char*)malloc((size_t)g_good_len + 64);

  /* .tri */
  expect_tri_error("empty", g_good, 0, "byte 0", "magic");
  memcpy(b, g_good, (size_t)g_good_len);
  b[0] = 'X';
  expect_tri_error("magic", b, g_good_len, "byte 0", "magic");
  memcpy(b, g_good, (size_t)g_good_len);
  put_u32(b + 8, 2);
  expect_tri_error("version", b, g_good_len, "byte 8", "version 2");
  expect_tri_error("short_header", g_good, 100, "byte 100", "truncated header");
  expect_tri_error("truncated", g_good, g_good_len - 10, "byte 16", "truncated");
  memcpy(b, g_good, (size_t)g_good_len);
  memset(b + g_good_len, 0, 48);
  expect_tri_error("trailing", b, g_good_len + 48, "byte 16", "trailing");
  memcpy(b, g_good, (size_t)g_good_len);
  put_u32(b + 16, 17);
  expect_tri_error("count_high", b, g_good_len, "count 17", "truncated");
  memcpy(b, g_good, (size_t)g_good_len);
  put_u32(b + 16, 0xFFFFFFFFu);
  put_u32(b + 20, 0x7FFFFFFFu);
  expect_tri_error("count_huge", b, g_good_len, "byte 16", "count");
  memcpy(b, g_good, (size_t)g_good_len);
  put_u32(b + 20, 0x80000000u);
  expect_tri_error("count_negative", b, g_good_len, "byte 16", "negative");
  memcpy(b, g_good, (size_t)g_good_len);
  put_u32(b + 120, 9);
  expect_tri_error("lights", b, g_good_len, "byte 120", "light count 9");
  memcpy(b, g_good, (size_t)g_good_len);
  memset(b + 24, 'a', SCENE_NAME_LEN);
  expect_tri_error("name", b, g_good_len, "byte 24", "NUL");
  memcpy(b, g_good, (size_t)g_good_len);
  put_u32(b + TRI_HEADER_SIZE + 5 * 48 + 4 * 4, 0x7FC00000u); /* NaN: record 5, y of vertex 1 */
  expect_tri_error("nan", b, g_good_len, "record 5", "NaN coordinate");
  memcpy(b, g_good, (size_t)g_good_len);
  put_u32(b + TRI_HEADER_SIZE + 15 * 48 + 8 * 4, 0xFF800000u); /* -Inf: record 15, z of vertex 2 */
  expect_tri_error("inf", b, g_good_len, "record 15", "infinite coordinate");
  memcpy(b, g_good, (size_t)g_good_len);
  put_u32(b + TRI_HEADER_SIZE + 3 * 48 + 10 * 4, 0x7F800000u);
  expect_tri_error("inf_colour", b, g_good_len, "record 3", "colour");
  memcpy(b, g_good, (size_t)g_good_len);
  put_u32(b + 92, 0);
  expect_tri_error("angle", b, g_good_len, "byte 92", "angle");
  {
    Scene h;
    CHECK(tri_open("/nonexistent/x.tri", &h, err, sizeof err) == NULL &&
              strstr(err, "/nonexistent/x.tri: cannot open") != NULL,
          "missing file: %s", err);
  }

  /* NFF: line numbers and the problem */
  const char* head = "b 0 0 0\nv\nfrom 0 0 5\nat 0 0 0\nup 0 1 0\nangle 45\nhither 1\nresolution 64 64\n";
  char text[4096];
  snprintf(text, sizeof text, "%s# fine so far\nq 1 2 3\n", head);
  expect_nff_error("entity", text, "10:", "unknown NFF entity 'q'");
  snprintf(text, sizeof text, "%sf 1 0 0 1 0 1 0 0\np 3\n0 0 0\n1 x 0\n0 1 0\n", head);
  expect_nff_error("number", text, "12:", "expected a number, got 'x'");
  snprintf(text, sizeof text, "%sp 3\n0 0 0\n1 0 0\n", head);
  expect_nff_error("eof", text, "11:", "file ends inside 'p'");
  snprintf(text, sizeof text, "%sp 2\n0 0 0\n1 0 0\n", head);
  expect_nff_error("count", text, "9:", "vertex count 2");
  snprintf(text, sizeof text, "%spp 3\n0 0 0 0 0 1\n1 0 nan 0 0 1\n0 1 0 0 0 1\n", head);
  expect_nff_error("nan", text, "11:", "not finite");
  snprintf(text, sizeof text, "%ss 0 0 0 inf\n", head);
  expect_nff_error("inf", text, "9:", "not finite");
  snprintf(text, sizeof text, "v\nfrom 0 0 5\nup 0 1 0\n");
  expect_nff_error("view", text, "3:", "expected 'at', got 'up'");
  snprintf(text, sizeof text, "%s", head);
  for (int i = 0; i < 9; i++) strcat(text, "l 1 2 3\n");
  expect_nff_error("lights", text, "17:", "more than 8 lights");
  snprintf(text, sizeof text, "v\nfrom 0 0 5\nat 0 0 0\nup 0 1 0\nangle 190\n");
  expect_nff_error("angle", text, "5:", "angle 190");
  snprintf(text, sizeof text, "%sc 0 0 0 1 0 0 0 1\n", head);
  expect_nff_error("cone", text, "9:", "base = apex");
  {
    char nul[16] = "b 0 0 0\n";
    nul[3] = 0;
    snprintf(path, sizeof path, "%s/bad_nul.nff", g_dir);
    write_bytes(path, nul, 8);
    Scene t;
    scene_init(&t);
    CHECK(nff_read(path, &t, NULL, err, sizeof err) == -1 && strstr(err, "byte 3") != NULL,
          "NUL byte: %s", err);
    remove(path);
  }
  /* and a good one with comments, a light colour and a polygon split into triangles */
  snprintf(text, sizeof text,
           "%s# comment\nl 1 2 3 0.5 0.5 0.5 # trailing comment\nf 1 0 0 0.5 0 1 0 0#glued\n"
           "p 4\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n",
           head);
  snprintf(path, sizeof path, "%s/good.nff", g_dir);
  write_text(path, text);
  {
    Scene t;
    scene_init(&t);
    CHECK(nff_read(path, &t, NULL, err, sizeof err) == 0, "good NFF: %s", err);
    CHECK(t.num_triangles == 2 && t.num_lights == 1 && t.lights[0].rgb[0] == 0.5f &&
              t.tris[0].rgb[0] == 0.5f && t.tris[0].rgb[1] == 0.0f && t.view.xres == 64,
          "good NFF content");
    CHECK(strcmp(t.name, "good") == 0, "name from the file: '%s'", t.name);
    scene_free(&t);
    remove(path);
  }

  /* generators and scene_load */
  Scene g;
  scene_init(&g);
  CHECK(spd_generate("cube", 0, NULL, &g, err, sizeof err) == -1 && strstr(err, "unknown scene 'cube'"),
        "unknown scene: %s", err);
  CHECK(spd_generate("tetra", 13, NULL, &g, err, sizeof err) == -1 &&
            strstr(err, "size factor 13 out of range 1..12"),
        "size factor: %s", err);
  CHECK(spd_generate("teapot", -3, NULL, &g, err, sizeof err) == -1 && strstr(err, "out of range"),
        "negative size factor: %s", err);
  SpdOptions o;
  spd_options_default(&o);
  o.sphere_resolution = 65;
  CHECK(spd_generate("lattice", 2, &o, &g, err, sizeof err) == -1 && strstr(err, "sphere resolution 65"),
        "resolution: %s", err);
  CHECK(scene_load("scene.obj", 0, &g, err, sizeof err) == -1 && strstr(err, "scene.obj"),
        "scene_load of an unknown kind: %s", err);
  CHECK(scene_load("tetra", 2, &g, err, sizeof err) == 0 && g.num_triangles == 16, "scene_load tetra");
  scene_free(&g);

  /* no half-written output */
  snprintf(path, sizeof path, "%s/no_such_dir/out.tri", g_dir);
  CHECK(tri_write(path, &s, err, sizeof err) == -1 && strstr(err, "cannot create"), "tri_write: %s", err);
  snprintf(path, sizeof path, "%s/never.nff", g_dir);
  CHECK(spd_write_nff(path, "cube", 1, NULL, 1, err, sizeof err) == -1, "bad scene NFF");
  FILE* never = fopen(path, "rb");
  CHECK(never == NULL, "a failed NFF write left %s", path);
  if (never) fclose(never);
  CHECK(temporaries_left() == 0, "temporary files left in %s", g_dir);
  snprintf(path, sizeof path, "%s/good.tri", g_dir);
  remove(path);
  scene_free(&s);
  free(g_good);
  free(b);
  return check_report("spd.badinput");
}
