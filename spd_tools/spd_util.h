/* spd_util.h: error messages and safe (temporary + rename) output, shared by spd_tools. */
#ifndef SPD_UTIL_H
#define SPD_UTIL_H

#include <stddef.h>
#include <stdio.h>

/* printf into err (if non-NULL); returns -1 so callers can `return spd_fail(...)`. */
int spd_fail(char* err, size_t errlen, const char* fmt, ...) __attribute__((format(printf, 3, 4)));

/* Open "<path>.tmp.<pid>" for writing; its name goes to tmp. NULL with a message on failure. */
FILE* spd_open_temp(const char* path, char* tmp, size_t tmplen, const char* mode, char* err,
                    size_t errlen);

/* Close the temporary; if ok and every write succeeded, rename it onto path, else remove it. */
int spd_close_temp(FILE* f, const char* tmp, const char* path, int ok, char* err, size_t errlen);

#endif
