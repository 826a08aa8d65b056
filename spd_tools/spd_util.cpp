/* spd_util.cpp: error formatting and write-to-temporary-then-rename output. */
#include "spd_util.h"

#include <errno.h>
#include <stdarg.h>
#include <string.h>
#include <unistd.h>

int spd_fail(char* err, size_t errlen, const char* fmt, ...) {
  if (err && errlen) {
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err, errlen, fmt, ap);
    va_end(ap);
  }
  return -1;
}

FILE* spd_open_temp(const char* path, char* tmp, size_t tmplen, const char* mode, char* err,
                    size_t errlen) {
  if ((size_t)snprintf(tmp, tmplen, "%s.tmp.%ld", path, (long)getpid()) >= tmplen) {
    spd_fail(err, errlen, "%s: path too long", path);
    return NULL;
  }
  FILE* f = fopen(tmp, mode);
  if (!f) spd_fail(err, errlen, "%s: cannot create: %s", tmp, strerror(errno));
  return f;
}

int spd_close_temp(FILE* f, const char* tmp, const char* path, int ok, char* err, size_t errlen) {
  if (ferror(f)) ok = 0;
  int saved = errno;
  if (fclose(f) != 0) ok = 0;
  if (!ok) {
    remove(tmp);
    return spd_fail(err, errlen, "%s: write failed: %s", path, strerror(saved ? saved : errno));
  }
  if (rename(tmp, path) != 0) {
    saved = errno;
    remove(tmp);
    return spd_fail(err, errlen, "%s: cannot rename the temporary into place: %s", path,
                    strerror(saved));
  }
  return 0;
}
