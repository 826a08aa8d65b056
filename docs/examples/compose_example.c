/* compose_example.c: another renderer's images composed with delta-sortlast's compositor.
 *
 * Every rank "renders" into buffers it owns: a depth and an RGBA colour per pixel, depth 1.0
 * where it drew nothing. Here rank r draws a disc of its own colour at its own depth, the discs
 * overlapping; delta_compositor_compose merges the ranks' images (the nearer pixel wins) and
 * brings the picture to rank 0, which checks it against the answer it can work out alone. Three
 * frames, the discs moving and shrinking, through one compositor: nothing of a frame may be left
 * in the next.
 *
 *   cmake -S docs/examples -B ex -DCMAKE_PREFIX_PATH=<install prefix> && cmake --build ex
 *   mpirun -np 4 ex/compose_example dpfl [full|runs]
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "delta_compose.h"
#include "nx.h"

#define WIDTH 96
#define HEIGHT 64

#define FRAMES 3

/* rank r's disc in frame f: centre, radius, depth, colour */
static int covers(int r, int ranks, int f, int x, int y) {
  const int cx = WIDTH * (r + 1) / (ranks + 1) + 5 * f, cy = HEIGHT / 2 - 3 * f, radius = HEIGHT / 3 - 4 * f;
  return (x - cx) * (x - cx) + (y - cy) * (y - cy) <= radius * radius;
}
/* distinct depths, not in rank order: odd ranks in front of even ones */
static float depth_of(int r, int ranks) { return 0.2f + 0.6f * (float)(r % 2 ? r : ranks + r) / (float)(2 * ranks); }

static void draw(int r, int ranks, int f, float* depth, unsigned char* rgba) {
  for (int y = 0; y < HEIGHT; y++)
    for (int x = 0; x < WIDTH; x++) {
      const int t = y * WIDTH + x;
      const int in = covers(r, ranks, f, x, y);
      depth[t] = in ? depth_of(r, ranks) : 1.0f;
      rgba[4 * t + 0] = in ? (unsigned char)(40 + 50 * r) : 0;
      rgba[4 * t + 1] = in ? (unsigned char)(200 - 30 * r) : 0;
      rgba[4 * t + 2] = in ? 90 : 0;
      rgba[4 * t + 3] = in ? 255 : 0;
    }
}

int main(int argc, char** argv) {
  nx_init(&argc, &argv); /* or MPI_Init: the library starts MPI itself otherwise */
  const int me = (int)mynode(), ranks = (int)numnodes();
  const char* scheme = argc > 1 ? argv[1] : "dpfl";
  const unsigned char background[3] = {10, 20, 30};
  char err[256];
  DeltaCompositor* c = delta_compositor_create(WIDTH, HEIGHT, scheme, 0, 0, err, sizeof err);
  if (!c) {
    if (me == 0) fprintf(stderr, "compose_example: %s\n", err);
    return 2; /* every rank refuses alike */
  }
  if (argc > 2 && delta_compositor_set_collect(c, argv[2], err, sizeof err) != 0) { /* "runs" or "full" */
    if (me == 0) fprintf(stderr, "compose_example: %s\n", err);
    delta_compositor_destroy(c);
    return 2;
  }
  float* depth = (float*)malloc(sizeof(float) * WIDTH * HEIGHT);
  unsigned char* rgba = (unsigned char*)malloc(4 * WIDTH * HEIGHT);
  unsigned char* picture = (unsigned char*)malloc(3 * WIDTH * HEIGHT);
  int wrong = 0;
  for (int f = 0; f < FRAMES; f++) {
    draw(me, ranks, f, depth, rgba);
    DeltaComposeTimes times;
    if (delta_compositor_compose(c, depth, rgba, background, picture, &times, err, sizeof err) != 0) {
      fprintf(stderr, "compose_example: %s\n", err);
      return 1;
    }
    if (me != 0) continue;
    /* the answer: per pixel the nearest disc, the background where none */
    int wrong_here = 0;
    for (int y = 0; y < HEIGHT; y++)
      for (int x = 0; x < WIDTH; x++) {
        const int t = y * WIDTH + x;
        int best = -1;
        for (int r = 0; r < ranks; r++)
          if (covers(r, ranks, f, x, y) && (best < 0 || depth_of(r, ranks) < depth_of(best, ranks))) best = r;
        unsigned char want[3] = {background[0], background[1], background[2]};
        if (best >= 0) {
          want[0] = (unsigned char)(40 + 50 * best);
          want[1] = (unsigned char)(200 - 30 * best);
          want[2] = 90;
        }
        wrong_here += memcmp(picture + 3 * t, want, 3) != 0;
      }
    wrong += wrong_here;
    printf("compose_example: %d ranks, scheme %s, %d x %d, frame %d: %s (%d pixels wrong); %.3f ms\n", ranks,
           scheme, WIDTH, HEIGHT, f + 1, wrong_here ? "WRONG" : "the picture is right", wrong_here,
           times.total_s * 1e3);
  }
  delta_compositor_destroy(c);
  free(depth);
  free(rgba);
  free(picture);
  return wrong ? 1 : 0;
}
