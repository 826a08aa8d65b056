/* spd_util.cpp: error formatting (output files: safe_output.cpp). */
#include "spd_util.h"
#include "scene.h"

#include <errno.h>
#include <fcntl.h>
#include <stdarg.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

int spd_fail(char* err, size_t errlen, const char* fmt, ...) {
  if (err && errlen) {
    char raw[2048];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(raw, sizeof raw, fmt, ap);
    va_end(ap);
    spd_printable(raw, err, errlen);
  }
  return -1;
}

int spd_utf8_length(const unsigned char* s) {
  int n;
  unsigned int cp;
  if (s[0] < 0x80) return 1;
  if (s[0] >= 0xC2 && s[0] <= 0xDF) n = 2, cp = s[0] & 0x1F;
  else if (s[0] >= 0xE0 && s[0] <= 0xEF) n = 3, cp = s[0] & 0x0F;
  else if (s[0] >= 0xF0 && s[0] <= 0xF4) n = 4, cp = s[0] & 0x07;
  else return 0;
  for (int k = 1; k < n; k++) {
    if ((s[k] & 0xC0) != 0x80) return 0;
    cp = (cp << 6) | (s[k] & 0x3F);
  }
  if ((n == 3 && (cp < 0x800 || (cp >= 0xD800 && cp <= 0xDFFF))) || (n == 4 && (cp < 0x10000 || cp > 0x10FFFF)))
    return 0;
  return n;
}

char* spd_printable(const char* text, char* out, size_t outlen) {
  size_t at = 0;
  if (!outlen) return out;
  const unsigned char* s = (const unsigned char*)text;
  while (*s) {
    int n = spd_utf8_length(s);
    const int c1 = n == 2 && s[0] == 0xC2 && s[1] < 0xA0; /* U+0080..U+009F */
    char piece[8];
    size_t len;
    if (n == 0 || c1 || *s < 0x20 || *s == 0x7F) {
      len = (size_t)snprintf(piece, sizeof piece, "\\x%02x", *s);
      n = 1;
    } else {
      memcpy(piece, s, (size_t)n);
      len = (size_t)n;
    }
    if (at + len >= outlen) break;
    memcpy(out + at, piece, len);
    at += len;
    s += n;
  }
  out[at] = '\0';
  return out;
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

int64_t spd_triangle_budget(void) {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
  const int64_t memory = pages > 0 && page > 0 ? (int64_t)pages * page : (int64_t)4 << 30;
  return memory / 4 / (int64_t)sizeof(Triangle);
}
