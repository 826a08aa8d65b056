/* distribute_test.cpp: §3.1 distribution under mpirun. For each mode and for scenes with fewer
 * triangles than nodes, exactly one large group, one more than a large group, and many: every
 * node gets exactly the triangles distribute_owner gives it, in file order, and the shares add up
 * to the scene. A scene generated in memory (tetra) is handed out the same way. Node 0's failures
 * (no such file, a truncated file, a NaN half-way through the records) must reach every node:
 * all return -1, nobody hangs.
 *
 *   mpirun -np N distribute_test WORKDIR
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "distribute.h"
#include "nx.h"
#include "scene_load.h"
#include "tri_format.h"

static int failures = 0;
#define CHECK(cond, ...)                                     \
  do {                                                       \
    if (!(cond)) {                                           \
      if (failures < 20) {                                   \
        fprintf(stderr, "FAIL node %ld: ", mynode());        \
        fprintf(stderr, __VA_ARGS__);                        \
        fprintf(stderr, "\n");                               \
      }                                                      \
      failures++;                                            \
    }                                                        \
  } while (0)

static void make_scene(Scene* s, int64_t count) {
  scene_init(s);
  snprintf(s->name, sizeof s->name, "numbered");
  s->num_triangles = count;
  s->tris = (Triangle*)malloc(sizeof(Triangle) * (size_t)(count > 0 ? count : 1));
  for (int64_t t = 0; t < count; t++) {
    Triangle* tr = &s->tris[t];
    memset(tr, 0, sizeof *tr);
    tr->v[0][0] = (float)t;
    tr->v[1][0] = (float)t + 1;
    tr->v[2][1] = 1;
    tr->rgb[0] = 0.5f;
  }
}

static void check_numbered(int mode, int64_t count, const char* path) {
  const int nodes = (int)numnodes(), me = (int)mynode();
  Scene local;
  DistributeStats st;
  char err[300];
  int rc = distribute_scene(mode, path, 0, &local, &st, err, sizeof err);
  CHECK(rc == 0, "%s of %lld: %s", distribute_mode_name(mode), (long long)count, err);
  if (rc) return;
  int64_t k = 0, wrong = 0;
  for (int64_t t = 0; t < count; t++) {
    if (distribute_owner(mode, t, count, nodes) != me) continue;
    if (k >= local.num_triangles || local.tris[k].v[0][0] != (float)t) wrong++;
    k++;
  }
  CHECK(k == local.num_triangles && wrong == 0, "%s of %lld: %lld triangles, expected %lld, %lld out of place",
        distribute_mode_name(mode), (long long)count, (long long)local.num_triangles, (long long)k, (long long)wrong);
  CHECK(st.total_triangles == count, "total %lld", (long long)st.total_triangles);
  CHECK(strcmp(local.name, "numbered") == 0, "header name '%s'", local.name);
  long sum[1] = {(long)local.num_triangles}, work[1];
  gisum(sum, 1, work);
  CHECK(sum[0] == count, "%s: shares add up to %ld of %lld", distribute_mode_name(mode), sum[0], (long long)count);
  /* group interleaving: small groups of one large group differ by at most one triangle */
  scene_free(&local);
}

static void expect_failure(const char* path, const char* what) {
  Scene local;
  DistributeStats st;
  char err[300] = "";
  int rc = distribute_scene(DIST_GROUP_INTERLEAVE, path, 0, &local, &st, err, sizeof err);
  CHECK(rc != 0, "%s was accepted", what);
  if (mynode() == 0 && rc != 0) printf("expected failure (%s): %s\n", what, err);
}

int main(int argc, char** argv) {
  nx_init(&argc, &argv);
  const int nodes = (int)numnodes(), me = (int)mynode();
  const char* dir = argc > 1 ? argv[1] : ".";
  char path[512], bad[512], trunc[512];
  snprintf(path, sizeof path, "%s/dist_%d.tri", dir, nodes);
  snprintf(bad, sizeof bad, "%s/dist_nan_%d.tri", dir, nodes);
  snprintf(trunc, sizeof trunc, "%s/dist_short_%d.tri", dir, nodes);
  int64_t counts[] = {1, 3, 7, 2000, 2001, 2000L * 3 + 13, 100000};
  for (int64_t count : counts) {
    if (me == 0) {
      Scene s;
      make_scene(&s, count);
      char err[300];
      if (tri_write(path, &s, err, sizeof err) != 0) {
        fprintf(stderr, "tri_write: %s\n", err);
        return 1;
      }
      scene_free(&s);
    }
    gsync();
    for (int mode = 0; mode < 3; mode++) check_numbered(mode, count, path);
  }

  /* a scene generated in memory, handed out from node 0 */
  {
    Scene local, full;
    DistributeStats st;
    char err[300];
    int rc = distribute_scene(DIST_GROUP_INTERLEAVE, "tetra", 4, &local, &st, err, sizeof err);
    CHECK(rc == 0, "tetra: %s", err);
    scene_init(&full);
    CHECK(scene_load("tetra", 4, &full, err, sizeof err) == 0, "tetra here: %s", err);
    if (rc == 0) {
      int64_t k = 0, wrong = 0;
      for (int64_t t = 0; t < full.num_triangles; t++) {
        if (distribute_owner(DIST_GROUP_INTERLEAVE, t, full.num_triangles, nodes) != me) continue;
        if (k >= local.num_triangles || memcmp(&local.tris[k], &full.tris[t], sizeof(Triangle)) != 0) wrong++;
        k++;
      }
      CHECK(k == local.num_triangles && wrong == 0, "tetra share: %lld vs %lld, %lld wrong", (long long)local.num_triangles,
            (long long)k, (long long)wrong);
      CHECK(memcmp(&local.view, &full.view, sizeof full.view) == 0, "tetra view differs");
      scene_free(&local);
    }
    scene_free(&full);
  }

  /* node 0's failures reach everybody */
  if (me == 0) {
    Scene s;
    make_scene(&s, 9000);
    char err[300];
    tri_write(bad, &s, err, sizeof err);
    tri_write(trunc, &s, err, sizeof err);
    scene_free(&s);
    FILE* f = fopen(bad, "r+b");
    float nan_value = __builtin_nanf("");
    fseek(f, TRI_HEADER_SIZE + 48L * 4321, SEEK_SET);
    fwrite(&nan_value, 4, 1, f);
    fclose(f);
    if (truncate(trunc, TRI_HEADER_SIZE + 48L * 5000 + 7) != 0) perror("truncate");
  }
  gsync();
  expect_failure("/nonexistent/scene.tri", "a missing file");
  expect_failure(bad, "a NaN in record 4321");
  expect_failure(trunc, "a truncated file");
  expect_failure("no-such-scene", "an unknown scene name");

  long f[1] = {failures}, work[1];
  gisum(f, 1, work);
  if (me == 0) {
    unlink(path);
    unlink(bad);
    unlink(trunc);
    printf("distribute_test: %d nodes, %ld failures\n", nodes, f[0]);
  }
  return f[0] ? 1 : 0;
}
