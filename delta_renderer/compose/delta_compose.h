/* delta_compose.h: the composition schemes as a library for any renderer's images, callable from
 * C and C++ (docs/COMPOSITION.md, "Composing another renderer's images").
 *
 * Every rank of an MPI job (or of a simulated Delta) holds a full-screen sub-image: a depth per
 * pixel (window depth in [0, 1], 1.0 where the rank drew nothing) and an RGBA colour, both top row
 * first. delta_compositor_compose merges them with one of the schemes of compose.h -- the nearer
 * pixel wins, ties go to the smaller colour, so any scheme and any number of ranks give the same
 * bits -- and brings the picture to rank 0. MPI is started on first use if the caller has not
 * started it (the NX layer, nx.h, is the library's only dependency).
 *
 *   char err[256];
 *   DeltaCompositor* c = delta_compositor_create(width, height, "dpfl", 0, 0, err, sizeof err);
 *   ... render into depth[] and rgba[] ...
 *   if (delta_compositor_compose(c, depth, rgba, background, picture, NULL, err, sizeof err) != 0)
 *     fprintf(stderr, "%s\n", err);      -- every rank returns -1 alike
 *   delta_compositor_destroy(c);
 */
#ifndef DELTA_COMPOSE_LIBRARY_H
#define DELTA_COMPOSE_LIBRARY_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct DeltaCompositor DeltaCompositor;

/* Seconds of one composition, each the maximum over ranks: the images checked and turned into
 * pixel keys plus the scheme's own pre-processing (bounding boxes, active-pixel queues); the
 * composition proper; the collect of the picture to rank 0; and the whole call (total_s, what a
 * compositor such as IceT reports: not the sum of the three, as each part's slowest rank may be
 * another). The collect ends with the ranks' agreement on bad images. Direct send overlaps the
 * first two: its prepare is 0, its collect that agreement alone. */
typedef struct DeltaComposeTimes {
  double prepare_s, compose_s, collect_s, total_s;
} DeltaComposeTimes;

/* Local: every rank calls it with the same arguments, and every rank refuses the same ones.
 * scheme is a name of compose.h ("bs", "pp", "ppb", "dpf", "dpfl", "dpfs", "dpfsl"); rows and
 * cols the logical mesh (rows * cols = the ranks), or 0, 0 for the most square one. Returns the
 * compositor, or NULL with a message in err. */
DeltaCompositor* delta_compositor_create(int width, int height, const char* scheme, int rows, int cols,
                                         char* err, size_t errlen);

/* Collective: every rank calls it once per picture. depth holds width * height floats, rgba
 * 4 * width * height bytes; the caller keeps both. On rank 0, picture (3 * width * height bytes,
 * top row first, RGB) gets the composed image, background where no rank drew; other ranks may
 * pass NULL. times may be NULL. Returns 0, or -1 on every rank when any rank's image is bad (a
 * depth that is NaN or outside [0, 1]): that rank's err names the pixel, the others' say which
 * rank failed. The ranks agree on that at the end of the call, a bad image having taken part as
 * nothing drawn, so the picture then holds the others' composite, which is not the answer. */
int delta_compositor_compose(DeltaCompositor* c, const float* depth, const unsigned char* rgba,
                             const unsigned char background[3], unsigned char* picture,
                             DeltaComposeTimes* times, char* err, size_t errlen);

/* Local, every rank alike: how the picture travels to rank 0. "full" (the default): every
 * pixel's colour, the gather of the paper's §5; "runs": the runs of the drawn pixels and their
 * colours, rank 0 starting from the background, which pays where bytes are dear (a network)
 * and not over shared memory (docs/COMPOSITION.md). The same picture either way. 0, or -1 with
 * a message. */
int delta_compositor_set_collect(DeltaCompositor* c, const char* collect, char* err, size_t errlen);

/* The ranks and the mesh the compositor composes on. */
int delta_compositor_ranks(const DeltaCompositor* c, int* rows, int* cols);

void delta_compositor_destroy(DeltaCompositor* c);

#ifdef __cplusplus
}
#endif

#endif
