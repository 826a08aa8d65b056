/* teapot_data.h: the Utah teapot's 32 bicubic Bezier patches as SPD distributes them (CC0),
 * embedded at build time from tests/data/teapot_patches.txt by embed_teapot.cmake. */
#ifndef SPD_TEAPOT_DATA_H
#define SPD_TEAPOT_DATA_H

struct TeapotPatch {
  const char* part;  /* rim, body, handle, spout, lid, bottom */
  int index[16];     /* 0-based vertex indices, row-major 4 x 4 */
};

extern const int kTeapotPatchCount;
extern const int kTeapotVertexCount;
extern const TeapotPatch kTeapotPatches[];
extern const double kTeapotVertices[][3];

#endif
