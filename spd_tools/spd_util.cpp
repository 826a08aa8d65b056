/* spd_util.cpp: error formatting (output files: safe_output.cpp). */
#include "spd_util.h"

#include <errno.h>
#include <fcntl.h>
#include <stdarg.h>
#include <string.h>
#include <sys/stat.h>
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

FILE* spd_open_regular(const char* path, char* err, size_t errlen) {
  int fd = open(path, O_RDONLY | O_NONBLOCK);
  if (fd < 0) {
    spd_fail(err, errlen, "%s: cannot open: %s", path, strerror(errno));
    return NULL;
  }
  struct stat st;
  if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    close(fd);
    spd_fail(err, errlen, "%s: not a regular file", path);
    return NULL;
  }
  int flags = fcntl(fd, F_GETFL);
  if (flags >= 0) fcntl(fd, F_SETFL, flags & ~O_NONBLOCK);
  FILE* f = fdopen(fd, "rb");
  if (!f) {
    spd_fail(err, errlen, "%s: cannot open: %s", path, strerror(errno));
    close(fd);
  }
  return f;
}
