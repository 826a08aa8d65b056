/* subimage_file.h: a node's sub-image as a file (--dump-subimages), the raw layout IceT's tools
 * read too: DIR/rank-NNN.zc, float32 window depth (1.0 where empty) then RGBA8, both top row
 * first, little-endian. */
#ifndef DELTA_SUBIMAGE_FILE_H
#define DELTA_SUBIMAGE_FILE_H

#include <stddef.h>
#include <stdint.h>

#include "render.h"

/* Writes z as DIR/rank-NNN.zc via a temporary renamed into place. 0, or -1 with a message. */
int subimage_write(const char* dir, int rank, const ZBuffer* z, char* err, size_t errlen);

/* What the files do not say, in DIR/subimages.txt beside them (written by node 0 of a run that
 * dumps): "delta-subimages 1", then "width W", "height H", "background R G B" (the picture's
 * bytes where no rank drew) and "ranks N", one a line. */
struct SubimageMeta {
  int width, height;
  int background[3];
  int ranks;
};
int subimage_meta_write(const char* dir, const SubimageMeta* meta, char* err, size_t errlen);
/* 1 when DIR/subimages.txt was read into meta, 0 when there is none, -1 with a message when it
 * is there but broken. */
int subimage_meta_read(const char* dir, SubimageMeta* meta, char* err, size_t errlen);

/* How many rank files DIR holds: rank-000.zc, rank-001.zc, ... without a gap, and no other
 * rank-*.zc. 0, or -1 with a message (no such folder, a gap, a name out of the pattern). */
int subimage_count(const char* dir, int* count, char* err, size_t errlen);

/* The size in bytes of DIR/rank-NNN.zc, checked to be a regular file; -1 with a message. */
int64_t subimage_file_bytes(const char* dir, int rank, char* err, size_t errlen);

/* Reads DIR/rank-NNN.zc of width x height pixels into depth (width * height floats) and rgba
 * (4 bytes a pixel). The file must be a regular file of exactly 8 * width * height bytes (it is
 * never opened otherwise, so a FIFO or a device cannot block the read). 0, or -1 with a message. */
int subimage_read(const char* dir, int rank, int width, int height, float* depth, uint8_t* rgba, char* err,
                  size_t errlen);

#endif
