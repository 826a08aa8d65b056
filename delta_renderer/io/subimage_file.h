/* subimage_file.h: a node's sub-image as a file (--dump-subimages), the raw layout IceT's tools
 * read too: DIR/rank-NNN.zc, float32 window depth (1.0 where empty) then RGBA8, both top row
 * first, little-endian. */
#ifndef DELTA_SUBIMAGE_FILE_H
#define DELTA_SUBIMAGE_FILE_H

#include <stddef.h>

#include "render.h"

/* Writes z as DIR/rank-NNN.zc via a temporary renamed into place. 0, or -1 with a message. */
int subimage_write(const char* dir, int rank, const ZBuffer* z, char* err, size_t errlen);

#endif
