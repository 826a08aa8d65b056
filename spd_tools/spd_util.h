/* spd_util.h: error messages, shared by spd_tools (output files: safe_output.h). */
#ifndef SPD_UTIL_H
#define SPD_UTIL_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

/* printf into err (if non-NULL), made printable (spd_printable: a message may quote the file);
 * returns -1 so callers can `return spd_fail(...)`. */
int spd_fail(char* err, size_t errlen, const char* fmt, ...) __attribute__((format(printf, 3, 4)));

/* Bytes of the valid UTF-8 sequence at s (1 for ASCII), or 0 when it is not one (overlong, a
 * surrogate, beyond U+10FFFF, cut short). */
int spd_utf8_length(const unsigned char* s);

/* text with every byte a terminal would act on written as \xNN: the C0 controls, DEL, the C1
 * controls and any byte that is not valid UTF-8; printable text and valid UTF-8 stay as they are.
 * A scene's name and a file's words reach messages and stdout through it. Returns out. */
char* spd_printable(const char* text, char* out, size_t outlen);

/* The most triangles a scene read from a file may hold: a quarter of this machine's memory in
 * triangles (the rest is for the renderer's buffers, the copies of the distribution and the
 * system). An NFF file's spheres and cones are checked against it before they are tessellated
 * (a sphere of some 20 bytes becomes 192 triangles of 60). */
int64_t spd_triangle_budget(void);

/* Opens path for reading ("rb") only if it is a regular file, checked on the opened descriptor.
 * It is opened without blocking, so a FIFO (or a device) in its place cannot hang the reader.
 * NULL with "PATH: cannot open: <reason>" or "PATH: not a regular file". */
FILE* spd_open_regular(const char* path, char* err, size_t errlen);

#endif
