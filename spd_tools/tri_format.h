/* tri_format.h: the .tri binary scene file (DESIGN.md, Data): a header, then exactly 48 bytes
 * per triangle, the paper's record size (§5 Table 2). All fields little-endian.
 *
 * Byte layout (offsets in bytes; f32 = IEEE 754 binary32, i32/u32/i64 two's complement):
 *     0  8  magic "DELTATRI"
 *     8  4  u32 version = 1
 *    12  4  u32 header size in bytes = 316 (offset of the first record)
 *    16  8  i64 triangle count T
 *    24 32  scene name, NUL-padded (at least one NUL)
 *    56 12  f32[3] view from
 *    68 12  f32[3] view at
 *    80 12  f32[3] view up
 *    92  4  f32 angle (full field of view, degrees)
 *    96  4  f32 hither
 *   100  4  i32 xres
 *   104  4  i32 yres
 *   108 12  f32[3] background rgb
 *   120  4  i32 light count L, 0..8
 *   124 192 8 light slots of f32[3] position + f32[3] rgb (24 bytes each; unused slots zero)
 *   316     first record
 *   then T records of 48 bytes: f32 x0 y0 z0 x1 y1 z1 x2 y2 z2 r g b
 * The file size must be exactly header size + 48 T.
 *
 * The streaming reader serves node 0's §3.1 group interleaving: it reads a large group
 * (2,000 triangles) at a time without loading the whole file.
 */
#ifndef SPD_TRI_FORMAT_H
#define SPD_TRI_FORMAT_H

#include <stddef.h>
#include <stdint.h>

#include "scene.h"

#define TRI_MAGIC "DELTATRI"
#define TRI_VERSION 1
#define TRI_HEADER_SIZE 316
#define TRI_RECORD_SIZE 48

/* Read a whole .tri file. 0, or -1 with a message naming the file and the byte offset. */
int tri_read(const char* path, Scene* out, char* err, size_t errlen);

/* Write a .tri file via a temporary and a rename. 0, or -1 with a message. */
int tri_write(const char* path, const Scene* s, char* err, size_t errlen);

/* Streaming reader. tri_open validates the header and the file size and fills header_out
 * (everything but the triangles: num_triangles set, tris NULL). */
struct TriReader;
TriReader* tri_open(const char* path, Scene* header_out, char* err, size_t errlen);
/* Read up to max_count records into dst; returns the number read (0 at the end), or -1 with a
 * message (short read, NaN/Inf with its record index). */
long tri_read_records(TriReader* r, Triangle* dst, long max_count, char* err, size_t errlen);
void tri_close(TriReader* r);

/* Header encode/decode on a TRI_HEADER_SIZE buffer (for tests and tools). */
void tri_encode_header(const Scene* s, unsigned char* buf);

#endif
