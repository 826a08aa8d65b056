/* spd_util.h: error messages, shared by spd_tools (output files: safe_output.h). */
#ifndef SPD_UTIL_H
#define SPD_UTIL_H

#include <stddef.h>
#include <stdio.h>

/* printf into err (if non-NULL); returns -1 so callers can `return spd_fail(...)`. */
int spd_fail(char* err, size_t errlen, const char* fmt, ...) __attribute__((format(printf, 3, 4)));

/* Opens path for reading ("rb") only if it is a regular file, checked on the opened descriptor.
 * It is opened without blocking, so a FIFO (or a device) in its place cannot hang the reader.
 * NULL with "PATH: cannot open: <reason>" or "PATH: not a regular file". */
FILE* spd_open_regular(const char* path, char* err, size_t errlen);

#endif
